#pragma once
// A minimal binary archive for the window's caches: plain values and vectors of plain values
// (double, enums, Eigen's fixed-size vectors, quaternions and matrices: arrays of doubles)
// written as their bytes, strings and
// vectors with a length first. Same machine and build only (no byte-order or versioning):
// the cache that uses it keys its files by the executable.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace divenav::ui {

// Values whose bytes are the whole value (Eigen's fixed-size types declare copy constructors,
// so they are not "trivially copyable", but they hold nothing but their coefficients).
template <typename T>
inline constexpr bool kPlainBytes =
    std::is_trivially_destructible_v<T>&& std::is_standard_layout_v<T>;

class ArchiveWriter {
 public:
  template <typename T>
  void value(const T& v) {
    static_assert(kPlainBytes<T>);
    const auto* bytes = reinterpret_cast<const char*>(&v);
    buffer_.insert(buffer_.end(), bytes, bytes + sizeof(T));
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    buffer_.insert(buffer_.end(), s.begin(), s.end());
  }
  template <typename T>
  void values(const std::vector<T>& v) {
    static_assert(kPlainBytes<T>);
    value<std::uint64_t>(v.size());
    const auto* bytes = reinterpret_cast<const char*>(v.data());
    buffer_.insert(buffer_.end(), bytes, bytes + v.size() * sizeof(T));
  }
  void texts(const std::vector<std::string>& v) {
    value<std::uint64_t>(v.size());
    for (const std::string& s : v) text(s);
  }
  [[nodiscard]] const std::vector<char>& bytes() const { return buffer_; }

 private:
  std::vector<char> buffer_;
};

// Throws std::runtime_error when the bytes end early (a truncated or foreign file).
class ArchiveReader {
 public:
  ArchiveReader(const char* data, std::size_t size) : data_(data), size_(size) {}
  template <typename T>
  T value() {
    static_assert(kPlainBytes<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  std::string text() {
    const auto n = value<std::uint64_t>();
    const char* bytes = take(n);
    return std::string(bytes, bytes + n);
  }
  template <typename T>
  std::vector<T> values() {
    const auto n = value<std::uint64_t>();
    if (n > size_ / sizeof(T)) throw std::runtime_error("cache entry larger than its file");
    std::vector<T> v(n);
    // An empty vector's data() may be null, and memcpy from or to null is undefined even for
    // zero bytes (UBSan's nonnull-attribute check under ./run.sh sanitize).
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  std::vector<std::string> texts() {
    const auto n = value<std::uint64_t>();
    std::vector<std::string> v;
    for (std::uint64_t k = 0; k < n; ++k) v.push_back(text());
    return v;
  }
  // A vector<char> written by ArchiveWriter::values, read in place (no copy) as an archive.
  ArchiveReader nested() {
    const auto n = value<std::uint64_t>();
    return ArchiveReader(take(n), n);
  }
  [[nodiscard]] bool at_end() const { return offset_ == size_; }

 private:
  const char* take(std::size_t n) {
    if (n > size_ - offset_) throw std::runtime_error("cache file ends early");
    const char* at = data_ + offset_;
    offset_ += n;
    return at;
  }
  const char* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

}  // namespace divenav::ui
