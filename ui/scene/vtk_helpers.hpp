#pragma once
// Small VTK helpers the scene's layers share: colours from the common scheme, a polyline
// (optionally a subset of its points) and its per-point colour values.
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "models/colour_scheme.hpp"

class vtkDoubleArray;
class vtkPolyData;
class vtkProperty;
class vtkTextProperty;

namespace divenav::ui {

inline constexpr Rgb kSceneInk{40, 44, 52};

void set_colour(vtkProperty* property, Rgb colour);
void set_text_colour(vtkTextProperty* property, Rgb colour);
// A plain text style: `size_pt`, no shadow, not bold, the scene's ink.
void set_text_style(vtkTextProperty* property, int size_pt);

// One polyline through `points` (or through `points[subset[k]]`, in that order).
[[nodiscard]] vtkSmartPointer<vtkPolyData> make_polyline(const std::vector<Eigen::Vector3d>& points,
                                                         const std::vector<std::size_t>* subset);
[[nodiscard]] vtkSmartPointer<vtkDoubleArray> make_scalars(const std::vector<double>& values,
                                                           const std::vector<std::size_t>* subset);

}  // namespace divenav::ui
