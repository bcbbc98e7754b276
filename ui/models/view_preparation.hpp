#pragma once
// Prepares everything the views draw for one dive (prepared_views.hpp). Runs on the load job's
// worker thread; the headless pictures and tests call it directly. Throws ProcessCancelled when
// `cancel` is set between views.
#include <atomic>
#include <memory>

#include "models/dive_data.hpp"
#include "models/prepared_views.hpp"

namespace divenav::ui {

[[nodiscard]] std::shared_ptr<const PreparedViews> prepare_views(
    const DiveData& data, const std::atomic<bool>* cancel = nullptr);

// The smoother (EKF + RTS) of the attitude comparison: the best estimate, the residuals'
// reference when there is no truth.
[[nodiscard]] bool is_reference_heading(const MethodHeading& heading);

// The parts, for views and tests that need only one.
[[nodiscard]] DepthBands depth_bands(const Track& track);
[[nodiscard]] HeadingCurves heading_curves(const DiveData& data);
[[nodiscard]] RawSignals raw_signals(const SensorLog& log);
[[nodiscard]] PlanExtent plan_extent(const Track& track);

}  // namespace divenav::ui
