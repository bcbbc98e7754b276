#pragma once
// A recording made of several files (Sensor Logger, phyphox): a folder or a zip of it, opened
// read-only. Members are found by their base name wherever the zip nests them, and read as a
// stream of lines in 64 KiB chunks, so a 100 MB zip is read in bounded memory (libzip).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace divenav {

class FileBundle {
 public:
  // Throws InputError when the path is neither a folder nor a readable zip.
  explicit FileBundle(const std::filesystem::path& path);
  // A zip already in memory (`name` is for messages); throws InputError when it is not a zip.
  [[nodiscard]] static std::unique_ptr<FileBundle> from_zip_bytes(
      std::string bytes, const std::filesystem::path& name);
  ~FileBundle();
  FileBundle(const FileBundle&) = delete;
  FileBundle& operator=(const FileBundle&) = delete;

  // Member paths relative to the bundle ("Accelerometer.csv", "meta/time.csv").
  [[nodiscard]] const std::vector<std::string>& members() const { return members_; }
  // The member whose path ends with `/name` or is `name` (case-sensitive), if any.
  [[nodiscard]] std::optional<std::string> find(std::string_view name) const;
  // "bundle.zip/Accelerometer.csv", for messages.
  [[nodiscard]] std::string display_name(const std::string& member) const;
  // Calls `line` for each line (without "\r\n"), with its 1-based number; returning false stops.
  void for_each_line(
      const std::string& member,
      const std::function<bool(std::string_view line, std::size_t number)>& line) const;
  [[nodiscard]] std::string read_text(const std::string& member) const;
  [[nodiscard]] bool is_zip() const { return zip_ != nullptr; }

 private:
  FileBundle() = default;
  void list_zip_members();

  std::filesystem::path path_;
  struct Zip;
  std::unique_ptr<Zip> zip_;
  std::vector<std::string> members_;
};

// True when the path is a zip (by its "PK\3\4" signature) or a folder.
[[nodiscard]] bool is_zip_file(const std::filesystem::path& path);

}  // namespace divenav
