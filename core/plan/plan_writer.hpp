#pragma once
// Writes a DivePlan back as the `divenav-plan` JSON that plan_file.hpp reads (docs/planner.md),
// so the window's plan editor and `divenav plan` share one file: reading what this writes gives
// the same plan. Levels derived from the route are not written (the reader derives them again).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "plan/plan_file.hpp"

namespace divenav {

[[nodiscard]] nlohmann::json dive_plan_json(const DivePlan& plan);

// Indented text, one key per line where short, ending in a newline.
[[nodiscard]] std::string format_dive_plan(const DivePlan& plan);

// Atomic (write_file_text: a temporary file, then a rename).
void write_dive_plan(const std::filesystem::path& path, const DivePlan& plan);

}  // namespace divenav
