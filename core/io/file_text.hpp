#pragma once
// Whole-file reading, gzip-transparent: zlib's gzread passes plain files through unchanged, so
// `.csv` and `.csv.gz` take one code path. Files are opened read-only; nothing is ever written.
#include <cstddef>
#include <filesystem>
#include <string>

namespace divenav {

// Throws InputError (line 0) when the file is missing, unreadable or a corrupt gzip stream.
[[nodiscard]] std::string read_file_text(const std::filesystem::path& path);

// At most the first `max_bytes` of the file (decompressed when gzip), for telling formats apart
// without reading a whole recording. Throws like read_file_text.
[[nodiscard]] std::string read_file_head(const std::filesystem::path& path, std::size_t max_bytes);

// Writes atomically: to "path.tmp" first, then renames, so a crash never leaves half a file.
void write_file_text(const std::filesystem::path& path, const std::string& text);

}  // namespace divenav
