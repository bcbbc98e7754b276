#pragma once
// Reference orientation recorded beside a log (optical motion capture in BROAD, or the
// simulator's truth): `t,qw,qx,qy,qz,moving`, plain or gzip. The quaternion rotates device-frame
// vectors into ENU like every estimate; a row whose four quaternion cells are NaN or empty has no
// reference (the cameras lost the markers). `moving` = 1 marks the rows that are scored; without
// a `moving` column (the simulator's truth.csv) every row with a reference is scored. Other
// columns (positions, heading_deg, mode) are ignored.
#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace divenav {

struct OrientationTruth {
  std::string source;  // file name, for messages
  std::vector<double> t_s;
  std::vector<Eigen::Quaterniond> device_to_enu;  // all four coefficients NaN where absent
  std::vector<unsigned char> moving;              // 1 = scored sample, 0 = not scored
  std::vector<std::size_t> lines;                 // source line of each row, for messages

  [[nodiscard]] std::size_t size() const { return t_s.size(); }
  [[nodiscard]] bool has_reference(std::size_t row) const {
    return !device_to_enu[row].coeffs().hasNaN();
  }
};

// Throws InputError naming file, line and column for a bad cell, a missing column, a quaternion
// that is not unit length (|q| outside [0.9, 1.1]: not a rotation; closer ones are normalised),
// a partly empty quaternion, a `moving` other than 0/1, or time going backwards.
[[nodiscard]] OrientationTruth read_orientation_truth(const std::filesystem::path& path);
[[nodiscard]] OrientationTruth parse_orientation_truth(std::string_view text,
                                                       const std::string& source_name);

}  // namespace divenav
