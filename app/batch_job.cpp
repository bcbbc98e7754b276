#include "batch_job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "formats/dive_file_reader.hpp"
#include "formats/dive_inspection.hpp"
#include "formats/route_track.hpp"
#include "geo/georeference.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "pipeline/process.hpp"
#include "track/track_io.hpp"

namespace divenav::cli {
namespace {

namespace fs = std::filesystem;

// The dive's last surface fix after its first one (the entry, where the track is placed), if any.
std::optional<DiveFix> last_fix_after_entry(const std::vector<DiveFix>& fixes) {
  std::vector<DiveFix> timed;
  for (const DiveFix& fix : fixes) {
    if (fix.kind != FixKind::site && std::isfinite(fix.t_s)) timed.push_back(fix);
  }
  if (timed.size() < 2) return std::nullopt;
  return *std::max_element(timed.begin(), timed.end(),
                           [](const DiveFix& a, const DiveFix& b) { return a.t_s < b.t_s; });
}

// Horizontal distance from the track's row nearest in time to the fix.
std::optional<double> end_error_m(const Track& track, const std::vector<DiveFix>& fixes) {
  const auto fix = last_fix_after_entry(fixes);
  if (!fix || !track.origin || track.size() == 0) return std::nullopt;
  const auto after = std::lower_bound(track.t_s.begin(), track.t_s.end(), fix->t_s);
  std::size_t row = static_cast<std::size_t>(after - track.t_s.begin());
  if (row == track.size() || (row > 0 && fix->t_s - track.t_s[row - 1] < *after - fix->t_s)) --row;
  const Georeference frame(track.origin->lat_deg, track.origin->lon_deg);
  const Eigen::Vector3d fix_enu_m = frame.to_enu_m(fix->lat_deg, fix->lon_deg);
  return (track.position_enu_m[row].head<2>() - fix_enu_m.head<2>()).norm();
}

BatchRow imu_row(DiveFile file, const fs::path& out, const ProcessSettings& settings) {
  const std::vector<DiveFix> fixes =
      file.dives.empty() ? std::vector<DiveFix>{} : file.dives.front().fixes;
  BatchRow row;
  row.format = file.format;
  row.dive = 1;
  const SensorLog log = sensor_log_of(std::move(file));
  const ProcessResult result = process_log(log, settings);
  fs::create_directories(out);
  write_track_csv(out / "track.csv", result.track);
  write_file_text(out / "summary.json", summary_json(result.summary));
  row.duration_s = result.summary.duration_s;
  if (std::isfinite(result.summary.max_depth_m)) row.max_depth_m = result.summary.max_depth_m;
  row.distance_m = result.summary.distance_m;
  row.end_error_m = end_error_m(result.track, fixes);
  for (const std::string& warning : result.summary.warnings) {
    row.message += (row.message.empty() ? "" : "; ") + warning;
  }
  return row;
}

// A dive computer's dive: its profile's figures and, with the device's own route, the route's.
BatchRow computer_row(const DiveFile& file, std::size_t number, const fs::path& out) {
  const DiveRecord& dive = file.dives[number - 1];
  BatchRow row;
  row.format = file.format;
  row.dive = number;
  if (!dive.samples.empty() || !dive.route.empty()) row.duration_s = dive.duration_s();
  if (std::isfinite(dive.max_depth_m())) row.max_depth_m = dive.max_depth_m();
  if (dive.route.empty()) {
    row.message = "depth profile only: no IMU rows and no route of the device";
    return row;
  }
  const Track track = route_track(dive);
  DiveSummary summary;
  summarise_track(track, summary);
  row.distance_m = summary.distance_m;
  row.end_error_m = end_error_m(track, dive.fixes);
  write_track_csv(out / fmt::format("route-{}.csv", number), track);
  row.message = "the device's own route, corrected by its fixes";
  return row;
}

std::vector<BatchRow> computer_rows(const DiveFile& file, const fs::path& out) {
  fs::create_directories(out);
  write_file_text(out / "inspection.json", inspect_dive_file(file).dump(2) + "\n");
  std::vector<BatchRow> rows;
  for (std::size_t number = 1; number <= file.dives.size(); ++number) {
    rows.push_back(computer_row(file, number, out));
  }
  if (rows.empty()) {
    BatchRow row;
    row.format = file.format;
    row.message = "the file holds no dive";
    rows.push_back(row);
  }
  return rows;
}

// The rows of an input whose format is known.
std::vector<BatchRow> rows_of(const fs::path& input, const fs::path& out,
                              const ProcessSettings& settings) {
  DiveFile file = read_dive_file(input);
  if (file.imu) return {imu_row(std::move(file), out, settings)};
  return computer_rows(file, out);
}

BatchRow skipped_row() {
  BatchRow row;
  row.status = BatchStatus::skipped;
  row.message = "not a dive file (no format DiveNav reads)";
  return row;
}

BatchRow failed_row(std::string message) {
  BatchRow row;
  row.status = BatchStatus::failed;
  row.message = std::move(message);
  return row;
}

std::string csv_quoted(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c == '\n' || c == '\r' ? ' ' : c;
  }
  return quoted + "\"";
}

std::string csv_number(const std::optional<double>& value, int decimals) {
  return value ? fmt::format("{:.{}f}", *value, decimals) : std::string();
}

}  // namespace

std::string to_string(BatchStatus status) {
  switch (status) {
    case BatchStatus::ok:
      return "ok";
    case BatchStatus::skipped:
      return "skipped";
    case BatchStatus::failed:
      return "failed";
  }
  return "failed";
}

std::vector<BatchRow> run_batch_job(const fs::path& input, const fs::path& root,
                                    const fs::path& out_root, const ProcessSettings& settings) {
  const fs::path relative = input.lexically_relative(root);
  std::vector<BatchRow> rows;
  std::optional<std::string> format;
  try {
    format = dive_format_of(input);
    rows = format ? rows_of(input, out_root / relative, settings) : std::vector{skipped_row()};
  } catch (const InputError& error) {
    rows = {failed_row(error.what())};
  } catch (const std::exception& error) {
    rows = {failed_row(fmt::format("{}: {}", input.string(), error.what()))};
  }
  if (format) {
    for (BatchRow& row : rows) row.format = *format;  // a failed read still says what it was
  }
  for (BatchRow& row : rows) row.file = relative.generic_string();
  return rows;
}

std::string format_batch_summary_csv(const std::vector<BatchRow>& rows) {
  std::string csv =
      "file,format,dive,duration_s,max_depth_m,distance_m,end_error_m,status,message\n";
  for (const BatchRow& row : rows) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{}\n", csv_quoted(row.file), row.format,
                       row.dive == 0 ? std::string() : std::to_string(row.dive),
                       csv_number(row.duration_s, 1), csv_number(row.max_depth_m, 2),
                       csv_number(row.distance_m, 1), csv_number(row.end_error_m, 1),
                       to_string(row.status), csv_quoted(row.message));
  }
  return csv;
}

}  // namespace divenav::cli
