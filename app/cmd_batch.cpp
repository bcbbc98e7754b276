// divenav batch: every dive of a folder tree, processed in parallel, into one output folder per
// input (mirroring the tree) and one summary.csv; exit 1 listing the inputs that failed. For more
// dives than one machine does in time, run it per subfolder with GNU parallel or a Slurm array
// (docs/batch.md).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "batch_inputs.hpp"
#include "batch_job.hpp"
#include "command_registry.hpp"
#include "io/file_text.hpp"
#include "io/platform.hpp"
#include "option_helpers.hpp"

namespace divenav::cli {
namespace {

namespace fs = std::filesystem;

struct BatchOptions {
  fs::path root;
  fs::path out;
  unsigned jobs = 0;  // 0: one per core
  std::string platform = "diver";
  std::optional<double> declination_deg;
};

void declare(CLI::App& app, BatchOptions& o) {
  app.add_option("DIR", o.root,
                 "the folder tree to process: every file or recording folder in it whose content "
                 "is a format `inspect` reads; other files are skipped with a note")
      ->required()
      ->check(CLI::ExistingDirectory)
      ->type_name("DIR");
  app.add_option("--out", o.out,
                 "the output folder (outside DIR): one folder per input, mirroring the tree, and "
                 "summary.csv")
      ->required()
      ->type_name("DIR");
  app.add_option("--jobs", o.jobs, "inputs processed at once (default: one per core)")
      ->check(CLI::PositiveNumber)
      ->type_name("N");
  add_platform_option(app, o.platform, "what carried the devices of the IMU logs");
  add_declination_option(app, o.declination_deg, " (for the IMU logs)");
  app.footer(
      "summary.csv: file,format,dive,duration_s,max_depth_m,distance_m,end_error_m,status,message "
      "(docs/formats.md). Exit 1 when an input failed; the failed inputs are listed on stderr.");
}

// Nothing is written next to the inputs: the output folder may not be DIR or lie inside it.
void check_out_is_outside(const fs::path& root, const fs::path& out) {
  const fs::path canonical_root = fs::weakly_canonical(root);
  const fs::path canonical_out = fs::weakly_canonical(out);
  const auto [root_end, out_at] = std::mismatch(canonical_root.begin(), canonical_root.end(),
                                                canonical_out.begin(), canonical_out.end());
  if (root_end == canonical_root.end()) {
    throw std::invalid_argument("--out " + out.string() + " lies inside DIR " + root.string() +
                                ": choose a folder outside the inputs' tree");
  }
}

// One line per finished input; on a terminal the same line is rewritten in place.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}

  void finished(const std::vector<BatchRow>& rows) {
    const std::lock_guard lock(mutex_);
    ++done_;
    for (const BatchRow& row : rows) {
      if (row.status == BatchStatus::failed) ++failed_;
      if (row.status == BatchStatus::skipped) ++skipped_;
    }
    const std::string line =
        fmt::format("batch: {}/{} inputs, {} failed, {} skipped: {} ({})", done_, total_, failed_,
                    skipped_, rows.front().file, to_string(rows.front().status));
    std::cerr << (tty_ ? "\r\x1b[K" : "") << line << (tty_ ? "" : "\n") << std::flush;
  }

  void end() const {
    if (tty_) std::cerr << "\n";
  }

 private:
  std::mutex mutex_;
  std::size_t total_;
  bool tty_;
  std::size_t done_ = 0;
  std::size_t failed_ = 0;
  std::size_t skipped_ = 0;
};

// A fixed pool: each worker takes the next input until none is left; results keep input order.
std::vector<std::vector<BatchRow>> run_jobs(const std::vector<fs::path>& inputs,
                                            const BatchOptions& o,
                                            const ProcessSettings& settings) {
  std::vector<std::vector<BatchRow>> results(inputs.size());
  Progress progress(inputs.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < inputs.size(); i = next++) {
      results[i] = run_batch_job(inputs[i], o.root, o.out, settings);
      progress.finished(results[i]);
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min<std::size_t>(o.jobs ? o.jobs : cores, inputs.size());
  std::vector<std::jthread> pool;
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
  pool.clear();  // joins
  progress.end();
  return results;
}

int run_batch(const BatchOptions& o) {
  check_out_is_outside(o.root, o.out);
  ProcessSettings settings;
  settings.platform = platform_from_string(o.platform);
  if (o.declination_deg) settings.declination_deg = *o.declination_deg;
  const std::vector<fs::path> inputs = find_batch_inputs(o.root);
  fs::create_directories(o.out);
  std::vector<BatchRow> rows;
  for (auto& input_rows : run_jobs(inputs, o, settings)) {
    rows.insert(rows.end(), input_rows.begin(), input_rows.end());
  }
  write_file_text(o.out / "summary.csv", format_batch_summary_csv(rows));
  std::vector<const BatchRow*> failed;
  std::size_t dives = 0;
  for (const BatchRow& row : rows) {
    if (row.status == BatchStatus::failed) failed.push_back(&row);
    if (row.status == BatchStatus::ok) ++dives;
  }
  std::cout << fmt::format("batch: {} dives from {} inputs, {} failed -> {}\n", dives,
                           inputs.size(), failed.size(), (o.out / "summary.csv").string());
  if (failed.empty()) return 0;
  std::cerr << "batch: these inputs failed:\n";
  for (const BatchRow* row : failed) std::cerr << "  " << row->file << ": " << row->message << "\n";
  return 1;
}

const CommandRegistration kRegistration{
    "batch", make_command("process every dive of a folder tree in parallel, with a summary.csv",
                          declare, run_batch)};

}  // namespace
}  // namespace divenav::cli
