#include "models/plan_evaluation.hpp"

#include "geo/georeference.hpp"
#include "io/input_error.hpp"
#include "plan/plan_error.hpp"
#include "plan/plan_inputs.hpp"

namespace divenav::ui {

PlanEvaluation evaluate_plan_text(const std::string& text, const std::string& name,
                                  const std::filesystem::path& base_dir, const Track* track) {
  PlanEvaluation out;
  out.text = text;
  try {
    auto plan = std::make_shared<const DivePlan>(parse_dive_plan(text, name, base_dir));
    out.plan = plan;
    const PlanInputs inputs = plan_inputs(*plan, std::nullopt, std::nullopt, out.notes);
    PlanOutcome outcome;
    try {
      outcome = evaluate_plan(*plan, inputs);
    } catch (const PlanValueError& error) {
      throw_at_plan_value(text, name, error);  // as an InputError at the value's line
    }
    out.notes.insert(out.notes.begin(), outcome.warnings.begin(), outcome.warnings.end());
    if (track && track->size() && plan->route)
      out.comparison = compare_plan_with_track(outcome, plan->deco, *track);
    out.outcome = std::make_shared<const PlanOutcome>(std::move(outcome));
  } catch (const std::exception& error) {
    out.error = error.what();
  }
  return out;
}

std::optional<PlanOverlay> plan_overlay(const PlanEvaluation& evaluation, const Track* track) {
  if (!evaluation.plan || !evaluation.outcome || !evaluation.plan->route ||
      evaluation.outcome->legs.empty()) {
    return std::nullopt;
  }
  const DivePlan& plan = *evaluation.plan;
  const PlanOutcome& outcome = *evaluation.outcome;
  PlanOverlay overlay;
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
  if (evaluation.comparison) {
    anchor = evaluation.comparison->anchor_en_m;
    overlay.over_dive = true;
  } else if (track && track->origin && plan.route->origin) {
    const Georeference geo(track->origin->lat_deg, track->origin->lon_deg);
    anchor = geo.to_enu_m(plan.route->origin->lat_deg, plan.route->origin->lon_deg).head<2>();
  }
  for (std::size_t k = 0; k < outcome.legs.size(); ++k) {
    const LegSolution& leg = outcome.legs[k];
    PlanOverlayLeg drawn;
    drawn.start_en_m = anchor + leg.start_en_m;
    drawn.end_en_m = anchor + leg.end_en_m;
    drawn.ellipse_centre_en_m = drawn.end_en_m;
    if (k < outcome.ellipses.size()) {
      drawn.ellipse_centre_en_m += outcome.ellipses[k].mean_offset_en_m;
      drawn.ellipse_cov_m2 = outcome.ellipses[k].covariance_m2;
    }
    if (evaluation.comparison && k < evaluation.comparison->legs.size())
      drawn.reconstructed_end_en_m = evaluation.comparison->legs[k].reconstructed_end_en_m;
    overlay.legs.push_back(drawn);
  }
  return overlay;
}

}  // namespace divenav::ui
