#pragma once
// Whole-file reading, gzip-transparent: zlib's gzread passes plain files through unchanged, so
// `.csv` and `.csv.gz` take one code path. Files are opened read-only; nothing is ever written.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace divenav {

// Throws InputError (line 0) when the file is missing, unreadable or a corrupt gzip stream.
[[nodiscard]] std::string read_file_text(const std::filesystem::path& path);

// At most the first `max_bytes` of the file (decompressed when gzip), for telling formats apart
// without reading a whole recording. Throws like read_file_text.
[[nodiscard]] std::string read_file_head(const std::filesystem::path& path, std::size_t max_bytes);

// Writes atomically: to "path.tmp" first, then renames, so a crash never leaves half a file.
void write_file_text(const std::filesystem::path& path, const std::string& text);

// The same for text made in pieces: `write_pieces` calls its argument with each piece in turn,
// so a large file (a 2-hour track is 117 MB) is never held whole in memory.
using TextPieceSink = std::function<void(std::string_view piece)>;
void write_file_in_pieces(const std::filesystem::path& path,
                          const std::function<void(const TextPieceSink&)>& write_pieces);

}  // namespace divenav
