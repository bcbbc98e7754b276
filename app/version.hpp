#pragma once
// The program's version (CMake's project(VERSION)) and the git commit it was built from.
#include <string>

namespace divenav::cli {

[[nodiscard]] std::string version_number();  // e.g. "0.1.0"
[[nodiscard]] std::string version_line();    // "divenav 0.1.0 (git 1a2b3c4d5e6f)"

}  // namespace divenav::cli
