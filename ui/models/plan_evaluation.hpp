#pragma once
// The planning mode's background work (Qt-free, run by PlanDocument on a worker thread): a
// divenav-plan text read with the same reader as `divenav plan` (so every check and its
// file:line:col message are the same), evaluated with the core planner, compared with the open
// dive's track, and turned into what the plan view draws (PlanOverlay).
#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plan/plan_outcome.hpp"
#include "plan/plan_vs_dive.hpp"
#include "track/track.hpp"

namespace divenav::ui {

struct PlanEvaluation {
  std::string text;                      // the divenav-plan JSON evaluated
  std::shared_ptr<const DivePlan> plan;  // as read back (levels derived); null when unreadable
  std::shared_ptr<const PlanOutcome> outcome;  // null when the models refuse it
  std::string error;                           // "FILE:LINE:COL: what" when plan or outcome is null
  std::vector<std::string> notes;              // the outcome's warnings and the inputs' notes
  std::optional<PlanDiveComparison> comparison;  // with the open dive, when it has one
};

// `name` names the plan in messages; profiles the plan names are resolved against `base_dir`.
// Never throws for bad input: the reason goes into `error`.
[[nodiscard]] PlanEvaluation evaluate_plan_text(const std::string& text, const std::string& name,
                                                const std::filesystem::path& base_dir,
                                                const Track* track);

// What the plan view draws of a plan, in the frame of the track it is drawn over (metres from
// the track's origin; from the plan's origin when there is no track).
struct PlanOverlayLeg {
  Eigen::Vector2d start_en_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_en_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d ellipse_centre_en_m = Eigen::Vector2d::Zero();  // end + expected offset
  Eigen::Matrix2d ellipse_cov_m2 = Eigen::Matrix2d::Zero();       // the 95 % ellipse's covariance
  std::optional<Eigen::Vector2d> reconstructed_end_en_m;  // the dive's position at the turn time
};

struct PlanOverlay {
  std::vector<PlanOverlayLeg> legs;
  bool over_dive = false;  // anchored on the open dive's track
};

// Anchored where the comparison puts the route's start when there is one, else at the plan's
// origin in the track's frame (both with latitude/longitude), else at the frame's origin.
[[nodiscard]] std::optional<PlanOverlay> plan_overlay(const PlanEvaluation& evaluation,
                                                      const Track* track);

}  // namespace divenav::ui
