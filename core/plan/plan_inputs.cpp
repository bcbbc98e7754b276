#include "plan/plan_inputs.hpp"

#include "calib/device_profile.hpp"
#include "calib/navigation_calibration.hpp"

namespace divenav {

std::optional<double> device_heading_sigma_deg(const std::filesystem::path& path,
                                               std::vector<std::string>& notes) {
  const DeviceCalibration c = load_device_profile(path);
  if (!c.estimated.mag_hard_iron) {
    notes.push_back(path.string() +
                    ": the device profile has no magnetometer calibration; its compass error "
                    "is unknown and left out of the ellipses");
    return std::nullopt;
  }
  return compass_heading_sigma_deg(c.report.mag, c.estimated.mag_soft_iron);
}

PlanInputs plan_inputs(const DivePlan& plan, const std::optional<std::filesystem::path>& device,
                       const std::optional<std::filesystem::path>& diver,
                       std::vector<std::string>& notes) {
  PlanInputs inputs;
  const auto device_path = device ? device : plan.device_profile;
  if (device_path) inputs.device_heading_sigma_deg = device_heading_sigma_deg(*device_path, notes);
  const auto diver_path = diver ? diver : plan.diver_profile;
  if (diver_path) inputs.diver = load_diver_profile(*diver_path);
  return inputs;
}

}  // namespace divenav
