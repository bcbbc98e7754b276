#pragma once
// A diver's kick calibration, as divers are taught it: swim a known line out and back counting
// kicks; each leg gives metres per kick, their mean is the stride and their spread how much one
// leg's stride may differ. Saved as JSON (version 1):
// {"divenav_diver_profile": 1, "stride_m": 0.95, "stride_sd_m": 0.04, "line_m": 50,
//  "legs_kicks": [52, 54, ...], "source": "..."}
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace divenav {

struct DiverProfile {
  double stride_m = 1.0;
  double stride_sd_m = 0.0;  // sample standard deviation over the legs (0 with one leg)
  double line_m = 0.0;
  std::vector<double> legs_kicks;
  std::string source;
};

// Throws std::invalid_argument for a non-positive line or no leg with kicks.
[[nodiscard]] DiverProfile stride_from_kick_counts(double line_m,
                                                   const std::vector<double>& legs_kicks);

[[nodiscard]] nlohmann::json diver_profile_json(const DiverProfile& profile);
void save_diver_profile(const std::filesystem::path& path, const DiverProfile& profile);
// Throws InputError (file, line, column) for a malformed profile.
[[nodiscard]] DiverProfile load_diver_profile(const std::filesystem::path& path);

}  // namespace divenav
