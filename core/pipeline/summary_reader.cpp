#include "pipeline/summary_reader.hpp"

#include <nlohmann/json.hpp>

#include "formats/json_text.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"

namespace divenav {

namespace {

using nlohmann::json;

double number(const json& object, const char* key, const std::string& source) {
  const auto found = object.find(key);
  if (found == object.end() || !found->is_number()) {
    throw InputError(source, 0, 0,
                     std::string("summary field '") + key + "' missing or not a number");
  }
  return found->get<double>();
}

std::vector<std::string> words(const json& object, const char* key) {
  std::vector<std::string> out;
  if (const auto found = object.find(key); found != object.end() && found->is_array()) {
    for (const auto& item : *found) {
      if (item.is_string()) out.push_back(item.get<std::string>());
    }
  }
  return out;
}

std::optional<LatLon> lat_lon(const json& object) {
  if (!object.is_object() || !object.contains("lat") || !object.contains("lon"))
    return std::nullopt;
  return LatLon{object.at("lat").get<double>(), object.at("lon").get<double>()};
}

DiveSummary from_json(const json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source, 1, 1, "a summary is a JSON object");
  DiveSummary s;
  s.source = j.value("source", std::string());
  s.platform = j.value("platform", std::string());
  s.duration_s = number(j, "duration_s", source);
  s.distance_m = number(j, "distance_m", source);
  s.max_depth_m = number(j, "max_depth_m", source);
  s.kicks = static_cast<std::size_t>(number(j, "kicks", source));
  if (const auto found = j.find("final_position"); found != j.end()) {
    s.final_position_enu_m = {number(*found, "east_m", source), number(*found, "north_m", source),
                              number(*found, "up_m", source)};
    s.final_lat_lon = lat_lon(*found);
  }
  if (const auto found = j.find("final_ellipse_95"); found != j.end()) {
    s.final_ellipse.semi_major_m = number(*found, "semi_major_m", source);
    s.final_ellipse.semi_minor_m = number(*found, "semi_minor_m", source);
    s.final_ellipse.major_axis_heading_deg = number(*found, "major_axis_heading_deg", source);
  }
  if (const auto found = j.find("origin"); found != j.end()) s.origin = lat_lon(*found);
  if (const auto found = j.find("stride_m"); found != j.end()) {
    s.stride_m = number(*found, "value", source);
    s.stride_sigma_m = number(*found, "sigma", source);
    for (const auto& [key, field] :
         {std::pair{"start", &s.stride_start_m}, std::pair{"end", &s.stride_end_m},
          std::pair{"prior", &s.stride_prior_m}}) {
      if (found->contains(key)) {
        *field = Eigen::Vector2d(number(*found, key, source),
                                 number(*found, (std::string(key) + "_sigma").c_str(), source));
      }
    }
  }
  if (const auto found = j.find("current_mps"); found != j.end()) {
    s.current_en_mps =
        Eigen::Vector2d(number(*found, "east", source), number(*found, "north", source));
    s.current_sigma_en_mps = Eigen::Vector2d(number(*found, "sigma_east", source),
                                             number(*found, "sigma_north", source));
  }
  if (const auto found = j.find("heading_bias_deg"); found != j.end()) {
    s.heading_bias_deg = number(*found, "value", source);
    s.heading_bias_sigma_deg = number(*found, "sigma", source);
  }
  if (const auto found = j.find("mounting_yaw_deg"); found != j.end()) {
    s.mount_yaw_deg = number(*found, "value", source);
    s.mount_yaw_sigma_deg = number(*found, "sigma", source);
    s.mount_yaw_from_kicks_deg = number(*found, "from_kicks", source);
    s.mount_yaw_from_kicks_sigma_deg = number(*found, "from_kicks_sigma", source);
  }
  if (j.contains("depth_sigma_m")) s.depth_sigma_m = number(j, "depth_sigma_m", source);
  s.warnings = words(j, "warnings");
  s.not_estimated = words(j, "not_estimated");
  return s;
}

}  // namespace

DiveSummary parse_summary_json(std::string_view text, const std::string& source_name) {
  // parse_json_text also turns a number beyond a double (1e1013) into an InputError.
  const json parsed = parse_json_text(text, source_name);
  try {
    return from_json(parsed, source_name);
  } catch (const json::exception& error) {
    throw InputError(source_name, 0, 0, std::string("unexpected summary content: ") + error.what());
  }
}

DiveSummary read_summary_json(const std::filesystem::path& path) {
  return parse_summary_json(read_file_text(path), path.string());
}

}  // namespace divenav
