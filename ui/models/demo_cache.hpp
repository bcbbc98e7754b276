#pragma once
// The built-in demo dive, simulated and reconstructed once and then kept in the user's cache
// folder (QStandardPaths::CacheLocation), so later starts open it in a second instead of
// simulating and processing again. A cache file is only used by the executable that wrote it
// (keyed by the executable's size and modification time, and the recipe): a rebuild, whatever
// changed, makes the demo again. Nothing is written anywhere else.
#include <atomic>
#include <filesystem>
#include <optional>

#include "models/dive_data.hpp"
#include "models/dive_loader.hpp"

namespace divenav::ui {

// Where the demo of `recipe` is cached for this executable.
[[nodiscard]] std::filesystem::path demo_cache_path(const DemoRecipe& recipe);

// The cached demo, or nullopt when there is none for this executable (or it is unreadable).
[[nodiscard]] std::optional<DiveData> read_demo_cache(const DemoRecipe& recipe);
// Best effort: a cache that cannot be written is simply not there next time.
void write_demo_cache(const DemoRecipe& recipe, const DiveData& data);

// The demo from the cache, or made (make_demo_dive) and cached.
[[nodiscard]] DiveData cached_demo_dive(const DemoRecipe& recipe = {},
                                        const LoadProgress& progress = {},
                                        const std::atomic<bool>* cancel = nullptr);

}  // namespace divenav::ui
