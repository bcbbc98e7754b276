// inspect, convert, process and export end to end on the new formats: a phone recording
// converted and processed, a dive log inspected as JSON, and every geographic export read back
// by GDAL's ogrinfo (skipped with a message when gdal-bin is absent).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "export/track_thinning.hpp"
#include "io/file_text.hpp"
#include "io/log_reader.hpp"
#include "support/test_paths.hpp"
#include "track/track_io.hpp"

namespace divenav {
namespace {

int run_shell(const std::string& command, std::string& output) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buffer{};
  output.clear();
  while (const std::size_t got = fread(buffer.data(), 1, buffer.size(), pipe))
    output.append(buffer.data(), got);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A still phone (Android conventions) for 60 s at 50 Hz with a barometer and one GPS fix.
void write_sensor_logger(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream accel(dir / "Accelerometer.csv"), gravity(dir / "Gravity.csv"),
      gyro(dir / "Gyroscope.csv"), mag(dir / "Magnetometer.csv"), baro(dir / "Barometer.csv");
  for (auto* f : {&accel, &gravity, &gyro, &mag}) *f << "time,seconds_elapsed,z,y,x\n";
  baro << "time,seconds_elapsed,relativeAltitude,pressure\n";
  const long long t0 = 1717236000000000000LL;
  for (int i = 0; i < 3000; ++i) {
    const std::string stamp =
        std::to_string(t0 + i * 20000000LL) + "," + std::to_string(i * 0.02) + ",";
    accel << stamp << "0.01,0,0\n";
    gravity << stamp << "9.8,0,0\n";
    gyro << stamp << "0.001,0,0\n";
    mag << stamp << "-40,0,20\n";
    if (i % 50 == 0) baro << stamp << "0,1013.25\n";
  }
  std::ofstream(dir / "Metadata.csv") << "platform,appVersion,sampleRateMs\nandroid,1.31,20\n";
  std::ofstream(dir / "Location.csv")
      << "time,seconds_elapsed,horizontalAccuracy,longitude,latitude\n"
      << t0 << ",0,3,1.2923,52.6291\n";
}

TEST(FormatsCli, ConvertAndProcessAPhoneRecording) {
  const auto dir = test::scratch_dir("formats_cli_phone");
  write_sensor_logger(dir / "recording");
  std::string output;
  ASSERT_EQ(test::run_divenav(
                "convert " + (dir / "recording").string() + " --out " + (dir / "log.csv").string(),
                &output),
            0)
      << output;
  const SensorLog log = read_sensor_log(dir / "log.csv");
  EXPECT_EQ(log.size(), 3000u);
  EXPECT_NEAR(log.accel_mps2[0].z(), 9.81, 1e-9);
  ASSERT_EQ(log.fixes.size(), 1u);
  EXPECT_EQ(log.meta("start_utc").value_or(""), "2024-06-01T10:00:00.000Z");
  ASSERT_EQ(test::run_divenav("process " + (dir / "recording").string() + " --out " +
                                  (dir / "out").string() + " --quiet",
                              &output),
            0)
      << output;
  const auto summary = nlohmann::json::parse(read_file_text(dir / "out" / "summary.json"));
  EXPECT_NEAR(summary["duration_s"].get<double>(), 59.98, 0.01);
  // A dive computer's file is not an IMU log: one clear message, exit code 1.
  std::ofstream(dir / "dc.xml")
      << "<divelog><dives><dive><divecomputer><sample time='0:00 min' depth='1 m'/>"
         "</divecomputer></dive></dives></divelog>";
  EXPECT_EQ(test::run_divenav(
                "process " + (dir / "dc.xml").string() + " --out " + (dir / "x").string(), &output),
            1);
  EXPECT_NE(output.find("no IMU rows"), std::string::npos) << output;
}

TEST(FormatsCli, InspectJsonListsDivesAndFixesInDegrees) {
  const auto dir = test::scratch_dir("formats_cli_inspect");
  std::ofstream(dir / "two.ssrf")
      << "<divelog program='subsurface' version='3'><divesites><site uuid='1' gps='-8.5 "
         "115.25'/></divesites><dives>"
         "<dive divesiteid='1' date='2024-05-01' time='09:00:00'><divecomputer>"
         "<extradata key='GPS1' value='-8.501, 115.251'/>"
         "<sample time='0:00 min' depth='0 m'/><sample time='30:00 min' depth='18.2 m'/><sample "
         "time='45:00 min' depth='0 m'/>"
         "</divecomputer></dive><dive><divecomputer><sample time='0:00 min' depth='3 "
         "m'/></divecomputer></dive></dives></divelog>";
  std::string output;
  ASSERT_EQ(test::run_divenav("inspect " + (dir / "two.ssrf").string() + " --json", &output), 0)
      << output;
  const auto inspection = nlohmann::json::parse(output);
  EXPECT_EQ(inspection["format"], "subsurface-xml");
  ASSERT_EQ(inspection["dives"].size(), 2u);
  const auto& dive = inspection["dives"][0];
  EXPECT_EQ(dive["start_utc"], "2024-05-01T09:00:00.000Z");
  EXPECT_DOUBLE_EQ(dive["duration_s"].get<double>(), 2700.0);
  EXPECT_DOUBLE_EQ(dive["max_depth_m"].get<double>(), 18.2);
  ASSERT_EQ(dive["fixes"].size(), 2u);
  EXPECT_DOUBLE_EQ(dive["fixes"][0]["lat"].get<double>(), -8.501);
  EXPECT_DOUBLE_EQ(dive["fixes"][0]["t_s"].get<double>(), 0.0);
  EXPECT_TRUE(dive["fixes"][1]["t_s"].is_null());  // the site has no time
  ASSERT_EQ(test::run_divenav("inspect " + (dir / "two.ssrf").string(), &output), 0);
  EXPECT_NE(output.find("dive 2: start unknown"), std::string::npos) << output;
}

TEST(FormatsCli, InspectTheRealSuuntoExport) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/suunto_nautic_sidemount.json");
  std::string output;
  ASSERT_EQ(test::run_divenav("inspect " + path.string() + " --json", &output), 0) << output;
  const auto dive = nlohmann::json::parse(output)["dives"][0];
  EXPECT_NEAR(dive["route"]["length_m"].get<double>(), 226.36,
              0.5);                      // the file's DiveRouteDistance
  EXPECT_EQ(dive["fixes"].size(), 17u);  // origin + 16 GPS samples
}

TEST(FormatsCli, EveryGeographicExportReadsBackInOgrinfo) {
  std::string output;
  if (run_shell("command -v ogrinfo", output) != 0) {
    GTEST_SKIP() << "ogrinfo not installed (Debian package gdal-bin): GDAL read-back skipped";
  }
  const auto dir = test::scratch_dir("formats_cli_ogrinfo");
  ASSERT_EQ(test::run_divenav(
                "simulate --scenario dive --duration 600 --rate 20 --seed 3 --out " + dir.string(),
                &output),
            0)
      << output;
  ASSERT_EQ(
      test::run_divenav(
          "process " + (dir / "log.csv").string() + " --out " + dir.string() + " --quiet", &output),
      0)
      << output;
  for (const char* name : {"dive.geojson", "dive.gpx", "dive.kml"}) {
    SCOPED_TRACE(name);
    ASSERT_EQ(test::run_divenav("export " + (dir / "track.csv").string() + " --every 5 --out " +
                                    (dir / name).string(),
                                &output),
              0)
        << output;
    ASSERT_EQ(run_shell("ogrinfo -ro -al -so '" + (dir / name).string() + "'", output), 0)
        << output;
    EXPECT_NE(output.find("Feature Count: "), std::string::npos) << output;
  }
  const Track track = read_track_csv(dir / "track.csv");
  const std::string points = std::to_string(thinned_rows(track, 5.0).size());
  const std::string ellipses = std::to_string(thinned_rows(track, 60.0).size());
  run_shell("ogrinfo -ro -al -so '" + (dir / "dive.gpx").string() + "' track_points", output);
  EXPECT_NE(output.find("Feature Count: " + points + "\n"), std::string::npos)
      << points << " points expected: " << output;
  run_shell("ogrinfo -ro -al -so '" + (dir / "dive.kml").string() + "' '95 % position ellipses'",
            output);
  EXPECT_NE(output.find("Feature Count: " + ellipses + "\n"), std::string::npos)
      << ellipses << " ellipses expected: " << output;
  run_shell("ogrinfo -ro -al -so '" + (dir / "dive.geojson").string() + "'", output);
  EXPECT_NE(output.find("Line String"), std::string::npos) << output;
  // Subsurface and UDDF exports go back into `inspect`.
  for (const char* name : {"dive.ssrf", "dive.uddf"}) {
    ASSERT_EQ(test::run_divenav("export " + (dir / "track.csv").string() + " --every 10 --out " +
                                    (dir / name).string(),
                                &output),
              0)
        << output;
    ASSERT_EQ(test::run_divenav("inspect " + (dir / name).string() + " --json", &output), 0)
        << output;
    const auto dive = nlohmann::json::parse(output)["dives"][0];
    EXPECT_NEAR(dive["duration_s"].get<double>(), track.t_s.back() - track.t_s.front(), 1.0)
        << name;
    EXPECT_GE(dive["fixes"].size(), 1u) << name;
  }
}

}  // namespace
}  // namespace divenav

namespace divenav {
namespace {

// A dive computer's Subsurface file of a simulated dive, its clock starting 25 s after the
// phone's: process finds the offset from the depth curves and reports it in summary.json.
TEST(FormatsCli, ProcessAlignsADiveComputersClock) {
  const auto dir = test::scratch_dir("formats_cli_merge");
  std::string output;
  ASSERT_EQ(test::run_divenav(
                "simulate --scenario dive --duration 600 --rate 20 --seed 5 --out " + dir.string(),
                &output),
            0)
      << output;
  const SensorLog log = read_sensor_log(dir / "log.csv");
  ASSERT_TRUE(log.has_pressure());
  const double surface_hpa = log.pressure_hpa[0];
  std::string xml = "<divelog program='subsurface' version='2'><dives><dive><divecomputer>\n";
  constexpr double kComputerStartS = 25.0;
  for (std::size_t i = 0; i < log.size(); i += 200) {  // every 10 s
    if (log.t_s[i] < kComputerStartS || std::isnan(log.pressure_hpa[i])) continue;
    const double depth = std::max(0.0, (log.pressure_hpa[i] - surface_hpa) / 100.5);
    const long t = std::lround(log.t_s[i] - kComputerStartS);
    xml += "<sample time='" + std::to_string(t / 60) + ":" + (t % 60 < 10 ? "0" : "") +
           std::to_string(t % 60) + " min' depth='" + std::to_string(depth) + " m'/>\n";
  }
  xml += "</divecomputer></dive></dives></divelog>\n";
  std::ofstream(dir / "computer.xml") << xml;
  ASSERT_EQ(test::run_divenav("process " + (dir / "log.csv").string() + " " +
                                  (dir / "computer.xml").string() + " --out " +
                                  (dir / "out").string() + " --quiet",
                              &output),
            0)
      << output;
  const auto summary = nlohmann::json::parse(read_file_text(dir / "out" / "summary.json"));
  ASSERT_EQ(summary["sources"].size(), 2u);
  EXPECT_DOUBLE_EQ(summary["sources"][0]["clock_offset_s"].get<double>(), 0.0);
  EXPECT_NEAR(summary["sources"][1]["clock_offset_s"].get<double>(), kComputerStartS, 1.0);
  EXPECT_GT(summary["sources"][1]["depth_correlation"].get<double>(), 0.95);
  // Forced to a wrong offset the curves are not checked; a given offset is reported as given.
  ASSERT_EQ(test::run_divenav(
                "process " + (dir / "log.csv").string() + " " + (dir / "computer.xml").string() +
                    " --offset computer.xml=40 --out " + (dir / "out2").string() + " --quiet",
                &output),
            0)
      << output;
  const auto forced = nlohmann::json::parse(read_file_text(dir / "out2" / "summary.json"));
  EXPECT_DOUBLE_EQ(forced["sources"][1]["clock_offset_s"].get<double>(), 40.0);
  EXPECT_TRUE(forced["sources"][1]["given"].get<bool>());
}

}  // namespace
}  // namespace divenav
