// divenav plan PLAN.json --out DIR: the navigation plan with its error budget, gas and
// decompression (issue 13; models in core/plan, docs/planner.md). Writes DIR/plan.json,
// DIR/route.gpx (when the route has an origin) and the printable slate DIR/slate.pdf + .png
// (in builds with the window: the slate is drawn with Qt).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "command_registry.hpp"
#include "io/file_text.hpp"
#include "plan/plan_error.hpp"
#include "plan/plan_inputs.hpp"
#include "plan/plan_outcome.hpp"
#include "plan/plan_rehearsal.hpp"
#include "track/track_io.hpp"

#ifdef DIVENAV_HAS_UI
#include "render/plan_slate.hpp"
#endif

namespace divenav::cli {
namespace {

struct PlanOptions {
  std::filesystem::path plan;
  std::filesystem::path out;
  std::optional<std::filesystem::path> diver;
  std::optional<std::filesystem::path> device;
  bool no_slate = false;
  bool rehearse = false;
  RehearsalSettings rehearsal;
};

void declare(CLI::App& app, PlanOptions& o) {
  app.add_option("PLAN", o.plan, "the divenav-plan JSON file (docs/planner.md)")
      ->required()
      ->type_name("PLAN.json");
  app.add_option("--out", o.out, "folder for plan.json, route.gpx, slate.pdf and slate.png")
      ->required()
      ->type_name("DIR");
  app.add_option("--diver", o.diver, "kick calibration (`divenav calibrate-kicks`): the stride")
      ->type_name("DIVER.json");
  app.add_option("--device", o.device, "device profile (`divenav calibrate`): the compass error")
      ->type_name("PROFILE.json");
  app.add_flag("--no-slate", o.no_slate, "do not draw the slate");
  app.add_flag("--rehearse", o.rehearse,
               "swim the plan in the simulator, reconstruct it, report predicted vs achieved");
  app.add_option("--seed", o.rehearsal.seed, "rehearsal: simulator seed");
  app.add_option("--grade", o.rehearsal.grade, "rehearsal: simulated sensor grade")
      ->check(CLI::IsMember({"ideal", "phone", "mems-good"}));
}

void print_summary(const DivePlan& plan, const PlanOutcome& o) {
  std::printf("runtime %.0f s (%ld:%02ld), max depth %.1f m, no-stop limit at %.1f m: %s\n",
              o.deco.runtime_s, std::lround(o.deco.runtime_s) / 60,
              std::lround(o.deco.runtime_s) % 60, o.deco.max_depth_m, plan.levels.front().depth_m,
              o.ndl_min ? (std::to_string(*o.ndl_min) + " min").c_str() : "over 300 min");
  for (const auto& s : o.deco.switches)
    std::printf("  switch to %s at %.0f m\n", plan.deco.gases[s.gas].label().c_str(), s.depth_m);
  for (const auto& s : o.deco.stops)
    std::printf("  stop %4.0f m %5.1f min\n", s.depth_m, s.duration_s / 60.0);
  for (std::size_t i = 0; i < o.gas.size(); ++i) {
    std::printf("  gas %zu %-8s used %6.0f L, ends %4.0f bar (reserve %3.0f bar)%s\n", i + 1,
                plan.deco.gases[i].label().c_str(), o.gas[i].used_l, o.gas[i].end_bar,
                o.gas[i].reserve_bar, o.gas[i].below_reserve ? "  BELOW RESERVE" : "");
  }
  for (std::size_t i = 0; i < o.legs.size(); ++i) {
    const auto& l = o.legs[i];
    std::printf(
        "  leg %zu: course %05.1f steer %05.1f (recip %05.1f) %4.0f m %5.0f s %4.0f kicks, 95%% "
        "ellipse %.1f x %.1f m\n",
        i + 1, l.course_deg, l.steer_deg, l.reciprocal_deg, l.distance_m, l.time_s, l.kicks,
        o.ellipses[i].ellipse95.semi_major_m, o.ellipses[i].ellipse95.semi_minor_m);
  }
  for (const auto& w : o.warnings) std::printf("warning: %s\n", w.c_str());
}

// The plan swum by the simulator and reconstructed by the pipeline: predicted against achieved
// per leg, in DIR/rehearsal.csv, with the simulated log and its reconstruction in
// DIR/rehearsal/.
void rehearse(const DivePlan& plan, const PlanOutcome& outcome, const PlanOptions& o) {
  if (!plan.route) throw std::invalid_argument("--rehearse needs a plan with a route");
  const Rehearsal r = rehearse_plan(plan, outcome, o.rehearsal);
  write_simulation(o.out / "rehearsal", r.simulation);
  write_track_csv(o.out / "rehearsal" / "track.csv", r.reconstruction.track);
  std::string csv =
      "leg,end_s,planned_east_m,planned_north_m,true_east_m,true_north_m,reconstructed_east_m,"
      "reconstructed_north_m,true_off_plan_m,reconstruction_error_m,predicted_semi_major_m,"
      "truth_inside_predicted\n";
  std::printf(
      "rehearsal (simulator %s, seed %llu): leg, planned -> true -> reconstructed turn "
      "point (E,N m)\n",
      o.rehearsal.grade.c_str(), static_cast<unsigned long long>(o.rehearsal.seed));
  for (std::size_t k = 0; k < r.legs.size(); ++k) {
    const auto& l = r.legs[k];
    const double off_plan = (l.true_en_m - l.planned_en_m).norm();
    const double recon_error = (l.reconstructed_en_m - l.true_en_m).norm();
    char line[512];
    std::snprintf(line, sizeof line, "%zu,%.1f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%d\n",
                  k + 1, l.end_s, l.planned_en_m.x(), l.planned_en_m.y(), l.true_en_m.x(),
                  l.true_en_m.y(), l.reconstructed_en_m.x(), l.reconstructed_en_m.y(), off_plan,
                  recon_error, l.predicted_semi_major_m, l.truth_inside_predicted ? 1 : 0);
    csv += line;
    std::printf(
        "  leg %zu: (%.1f, %.1f) -> (%.1f, %.1f) -> (%.1f, %.1f): %.1f m off plan (95%% "
        "ellipse %.1f m), reconstruction %.1f m from truth\n",
        k + 1, l.planned_en_m.x(), l.planned_en_m.y(), l.true_en_m.x(), l.true_en_m.y(),
        l.reconstructed_en_m.x(), l.reconstructed_en_m.y(), off_plan, l.predicted_semi_major_m,
        recon_error);
  }
  write_file_text(o.out / "rehearsal.csv", csv);
}

int run_plan(const PlanOptions& o) {
  const std::string text = read_file_text(o.plan);
  const DivePlan plan = parse_dive_plan(text, o.plan.string(), o.plan.parent_path());
  std::vector<std::string> notes;
  const PlanInputs inputs = plan_inputs(plan, o.device, o.diver, notes);
  PlanOutcome outcome;
  try {
    outcome = evaluate_plan(plan, inputs);
  } catch (const PlanValueError& error) {
    throw_at_plan_value(text, o.plan.string(), error);
  }
  for (const auto& n : notes) outcome.warnings.push_back(n);
  std::filesystem::create_directories(o.out);
  write_file_text(o.out / "plan.json", plan_outcome_json(plan, outcome).dump(2) + "\n");
  if (const auto gpx = route_gpx(plan, outcome)) {
    write_file_text(o.out / "route.gpx", *gpx);
  } else if (plan.route) {
    std::printf("route.gpx not written: the route has no origin (route.origin lat/lon)\n");
  }
  print_summary(plan, outcome);
#ifdef DIVENAV_HAS_UI
  if (!o.no_slate) {
    ui::write_plan_slate(o.out / "slate.pdf", o.out / "slate.png", plan, outcome);
    std::printf("slate: %s and %s\n", (o.out / "slate.pdf").string().c_str(),
                (o.out / "slate.png").string().c_str());
  }
#else
  if (!o.no_slate)
    std::printf("slate not drawn: this build has no window (DIVENAV_BUILD_UI=OFF)\n");
#endif
  if (o.rehearse) rehearse(plan, outcome, o);
  std::printf("written: %s\n", (o.out / "plan.json").string().c_str());
  return 0;
}

const CommandRegistration kRegistration{
    "plan", make_command("dive plan: compass legs with current and error ellipses, gas, "
                         "decompression, slate",
                         declare, run_plan)};

}  // namespace
}  // namespace divenav::cli
