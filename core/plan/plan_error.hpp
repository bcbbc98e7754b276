#pragma once
// A value in a plan that the models cannot use (a runtime shorter than the descent, a current
// stronger than the swimmer...). `pointer` is the JSON pointer of the offending value, so the
// plan reader can turn it into the file's line and column.
#include <stdexcept>
#include <string>

namespace divenav {

class PlanValueError : public std::invalid_argument {
 public:
  PlanValueError(std::string pointer, const std::string& what)
      : std::invalid_argument(what), pointer_(std::move(pointer)) {}
  [[nodiscard]] const std::string& pointer() const { return pointer_; }

 private:
  std::string pointer_;
};

}  // namespace divenav
