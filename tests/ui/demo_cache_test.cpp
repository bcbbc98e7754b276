// The demo cache gives back exactly what was cached, and ignores a file that is not its own.
#include <gtest/gtest.h>

#include <QFile>
#include <fstream>

#include "models/demo_cache.hpp"
#include "support/synthetic_dive.hpp"

namespace divenav::ui {
namespace {

DiveData synthetic_demo() {
  DiveData data;
  data.kind = InputKind::demo;
  data.title = "cache test";
  data.settings.declination_deg = 2.5;
  data.track = test::make_synthetic_dive();
  data.truth = std::make_shared<const Track>(test::make_synthetic_dive({.rate_hz = 5.0}));
  auto log = std::make_shared<SensorLog>();
  log->source = "synthetic";
  log->metadata["device"] = "test";
  log->fixes.push_back({1.0, 43.1, 5.9, 3.0});
  log->t_s = {0.0, 0.01, 0.02};
  log->accel_mps2 = {{0, 0, 9.8}, {0.1, 0, 9.7}, {0, 0.2, 9.9}};
  log->gyro_radps = {{0, 0, 0}, {0, 0.01, 0}, {0, 0, 0.02}};
  data.log = log;
  complete_dive_data(data);
  data.notes.push_back("a note");
  return data;
}

TEST(DemoCache, GivesBackWhatWasCached) {
  const DemoRecipe recipe{"cache-test", 99, "mems-good"};
  const DiveData original = synthetic_demo();
  write_demo_cache(recipe, original);
  const std::optional<DiveData> read = read_demo_cache(recipe);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->kind, InputKind::demo);
  EXPECT_EQ(read->title, original.title);
  EXPECT_EQ(read->settings.declination_deg, original.settings.declination_deg);
  ASSERT_EQ(read->track.size(), original.track.size());
  const std::size_t i = original.track.size() / 3;
  EXPECT_EQ(read->track.position_enu_m[i], original.track.position_enu_m[i]);
  EXPECT_EQ(read->track.device_to_enu[i].coeffs(), original.track.device_to_enu[i].coeffs());
  EXPECT_EQ(read->track.cov_en_m2[i], original.track.cov_en_m2[i]);
  EXPECT_EQ(read->track.mode, original.track.mode);
  EXPECT_EQ(read->track.origin.has_value(), original.track.origin.has_value());
  EXPECT_EQ(read->truth->size(), original.truth->size());
  EXPECT_EQ(read->log->accel_mps2, original.log->accel_mps2);
  EXPECT_EQ(read->log->metadata, original.log->metadata);
  EXPECT_EQ(read->log->fixes.size(), 1u);
  ASSERT_EQ(read->headings.size(), original.headings.size());
  for (std::size_t k = 0; k < read->headings.size(); ++k) {
    EXPECT_EQ(read->headings[k].label, original.headings[k].label);
    EXPECT_EQ(*read->headings[k].t_s, *original.headings[k].t_s);
    EXPECT_EQ(read->headings[k].sigma_deg, original.headings[k].sigma_deg);
  }
  EXPECT_EQ(read->fast_ascents.size(), original.fast_ascents.size());
  EXPECT_EQ(read->notes, original.notes);
  EXPECT_EQ(read->summary.has_value(), original.summary.has_value());
}

TEST(DemoCache, IgnoresAFileThatIsNotItsOwn) {
  const DemoRecipe recipe{"cache-test-foreign", 7, "phone"};
  const auto path = demo_cache_path(recipe);
  std::filesystem::create_directories(path.parent_path());
  {
    std::ofstream out(path, std::ios::binary);
    out << "not a cache";
  }
  EXPECT_FALSE(read_demo_cache(recipe).has_value());
  write_demo_cache(recipe, synthetic_demo());  // replaced by a good one
  EXPECT_TRUE(read_demo_cache(recipe).has_value());
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);  // truncated
  EXPECT_FALSE(read_demo_cache(recipe).has_value());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace divenav::ui
