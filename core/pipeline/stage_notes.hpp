#pragma once
// What a stage tells the diver besides its numbers: warnings (the result may be off, and why)
// and what it could not estimate at all. The pipeline copies both into summary.json.
#include <string>
#include <vector>

namespace divenav {

struct StageNotes {
  std::vector<std::string> warnings;
  std::vector<std::string> not_estimated;
};

}  // namespace divenav
