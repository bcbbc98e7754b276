#pragma once
// Writes small FIT files for the decoder's tests: definitions in either byte order, normal and
// compressed-timestamp data headers, developer fields, header and file CRCs.
#include <cstdint>
#include <string>
#include <vector>

namespace divenav::test {

struct FitFieldSpec {
  std::uint8_t number;
  std::uint8_t size;
  std::uint8_t base_type;  // e.g. 0x86 uint32, 0x85 sint32, 0x01 sint8, 0x84 uint16
};

class FitWriter {
 public:
  void define(std::uint8_t local, std::uint16_t global, const std::vector<FitFieldSpec>& fields,
              bool big_endian = false, std::uint8_t developer_bytes = 0);
  // Values in field order, each written in the definition's byte order with the field's size.
  void data(std::uint8_t local, const std::vector<std::int64_t>& values);
  // A compressed-timestamp data message: 5-bit time offset, local type 0..3.
  void compressed(std::uint8_t local, std::uint8_t time_offset,
                  const std::vector<std::int64_t>& values);
  void raw(const std::string& bytes) { records_ += bytes; }
  [[nodiscard]] std::string file() const;  // 14-byte header + records + CRC

 private:
  struct Local {
    std::vector<FitFieldSpec> fields;
    bool big_endian = false;
    std::uint8_t developer_bytes = 0;
  };
  void values(const Local& local, const std::vector<std::int64_t>& values);
  Local locals_[16];
  std::string records_;
};

inline constexpr std::int64_t kStartFit = 1000000010;  // FIT seconds; 10 mod 32: offsets roll over
inline constexpr std::int64_t kLat = 536870912;        // 45° in semicircles
inline constexpr std::int64_t kLon = -1431655765;      // -120° in semicircles (rounded)

// A dive as a Garmin writes it: file_id, a record with its own timestamp, 40 compressed-timestamp
// records (0.5 m per second down, 18 °C, a developer field), a session with the entry position
// and an invalid exit longitude. Used by the FIT tests and as the fuzz seed (tests/fuzz/fit_seed).
[[nodiscard]] std::string crafted_dive(bool session_big_endian);

}  // namespace divenav::test
