#pragma once
// Where tests find the program, the shared real recordings and their scratch space.
#include <filesystem>
#include <string>

namespace divenav::test {

// A fresh, empty directory under the build tree for one test's files.
[[nodiscard]] std::filesystem::path scratch_dir(const std::string& name);

// ../shared/data/<relative>, or an empty path when ../shared is absent (a user's clone).
[[nodiscard]] std::filesystem::path shared_data(const std::string& relative);

// Runs `divenav ARGS`, returns its exit code (-1 when killed by a signal); stdout+stderr go to
// `output` when given. `environment`: a shell prefix such as "env -u DISPLAY".
int run_divenav(const std::string& arguments, std::string* output = nullptr,
                const std::string& environment = "");

}  // namespace divenav::test

// Skips the current test with a clear message when a shared recording is absent.
#define DIVENAV_REQUIRE_SHARED(path_variable, relative)              \
  const auto path_variable = ::divenav::test::shared_data(relative); \
  if (path_variable.empty()) {                                       \
    GTEST_SKIP() << "../shared/data/" relative                       \
                    " not present (a plain clone has no shared "     \
                    "data): real-recording check skipped";           \
  }
