#include "plan/plan_outcome.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "geo/georeference.hpp"

namespace divenav {
namespace {

NavUncertainty route_uncertainty(const PlanRoute& route, const PlanInputs& inputs, double stride_m,
                                 std::vector<std::string>& warnings) {
  NavUncertainty u;
  u.heading_bias_deg =
      route.heading_bias_deg.value_or(inputs.device_heading_sigma_deg.value_or(0.0));
  if (!route.heading_bias_deg && !inputs.device_heading_sigma_deg)
    warnings.push_back(
        "no compass error given (route.uncertainty.heading_bias_deg or a device "
        "profile): the ellipses leave it out");
  u.heading_leg_deg = route.heading_leg_deg.value_or(0.0);
  const double stride_sd =
      route.stride_sd_m.value_or(inputs.diver ? inputs.diver->stride_sd_m : 0.0);
  u.stride_relative = stride_sd / stride_m;
  u.current_mps = route.current_sigma_mps.value_or(0.0);
  return u;
}

std::string format_runtime(double seconds) {
  char text[32];
  const long s = std::lround(seconds);
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

nlohmann::json gas_json(const DivePlan& plan, const PlanOutcome& o) {
  nlohmann::json cylinders = nlohmann::json::array();
  for (std::size_t i = 0; i < o.gas.size(); ++i) {
    const auto& g = plan.deco.gases[i];
    const auto& u = o.gas[i];
    cylinders.push_back({{"gas", g.label()},
                         {"o2", g.o2},
                         {"he", g.he},
                         {"cylinder_l", plan.cylinders[i].volume_l},
                         {"start_bar", plan.cylinders[i].pressure_bar},
                         {"gas_used_l", u.used_l},
                         {"end_bar", u.end_bar},
                         {"reserve_l", u.reserve_l},
                         {"reserve_bar", u.reserve_bar},
                         {"reserve_warning", u.below_reserve}});
  }
  return cylinders;
}

nlohmann::json legs_json(const PlanOutcome& o) {
  nlohmann::json legs = nlohmann::json::array();
  double runtime_s = 0.0;
  for (std::size_t i = 0; i < o.legs.size(); ++i) {
    const auto& l = o.legs[i];
    const auto& e = o.ellipses[i];
    runtime_s += l.time_s;
    legs.push_back({{"course_deg", l.course_deg},
                    {"distance_m", l.distance_m},
                    {"depth_m", l.depth_m},
                    {"ferry_angle_deg", l.ferry_angle_deg},
                    {"steer_deg", l.steer_deg},
                    {"reciprocal_deg", l.reciprocal_deg},
                    {"return_steer_deg", l.return_steer_deg},
                    {"ground_mps", l.ground_mps},
                    {"time_s", l.time_s},
                    {"swim_time_total_s", runtime_s},
                    {"kicks", l.kicks},
                    {"end_east_m", l.end_en_m.x()},
                    {"end_north_m", l.end_en_m.y()},
                    {"ellipse95_end",
                     {{"semi_major_m", e.ellipse95.semi_major_m},
                      {"semi_minor_m", e.ellipse95.semi_minor_m},
                      {"major_axis_heading_deg", e.ellipse95.major_axis_heading_deg},
                      {"mean_offset_east_m", e.mean_offset_en_m.x()},
                      {"mean_offset_north_m", e.mean_offset_en_m.y()}}}});
  }
  return legs;
}

const char* phase_name(SegmentPhase p) {
  switch (p) {
    case SegmentPhase::descent:
      return "descent";
    case SegmentPhase::level:
      return "level";
    case SegmentPhase::ascent:
      return "ascent";
    case SegmentPhase::stop:
      return "stop";
  }
  return "";
}

}  // namespace

PlanOutcome evaluate_plan(const DivePlan& plan, const PlanInputs& inputs) {
  PlanOutcome o;
  if (plan.route) {
    o.stride_m = plan.route->stride_m;
    if (inputs.diver) o.stride_m = inputs.diver->stride_m;
    o.legs = solve_route(*plan.route, o.stride_m);
    o.uncertainty = route_uncertainty(*plan.route, inputs, o.stride_m, o.warnings);
    o.ellipses = turn_point_ellipses(o.legs, plan.route->swim_mps, o.uncertainty);
  }
  o.deco = plan_decompression(plan.deco, plan.levels);
  o.ndl_min = no_decompression_limit_min(plan.deco, plan.levels.front().depth_m);
  o.gas = plan_gas_use(o.deco, plan.cylinders, plan.deco.water, plan.gas);
  for (std::size_t i = 0; i < o.gas.size(); ++i) {
    const std::string name = plan.deco.gases[i].label() + " (gas " + std::to_string(i + 1) + ")";
    if (o.gas[i].empty) {
      o.warnings.push_back(name + ": the plan breathes the cylinder empty");
    } else if (o.gas[i].below_reserve) {
      std::ostringstream w;
      w << name << ": ends at " << std::lround(o.gas[i].end_bar) << " bar, below its reserve of "
        << std::lround(o.gas[i].reserve_bar) << " bar";
      o.warnings.push_back(w.str());
    }
  }
  return o;
}

nlohmann::json plan_outcome_json(const DivePlan& plan, const PlanOutcome& o) {
  nlohmann::json stops = nlohmann::json::array();
  for (const auto& s : o.deco.stops)
    stops.push_back({{"depth_m", s.depth_m}, {"minutes", s.duration_s / 60.0}});
  nlohmann::json switches = nlohmann::json::array();
  for (const auto& s : o.deco.switches) {
    const auto& g = plan.deco.gases[s.gas];
    switches.push_back({{"depth_m", s.depth_m},
                        {"runtime_s", s.runtime_s},
                        {"o2", g.o2},
                        {"he", g.he},
                        {"gas", g.label()}});
  }
  nlohmann::json profile = nlohmann::json::array();
  for (const auto& s : o.deco.segments) {
    profile.push_back({{"start_s", s.start_s},
                       {"end_s", s.end_s},
                       {"start_depth_m", s.start_depth_m},
                       {"end_depth_m", s.end_depth_m},
                       {"gas", s.gas},
                       {"phase", phase_name(s.phase)}});
  }
  nlohmann::json out = {
      {"divenav_plan_result", 1},
      {"runtime_s", o.deco.runtime_s},
      {"runtime", format_runtime(o.deco.runtime_s)},
      {"ndl_min", o.ndl_min ? nlohmann::json(*o.ndl_min) : nlohmann::json(nullptr)},
      {"ndl_depth_m", plan.levels.front().depth_m},
      {"max_depth_m", o.deco.max_depth_m},
      {"stops", stops},
      {"gas_switches", switches},
      {"cylinders", gas_json(plan, o)},
      {"profile", profile},
      {"levels_from_route", plan.levels_from_route},
      {"warnings", o.warnings}};
  nlohmann::json used = nlohmann::json::array(), end_bar = nlohmann::json::array();
  for (const auto& g : o.gas) {
    used.push_back(g.used_l);
    end_bar.push_back(g.end_bar);
  }
  out["gas_used_l"] = used;
  out["end_pressure_bar"] = end_bar;
  if (plan.route) {
    out["legs"] = legs_json(o);
    out["stride_m"] = o.stride_m;
    out["uncertainty"] = {{"heading_bias_deg", o.uncertainty.heading_bias_deg},
                          {"heading_leg_deg", o.uncertainty.heading_leg_deg},
                          {"stride_relative", o.uncertainty.stride_relative},
                          {"current_mps", o.uncertainty.current_mps}};
  }
  return out;
}

std::optional<std::string> route_gpx(const DivePlan& plan, const PlanOutcome& o) {
  if (!plan.route || !plan.route->origin || o.legs.empty()) return std::nullopt;
  const Georeference geo(plan.route->origin->lat_deg, plan.route->origin->lon_deg);
  std::vector<std::pair<std::string, LatLon>> points{{"Start", geo.to_lat_lon(0.0, 0.0)}};
  for (std::size_t i = 0; i < o.legs.size(); ++i) {
    const auto& end = o.legs[i].end_en_m;
    // Built by appending: "T" + to_string trips GCC 12's false -Wrestrict (GCC bug 105329).
    std::string name = i + 1 == o.legs.size() ? "End" : "T";
    if (i + 1 < o.legs.size()) name += std::to_string(i + 1);
    points.push_back({name, geo.to_lat_lon(end.x(), end.y())});
  }
  std::ostringstream gpx;
  gpx.precision(9);
  gpx << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<gpx version=\"1.1\" creator=\"DiveNav\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n";
  for (const auto& [name, p] : points)
    gpx << "  <wpt lat=\"" << p.lat_deg << "\" lon=\"" << p.lon_deg << "\"><name>" << name
        << "</name></wpt>\n";
  gpx << "  <rte>\n    <name>DiveNav plan</name>\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& [name, p] = points[i];
    gpx << "    <rtept lat=\"" << p.lat_deg << "\" lon=\"" << p.lon_deg << "\"><name>" << name
        << "</name>";
    if (i > 0) {
      const auto& leg = o.legs[i - 1];
      gpx << "<desc>steer " << std::lround(leg.steer_deg) << " deg, " << std::lround(leg.kicks)
          << " kicks, " << std::lround(leg.time_s) << " s, " << leg.depth_m << " m</desc>";
    }
    gpx << "</rtept>\n";
  }
  gpx << "  </rte>\n</gpx>\n";
  return gpx.str();
}

}  // namespace divenav
