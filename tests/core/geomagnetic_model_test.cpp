#include "geo/geomagnetic_model.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "geo/site_declination.hpp"

namespace divenav {
namespace {

// NOAA's published WMM2025 test values (WMM2025 report's test-value table: date, height above
// the ellipsoid km, latitude, longitude, declination D, inclination I in degrees to 0.01, total
// intensity F in nT).
struct TestValue {
  double year, height_km, lat_deg, lon_deg, declination_deg, inclination_deg, intensity_nT;
};
constexpr TestValue kWmm2025TestValues[] = {
    {2025.0, 28, 89, -121, -99.77, 88.47, 56214.419888},
    {2025.0, 65, 43, 93, 0.50, 64.10, 55626.621348},
    {2025.0, 51, -33, 109, -5.49, -67.50, 57054.752538},
    {2025.0, 18, 0, 21, 1.29, -26.06, 32594.761714},
    {2025.5, 6, -36, -137, 20.28, -52.11, 41280.516301},
    {2025.5, 69, 38, -144, 12.93, 56.97, 42373.774537},
    {2026.0, 82, -64, 87, -81.74, -75.40, 55453.154865},
    {2026.0, 83, 86, -46, -30.61, 86.84, 54362.163830},
};

TEST(GeomagneticModel, IsFoundInTheSourceTree) {
  const auto dir = find_magnetic_model();
  ASSERT_TRUE(dir.has_value())
      << "resources/magnetic/wmm2025.wmm missing (scripts/make_wmm2025.sh)";
}

TEST(GeomagneticModel, MatchesTheWmm2025TestValues) {
  for (const TestValue& v : kWmm2025TestValues) {
    const SiteField site = site_field(v.lat_deg, v.lon_deg, v.height_km * 1000.0, v.year);
    SCOPED_TRACE(std::to_string(v.lat_deg) + ", " + std::to_string(v.lon_deg));
    EXPECT_NEAR(site.field.declination_deg, v.declination_deg, 0.006);
    EXPECT_NEAR(site.field.inclination_deg, v.inclination_deg, 0.006);
    EXPECT_NEAR(site.field.intensity_uT * 1000.0, v.intensity_nT, 0.5);
    EXPECT_FALSE(site.outside_validity);
  }
}

TEST(GeomagneticModel, EnvironmentVariableOverridesTheSearch) {
  ::setenv("DIVENAV_MAGNETIC_DIR", "/nonexistent/magnetic", 1);
  const auto path = magnetic_model_search_path();
  ::unsetenv("DIVENAV_MAGNETIC_DIR");
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), "/nonexistent/magnetic");
  EXPECT_THROW((void)site_field(0, 0, 0, 2026, "no-such-model"), std::runtime_error);
}

TEST(GeomagneticModel, ReadsDatesAsDecimalYears) {
  EXPECT_DOUBLE_EQ(decimal_year_from_text("2026.5").value(), 2026.5);
  EXPECT_DOUBLE_EQ(decimal_year_from_text("2025-01-01").value(), 2025.0);
  EXPECT_NEAR(decimal_year_from_text("2026-07-02").value(), 2026.0 + 182.0 / 365.0, 1e-12);
  EXPECT_FALSE(decimal_year_from_text("yesterday").has_value());
  EXPECT_FALSE(decimal_year_from_text("2026-02-30").has_value());
}

TEST(SiteDeclination, GivenOverridesTheModel) {
  DeclinationRequest request;
  request.given_deg = -4.0;
  request.site = LatLon{52.6291, 1.2923};
  const DeclinationChoice choice = choose_declination(request);
  EXPECT_EQ(choice.source, "given");
  EXPECT_DOUBLE_EQ(choice.declination_deg, -4.0);
}

TEST(SiteDeclination, ComesFromTheModelAtTheFix) {
  DeclinationRequest request;
  request.site = LatLon{-36.0, -137.0};
  request.date_text = "2025.5";
  const DeclinationChoice choice = choose_declination(request);
  EXPECT_EQ(choice.source, "wmm2025");
  // The test value at 6 km is 20.28°; at sea level the declination differs by < 0.05°.
  EXPECT_NEAR(choice.declination_deg, 20.28, 0.05);
  EXPECT_TRUE(choice.warnings.empty());
  ASSERT_TRUE(choice.model_field.has_value());
}

TEST(SiteDeclination, WithoutAPositionHeadingsStayMagneticWithAWarning) {
  const DeclinationChoice choice = choose_declination(DeclinationRequest{});
  EXPECT_EQ(choice.source, "none");
  EXPECT_DOUBLE_EQ(choice.declination_deg, 0.0);
  EXPECT_EQ(choice.warnings.size(), 1u);
}

// GeographicLib's own command-line tool (Debian geographiclib-tools), pointed at our files.
TEST(GeomagneticModel, AgreesWithGeographicLibsMagneticFieldTool) {
  if (std::system("command -v MagneticField >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "MagneticField (geographiclib-tools) is not installed";
  }
  const std::string dir = find_magnetic_model()->string();
  const std::string command =
      "echo '2027.5 -12 -129 40000' | MagneticField -n wmm2025 -d " + dir + " -p 4";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  double declination = 0, inclination = 0, horizontal = 0;
  ASSERT_EQ(std::fscanf(pipe, "%lf %lf %lf", &declination, &inclination, &horizontal), 3);
  ::pclose(pipe);
  const SiteField site = site_field(-12, -129, 40000, 2027.5);
  EXPECT_NEAR(site.field.declination_deg, declination, 1e-4);
  EXPECT_NEAR(site.field.inclination_deg, inclination, 1e-4);
}

}  // namespace
}  // namespace divenav
