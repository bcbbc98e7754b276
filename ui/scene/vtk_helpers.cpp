#include "scene/vtk_helpers.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>

namespace divenav::ui {

void set_colour(vtkProperty* property, Rgb colour) {
  property->SetColor(colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
}

void set_text_colour(vtkTextProperty* property, Rgb colour) {
  property->SetColor(colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
}

void set_text_style(vtkTextProperty* property, int size_pt) {
  set_text_colour(property, kSceneInk);
  property->SetFontSize(size_pt);
  property->ShadowOff();
  property->BoldOff();
  property->ItalicOff();
}

vtkSmartPointer<vtkPolyData> make_polyline(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<std::size_t>* subset) {
  const std::size_t count = subset ? subset->size() : points.size();
  vtkNew<vtkPoints> vertices;
  vertices->SetDataTypeToFloat();
  vertices->SetNumberOfPoints(static_cast<vtkIdType>(count));
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(1, static_cast<vtkIdType>(count));
  lines->InsertNextCell(static_cast<int>(count));
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d& p = points[subset ? (*subset)[k] : k];
    vertices->SetPoint(static_cast<vtkIdType>(k), p.x(), p.y(), p.z());
    lines->InsertCellPoint(static_cast<vtkIdType>(k));
  }
  auto polyline = vtkSmartPointer<vtkPolyData>::New();
  polyline->SetPoints(vertices);
  if (count >= 2) polyline->SetLines(lines);
  return polyline;
}

vtkSmartPointer<vtkDoubleArray> make_scalars(const std::vector<double>& values,
                                             const std::vector<std::size_t>* subset) {
  const std::size_t count = subset ? subset->size() : values.size();
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName("colour");
  array->SetNumberOfValues(static_cast<vtkIdType>(count));
  for (std::size_t k = 0; k < count; ++k) {
    array->SetValue(static_cast<vtkIdType>(k), values[subset ? (*subset)[k] : k]);
  }
  return array;
}

}  // namespace divenav::ui
