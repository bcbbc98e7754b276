// The FIT container decoder on files the test writes: both byte orders, compressed timestamps
// rolling over 32 s, developer fields, semicircles, and corrupt or truncated files that must
// give one InputError with the byte offset, never a crash.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/fit_dive.hpp"
#include "io/input_error.hpp"
#include "support/fit_writer.hpp"

namespace divenav {
namespace {

using test::crafted_dive;
using test::kStartFit;

TEST(FormatsFit, DecodesCompressedTimestampsDeveloperFieldsAndBothByteOrders) {
  for (const bool big_endian : {false, true}) {
    SCOPED_TRACE(big_endian ? "big-endian session" : "little-endian session");
    const std::string bytes = crafted_dive(big_endian);
    std::vector<std::uint32_t> record_times;
    const FitSummary summary = decode_fit(bytes, "crafted.fit", [&](const FitMessage& m) {
      if (m.global == 20) record_times.push_back(*m.timestamp);
    });
    EXPECT_EQ(summary.compressed_timestamps, 40u);
    EXPECT_EQ(summary.developer_fields, 40u);
    ASSERT_EQ(record_times.size(), 41u);
    for (std::size_t k = 0; k < record_times.size(); ++k)
      EXPECT_EQ(record_times[k], kStartFit + static_cast<std::int64_t>(k));
    const DiveFile file = parse_fit_dives(bytes, "crafted.fit");
    ASSERT_EQ(file.dives.size(), 1u);
    const DiveRecord& dive = file.dives[0];
    EXPECT_EQ(dive.computer, "Garmin");
    EXPECT_DOUBLE_EQ(*dive.start_utc_s, kStartFit + kFitEpochUnixS);
    EXPECT_DOUBLE_EQ(dive.max_depth_m(), 20.0);
    EXPECT_DOUBLE_EQ(dive.duration_s(), 40.0);
    EXPECT_DOUBLE_EQ(dive.samples[5].temp_c, 18.0);
    ASSERT_EQ(dive.fixes.size(), 1u);  // exit longitude invalid (0x7FFFFFFF): no exit fix
    EXPECT_EQ(dive.fixes[0].kind, FixKind::entry);
    EXPECT_DOUBLE_EQ(dive.fixes[0].lat_deg, 45.0);
    EXPECT_NEAR(dive.fixes[0].lon_deg, -120.0, 1e-7);
  }
}

TEST(FormatsFit, SemicirclesToDegrees) {
  EXPECT_DOUBLE_EQ(semicircles_to_degrees(2147483648.0), 180.0);
  EXPECT_DOUBLE_EQ(semicircles_to_degrees(-1073741824.0), -90.0);
}

TEST(FormatsFit, CorruptAndTruncatedFilesGiveAnInputErrorWithTheByteOffset) {
  const std::string good = crafted_dive(false);
  // Every truncation: the header's data size no longer fits.
  for (std::size_t cut = 0; cut < good.size(); cut += 7) {
    try {
      (void)parse_fit_dives(good.substr(0, cut), "cut.fit");
      ADD_FAILURE() << "a file cut at " << cut << " bytes was accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("byte offset"), std::string::npos) << error.what();
    }
  }
  // Every flipped byte after the header: the file CRC catches it.
  for (std::size_t at = 14; at + 2 < good.size(); at += 3) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    EXPECT_THROW((void)parse_fit_dives(bad, "flipped.fit"), InputError) << "byte " << at;
  }
}

TEST(FormatsFit, DataBeforeItsDefinitionIsNamed) {
  test::FitWriter fit;
  fit.raw(std::string("\x05", 1));  // data message of local type 5, never defined
  try {
    (void)parse_fit_dives(fit.file(), "undefined.fit");
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("byte offset 14: data message of local type 5 before its definition"),
              std::string::npos)
        << error.what();
  }
}

// Found by fuzz_fit: a timestamp field (253) declared signed holds a negative time, whose cast
// to FIT's uint32 seconds was undefined behaviour. It is an InputError at the record now.
TEST(FormatsFit, ATimestampOutsideUint32IsAnInputErrorNotUndefinedBehaviour) {
  test::FitWriter fit;
  fit.define(0, 0, {{1, 2, 0x84}});
  fit.data(0, {1});
  fit.define(2, 20, {{253, 4, 0x85}, {92, 4, 0x86}});  // timestamp as sint32
  fit.data(2, {-5, 1000});
  try {
    (void)parse_fit_dives(fit.file(), "negative_time.fit");
    ADD_FAILURE() << "a negative timestamp was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("is not a FIT time"), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("byte offset"), std::string::npos) << error.what();
  }
}

// Found by fuzz_fit: a manufacturer declared as float32 held 3.7e16, and its name was made by
// a cast to int (undefined outside int's range). The number is written whole now.
TEST(FormatsFit, AManufacturerNumberBeyondIntIsWrittenWhole) {
  test::FitWriter fit;
  fit.define(0, 0, {{1, 4, 0x88}});  // file_id: manufacturer as float32
  fit.data(0, {0x501502F9});         // 1e10 as IEEE 754 single
  fit.define(2, 20, {{253, 4, 0x86}, {92, 4, 0x86}});
  fit.data(2, {kStartFit, 1000});
  fit.define(1, 18, {{253, 4, 0x86}, {2, 4, 0x86}, {7, 4, 0x86}});  // session
  fit.data(1, {kStartFit + 10, kStartFit, 10000});
  const DiveFile file = parse_fit_dives(fit.file(), "float_manufacturer.fit");
  ASSERT_EQ(file.dives.size(), 1u);
  EXPECT_EQ(file.dives[0].computer, "FIT manufacturer 10000000000");
}

}  // namespace
}  // namespace divenav
