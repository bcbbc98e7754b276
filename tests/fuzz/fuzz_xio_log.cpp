// libFuzzer target: the reader on x-io Technologies' CSV (headers such as 'Accelerometer X (g)',
// unit conversion of every cell). The input is the file after its header, so the fuzzer spends
// its time in the rows and unit conversions rather than rediscovering the header; corpus files
// starting with '#' or a letter replace the header (to fuzz headers too).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "io/input_error.hpp"
#include "io/log_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string kHeader =
      "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
      "Accelerometer Y (g),Accelerometer Z (g),Magnetometer X (uT),Magnetometer Y (uT),"
      "Magnetometer Z (uT),Barometer (hPa)\n";
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const bool has_header = size > 0 && (data[0] == '#' || (data[0] >= 'A' && data[0] <= 'z'));
  const std::string text = has_header ? std::string(input) : kHeader + std::string(input);
  try {
    (void)divenav::parse_sensor_log(text, "fuzz_xio.csv");
  } catch (const divenav::InputError&) {
  }
  return 0;
}
