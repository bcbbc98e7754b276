// libFuzzer target: the FIT reader (core/formats/fit_decoder, fit_dive). Any input must either
// parse or throw InputError (byte offset); anything else (a crash, another exception, a
// sanitizer report, a hang) is a bug. Only the parser runs: ./run.sh fuzz.
//
// A mutated FIT file almost always fails its CRC, which would stop every input at the header:
// the target writes the data size and both CRCs for the mutated bytes first, so the fuzzer reaches
// the definitions and messages. (A bad CRC's own error is tested in tests/core/formats_fit_test.)
#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/fit_decoder.hpp"
#include "formats/fit_dive.hpp"
#include "io/input_error.hpp"
#include "reader_input.hpp"

namespace {

void put_le(std::string& bytes, std::size_t at, std::uint32_t value, int size) {
  for (int k = 0; k < size; ++k) bytes[at + k] = static_cast<char>((value >> (8 * k)) & 0xFF);
}

// The header's data size, the header CRC (14-byte headers) and the file CRC, for these bytes.
std::string with_consistent_crcs(std::string bytes) {
  const std::size_t header = static_cast<unsigned char>(bytes[0]);
  if ((header != 12 && header != 14) || bytes.size() < header + 2) return bytes;
  put_le(bytes, 4, static_cast<std::uint32_t>(bytes.size() - header - 2), 4);
  if (header == 14) put_le(bytes, 12, divenav::fit_crc(std::string_view(bytes).substr(0, 12)), 2);
  const std::string_view covered = std::string_view(bytes).substr(0, bytes.size() - 2);
  put_le(bytes, bytes.size() - 2, divenav::fit_crc(covered), 2);
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string bytes = with_consistent_crcs(std::string(divenav::fuzz::text_of(data, size)));
  try {
    (void)divenav::parse_fit_dives(bytes, "fuzz.fit");
  } catch (const divenav::InputError&) {
  }
  return 0;
}
