#include "plan/diver_profile.hpp"

#include <cmath>
#include <stdexcept>

#include "io/file_text.hpp"
#include "plan/json_fields.hpp"

namespace divenav {

DiverProfile stride_from_kick_counts(double line_m, const std::vector<double>& legs_kicks) {
  if (!(line_m > 0.0)) throw std::invalid_argument("the line length must be > 0 m");
  DiverProfile p;
  p.line_m = line_m;
  std::vector<double> strides;
  for (const double kicks : legs_kicks) {
    if (kicks > 0.0) {
      strides.push_back(line_m / kicks);
      p.legs_kicks.push_back(kicks);
    }
  }
  if (strides.empty()) throw std::invalid_argument("no leg with kicks to calibrate the stride");
  double sum = 0.0;
  for (const double s : strides) sum += s;
  p.stride_m = sum / strides.size();
  if (strides.size() > 1) {
    double squares = 0.0;
    for (const double s : strides) squares += (s - p.stride_m) * (s - p.stride_m);
    p.stride_sd_m = std::sqrt(squares / (strides.size() - 1.0));
  }
  return p;
}

nlohmann::json diver_profile_json(const DiverProfile& p) {
  return {{"divenav_diver_profile", 1},   {"stride_m", p.stride_m},
          {"stride_sd_m", p.stride_sd_m}, {"line_m", p.line_m},
          {"legs_kicks", p.legs_kicks},   {"source", p.source}};
}

void save_diver_profile(const std::filesystem::path& path, const DiverProfile& profile) {
  write_file_text(path, diver_profile_json(profile).dump(2) + "\n");
}

DiverProfile load_diver_profile(const std::filesystem::path& path) {
  const JsonDocument doc(path.string(), read_file_text(path));
  doc.require_keys_within(
      "", {"divenav_diver_profile", "stride_m", "stride_sd_m", "line_m", "legs_kicks", "source"});
  (void)doc.number("/divenav_diver_profile", std::nullopt, 1.0, 1.0);
  DiverProfile p;
  p.stride_m = doc.number("/stride_m", std::nullopt, 0.05, 5.0);
  p.stride_sd_m = doc.number("/stride_sd_m", 0.0, 0.0, 5.0);
  p.line_m = doc.number("/line_m", 0.0, 0.0, 1e5);
  if (doc.find("/legs_kicks")) {
    const std::size_t n = doc.array_size("/legs_kicks", 0);
    for (std::size_t i = 0; i < n; ++i)
      p.legs_kicks.push_back(
          doc.number("/legs_kicks/" + std::to_string(i), std::nullopt, 0.0, 1e6));
  }
  p.source = doc.text("/source", "");
  return p;
}

}  // namespace divenav
