#include "version.hpp"

#include <fmt/format.h>

#include "version_info.hpp"  // generated at build time by cmake/git_version.cmake

namespace divenav::cli {

std::string version_number() {
  return DIVENAV_VERSION;
}

std::string version_line() {
  return fmt::format("divenav {} (git {})", DIVENAV_VERSION, DIVENAV_GIT_COMMIT);
}

}  // namespace divenav::cli
