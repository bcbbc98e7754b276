#pragma once
// Shared by the libFuzzer targets (./run.sh fuzz): the input as text, the one exception a reader
// may throw, and the multi-file recordings (Sensor Logger, phyphox) built from one input.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "formats/file_bundle.hpp"

namespace divenav::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A recording's files in one input, each after a line "==> NAME <==" (as `head` prints several
// files), e.g. "==> Accelerometer.csv <==\ntime,seconds_elapsed,z,y,x\n...". Returned as a zip in
// memory (members stored, not compressed), so the reader goes through the same FileBundle code as
// for a real zip and the fuzzer mutates the CSV text itself.
[[nodiscard]] std::unique_ptr<FileBundle> bundle_of_members(std::string_view text);

}  // namespace divenav::fuzz
