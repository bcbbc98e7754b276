#include "batch_inputs.hpp"

#include <algorithm>

#include "formats/dive_file_reader.hpp"
#include "io/input_error.hpp"

namespace divenav::cli {
namespace {

namespace fs = std::filesystem;

bool is_real_directory(const fs::path& path) {
  std::error_code error;
  return fs::is_directory(fs::symlink_status(path, error));
}

std::vector<fs::path> sorted_children(const fs::path& folder) {
  std::vector<fs::path> children;
  std::error_code error;
  for (const auto& entry :
       fs::directory_iterator(folder, fs::directory_options::skip_permission_denied, error)) {
    children.push_back(entry.path());
  }
  std::sort(children.begin(), children.end());
  return children;
}

bool looks_like_recording(const fs::path& folder) {
  try {
    return dive_format_of(folder).has_value();
  } catch (const InputError&) {
    return false;  // an unreadable folder is walked like any other; its files report themselves
  }
}

// A folder is one recording when it looks like one and none of its subfolders does on its own:
// the bundle readers find members at any depth, so a parent of two recordings looks like one
// too. phyphox keeps its own `meta/` (time.csv, device.csv) inside the recording.
bool is_recording_folder(const fs::path& folder) {
  if (!looks_like_recording(folder)) return false;
  for (const fs::path& child : sorted_children(folder)) {
    if (is_real_directory(child) && child.filename() != "meta" && looks_like_recording(child)) {
      return false;
    }
  }
  return true;
}

void collect(const fs::path& folder, std::vector<fs::path>& inputs) {
  for (const fs::path& child : sorted_children(folder)) {
    if (!is_real_directory(child)) {
      std::error_code error;
      if (fs::is_regular_file(child, error)) inputs.push_back(child);
    } else if (is_recording_folder(child)) {
      inputs.push_back(child);
    } else {
      collect(child, inputs);
    }
  }
}

}  // namespace

std::vector<fs::path> find_batch_inputs(const fs::path& root) {
  std::vector<fs::path> inputs;
  if (is_recording_folder(root)) {
    inputs.push_back(root);
  } else {
    collect(root, inputs);
  }
  return inputs;
}

}  // namespace divenav::cli
