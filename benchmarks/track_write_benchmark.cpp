// Writing track.csv of a 2-hour, 100 Hz dive (720,000 rows with lat/lon): the whole-string
// formatter on one core against the file writer, which formats the next piece on the second
// core while the current one is written (core/track/track_io.cpp). The track is synthetic (the
// formatting cost depends on the number of rows and columns, not on the values' meaning).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "track/track_io.hpp"

namespace {

const divenav::Track& two_hour_track() {
  static const divenav::Track track = [] {
    constexpr std::size_t kRows = 720000;
    divenav::Track t;
    t.resize(kRows);
    for (std::size_t i = 0; i < kRows; ++i) {
      const double s = 0.01 * static_cast<double>(i);
      t.t_s[i] = s;
      t.position_enu_m[i] = {300.0 * std::sin(s / 700.0), 200.0 * std::cos(s / 500.0), -0.001 * s};
      t.depth_m[i] = 15.0 + std::sin(s / 100.0);
      t.device_to_enu[i] =
          Eigen::Quaterniond(Eigen::AngleAxisd(s / 60.0, Eigen::Vector3d::UnitZ()));
      t.heading_deg[i] = std::fmod(s * 6.0, 360.0);
      t.heading_sigma_deg[i] = 1.2 + 1e-4 * s;
      t.mode[i] = i % 5 == 0 ? divenav::MotionMode::glide : divenav::MotionMode::kick;
      t.cov_en_m2[i] << 4.0 + s, 0.3 * s, 0.3 * s, 5.0 + s;
      t.speed_mps[i] = 0.6 + 0.1 * std::sin(s);
      t.temp_c[i] = 18.5;
    }
    t.origin = divenav::LatLon{43.2965, 5.3698};
    return t;
  }();
  return track;
}

void BM_FormatTrackCsvOneCore(benchmark::State& state) {
  const divenav::Track& track = two_hour_track();
  for (auto _ : state) {
    std::string text = divenav::format_track_csv(track);
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["rows"] = static_cast<double>(track.size());
}
BENCHMARK(BM_FormatTrackCsvOneCore)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same without an origin: no lat/lon columns, to size the georeferencing's share.
void BM_FormatTrackCsvOneCoreNoLatLon(benchmark::State& state) {
  divenav::Track track = two_hour_track();
  track.origin.reset();
  for (auto _ : state) {
    std::string text = divenav::format_track_csv(track);
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["rows"] = static_cast<double>(track.size());
}
BENCHMARK(BM_FormatTrackCsvOneCoreNoLatLon)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_WriteTrackCsvInPieces(benchmark::State& state) {
  const divenav::Track& track = two_hour_track();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "divenav_track_write_benchmark.csv";
  for (auto _ : state) divenav::write_track_csv(path, track);
  std::filesystem::remove(path);
  state.counters["rows"] = static_cast<double>(track.size());
}
BENCHMARK(BM_WriteTrackCsvInPieces)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
