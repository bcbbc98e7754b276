#include "formats/file_bundle.hpp"

#include <zip.h>

#include <array>
#include <fstream>

#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr std::size_t kChunkBytes = 64 * 1024;

// Feeds chunks into whole lines; the partial last line is carried over to the next chunk.
class LineSplitter {
 public:
  explicit LineSplitter(const std::function<bool(std::string_view, std::size_t)>& line)
      : line_(line) {}
  bool feed(std::string_view chunk) {
    std::size_t start = 0;
    while (true) {
      const std::size_t newline = chunk.find('\n', start);
      if (newline == std::string_view::npos) break;
      if (!emit(chunk.substr(start, newline - start))) return false;
      start = newline + 1;
    }
    carry_.append(chunk.substr(start));
    return true;
  }
  void finish() {
    if (!carry_.empty()) {
      const std::string last = std::move(carry_);
      carry_.clear();
      line_(strip(last), ++number_);
    }
  }

 private:
  static std::string_view strip(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }
  bool emit(std::string_view piece) {
    if (carry_.empty()) return line_(strip(piece), ++number_);
    carry_.append(piece);
    const std::string whole = std::move(carry_);
    carry_.clear();
    return line_(strip(whole), ++number_);
  }
  const std::function<bool(std::string_view, std::size_t)>& line_;
  std::string carry_;
  std::size_t number_ = 0;
};

}  // namespace

struct FileBundle::Zip {
  zip_t* archive = nullptr;
  std::string bytes;  // the archive itself when it was given in memory (libzip reads it in place)
  ~Zip() {
    if (archive) zip_discard(archive);
  }
};

namespace {

// Closes a zip member however the reading ends (a line callback may throw InputError).
struct ZipMember {
  zip_file_t* file;
  ~ZipMember() {
    if (file) zip_fclose(file);
  }
};

zip_t* opened_zip(zip_t* archive, int code, const std::filesystem::path& path) {
  if (archive) return archive;
  zip_error_t zip_error;
  zip_error_init_with_code(&zip_error, code);
  const std::string why = zip_error_strerror(&zip_error);
  zip_error_fini(&zip_error);
  throw InputError(path.string(), 0, 0, "neither a folder nor a readable zip: " + why);
}

}  // namespace

bool is_zip_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, 4> magic{};
  in.read(magic.data(), 4);
  return in.gcount() == 4 && magic[0] == 'P' && magic[1] == 'K' && magic[2] == 3 && magic[3] == 4;
}

FileBundle::FileBundle(const std::filesystem::path& path) : path_(path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(path, error)) {
      if (entry.is_regular_file())
        members_.push_back(std::filesystem::relative(entry.path(), path).generic_string());
    }
    return;
  }
  int code = 0;
  zip_ = std::make_unique<Zip>();
  zip_->archive = opened_zip(zip_open(path.c_str(), ZIP_RDONLY, &code), code, path);
  list_zip_members();
}

std::unique_ptr<FileBundle> FileBundle::from_zip_bytes(std::string bytes,
                                                       const std::filesystem::path& name) {
  std::unique_ptr<FileBundle> bundle(new FileBundle());
  bundle->path_ = name;
  bundle->zip_ = std::make_unique<Zip>();
  bundle->zip_->bytes = std::move(bytes);
  const std::string& kept = bundle->zip_->bytes;
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(kept.data(), kept.size(), 0, &error);
  zip_t* archive = source ? zip_open_from_source(source, ZIP_RDONLY, &error) : nullptr;
  if (!archive && source) zip_source_free(source);  // zip_open_from_source keeps it on success
  const int code = zip_error_code_zip(&error);
  zip_error_fini(&error);
  bundle->zip_->archive = opened_zip(archive, code, name);
  bundle->list_zip_members();
  return bundle;
}

void FileBundle::list_zip_members() {
  zip_t* archive = zip_->archive;
  const zip_int64_t count = zip_get_num_entries(archive, 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    const char* name = zip_get_name(archive, static_cast<zip_uint64_t>(i), 0);
    if (name && name[0] && name[std::char_traits<char>::length(name) - 1] != '/')
      members_.push_back(name);
  }
}

FileBundle::~FileBundle() = default;

std::optional<std::string> FileBundle::find(std::string_view name) const {
  for (const std::string& member : members_) {
    if (member == name) return member;
    if (member.size() > name.size() && member[member.size() - name.size() - 1] == '/' &&
        std::string_view(member).substr(member.size() - name.size()) == name) {
      return member;
    }
  }
  return std::nullopt;
}

std::string FileBundle::display_name(const std::string& member) const {
  return (path_ / member).string();
}

void FileBundle::for_each_line(
    const std::string& member,
    const std::function<bool(std::string_view, std::size_t)>& line) const {
  LineSplitter splitter(line);
  std::string buffer(kChunkBytes, '\0');
  if (!zip_) {
    std::ifstream in(path_ / member, std::ios::binary);
    if (!in) throw InputError(display_name(member), 0, 0, "cannot open for reading");
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
      if (!splitter.feed(std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount()))))
        return;
    }
    splitter.finish();
    return;
  }
  const ZipMember file{zip_fopen(zip_->archive, member.c_str(), 0)};
  if (!file.file)
    throw InputError(display_name(member), 0, 0,
                     std::string("cannot open in the zip: ") + zip_strerror(zip_->archive));
  bool go_on = true;
  while (go_on) {
    const zip_int64_t got = zip_fread(file.file, buffer.data(), buffer.size());
    if (got < 0) {
      throw InputError(display_name(member), 0, 0,
                       std::string("corrupt zip member: ") + zip_file_strerror(file.file));
    }
    if (got == 0) break;
    go_on = splitter.feed(std::string_view(buffer.data(), static_cast<std::size_t>(got)));
  }
  if (go_on) splitter.finish();
}

std::string FileBundle::read_text(const std::string& member) const {
  std::string text;
  for_each_line(member, [&](std::string_view line, std::size_t) {
    text.append(line).push_back('\n');
    return true;
  });
  return text;
}

}  // namespace divenav
