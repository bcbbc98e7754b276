// The session's text (ui/models/session_text): what session_json writes, parse_session_text
// reads back; anything malformed is an InputError naming the session, never another exception
// (fuzz_session_text found an unknown platform escaping as std::invalid_argument).
#include "models/session_text.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"

namespace divenav::ui {
namespace {

DiveData small_dive() {
  DiveData data;
  data.kind = InputKind::sensor_log;
  data.title = "reef";
  data.input_path = "/data/logs/reef.csv";
  data.settings.declination_deg = 1.25;
  data.settings.extra_fixes.push_back({120.0, 52.6291, 1.2922, 4.0});
  data.track.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    data.track.t_s[i] = 0.5 * static_cast<double>(i);
    data.track.position_enu_m[i] = {1.0 * i, -2.0 * i, -0.5 * i};
    data.track.depth_m[i] = 0.5 * i;
    data.track.heading_deg[i] = 90.0;
    data.track.heading_sigma_deg[i] = 1.5;
    data.track.cov_en_m2[i] << 4.0, 0.5, 0.5, 9.0;
  }
  return data;
}

TEST(SessionText, WhatIsWrittenIsReadBack) {
  const DiveData dive = small_dive();
  ViewState view;
  view.cursor_t_s = 0.5;
  const std::string text = session_json(dive, view, "/data/sessions/reef.divenav");
  const SessionContent back = parse_session_text(text, "/data/sessions/reef.divenav");
  EXPECT_EQ(back.data.kind, InputKind::sensor_log);
  EXPECT_EQ(back.data.title, "reef");
  EXPECT_EQ(back.relative_path, "../logs/reef.csv");
  ASSERT_TRUE(back.data.settings.declination_deg.has_value());
  EXPECT_DOUBLE_EQ(*back.data.settings.declination_deg, 1.25);
  ASSERT_EQ(back.data.settings.extra_fixes.size(), 1u);
  EXPECT_DOUBLE_EQ(back.data.settings.extra_fixes[0].sigma_m, 4.0);
  ASSERT_EQ(back.data.track.size(), 3u);
  EXPECT_NEAR(back.data.track.position_enu_m[2].y(), -4.0, 1e-3);
  EXPECT_NEAR(back.data.track.cov_en_m2[1](1, 1), 9.0, 1e-3);
  ASSERT_TRUE(back.data.saved_view.has_value());
  EXPECT_DOUBLE_EQ(back.data.saved_view->cursor_t_s.value_or(-1.0), 0.5);
}

std::string with_platform(const std::string& word) {
  return R"({"divenav_session": 1, "input": {"kind": "none"}, "results": {},
             "processing": {"platform": ")" +
         word + R"("}})";
}

TEST(SessionText, AnUnknownPlatformIsTheSessionsError) {
  EXPECT_NO_THROW((void)parse_session_text(with_platform("foot"), "ok.divenav"));
  try {
    (void)parse_session_text(with_platform("dive267.313"), "odd.divenav");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "odd.divenav");
    EXPECT_NE(std::string(error.what()).find("unknown platform"), std::string::npos);
  }
}

TEST(SessionText, MalformedSessionsAreInputErrors) {
  for (const std::string& text :
       {std::string("{\"divenav_session\": 1e1013}"), std::string("{\"divenav_session\": 2}"),
        std::string("{\"divenav_session\": {\"kind\": 1}}"), std::string("[1]"),
        std::string("{\"divenav_session\": 1, \"input\": {\"kind\": 3}}"),
        std::string("{\"divenav_session\": 1, \"input\": {\"kind\": \"log\"}, \"results\": "
                    "{\"track_csv\": \"t,east_m\\n1,x\\n\"}}")}) {
    EXPECT_THROW((void)parse_session_text(text, "bad.divenav"), InputError) << text;
  }
}

}  // namespace
}  // namespace divenav::ui
