#include "models/session_text.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "formats/json_text.hpp"
#include "io/input_error.hpp"
#include "pipeline/dive_summary.hpp"
#include "pipeline/summary_reader.hpp"
#include "track/track_io.hpp"

namespace divenav::ui {

namespace {

using nlohmann::json;

std::string kind_word(InputKind kind) {
  switch (kind) {
    case InputKind::demo:
      return "demo";
    case InputKind::sensor_log:
      return "log";
    case InputKind::track_csv:
      return "track";
    case InputKind::session:
      return "session";
    case InputKind::dive_log:
      return "divelog";
    case InputKind::none:
      break;
  }
  return "none";
}

InputKind kind_from_word(const std::string& word, const std::string& source) {
  for (const InputKind kind : {InputKind::demo, InputKind::sensor_log, InputKind::track_csv,
                               InputKind::dive_log, InputKind::none}) {
    if (kind_word(kind) == word) return kind;
  }
  throw InputError(source, 0, 0, "unknown input kind '" + word + "' (demo, log, track, divelog)");
}

json settings_json(const ProcessSettings& s) {
  json fixes = json::array();
  for (const SurfaceFix& fix : s.extra_fixes) {
    fixes.push_back({{"t_s", fix.t_s},
                     {"lat_deg", fix.lat_deg},
                     {"lon_deg", fix.lon_deg},
                     {"sigma_m", fix.sigma_m}});
  }
  json out = {{"platform", to_string(s.platform)},
              {"water", s.water == Water::sea ? "sea" : "fresh"},
              {"smoother", s.dead_reckoning.smooth},
              {"extra_fixes", fixes}};
  if (s.surface_pressure_hpa) out["surface_pressure_hpa"] = *s.surface_pressure_hpa;
  return out;
}

// The parameters of the device and diver model: given by the user, or estimated by the pipeline.
json calibration_json(const DiveData& data) {
  const ProcessSettings& s = data.settings;
  json out = json::object();
  if (s.declination_deg) out["declination_deg"] = *s.declination_deg;
  if (s.stride_given) {
    out["stride_m"] = {{"value", s.dead_reckoning.stride_m},
                       {"sigma", s.dead_reckoning.stride_sigma_m},
                       {"source", "given"}};
  } else if (data.summary && data.summary->stride_m) {
    out["stride_m"] = {{"value", *data.summary->stride_m},
                       {"sigma", data.summary->stride_sigma_m.value_or(0.0)},
                       {"source", "estimated"}};
  }
  if (s.current_given) {
    out["current_mps"] = {{"east", s.dead_reckoning.current_en_mps.x()},
                          {"north", s.dead_reckoning.current_en_mps.y()},
                          {"sigma", s.dead_reckoning.current_sigma_mps},
                          {"source", "given"}};
  } else if (data.summary && data.summary->current_en_mps) {
    out["current_mps"] = {{"east", data.summary->current_en_mps->x()},
                          {"north", data.summary->current_en_mps->y()},
                          {"source", "estimated"}};
  }
  return out;
}

void read_settings(const json& j, const json& calibration, ProcessSettings& s,
                   const std::string& source) {
  try {
    s.platform = platform_from_string(j.value("platform", std::string("diver")));
  } catch (const std::invalid_argument& error) {
    // fuzz_session_text: an unknown word escaped as invalid_argument, not the file's error.
    throw InputError(source, 0, 0, std::string("session processing: ") + error.what());
  }
  s.water = j.value("water", std::string("sea")) == "fresh" ? Water::fresh : Water::sea;
  s.dead_reckoning.smooth = j.value("smoother", true);
  if (j.contains("surface_pressure_hpa"))
    s.surface_pressure_hpa = j.at("surface_pressure_hpa").get<double>();
  for (const auto& fix : j.value("extra_fixes", json::array())) {
    s.extra_fixes.push_back({fix.at("t_s").get<double>(), fix.at("lat_deg").get<double>(),
                             fix.at("lon_deg").get<double>(), fix.value("sigma_m", 5.0)});
  }
  if (calibration.contains("declination_deg")) {
    s.declination_deg = calibration.at("declination_deg").get<double>();
  }
  if (calibration.contains("stride_m") && calibration["stride_m"].value("source", "") == "given") {
    s.stride_given = true;
    s.dead_reckoning.stride_m = calibration["stride_m"].at("value").get<double>();
    s.dead_reckoning.stride_sigma_m = calibration["stride_m"].at("sigma").get<double>();
  }
  if (calibration.contains("current_mps") &&
      calibration["current_mps"].value("source", "") == "given") {
    const json& c = calibration["current_mps"];
    s.current_given = true;
    s.dead_reckoning.current_en_mps = {c.at("east").get<double>(), c.at("north").get<double>()};
    s.dead_reckoning.current_sigma_mps = c.at("sigma").get<double>();
  }
}

json view_json(const ViewState& v) {
  json out = {{"colouring", v.colouring},
              {"ellipse_spacing_s", v.ellipse_spacing_s},
              {"plan_grid", v.plan_grid}};
  if (v.depth_exaggeration) out["depth_exaggeration"] = *v.depth_exaggeration;
  if (v.cursor_t_s) out["cursor_t_s"] = *v.cursor_t_s;
  return out;
}

ViewState read_view(const json& j) {
  ViewState v;
  v.colouring = j.value("colouring", v.colouring);
  v.ellipse_spacing_s = j.value("ellipse_spacing_s", v.ellipse_spacing_s);
  v.plan_grid = j.value("plan_grid", v.plan_grid);
  if (j.contains("depth_exaggeration"))
    v.depth_exaggeration = j.at("depth_exaggeration").get<double>();
  if (j.contains("cursor_t_s")) v.cursor_t_s = j.at("cursor_t_s").get<double>();
  return v;
}

}  // namespace

std::string session_json(const DiveData& data, const ViewState& view,
                         const std::filesystem::path& session_path, const SessionExtras& extras) {
  json input = {{"kind", kind_word(data.kind)}};
  if (data.kind == InputKind::demo && data.demo) {
    input["demo"] = {
        {"scenario", data.demo->scenario}, {"seed", data.demo->seed}, {"grade", data.demo->grade}};
  }
  const std::filesystem::path& input_path = data.input_path;
  if (data.dive_number != 1) input["dive"] = data.dive_number;
  if (!data.input_format.empty()) input["format"] = data.input_format;
  if (!input_path.empty()) {
    input["path"] = std::filesystem::absolute(input_path).string();
    input["relative_path"] =
        std::filesystem::absolute(input_path)
            .lexically_relative(std::filesystem::absolute(session_path).parent_path())
            .string();
  }
  json results = json::object();
  if (data.track.size()) results["track_csv"] = format_track_csv(data.track);
  if (data.summary && !data.summary_from_track_only) {
    results["summary"] = json::parse(summary_json(*data.summary));
  }
  json session = {{"divenav_session", kSessionFormatVersion},
                  {"title", data.title},
                  {"input", input},
                  {"processing", settings_json(data.settings)},
                  {"calibration", calibration_json(data)},
                  {"view", view_json(view)},
                  {"results", results}};
  const std::string& plan = extras.plan_json.empty() ? data.plan_json : extras.plan_json;
  if (!plan.empty()) session["plan"] = json::parse(plan);
  if (!extras.autosaved_utc.empty()) session["autosaved_utc"] = extras.autosaved_utc;
  return session.dump(1) + "\n";
}

SessionContent parse_session_text(std::string_view text, const std::filesystem::path& path) {
  const std::string source = path.string();
  const json j = parse_json_text(text, source, "session is not valid JSON");
  // Not j.value(): a version that is not a number would throw type_error (fuzz_session_text).
  const auto found = j.is_object() ? j.find("divenav_session") : j.end();
  const long long version =
      found != j.end() && found->is_number_integer() ? found->get<long long>() : 0;
  if (version != kSessionFormatVersion) {
    throw InputError(source, 0, 0,
                     "session format " + std::to_string(version) +
                         " is not one this DiveNav reads (" +
                         std::to_string(kSessionFormatVersion) + ")");
  }
  SessionContent content;
  DiveData& data = content.data;
  try {
    const json& input = j.at("input");
    data.kind = kind_from_word(input.at("kind").get<std::string>(), source);
    data.title = j.value("title", path.filename().string());
    data.dive_number = input.value("dive", std::size_t{1});
    data.input_format = input.value("format", std::string());
    data.source_path = path;
    read_settings(j.value("processing", json::object()), j.value("calibration", json::object()),
                  data.settings, source);
    data.saved_view = read_view(j.value("view", json::object()));
    const json& results = j.at("results");
    // A session of a plan alone (nothing opened yet) has no track.
    if (results.contains("track_csv") || data.kind != InputKind::none) {
      data.track = parse_track_csv(results.at("track_csv").get<std::string>(), source + " (track)");
    }
    if (j.contains("plan")) data.plan_json = j.at("plan").dump(2) + "\n";
    if (results.contains("summary")) {
      data.summary = parse_summary_json(results.at("summary").dump(), source + " (summary)");
    }
    if (data.kind == InputKind::demo && input.contains("demo")) {
      DemoRecipe recipe;
      recipe.scenario = input["demo"].value("scenario", recipe.scenario);
      recipe.seed = input["demo"].value("seed", recipe.seed);
      recipe.grade = input["demo"].value("grade", recipe.grade);
      data.demo = recipe;
    } else if (input.contains("path")) {
      data.input_path = input.at("path").get<std::string>();
      content.relative_path = input.value("relative_path", std::string());
    }
  } catch (const json::exception& error) {
    throw InputError(source, 0, 0, std::string("unexpected session content: ") + error.what());
  }
  return content;
}

}  // namespace divenav::ui
