#pragma once
// `divenav batch`: one input of the tree, processed into its own output folder, and the rows it
// adds to summary.csv (one per dive; docs/formats.md, "Batch summary").
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/process_settings.hpp"

namespace divenav::cli {

enum class BatchStatus { ok, skipped, failed };
[[nodiscard]] std::string to_string(BatchStatus status);

struct BatchRow {
  std::string file;      // relative to the batch's root
  std::string format;    // DiveFile::format, empty when not a dive
  std::size_t dive = 0;  // 1-based; 0 for a file that holds none
  std::optional<double> duration_s;
  std::optional<double> max_depth_m;
  std::optional<double> distance_m;  // horizontal path of the track (or the device's route)
  // Horizontal distance from the track, at the time of the dive's last surface fix after the
  // entry, to that fix: the residual of the track's fit to its fixes (the filter for an IMU log,
  // the drift correction for a device's route), empty without such a fix.
  std::optional<double> end_error_m;
  BatchStatus status = BatchStatus::ok;
  std::string message;
};

// Processes `input` (a file or recording folder under `root`) into `out_root`/<its path relative
// to root>/: track.csv + summary.json for an IMU log; inspection.json (+ route-N.csv for each dive
// with the device's own route) for a dive computer's file. Never throws for a bad input: the rows
// say failed (or skipped, for a file that is no dive format) with the reason.
[[nodiscard]] std::vector<BatchRow> run_batch_job(const std::filesystem::path& input,
                                                  const std::filesystem::path& root,
                                                  const std::filesystem::path& out_root,
                                                  const ProcessSettings& settings);

[[nodiscard]] std::string format_batch_summary_csv(const std::vector<BatchRow>& rows);

}  // namespace divenav::cli
