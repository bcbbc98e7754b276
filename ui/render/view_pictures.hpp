#pragma once
// Each view as a picture, without a window on screen: the 2-D views are the real widgets
// rendered off screen (Qt's offscreen platform is enough, no display needed); the 3-D view is
// the same VTK scene in an off-screen VTK window (Debian's VTK is GLX-only: an X server is
// needed, xvfb-run provides one). The window's File > Export pictures and `divenav render`
// both use these.
#include <QImage>
#include <QSize>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "models/dive_data.hpp"
#include "models/prepared_views.hpp"
#include "models/view_state.hpp"

namespace divenav::ui {

enum class ViewId { track3d, plan, depth, heading, sensor_signals, summary };

[[nodiscard]] const std::vector<ViewId>& all_views();
[[nodiscard]] std::string view_name(ViewId view);  // "track3d", "plan", ...
[[nodiscard]] std::optional<ViewId> view_from_name(const std::string& name);
[[nodiscard]] bool needs_display(ViewId view);

// A 2-D view (not track3d) at `size` logical pixels. `views`: prepared for `data`
// (view_preparation.hpp; prepared here when null).
[[nodiscard]] QImage render_2d_view(ViewId view, const std::shared_ptr<const DiveData>& data,
                                    const ViewState& state, double cursor_t_s, QSize size,
                                    std::shared_ptr<const PreparedViews> views = nullptr);

// The 3-D view through an off-screen VTK window. Needs an X server (see above).
[[nodiscard]] QImage render_3d_view(const std::shared_ptr<const DiveData>& data,
                                    const ViewState& state, double cursor_t_s, QSize size,
                                    std::shared_ptr<const PreparedViews> views = nullptr);

// Where the 3-D picture's parts are after one off-screen render at `size` (window pixels,
// origin bottom-left: x min, x max, y min, y max): the 3-D scene, the caption strip and the
// caption's text, the legend column. Needs an X server, like render_3d_view.
struct ThreeDimensionalLayout {
  std::array<double, 4> scene_px{};
  std::array<double, 4> caption_strip_px{};
  std::array<double, 4> caption_text_px{};
  std::array<double, 4> legend_column_px{};
};
[[nodiscard]] ThreeDimensionalLayout lay_out_3d_view(const std::shared_ptr<const DiveData>& data,
                                                     QSize size);

}  // namespace divenav::ui
