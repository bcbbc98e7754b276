#pragma once
// `divenav batch`: the inputs of a folder tree. Every regular file is a candidate (the job tells
// a dive from a non-dive by its content); a folder that is a phone recording (Sensor Logger,
// phyphox: core/formats/dive_file_reader's dive_format_of) is one input and is not entered.
#include <filesystem>
#include <vector>

namespace divenav::cli {

// Sorted by path, so the summary's order does not depend on the file system. Symbolic links to
// folders are not followed (no loops). A subfolder named `meta` of a recording is phyphox's own.
[[nodiscard]] std::vector<std::filesystem::path> find_batch_inputs(
    const std::filesystem::path& root);

}  // namespace divenav::cli
