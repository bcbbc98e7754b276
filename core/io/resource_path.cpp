#include "io/resource_path.hpp"

#include <cstdlib>

namespace divenav {

std::vector<std::filesystem::path> resource_search_path(const char* environment, const char* subdir,
                                                        const char* source_dir) {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv(environment); env != nullptr && *env != '\0')
    dirs.emplace_back(env);
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) dirs.push_back(exe.parent_path().parent_path() / "share" / "divenav" / subdir);
  if (source_dir != nullptr) dirs.emplace_back(source_dir);
  return dirs;
}

}  // namespace divenav
