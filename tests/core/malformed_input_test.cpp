// Issue 14's malformed files, as a new user tried them: physically impossible readings, a log
// too slow for the seed's filters, and a binary file. Each must give a clear message naming the
// place, never a silent answer or a garbled terminal.
#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"
#include "io/log_reader.hpp"
#include "io/sensor_range.hpp"
#include "modes/mode_features.hpp"

namespace divenav {
namespace {

// A header and `rows` rows at `rate_hz`, at rest (gravity on z), with `cell` as row `bad_row`'s
// value of column `bad_column` (0-based among t,ax,ay,az,gx,gy,gz,mx,my,mz,p_hpa).
std::string log_text(int rows, double rate_hz, int bad_row = -1, int bad_column = 0,
                     const std::string& cell = "") {
  std::string text = "t,ax,ay,az,gx,gy,gz,mx,my,mz,p_hpa\n";
  for (int row = 0; row < rows; ++row) {
    std::string cells[] = {std::to_string(row / rate_hz),
                           "0.01",
                           "-0.02",
                           "9.81",
                           "0.001",
                           "0",
                           "0",
                           "20",
                           "0",
                           "-40",
                           "1013.25"};
    if (row == bad_row) cells[bad_column] = cell;
    for (std::size_t k = 0; k < std::size(cells); ++k) text += (k ? "," : "") + cells[k];
    text += "\n";
  }
  return text;
}

InputError error_of(const std::string& text) {
  try {
    (void)parse_sensor_log(text, "bad.csv");
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no error";
  return InputError("", 0, 0, "");
}

TEST(MalformedInput, NineRowsOfHugeAccelerationsAreRefusedAtTheirCell) {
  // The file: 1e308 m/s² in every cell of nine rows.
  std::string bad = "t,ax,ay,az,gx,gy,gz,mx,my,mz,p_hpa\n";
  for (int row = 0; row < 9; ++row) {
    bad += std::to_string(row * 0.02) + ",1e308,1e308,1e308,0,0,0,20,0,-40,1013\n";
  }
  const InputError error = error_of(bad);
  EXPECT_EQ(error.line(), 2u);
  EXPECT_EQ(error.column(), 10u);  // after "0.000000,"
  EXPECT_NE(std::string(error.what()).find("column 'ax': 1e+308 m/s² is outside"),
            std::string::npos)
      << error.what();
}

TEST(MalformedInput, EachSensorHasAPhysicalRange) {
  // Row 5 (line 7 with the header on line 1: rows start on line 2) holds the impossible value.
  struct Case {
    int column;
    const char* cell;
    const char* fragment;
  };
  for (const Case& c :
       {Case{2, "-5000", "column 'ay': -5000 m/s²"}, Case{5, "100", "column 'gy': 100 rad/s"},
        Case{8, "9000", "column 'my': 9000 µT"}, Case{10, "-3", "column 'p_hpa': -3 hPa"}}) {
    const InputError error = error_of(log_text(20, 50.0, 5, c.column, c.cell));
    EXPECT_EQ(error.line(), 7u) << error.what();
    EXPECT_NE(std::string(error.what()).find(c.fragment), std::string::npos) << error.what();
  }
}

TEST(MalformedInput, ExtremeButRealReadingsAreAccepted) {
  // A 16 g knock on the accelerometer, a 2000 °/s spin, a magnet near the compass.
  EXPECT_NO_THROW((void)parse_sensor_log(log_text(20, 50.0, 3, 1, "156.9"), "ok.csv"));
  EXPECT_NO_THROW((void)parse_sensor_log(log_text(20, 50.0, 3, 4, "34.9"), "ok.csv"));
  EXPECT_NO_THROW((void)parse_sensor_log(log_text(20, 50.0, 3, 7, "-4800"), "ok.csv"));
  EXPECT_TRUE(out_of_range_reason(Channel::accel, 4000.0).empty());
  EXPECT_FALSE(out_of_range_reason(Channel::accel, 4000.5).empty());
  EXPECT_TRUE(out_of_range_reason(Channel::time, 1e308).empty());
}

TEST(MalformedInput, ABinaryFileIsNamedAsSuchWithItsBytesEscaped) {
  const std::string elf(
      "\x7f"
      "ELF\x02\x01\x01\x00\x00\x1b[31m\xff\xfe",
      16);
  const InputError error = error_of(elf + "\n" + elf + "\n");
  const std::string message = error.what();
  EXPECT_EQ(error.line(), 1u);
  EXPECT_NE(message.find("binary file"), std::string::npos) << message;
  EXPECT_NE(message.find("\\x7fELF\\x02\\x01\\x01\\x00\\x00\\x1b[31m\\xff\\xfe"), std::string::npos)
      << message;
  for (const char c : message) {
    const auto byte = static_cast<unsigned char>(c);
    EXPECT_FALSE(byte < 0x20 || byte == 0x7f) << "raw control byte " << int(byte) << " in message";
  }
}

TEST(MalformedInput, EscapeInputKeepsUtf8AndCutsLongText) {
  EXPECT_EQ(escape_input("Magnetometer X (µT)"), "Magnetometer X (µT)");
  EXPECT_EQ(escape_input("a\tb\r\n"), "a\\tb\\r\\n");
  EXPECT_EQ(escape_input(std::string("\xc3", 1)), "\\xc3");  // a cut UTF-8 sequence
  EXPECT_EQ(escape_input("abcdef", 3), "abc...");
  EXPECT_EQ(escape_input("°°°°", 2), "°°...");  // counts characters, not bytes
  // A message built from unescaped input is escaped by InputError itself.
  EXPECT_EQ(std::string(InputError("f.csv", 2, 3, std::string("x\0y", 3)).what()),
            "f.csv:2:3: x\\x00y");
}

TEST(MalformedInput, ALogTooSlowForTheSeedsFiltersSaysWhatTheRateAllows) {
  EXPECT_NEAR(slowest_feature_rate_hz({}), 0.5 / 0.45, 1e-12);
  const SensorLog one_hz = parse_sensor_log(log_text(120, 1.0), "slow.csv");
  const ModeFeatures slow = compute_mode_features(one_hz);
  EXPECT_EQ(slow.size(), 0u);
  EXPECT_NE(slow.unavailable.find("samples at 1 Hz"), std::string::npos) << slow.unavailable;
  EXPECT_NE(slow.unavailable.find("above 1.11 Hz"), std::string::npos) << slow.unavailable;
  const ModeFeatures fast = compute_mode_features(parse_sensor_log(log_text(240, 2.0), "ok.csv"));
  EXPECT_GT(fast.size(), 0u);
  EXPECT_TRUE(fast.unavailable.empty()) << fast.unavailable;
}

}  // namespace
}  // namespace divenav
