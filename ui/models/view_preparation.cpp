#include "models/view_preparation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/series_sampling.hpp"
#include "pipeline/process.hpp"
#include "scene/track_colouring.hpp"

namespace divenav::ui {

namespace {

void check_cancel(const std::atomic<bool>* cancel) {
  if (cancel && cancel->load()) throw ProcessCancelled();
}

SharedSeries share(std::vector<double> values) {
  return std::make_shared<const std::vector<double>>(std::move(values));
}

// Unwrapped, shifted by whole turns to start near `near_deg` (so the curves overlay).
std::vector<double> unwrapped_near(const std::vector<double>& heading_deg, double near_deg) {
  std::vector<double> out = unwrap_degrees(heading_deg);
  const auto first = std::find_if(out.begin(), out.end(), [](double v) { return !std::isnan(v); });
  if (first == out.end() || std::isnan(near_deg)) return out;
  const double turns = std::round((near_deg - *first) / 360.0);
  for (double& v : out) v += 360.0 * turns;
  return out;
}

double first_finite(const std::vector<double>& values) {
  const auto first =
      std::find_if(values.begin(), values.end(), [](double v) { return !std::isnan(v); });
  return first == values.end() ? std::nan("") : *first;
}

// The smoother is the comparison's best estimate: the reference when there is no truth.
int reference_heading(const std::vector<MethodHeading>& headings, bool& against_truth) {
  against_truth = false;
  for (std::size_t k = 0; k < headings.size(); ++k) {
    if (headings[k].role == HeadingRole::truth) {
      against_truth = true;
      return static_cast<int>(k);
    }
  }
  for (std::size_t k = 0; k < headings.size(); ++k) {
    if (is_reference_heading(headings[k])) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace

bool is_reference_heading(const MethodHeading& heading) {
  return heading.role == HeadingRole::method && heading.reference;
}

DepthBands depth_bands(const Track& track) {
  DepthBands out;
  for (auto& counts : out.mode_counts) counts.assign(track.size() + 1, 0);
  for (std::size_t i = 0; i < track.size(); ++i) {
    for (std::size_t m = 0; m < out.mode_counts.size(); ++m) {
      out.mode_counts[m][i + 1] =
          out.mode_counts[m][i] + (static_cast<std::size_t>(track.mode[i]) == m ? 1 : 0);
    }
  }
  for (const double d : track.depth_m) {
    if (std::isnan(d)) continue;
    out.has_depth = true;
    out.deepest_m = std::max(out.deepest_m, d);
  }
  double coldest = std::numeric_limits<double>::infinity();
  double warmest = -coldest;
  for (const double v : track.temp_c) {
    if (std::isnan(v)) continue;
    coldest = std::min(coldest, v);
    warmest = std::max(warmest, v);
  }
  if (std::isfinite(coldest)) out.temperature_c = std::array<double, 2>{coldest, warmest};
  return out;
}

HeadingCurves heading_curves(const DiveData& data) {
  HeadingCurves out;
  const auto& headings = data.headings;
  double first_heading = std::nan("");
  for (const MethodHeading& h : headings) {
    std::vector<double> unwrapped = unwrapped_near(h.heading_deg, first_heading);
    if (std::isnan(first_heading)) first_heading = first_finite(unwrapped);
    out.unwrapped_deg.push_back(share(std::move(unwrapped)));
    out.sigma_deg.push_back(h.sigma_deg.size() == h.heading_deg.size() && !h.sigma_deg.empty()
                                ? share(h.sigma_deg)
                                : nullptr);
  }
  out.reference = reference_heading(headings, out.against_truth);
  out.residual_deg.assign(headings.size(), nullptr);
  if (out.reference < 0) return out;
  const MethodHeading& reference = headings[static_cast<std::size_t>(out.reference)];
  const std::vector<double> reference_unwrapped = unwrap_degrees(reference.heading_deg);
  for (std::size_t k = 0; k < headings.size(); ++k) {
    const MethodHeading& h = headings[k];
    if (static_cast<int>(k) == out.reference || h.role == HeadingRole::truth) continue;
    std::vector<double> residual(h.heading_deg.size());
    for (std::size_t i = 0; i < h.heading_deg.size(); ++i) {
      const double truth = value_at(*reference.t_s, reference_unwrapped, (*h.t_s)[i]);
      residual[i] = wrap_180(h.heading_deg[i] - truth);
    }
    out.residual_deg[k] = share(std::move(residual));
  }
  return out;
}

RawSignals raw_signals(const SensorLog& log) {
  RawSignals out;
  out.t_s = std::make_shared<const std::vector<double>>(log.t_s);
  std::array<std::vector<double>, 3> axes;
  std::vector<double> magnitude(log.size());
  for (auto& axis : axes) axis.resize(log.size());
  for (std::size_t i = 0; i < log.size(); ++i) {
    for (int a = 0; a < 3; ++a) axes[a][i] = log.accel_mps2[i][a];
    magnitude[i] = log.accel_mps2[i].norm();
  }
  for (int a = 0; a < 3; ++a) out.accel_mps2[a] = share(std::move(axes[a]));
  out.magnitude_mps2 = share(std::move(magnitude));
  return out;
}

PlanExtent plan_extent(const Track& track) {
  PlanExtent out;
  if (track.size() == 0) return out;
  out.low_en_m = out.high_en_m = track.position_enu_m.front().head<2>();
  for (const Eigen::Vector3d& p : track.position_enu_m) {
    out.low_en_m = out.low_en_m.cwiseMin(p.head<2>());
    out.high_en_m = out.high_en_m.cwiseMax(p.head<2>());
  }
  // Every ellipse: the largest is usually at an end, but a long gap between fixes can put it
  // anywhere.
  for (const Eigen::Matrix2d& cov : track.cov_en_m2) {
    out.largest_ellipse_m = std::max(out.largest_ellipse_m, ellipse_95(cov).semi_major_m);
  }
  return out;
}

std::shared_ptr<const PreparedViews> prepare_views(const DiveData& data,
                                                   const std::atomic<bool>* cancel) {
  auto views = std::make_shared<PreparedViews>();
  const Track& track = data.track;
  views->track_3d = build_track_geometry(track, suggested_depth_exaggeration(track));
  check_cancel(cancel);
  views->depth = depth_bands(track);
  views->plan = plan_extent(track);
  check_cancel(cancel);
  views->heading = heading_curves(data);
  check_cancel(cancel);
  if (data.log) views->sensor = raw_signals(*data.log);
  return views;
}

}  // namespace divenav::ui
