#include "eval/orientation_truth.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "io/csv_fields.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Column order of the quantities we read: t, qw, qx, qy, qz, moving.
constexpr std::array<std::string_view, 6> kColumnNames{"t", "qw", "qx", "qy", "qz", "moving"};
constexpr std::size_t kMovingSlot = 5;

// "nan" (any case) or an empty cell means "no optical reference in this row".
bool is_absent_cell(std::string_view text) {
  if (text.empty()) return true;
  if (text.size() != 3) return false;
  const auto lower = [](char c) { return static_cast<char>(c | 0x20); };
  return lower(text[0]) == 'n' && lower(text[1]) == 'a' && lower(text[2]) == 'n';
}

class TruthParser {
 public:
  TruthParser(std::string_view text, std::string source) : cursor_(text) {
    truth_.source = std::move(source);
  }
  OrientationTruth run();

 private:
  void read_header();
  void read_row();
  double cell(std::size_t slot, bool allow_absent) const;
  [[noreturn]] void fail(std::size_t column, const std::string& text) const {
    throw InputError(truth_.source, cursor_.line_number(), column, text);
  }

  LineCursor cursor_;
  OrientationTruth truth_;
  std::vector<FieldSpan> fields_;
  std::size_t header_fields_ = 0;
  std::array<std::optional<std::size_t>, kColumnNames.size()> index_{};  // field index per slot
};

void TruthParser::read_header() {
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    for (std::size_t slot = 0; slot < kColumnNames.size(); ++slot) {
      if (fields_[i].text != kColumnNames[slot]) continue;
      if (index_[slot])
        fail(fields_[i].column, "column '" + std::string(fields_[i].text) + "' repeats");
      index_[slot] = i;
    }
  }
  for (std::size_t slot = 0; slot < kMovingSlot; ++slot) {
    if (!index_[slot]) {
      fail(1, "header lacks the column '" + std::string(kColumnNames[slot]) +
                  "' (an orientation truth file has t,qw,qx,qy,qz[,moving])");
    }
  }
  header_fields_ = fields_.size();
}

double TruthParser::cell(std::size_t slot, bool allow_absent) const {
  const FieldSpan& field = fields_[*index_[slot]];
  if (allow_absent && is_absent_cell(field.text)) return kNaN;
  double value = 0.0;
  const NumberStatus status = parse_number(field.text, value);
  if (status != NumberStatus::ok) {
    fail(field.column, "column '" + std::string(kColumnNames[slot]) + "': '" +
                           std::string(field.text) + "' is not a finite number");
  }
  return value;
}

void TruthParser::read_row() {
  if (fields_.size() != header_fields_) {
    fail(1, "expected " + std::to_string(header_fields_) + " fields as in the header, found " +
                std::to_string(fields_.size()));
  }
  const double t_s = cell(0, false);
  if (!truth_.t_s.empty() && t_s < truth_.t_s.back()) {
    fail(fields_[*index_[0]].column, "time goes backwards");
  }
  const std::array<double, 4> wxyz{cell(1, true), cell(2, true), cell(3, true), cell(4, true)};
  const int absent =
      std::isnan(wxyz[0]) + std::isnan(wxyz[1]) + std::isnan(wxyz[2]) + std::isnan(wxyz[3]);
  Eigen::Quaterniond q(kNaN, kNaN, kNaN, kNaN);
  if (absent != 0 && absent != 4) {
    fail(fields_[*index_[1]].column, "quaternion is partly empty (all four cells or none)");
  }
  if (absent == 0) {
    q = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    const double norm = q.norm();
    if (norm < 0.9 || norm > 1.1) {
      fail(fields_[*index_[1]].column,
           "quaternion has length " + std::to_string(norm) + ", not a rotation");
    }
    q.normalize();
  }
  unsigned char moving = absent == 0 ? 1 : 0;
  if (index_[kMovingSlot]) {
    const double flag = cell(kMovingSlot, false);
    if (flag != 0.0 && flag != 1.0)
      fail(fields_[*index_[kMovingSlot]].column, "moving must be 0 or 1");
    moving = static_cast<unsigned char>(flag == 1.0 && absent == 0);
  }
  truth_.t_s.push_back(t_s);
  truth_.device_to_enu.push_back(q);
  truth_.moving.push_back(moving);
  truth_.lines.push_back(cursor_.line_number());
}

OrientationTruth TruthParser::run() {
  std::string_view line;
  while (cursor_.next(line)) {
    const std::string_view content = trim_blanks(line);
    if (content.empty() || content.front() == '#') continue;
    split_csv_line(line, fields_);
    if (header_fields_ == 0) {
      read_header();
    } else {
      read_row();
    }
  }
  if (header_fields_ == 0)
    throw InputError(truth_.source, 0, 0, "no header line: not a truth file");
  if (truth_.t_s.empty()) throw InputError(truth_.source, cursor_.line_number(), 0, "no data rows");
  return std::move(truth_);
}

}  // namespace

OrientationTruth parse_orientation_truth(std::string_view text, const std::string& source_name) {
  return TruthParser(text, source_name).run();
}

OrientationTruth read_orientation_truth(const std::filesystem::path& path) {
  return parse_orientation_truth(read_file_text(path), path.string());
}

}  // namespace divenav
