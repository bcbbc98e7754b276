// The command line's own behaviour: repeated options, unknown words and options, --version, and
// every command's help generated from its option declarations.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "geo/georeference.hpp"
#include "io/file_text.hpp"
#include "support/test_paths.hpp"
#include "track/track_io.hpp"

namespace divenav {
namespace {

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM";

// A simulated dive whose `# fix:` lines are moved out of the log and returned as --fix values,
// so the fixes reach the pipeline only through the command line.
std::vector<std::string> dive_without_fixes(const std::filesystem::path& dir) {
  std::string output;
  EXPECT_EQ(test::run_divenav("simulate --scenario dive --duration 600 --rate 20 --seed 7 --out '" +
                                  dir.string() + "'",
                              &output),
            0)
      << output;
  std::istringstream log(read_file_text(dir / "log.csv"));
  std::string kept;
  std::vector<std::string> fixes;
  const std::regex fix_line(R"(# fix: t=(\S+) lat=(\S+) lon=(\S+) sigma_m=(\S+))");
  for (std::string line; std::getline(log, line);) {
    std::smatch m;
    if (std::regex_match(line, m, fix_line)) {
      fixes.push_back(m[1].str() + "," + m[2].str() + "," + m[3].str() + "," + m[4].str());
    } else {
      kept += line + "\n";
    }
  }
  std::ofstream(dir / "no_fix.csv", std::ios::binary) << kept;
  return fixes;
}

TEST(CommandLine, RepeatedFixKeepsEveryFix) {
  const auto dir = test::scratch_dir("cli_repeated_fix");
  const std::vector<std::string> fixes = dive_without_fixes(dir);
  ASSERT_GE(fixes.size(), 2u) << "the simulated dive has an entry and an exit fix";
  const std::string log = "'" + (dir / "no_fix.csv").string() + "'";
  std::string one_fix;
  ASSERT_EQ(test::run_divenav(
                "process " + log + " --out '" + (dir / "one").string() + "' --fix " + fixes.front(),
                &one_fix),
            0)
      << one_fix;
  EXPECT_NE(one_fix.find("fewer than two GPS fixes"), std::string::npos) << one_fix;
  std::string two_fixes;
  ASSERT_EQ(test::run_divenav("process " + log + " --out '" + (dir / "two").string() + "' --fix " +
                                  fixes.front() + " --fix " + fixes.back(),
                              &two_fixes),
            0)
      << two_fixes;
  EXPECT_EQ(two_fixes.find("fewer than two GPS fixes"), std::string::npos) << two_fixes;
  // The smoothed track ends on the exit fix only when that second --fix was kept: seed 7 ends
  // 0.3 m from it with both fixes and about 4 m away (dead-reckoning drift; 11 m before issue
  // 15's kick band) with the first only.
  const auto end_error_m = [&](const std::string& run) {
    const Track track = read_track_csv(dir / run / "track.csv");
    EXPECT_TRUE(track.origin.has_value());
    const Georeference frame(track.origin->lat_deg, track.origin->lon_deg);
    double t_s = 0.0, lat_deg = 0.0, lon_deg = 0.0;
    EXPECT_EQ(std::sscanf(fixes.back().c_str(), "%lf,%lf,%lf", &t_s, &lat_deg, &lon_deg), 3);
    const Eigen::Vector3d fix_m = frame.to_enu_m(lat_deg, lon_deg);
    return (track.position_enu_m.back() - fix_m).head<2>().norm();
  };
  EXPECT_LT(end_error_m("two"), 1.5);
  EXPECT_GT(end_error_m("one"), 3.0);
}

TEST(CommandLine, AnOptionGivenTwiceThatTakesOneValueIsAnError) {
  std::string output;
  EXPECT_EQ(test::run_divenav("simulate --out /tmp/a --out /tmp/b", &output), 2);
  EXPECT_NE(output.find("--out"), std::string::npos) << output;
}

TEST(CommandLine, UnknownCommandIsAUsageErrorWithoutOpeningAWindow) {
  for (const std::string word : {"inspekt", "frobnicate"}) {
    std::string output;
    EXPECT_EQ(test::run_divenav(word, &output, kNoDisplay), 2) << output;
    EXPECT_NE(output.find("divenav: unknown command '" + word + "'; see divenav help"),
              std::string::npos)
        << output;
    EXPECT_EQ(output.find("display"), std::string::npos) << "no window was tried: " << output;
  }
  std::string output;
  EXPECT_EQ(test::run_divenav("help inspekt", &output), 2) << output;
  EXPECT_NE(output.find("unknown command 'inspekt'"), std::string::npos) << output;
}

TEST(CommandLine, UnknownOptionIsAUsageErrorNamingIt) {
  std::string output;
  EXPECT_EQ(test::run_divenav("simulate --out /tmp/x --sceanrio dive", &output), 2);
  EXPECT_NE(output.find("divenav simulate: unknown option --sceanrio"), std::string::npos)
      << output;
  EXPECT_NE(output.find("usage: divenav simulate"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav("--frobnicate", &output, kNoDisplay), 2);
  EXPECT_NE(output.find("unknown option '--frobnicate'"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav("simulate --out /tmp/x --rate fast", &output), 2);
  EXPECT_NE(output.find("--rate"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav("process x.csv --water lake", &output), 2);
  EXPECT_NE(output.find("lake"), std::string::npos) << output;
}

TEST(CommandLine, VersionNamesTheProjectVersionAndTheCommit) {
  std::string output;
  ASSERT_EQ(test::run_divenav("--version", &output, kNoDisplay), 0) << output;
  const std::regex line(
      "divenav " +
      std::regex_replace(std::string(DIVENAV_PROJECT_VERSION), std::regex(R"(\.)"), R"(\.)") +
      R"( \(git ([0-9a-f]{7,40}(-dirty)?|unknown)\)\n)");
  EXPECT_TRUE(std::regex_match(output, line)) << output;
}

// Runs a command and returns its output, failing the test on a non-zero exit.
std::string output_of(const std::string& arguments) {
  std::string output;
  EXPECT_EQ(test::run_divenav(arguments, &output), 0) << arguments << ": " << output;
  return output;
}

TEST(CommandLine, HelpOfACommandListsEveryOptionWithTypesAndDefaults) {
  const std::string help = output_of("help process");
  EXPECT_EQ(output_of("process --help"), help);
  for (const char* option :
       {"LOG", "--out", "--platform", "--water", "--surface-pressure", "--declination", "--stride",
        "--current", "--fix", "--attitude", "--headings", "--no-smoother", "--quiet", "--help"}) {
    EXPECT_NE(help.find(option), std::string::npos) << option << " missing from:\n" << help;
  }
  // Types, units and defaults come from the declarations.
  for (const char* text : {"{sea,fresh}=sea", "HPA", "DEG", "T,LAT,LON[,SIGMA_M]", "=diver"}) {
    EXPECT_NE(help.find(text), std::string::npos) << text << " missing from:\n" << help;
  }
}

TEST(CommandLine, HelpAllDescribesEveryCommandAndEachHelpNamesItsOptions) {
  const auto all = nlohmann::json::parse(output_of("help --all"));
  EXPECT_EQ(all["program"], "divenav");
  EXPECT_EQ(all["version"], DIVENAV_PROJECT_VERSION);
  const std::string overview = output_of("--help");
  std::size_t commands = 0;
  for (const auto& command : all["commands"]) {
    const std::string name = command["name"];
    ++commands;
    EXPECT_NE(overview.find("  " + name + " "), std::string::npos) << name;
    const std::string help = output_of("help " + name);
    EXPECT_EQ(command["help"], help) << name;
    EXPECT_EQ(output_of(name + " --help"), help) << name;
    EXPECT_FALSE(command["options"].empty()) << name;
    for (const auto& option : command["options"]) {
      const std::string option_name = option["name"];
      EXPECT_NE(help.find(option_name), std::string::npos) << name << " " << option_name;
      EXPECT_FALSE(option["description"].get<std::string>().empty()) << name << " " << option_name;
    }
  }
  EXPECT_GE(commands, 10u);
}

}  // namespace
}  // namespace divenav
