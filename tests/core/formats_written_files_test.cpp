// The readers on files the tests write: what the real samples do not show (several dives and
// dive computers, GPS1/GPS2, 0/0 sites, a scooter's re-fix jump, phone recordings of both
// platforms, folders and zips), detection by content, and bad input giving one InputError.
#include <gtest/gtest.h>
#include <zip.h>

#include <cmath>
#include <fstream>

#include "formats/dive_file_reader.hpp"
#include "formats/utc_time.hpp"
#include "io/input_error.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

void write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A zip of `files` (name -> content), stored by libzip.
void write_zip(const std::filesystem::path& path,
               const std::vector<std::pair<std::string, std::string>>& files) {
  int code = 0;
  zip_t* archive = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  ASSERT_NE(archive, nullptr);
  for (const auto& [name, text] : files) {
    zip_source_t* source = zip_source_buffer(archive, text.data(), text.size(), 0);
    ASSERT_GE(zip_file_add(archive, name.c_str(), source, ZIP_FL_OVERWRITE), 0);
  }
  ASSERT_EQ(zip_close(archive), 0);
}

std::string error_of(const std::filesystem::path& path) {
  try {
    (void)read_dive_file(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(FormatsWritten, SubsurfaceSeveralDivesComputersAndGpsExtradata) {
  const auto dir = test::scratch_dir("formats_ssrf");
  write(dir / "log.ssrf", R"(<divelog program='subsurface' version='3'>
<divesites><site uuid='aa' name='Reef' gps='-8.5 115.25'/></divesites>
<dives>
<trip date='2024-05-01'>
<dive number='1' divesiteid='aa' date='2024-05-01' time='09:00:00' duration='10:00 min'>
  <divecomputer model='Shearwater Perdix'>
  <extradata key='GPS1' value='-8.501, 115.251'/>
  <extradata key='GPS2' value='-8.502, 115.252'/>
  <sample time='0:00 min' depth='0.0 m' temp='28.0 C' bearing='90'/>
  <sample time='5:00 min' depth='12.5 m' bearing='-1'/>
  <sample time='10:00 min' depth='0.0 m' temp='27.5 C'/>
  </divecomputer>
  <divecomputer model='Garmin Descent'><sample time='0:00 min' depth='0.0 m'/></divecomputer>
</dive>
</trip>
<dive number='2' date='2024-05-01' time='13:00:00' duration='1:02:03 min'>
  <location gps='-8.6 115.3'>Wreck</location>
  <divecomputer model='Shearwater Perdix'><sample time='62:03 min' depth='3.0 m'/></divecomputer>
</dive>
</dives></divelog>
)");
  const DiveFile file = read_dive_file(dir / "log.ssrf");
  ASSERT_EQ(file.dives.size(), 2u);
  const DiveRecord& first = file.dives[0];
  EXPECT_EQ(first.computer, "Shearwater Perdix");
  ASSERT_EQ(first.other_computers.size(), 1u);
  EXPECT_EQ(first.other_computers[0], "Garmin Descent");
  ASSERT_EQ(first.fixes.size(), 3u);
  EXPECT_EQ(first.fixes[0].kind, FixKind::entry);
  EXPECT_DOUBLE_EQ(first.fixes[0].lon_deg, 115.251);
  EXPECT_EQ(first.fixes[1].kind, FixKind::exit);
  EXPECT_DOUBLE_EQ(first.fixes[1].t_s, 600.0);
  EXPECT_EQ(first.fixes[2].kind, FixKind::site);
  EXPECT_TRUE(std::isnan(first.samples[1].bearing_deg));  // -1 = none
  EXPECT_DOUBLE_EQ(first.samples[1].temp_c, 28.0);        // carried forward
  EXPECT_DOUBLE_EQ(first.max_depth_m(), 12.5);
  const DiveRecord& second = file.dives[1];
  EXPECT_EQ(second.site, "Wreck");
  EXPECT_DOUBLE_EQ(*second.declared_duration_s, 3723.0);
  EXPECT_DOUBLE_EQ(second.fixes.at(0).lat_deg, -8.6);
  EXPECT_EQ(format_iso8601_utc(*second.start_utc_s), "2024-05-01T13:00:00Z");
}

TEST(FormatsWritten, SubsurfaceBadValuesNameLineAndColumn) {
  const auto dir = test::scratch_dir("formats_ssrf_bad");
  write(dir / "bad.xml",
        "<divelog program='subsurface' version='2'><dives>\n<dive>\n <divecomputer>\n"
        "  <sample time='0:10 min' depth='4,5 m'/>\n</divecomputer></dive></dives></divelog>\n");
  EXPECT_EQ(error_of(dir / "bad.xml"),
            (dir / "bad.xml").string() + ":4:3: <sample>: depth='4,5 m' is not a number");
  write(dir / "cut.xml",
        "<divelog program='subsurface' version='2'><dives>\n<dive>\n <divecomputer>\n  <sam");
  EXPECT_NE(error_of(dir / "cut.xml").find("cut.xml:4:"), std::string::npos)
      << error_of(dir / "cut.xml");
}

TEST(FormatsWritten, UddfZeroSiteIsNoPositionAndBadZoneIsAWarning) {
  const auto dir = test::scratch_dir("formats_uddf");
  write(dir / "two.uddf", R"(<?xml version="1.0"?>
<uddf version="3.2.0">
<divesite><site id="s0"><name>Unknown</name><geography><latitude>0.0</latitude><longitude>0.0</longitude></geography></site></divesite>
<profiledata><repetitiongroup id="r">
<dive id="a"><informationbeforedive><datetime>2023-02-03T10:00:00+1:00</datetime><link ref="s0"/></informationbeforedive>
<samples><waypoint><divetime>0</divetime><depth>0</depth></waypoint><waypoint><divetime>60</divetime><depth>9.5</depth><temperature>300.15</temperature></waypoint></samples></dive>
<dive id="b"><informationbeforedive><datetime>2023-02-03T14:00:00Z</datetime></informationbeforedive>
<samples><waypoint><divetime>0</divetime><depth>1</depth></waypoint></samples></dive>
</repetitiongroup></profiledata></uddf>
)");
  const DiveFile file = read_dive_file(dir / "two.uddf");
  ASSERT_EQ(file.dives.size(), 2u);
  EXPECT_TRUE(file.dives[0].fixes.empty());  // 0.0/0.0
  EXPECT_EQ(file.dives[0].site, "Unknown");
  EXPECT_DOUBLE_EQ(file.dives[0].samples[1].temp_c, 27.0);
  EXPECT_TRUE(file.dives[0].start_is_local);
  ASSERT_EQ(file.warnings.size(), 1u);
  EXPECT_NE(file.warnings[0].find("malformed time-zone offset"), std::string::npos);
  EXPECT_EQ(format_iso8601_utc(*file.dives[1].start_utc_s), "2023-02-03T14:00:00Z");
  EXPECT_FALSE(file.dives[1].start_is_local);
}

TEST(FormatsWritten, SeacraftSurfaceRefixIsTakenOutOfTheRoute) {
  const auto dir = test::scratch_dir("formats_seacraft");
  std::string csv = "Date,Time,Pos3Dx,Pos3Dy,Pos3Dz,Course,Pitch,Roll,Distance,Speed,Temp,BattV\n";
  // 10 rows swimming north at 1 m/s (60 m/min) at 5 m, surfacing, then a 300 m jump east.
  for (int i = 0; i <= 10; ++i) {
    char row[160];
    std::snprintf(row, sizeof row, "1.6.2025,10:00:%02d,%d,0,%s,0,0,0,%d,60,20,4.1\n", 2 * i, 2 * i,
                  i < 10 ? "5" : "0.2", 2 * i);
    csv += row;
  }
  csv += "1.6.2025,10:00:22,20,300,0.1,0,0,0,20,0,20,-1\n";
  csv += "1.6.2025,10:00:24,22,300,0.1,0,0,0,22,60,20,4.1\n";
  write(dir / "scooter.csv", csv);
  const DiveFile file = read_dive_file(dir / "scooter.csv");
  const DiveRecord& dive = file.dives.at(0);
  ASSERT_EQ(dive.route.size(), 13u);
  EXPECT_DOUBLE_EQ(dive.route[11].east_m, 0.0);  // the jump taken out
  EXPECT_DOUBLE_EQ(dive.route[12].north_m, 22.0);
  EXPECT_DOUBLE_EQ(dive.route[12].east_m, 0.0);
  ASSERT_EQ(dive.events.size(), 1u);
  EXPECT_EQ(dive.events[0].name, "gps-refix");
  EXPECT_EQ(dive.events[0].value, "north_m=0.00 east_m=300.00");
  ASSERT_EQ(dive.route_refixes.size(), 1u);  // the same jump, kept for the route's correction
  EXPECT_DOUBLE_EQ(dive.route_refixes[0].east_m, 300.0);
  EXPECT_DOUBLE_EQ(dive.route_refixes[0].t_s, dive.events[0].t_s);
  EXPECT_DOUBLE_EQ(dive.route[3].speed_mps, 1.0);
  // 9 steps of 2 m at 5 m, the 2 m ascending step to 0.2 m (hypot 5.2), 0.1 m up, 2 m: the
  // 300 m re-fix is not swum.
  EXPECT_NEAR(dive.route_length_m(), 18.0 + 5.2 + 0.1 + 2.0, 1e-9);
  // A cut row is an error at that line.
  write(dir / "cut.csv", csv.substr(0, csv.size() - 20));
  EXPECT_NE(error_of(dir / "cut.csv").find("cut.csv:14:1: expected 12 fields"), std::string::npos)
      << error_of(dir / "cut.csv");
}

// Sensor Logger, iOS conventions: Accelerometer.csv without gravity, Gravity.csv reading -9.8 on
// z lying face up; columns in the app's z,y,x order.
std::vector<std::pair<std::string, std::string>> sensor_logger_files(
    const std::string& platform, const std::string& standardisation, double gravity_z) {
  std::string accel = "time,seconds_elapsed,z,y,x\n";
  std::string gravity = "time,seconds_elapsed,z,y,x\n";
  std::string gyro = "time,seconds_elapsed,z,y,x\n";
  std::string baro = "time,seconds_elapsed,relativeAltitude,pressure\n";
  const long long t0 = 1717236000000000000LL;  // 2024-06-01T10:00:00Z
  for (int i = 0; i < 500; ++i) {
    const long long t = t0 + i * 10000000LL;  // 100 Hz
    const std::string stamp = std::to_string(t) + "," + std::to_string(i * 0.01) + ",";
    accel += stamp + (platform == "iOS" && standardisation != "true" ? "-0.1" : "0.1") + ",0,0.2\n";
    gravity += stamp + std::to_string(gravity_z) + ",0,0\n";
    gyro += stamp + "0.01,0.02,0.03\n";
    if (i % 100 == 0) baro += stamp + "0," + std::to_string(1013.0 + i * 0.01) + "\n";
  }
  std::string meta = "version,device name,recording time,platform,appVersion,sampleRateMs";
  meta += standardisation.empty() ? "\n" : ",standardisation\n";
  meta += "3,phone,2024-06-01_10-00-00," + platform + ",1.30.0,10" +
          (standardisation.empty() ? "" : "," + standardisation) + "\n";
  std::string location = "time,seconds_elapsed,horizontalAccuracy,longitude,latitude\n";
  location += std::to_string(t0) + ",0,4.5,1.2923,52.6291\n";
  return {{"Accelerometer.csv", accel}, {"Gravity.csv", gravity}, {"Gyroscope.csv", gyro},
          {"Barometer.csv", baro},      {"Metadata.csv", meta},   {"Location.csv", location}};
}

TEST(FormatsWritten, SensorLoggerIosAndAndroidGiveTheSameSpecificForce) {
  const auto dir = test::scratch_dir("formats_sensor_logger");
  struct Case {
    const char* name;
    std::string platform, standardisation;
    double gravity_z;
  };
  for (const Case& c : {Case{"ios", "iOS", "", -9.8}, Case{"ios_std", "iOS", "true", 9.8},
                        Case{"android", "android", "false", 9.8}}) {
    SCOPED_TRACE(c.name);
    for (const auto& [name, text] :
         sensor_logger_files(c.platform, c.standardisation, c.gravity_z)) {
      write(dir / c.name / name, text);
    }
    const SensorLog log = load_sensor_log(dir / c.name);
    ASSERT_EQ(log.size(), 500u);
    EXPECT_NEAR(log.accel_mps2[10].z(), 9.9, 1e-9);  // +g up at rest, user acceleration 0.1 added
    EXPECT_NEAR(log.accel_mps2[10].x(),
                c.platform == "iOS" && c.standardisation != "true" ? -0.2 : 0.2, 1e-9);
    EXPECT_NEAR(log.gyro_radps[10].x(), 0.03, 1e-12);  // named columns, not positions
    EXPECT_NEAR(log.t_s[100], 1.0, 1e-6);
    ASSERT_TRUE(log.has_pressure());
    EXPECT_NEAR(log.pressure_hpa[100], 1014.0, 1e-9);
    EXPECT_TRUE(std::isnan(log.pressure_hpa[101]));
    ASSERT_EQ(log.fixes.size(), 1u);
    EXPECT_DOUBLE_EQ(log.fixes[0].sigma_m, 4.5);
  }
  // The same recording zipped inside a folder, with upper-case unit headers.
  auto files = sensor_logger_files("android", "", 9.8);
  for (auto& [name, text] : files) {
    if (name == "Gyroscope.csv") {
      text.replace(
          0, text.find('\n'),
          "time,seconds_elapsed,GYROSCOPE Z (rad/s),GYROSCOPE Y (rad/s),GYROSCOPE X (rad/s)");
    }
    name = "2024-06-01_10-00-00/" + name;
  }
  write_zip(dir / "recording.zip", files);
  const DiveFile file = read_dive_file(dir / "recording.zip");
  EXPECT_EQ(file.format, "sensor-logger");
  ASSERT_TRUE(file.imu.has_value());
  EXPECT_NEAR(file.imu->gyro_radps[3].z(), 0.01, 1e-12);
  EXPECT_EQ(format_iso8601_utc(*file.dives[0].start_utc_s), "2024-06-01T10:00:00Z");
}

TEST(FormatsWritten, SensorLoggerRawAccelerometerIsNotGivenGravityTwice) {
  const auto dir = test::scratch_dir("formats_sensor_logger_raw");
  for (auto [name, text] : sensor_logger_files("android", "", 9.8)) {
    if (name == "Accelerometer.csv") {  // a recording whose accelerometer already holds 1 g
      for (std::size_t at = text.find(",0.1,0,0.2"); at != std::string::npos;
           at = text.find(",0.1,0,0.2", at + 1)) {
        text.replace(at, 10, ",9.7,0,0.2");
      }
    }
    write(dir / name, text);
  }
  const SensorLog log = load_sensor_log(dir);
  EXPECT_NEAR(log.accel_mps2[10].z(), 9.7, 1e-9);  // not 9.7 + 9.8
}

TEST(FormatsWritten, SensorLoggerWithoutGravityOrWithBadCellsIsRefused) {
  const auto dir = test::scratch_dir("formats_sensor_logger_bad");
  for (const auto& [name, text] : sensor_logger_files("iOS", "", -9.8)) {
    if (name != "Gravity.csv") write(dir / "no_gravity" / name, text);
    const std::string bad_gyro =
        "time,seconds_elapsed,z,y,x\n1717236000000000000,0,0.01,0.02,0.03\n"
        "1717236000010000000,0.01,0.01,0.02,0.0\x01\n";
    write(dir / "bad_cell" / name, name == "Gyroscope.csv" ? bad_gyro : text);
  }
  EXPECT_NE(error_of(dir / "no_gravity").find("Gravity.csv is missing"), std::string::npos)
      << error_of(dir / "no_gravity");
  const std::string bad = error_of(dir / "bad_cell");
  EXPECT_NE(bad.find("Gyroscope.csv:"), std::string::npos) << bad;
  EXPECT_NE(bad.find("\\x01"), std::string::npos) << bad;  // the control byte quoted escaped
}

TEST(FormatsWritten, PhyphoxRawDataWithNanCellsAndStartTime) {
  const auto dir = test::scratch_dir("formats_phyphox");
  std::string raw =
      "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\",\"Acceleration z "
      "(m/s^2)\","
      "\"Gyroscope x (rad/s)\",\"Gyroscope y (rad/s)\",\"Gyroscope z (rad/s)\",\"Pressure "
      "(hPa)\"\n";
  for (int i = 0; i < 200; ++i) {
    char row[256];
    std::snprintf(row, sizeof row, "%.9E,%.9E,%.9E,%.9E,%.9E,%.9E,%.9E,%s\n", i * 0.02, 0.0, 0.0,
                  9.81, 0.1, 0.0, 0.0, i % 50 == 0 ? "1.013250000E3" : "NaN");
    raw += row;
  }
  const std::string time =
      "\"event\",\"experiment time\",\"system time\",\"system time text\"\n"
      "\"START\",0.000000000E0,1.700000000E9,\"2023-11-14 22:13:20.000 UTC+00:00\"\n";
  write_zip(dir / "phyphox.zip", {{"Raw Data.csv", raw},
                                  {"meta/time.csv", time},
                                  {"meta/device.csv", "\"property\",\"value\"\n"}});
  const DiveFile file = read_dive_file(dir / "phyphox.zip");
  EXPECT_EQ(file.format, "phyphox");
  ASSERT_TRUE(file.imu.has_value());
  EXPECT_EQ(file.imu->size(), 200u);
  EXPECT_NEAR(file.imu->accel_mps2[7].z(), 9.81, 1e-9);
  EXPECT_NEAR(file.imu->gyro_radps[7].x(), 0.1, 1e-9);
  EXPECT_NEAR(file.imu->pressure_hpa[50], 1013.25, 1e-9);
  EXPECT_TRUE(std::isnan(file.imu->pressure_hpa[51]));
  EXPECT_DOUBLE_EQ(*file.dives[0].start_utc_s, 1.7e9);
}

TEST(FormatsWritten, UnknownContentIsOneClearErrorQuotingTheStart) {
  const auto dir = test::scratch_dir("formats_unknown");
  write(dir / "dive.fit", std::string("\x7f"
                                      "ELF\x02\x01",
                                      6));  // the extension does not decide
  const std::string message = error_of(dir / "dive.fit");
  EXPECT_NE(message.find("dive.fit:1:1: not a format DiveNav reads"), std::string::npos) << message;
  EXPECT_NE(message.find("'\\x7FELF\\x02\\x01'"), std::string::npos) << message;
  write(dir / "empty.zip", "PK\x03\x04 broken");
  EXPECT_NE(error_of(dir / "empty.zip").find("neither a folder nor a readable zip"),
            std::string::npos);
}

TEST(FormatsWritten, DiveComputerFilesAreNotImuLogs) {
  const auto dir = test::scratch_dir("formats_not_imu");
  write(dir / "d.xml",
        "<divelog><dives><dive><divecomputer><sample time='0:00 min' depth='1 "
        "m'/></divecomputer></dive></dives></divelog>");
  try {
    (void)load_sensor_log(dir / "d.xml");
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("no IMU rows"), std::string::npos) << error.what();
  }
}

// The same overflow as in plans (fuzz_plan_file): a Suunto export with 1e400 is an InputError
// at its line and column, not an uncaught nlohmann::json::out_of_range.
TEST(FormatsWritten, SuuntoNumberBeyondADoubleIsAnInputError) {
  const auto dir = test::scratch_dir("formats_suunto_overflow");
  write(dir / "big.json", "{\"DeviceLog\": {\"Samples\": [\n {\"Depth\": 1e400}]}}\n");
  EXPECT_EQ(error_of(dir / "big.json"),
            (dir / "big.json").string() +
                ":2:12: not valid JSON: [json.exception.out_of_range.406] number overflow parsing "
                "'1e400'");
}

}  // namespace
}  // namespace divenav
