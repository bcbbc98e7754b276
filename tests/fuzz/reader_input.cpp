#include "reader_input.hpp"

#include <zip.h>

#include <utility>
#include <vector>

namespace divenav::fuzz {
namespace {

constexpr std::string_view kOpen = "==> ";
constexpr std::string_view kClose = " <==";

std::vector<std::pair<std::string, std::string>> split_members(std::string_view text) {
  std::vector<std::pair<std::string, std::string>> members;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(at, end - at);
    if (line.size() > kOpen.size() + kClose.size() && line.substr(0, kOpen.size()) == kOpen &&
        line.substr(line.size() - kClose.size()) == kClose) {
      members.emplace_back(
          std::string(line.substr(kOpen.size(), line.size() - kOpen.size() - kClose.size())),
          std::string());
    } else if (!members.empty()) {
      members.back().second.append(line).push_back('\n');
    }
    at = end + 1;
  }
  return members;
}

std::string stored_zip(const std::vector<std::pair<std::string, std::string>>& members) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
  zip_source_keep(buffer);
  zip_t* archive = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
  zip_error_fini(&error);
  for (const auto& [name, text] : members) {
    zip_source_t* member = zip_source_buffer(archive, text.data(), text.size(), 0);
    const zip_int64_t index = zip_file_add(archive, name.c_str(), member, ZIP_FL_OVERWRITE);
    if (index < 0) {
      zip_source_free(member);
      continue;
    }
    zip_set_file_compression(archive, static_cast<zip_uint64_t>(index), ZIP_CM_STORE, 0);
  }
  std::string bytes;
  if (zip_close(archive) != 0) {
    zip_discard(archive);
  } else if (zip_source_open(buffer) == 0) {
    std::string chunk(1 << 16, '\0');
    zip_int64_t got = 0;
    while ((got = zip_source_read(buffer, chunk.data(), chunk.size())) > 0) {
      bytes.append(chunk.data(), static_cast<std::size_t>(got));
    }
    zip_source_close(buffer);
  }
  zip_source_free(buffer);
  return bytes;
}

}  // namespace

std::unique_ptr<FileBundle> bundle_of_members(std::string_view text) {
  return FileBundle::from_zip_bytes(stored_zip(split_members(text)), "fuzz.zip");
}

}  // namespace divenav::fuzz
