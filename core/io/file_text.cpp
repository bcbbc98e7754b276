#include "io/file_text.hpp"

#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <memory>

#include "io/input_error.hpp"

namespace divenav {
namespace {

using GzFile = std::unique_ptr<gzFile_s, int (*)(gzFile)>;

GzFile open_for_reading(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(name, 0, 0, "no such file (or not a regular file)");
  }
  GzFile file(gzopen(name.c_str(), "rb"), gzclose);
  if (!file) throw InputError(name, 0, 0, "cannot open for reading");
  return file;
}

}  // namespace

std::string read_file_head(const std::filesystem::path& path, std::size_t max_bytes) {
  const GzFile file = open_for_reading(path);
  std::string text(max_bytes, '\0');
  const int got = gzread(file.get(), text.data(), static_cast<unsigned>(max_bytes));
  if (got < 0) throw InputError(path.string(), 0, 0, "read failed (corrupt gzip stream?)");
  text.resize(static_cast<std::size_t>(got));
  return text;
}

std::string read_file_text(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const GzFile file = open_for_reading(path);
  gzbuffer(file.get(), 1 << 20);
  std::string text;
  const auto size_on_disk = std::filesystem::file_size(path, ec);
  if (!ec) text.reserve(static_cast<std::size_t>(size_on_disk));
  constexpr unsigned kChunkBytes = 1 << 20;
  std::size_t used = 0;
  while (true) {
    text.resize(used + kChunkBytes);
    const int got = gzread(file.get(), text.data() + used, kChunkBytes);
    if (got < 0) {
      int code = 0;
      const char* message = gzerror(file.get(), &code);
      throw InputError(name, 0, 0, std::string("read failed: ") + message);
    }
    used += static_cast<std::size_t>(got);
    if (got < static_cast<int>(kChunkBytes)) break;
  }
  text.resize(used);
  int code = 0;
  gzerror(file.get(), &code);
  if (code != Z_OK) {
    throw InputError(name, 0, 0, "corrupt or truncated gzip stream");
  }
  return text;
}

void write_file_text(const std::filesystem::path& path, const std::string& text) {
  write_file_in_pieces(path, [&text](const TextPieceSink& sink) { sink(text); });
}

void write_file_in_pieces(const std::filesystem::path& path,
                          const std::function<void(const TextPieceSink&)>& write_pieces) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(temporary.string() + ": cannot open for writing");
    write_pieces([&out, &temporary](std::string_view piece) {
      out.write(piece.data(), static_cast<std::streamsize>(piece.size()));
      if (!out) throw std::runtime_error(temporary.string() + ": write failed");
    });
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace divenav
