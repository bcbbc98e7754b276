#include "track/track_io.hpp"

#include <algorithm>
#include <cstdio>
#include <future>

#include "io/csv_table.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/number_format.hpp"

namespace divenav {
namespace {

constexpr const char* kTrackHeader =
    "t,east_m,north_m,up_m,depth_m,qw,qx,qy,qz,heading_deg,heading_sigma_deg,mode,cov_ee,cov_en,"
    "cov_nn,speed_mps,temp_c";

void append_row(std::string& out, const Track& track, std::size_t i,
                const std::optional<Georeference>& georeference) {
  const auto comma_number = [&out](double value, int significant) {
    out += ',';
    append_number(out, value, significant);
  };
  append_fixed(out, track.t_s[i], 3);
  const Eigen::Vector3d& p = track.position_enu_m[i];
  for (int axis = 0; axis < 3; ++axis) {
    out += ',';
    append_fixed(out, p[axis], 3);
  }
  comma_number(track.depth_m[i], 6);
  const Eigen::Quaterniond& q = track.device_to_enu[i];
  for (const double c : {q.w(), q.x(), q.y(), q.z()}) comma_number(c, 7);
  comma_number(track.heading_deg[i], 6);
  comma_number(track.heading_sigma_deg[i], 4);
  out += ',';
  out += to_string(track.mode[i]);
  const Eigen::Matrix2d& c = track.cov_en_m2[i];
  comma_number(c(0, 0), 6);
  comma_number(c(0, 1), 6);
  comma_number(c(1, 1), 6);
  comma_number(track.speed_mps[i], 5);
  comma_number(track.temp_c[i], 5);
  if (georeference) {
    const LatLon position = georeference->to_lat_lon(p.x(), p.y(), 0.0);
    out += ',';
    append_fixed(out, position.lat_deg, 8);
    out += ',';
    append_fixed(out, position.lon_deg, 8);
  }
  out += '\n';
}

}  // namespace

namespace {

// The lines above the rows; the georeference the rows' lat/lon need, when the track has one.
std::string track_csv_header(const Track& track, std::optional<Georeference>& georeference) {
  std::string out = "# divenav-track: 1\n";
  if (track.origin) {
    georeference.emplace(track.origin->lat_deg, track.origin->lon_deg);
    out += "# origin: lat=";
    append_fixed(out, track.origin->lat_deg, 8);
    out += " lon=";
    append_fixed(out, track.origin->lon_deg, 8);
    out += '\n';
  }
  out += kTrackHeader;
  out += georeference ? ",lat,lon\n" : "\n";
  return out;
}

constexpr std::size_t kBytesPerRow = 180;  // a reservation, not a limit

}  // namespace

std::string format_track_csv(const Track& track) {
  std::optional<Georeference> georeference;
  std::string out = track_csv_header(track, georeference);
  out.reserve(track.size() * kBytesPerRow + out.size());
  for (std::size_t i = 0; i < track.size(); ++i) append_row(out, track, i, georeference);
  return out;
}

void write_track_csv(const std::filesystem::path& path, const Track& track) {
  write_file_in_pieces(path, [&track](const TextPieceSink& sink) {
    std::optional<Georeference> georeference;
    sink(track_csv_header(track, georeference));
    constexpr std::size_t kRowsPerPiece = 8192;  // about 1.5 MB
    const auto format_piece = [&track, &georeference](std::size_t first, std::string& piece) {
      piece.clear();
      const std::size_t last = std::min(first + kRowsPerPiece, track.size());
      for (std::size_t i = first; i < last; ++i) append_row(piece, track, i, georeference);
    };
    // Formatting the numbers is most of the writing (0.8 s of a 2-hour dive's 2.5 s `process`),
    // so the second core formats the next piece while this one formats and writes the current:
    // two pieces in memory, the bytes in the same order.
    std::string current;
    std::string next;
    current.reserve(kRowsPerPiece * kBytesPerRow);
    next.reserve(kRowsPerPiece * kBytesPerRow);
    for (std::size_t first = 0; first < track.size(); first += 2 * kRowsPerPiece) {
      auto later = std::async(std::launch::async, [&format_piece, &next, first] {
        format_piece(first + kRowsPerPiece, next);
      });
      format_piece(first, current);
      sink(current);
      later.get();
      if (!next.empty()) sink(next);
    }
  });
}

namespace {

std::optional<LatLon> parse_origin(const CsvTable& table) {
  const auto found = table.metadata().find("origin");
  if (found == table.metadata().end()) return std::nullopt;
  LatLon origin;
  if (std::sscanf(found->second.c_str(), "lat=%lf lon=%lf", &origin.lat_deg, &origin.lon_deg) !=
      2) {
    throw InputError(table.source(), 0, 0, "bad '# origin:' line: '" + found->second + "'");
  }
  return origin;
}

}  // namespace

Track parse_track_csv(std::string_view text, const std::string& source_name) {
  const CsvTable table = parse_csv_table(text, source_name, {"mode"},
                                         {"t", "east_m", "north_m", "up_m", "qw", "qx", "qy", "qz",
                                          "mode", "cov_ee", "cov_en", "cov_nn"});
  Track track;
  track.resize(table.rows());
  const auto& t = table.numbers("t");
  const auto& east = table.numbers("east_m");
  const auto& north = table.numbers("north_m");
  const auto& up = table.numbers("up_m");
  const auto& qw = table.numbers("qw");
  const auto& qx = table.numbers("qx");
  const auto& qy = table.numbers("qy");
  const auto& qz = table.numbers("qz");
  const auto& cee = table.numbers("cov_ee");
  const auto& cen = table.numbers("cov_en");
  const auto& cnn = table.numbers("cov_nn");
  const auto& modes = table.words("mode");
  const auto optional_column = [&table](const char* name, std::vector<double>& target) {
    if (table.has(name)) target = table.numbers(name);
  };
  for (std::size_t i = 0; i < table.rows(); ++i) {
    track.t_s[i] = t[i];
    track.position_enu_m[i] = {east[i], north[i], up[i]};
    track.device_to_enu[i] = Eigen::Quaterniond(qw[i], qx[i], qy[i], qz[i]);
    track.cov_en_m2[i] << cee[i], cen[i], cen[i], cnn[i];
    const auto mode = motion_mode_from_string(modes[i]);
    if (!mode) {
      throw InputError(
          source_name, table.line_of_row(i), 0,
          "unknown motion mode '" + modes[i] + "' (expected rest, kick, glide, unknown)");
    }
    track.mode[i] = *mode;
  }
  optional_column("depth_m", track.depth_m);
  optional_column("heading_deg", track.heading_deg);
  optional_column("heading_sigma_deg", track.heading_sigma_deg);
  optional_column("speed_mps", track.speed_mps);
  optional_column("temp_c", track.temp_c);
  track.origin = parse_origin(table);
  return track;
}

Track read_track_csv(const std::filesystem::path& path) {
  return parse_track_csv(read_file_text(path), path.string());
}

}  // namespace divenav
