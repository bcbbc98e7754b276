#pragma once
// What a plan's error budget and strides take from outside the plan file: the device profile's
// compass error (`divenav calibrate`) and the diver's kick calibration (`divenav
// calibrate-kicks`), from the paths the plan names or the ones given instead. Shared by
// `divenav plan` and the window's planning mode.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "plan/plan_outcome.hpp"

namespace divenav {

// The compass error a device profile leaves: what its magnetometer fit's standard errors
// allow; nullopt (and a note) when the profile has no magnetometer calibration.
[[nodiscard]] std::optional<double> device_heading_sigma_deg(const std::filesystem::path& path,
                                                             std::vector<std::string>& notes);

// `device` / `diver` override the plan's own "device" / "diver" paths. Throws InputError when
// a profile cannot be read.
[[nodiscard]] PlanInputs plan_inputs(const DivePlan& plan,
                                     const std::optional<std::filesystem::path>& device,
                                     const std::optional<std::filesystem::path>& diver,
                                     std::vector<std::string>& notes);

}  // namespace divenav
