#pragma once
// Where the program finds the data files it ships (resources/): an environment variable first,
// then <prefix>/share/divenav/<subdir> next to the installed executable, then the source tree's
// copy (for binaries run from the build tree). Used by the magnetic model and the mode forest.
#include <filesystem>
#include <vector>

namespace divenav {

// The directories in order, those that do not exist included; `source_dir` may be nullptr.
[[nodiscard]] std::vector<std::filesystem::path> resource_search_path(const char* environment,
                                                                      const char* subdir,
                                                                      const char* source_dir);

}  // namespace divenav
