#include "models/demo_cache.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>
#include <map>

#include "models/binary_archive.hpp"
#include "pipeline/summary_reader.hpp"

namespace divenav::ui {

namespace {

constexpr std::uint32_t kCacheFormat = 1;
const char* const kMagic = "divenav demo cache";

// The executable that writes and reads the cache: any rebuild gives another key.
std::string executable_key() {
  const QFileInfo exe(QCoreApplication::applicationFilePath());
  return exe.absoluteFilePath().toStdString() + ":" + std::to_string(exe.size()) + ":" +
         std::to_string(exe.lastModified().toMSecsSinceEpoch());
}

template <typename T>
void write_quaternions(ArchiveWriter& out, const std::vector<T>& q) {
  std::vector<Eigen::Vector4d> coeffs(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) coeffs[i] = q[i].coeffs();
  out.values(coeffs);
}

std::vector<Eigen::Quaterniond> read_quaternions(ArchiveReader& in) {
  const auto coeffs = in.values<Eigen::Vector4d>();
  std::vector<Eigen::Quaterniond> q(coeffs.size());
  for (std::size_t i = 0; i < q.size(); ++i) q[i].coeffs() = coeffs[i];
  return q;
}

void write_track(ArchiveWriter& out, const Track& t) {
  out.values(t.t_s);
  out.values(t.position_enu_m);
  out.values(t.depth_m);
  write_quaternions(out, t.device_to_enu);
  out.values(t.heading_deg);
  out.values(t.heading_sigma_deg);
  out.values(t.mode);
  out.values(t.cov_en_m2);
  out.values(t.speed_mps);
  out.values(t.temp_c);
  out.value<bool>(t.origin.has_value());
  out.value(t.origin.value_or(LatLon{}));
}

Track read_track(ArchiveReader& in) {
  Track t;
  t.t_s = in.values<double>();
  t.position_enu_m = in.values<Eigen::Vector3d>();
  t.depth_m = in.values<double>();
  t.device_to_enu = read_quaternions(in);
  t.heading_deg = in.values<double>();
  t.heading_sigma_deg = in.values<double>();
  t.mode = in.values<MotionMode>();
  t.cov_en_m2 = in.values<Eigen::Matrix2d>();
  t.speed_mps = in.values<double>();
  t.temp_c = in.values<double>();
  const bool has_origin = in.value<bool>();
  const auto origin = in.value<LatLon>();
  if (has_origin) t.origin = origin;
  return t;
}

void write_log(ArchiveWriter& out, const SensorLog& log) {
  out.text(log.source);
  out.text(log.device);
  out.value<std::uint64_t>(log.metadata.size());
  for (const auto& [key, value] : log.metadata) {
    out.text(key);
    out.text(value);
  }
  out.values(log.fixes);
  out.texts(log.ignored_columns);
  out.texts(log.warnings);
  out.values(log.t_s);
  out.values(log.accel_mps2);
  out.values(log.gyro_radps);
  out.values(log.mag_uT);
  out.values(log.pressure_hpa);
  out.values(log.depth_m);
  out.values(log.temp_c);
}

SensorLog read_log(ArchiveReader& in) {
  SensorLog log;
  log.source = in.text();
  log.device = in.text();
  const auto entries = in.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < entries; ++k) {
    std::string key = in.text();
    log.metadata[key] = in.text();
  }
  log.fixes = in.values<SurfaceFix>();
  log.ignored_columns = in.texts();
  log.warnings = in.texts();
  log.t_s = in.values<double>();
  log.accel_mps2 = in.values<Eigen::Vector3d>();
  log.gyro_radps = in.values<Eigen::Vector3d>();
  log.mag_uT = in.values<Eigen::Vector3d>();
  log.pressure_hpa = in.values<double>();
  log.depth_m = in.values<double>();
  log.temp_c = in.values<double>();
  return log;
}

// Time axes are shared between series: each distinct one is written once, then referred to.
class TimeAxes {
 public:
  std::uint32_t index_of(const std::shared_ptr<const std::vector<double>>& t_s) {
    const auto found = index_.find(t_s.get());
    if (found != index_.end()) return found->second;
    const auto index = static_cast<std::uint32_t>(axes_.size());
    index_[t_s.get()] = index;
    axes_.push_back(t_s);
    return index;
  }
  void write(ArchiveWriter& out) const {
    out.value<std::uint64_t>(axes_.size());
    for (const auto& axis : axes_) out.values(*axis);
  }
  void read(ArchiveReader& in) {
    const auto count = in.value<std::uint64_t>();
    for (std::uint64_t k = 0; k < count; ++k) {
      axes_.push_back(std::make_shared<const std::vector<double>>(in.values<double>()));
    }
  }
  [[nodiscard]] std::shared_ptr<const std::vector<double>> at(std::uint32_t index) const {
    if (index >= axes_.size()) throw std::runtime_error("cache refers to a missing time axis");
    return axes_[index];
  }

 private:
  std::map<const void*, std::uint32_t> index_;
  std::vector<std::shared_ptr<const std::vector<double>>> axes_;
};

std::vector<char> serialise(const std::string& key, const DiveData& data) {
  TimeAxes axes;
  ArchiveWriter series;
  series.value<std::uint64_t>(data.headings.size());
  for (const MethodHeading& h : data.headings) {
    series.text(h.label);
    series.value(h.role);
    series.value(axes.index_of(h.t_s));
    series.values(h.heading_deg);
    series.values(h.sigma_deg);
  }
  series.value<std::uint64_t>(data.filtered_signals.size());
  for (const SignalSeries& s : data.filtered_signals) {
    series.text(s.name);
    series.text(s.unit);
    series.value(s.group);
    series.value(axes.index_of(s.t_s));
    series.values(s.value);
  }
  ArchiveWriter out;
  out.text(kMagic);
  out.value(kCacheFormat);
  out.text(key);
  out.text(data.title);
  out.value(data.settings.declination_deg.value_or(0.0));
  out.value<bool>(data.settings.declination_deg.has_value());
  write_track(out, data.track);
  out.text(data.summary ? summary_json(*data.summary) : std::string());
  out.value<bool>(data.summary_from_track_only);
  write_log(out, *data.log);
  write_track(out, *data.truth);
  out.value<bool>(data.headings_absolute);
  axes.write(out);
  out.values(series.bytes());
  out.values(data.fast_ascents);
  out.texts(data.notes);
  return out.bytes();
}

DiveData deserialise(const std::string& key, const char* bytes, std::size_t size,
                     const DemoRecipe& recipe) {
  ArchiveReader in(bytes, size);
  if (in.text() != kMagic || in.value<std::uint32_t>() != kCacheFormat || in.text() != key) {
    throw std::runtime_error("cache of another build");
  }
  DiveData data;
  data.kind = InputKind::demo;
  data.demo = recipe;
  data.title = in.text();
  const double declination_deg = in.value<double>();
  if (in.value<bool>()) data.settings.declination_deg = declination_deg;
  data.track = read_track(in);
  const std::string summary = in.text();
  if (!summary.empty()) data.summary = parse_summary_json(summary, "demo cache");
  data.summary_from_track_only = in.value<bool>();
  data.log = std::make_shared<const SensorLog>(read_log(in));
  data.truth = std::make_shared<const Track>(read_track(in));
  data.headings_absolute = in.value<bool>();
  TimeAxes axes;
  axes.read(in);
  ArchiveReader series = in.nested();
  const auto headings = series.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < headings; ++k) {
    MethodHeading h;
    h.label = series.text();
    h.role = series.value<HeadingRole>();
    h.t_s = axes.at(series.value<std::uint32_t>());
    h.heading_deg = series.values<double>();
    h.sigma_deg = series.values<double>();
    data.headings.push_back(std::move(h));
  }
  const auto signal_count = series.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < signal_count; ++k) {
    SignalSeries s;
    s.name = series.text();
    s.unit = series.text();
    s.group = series.value<SignalGroup>();
    s.t_s = axes.at(series.value<std::uint32_t>());
    s.value = series.values<double>();
    data.filtered_signals.push_back(std::move(s));
  }
  data.fast_ascents = in.values<FastAscent>();
  data.notes = in.texts();
  if (!in.at_end()) throw std::runtime_error("cache file has trailing bytes");
  return data;
}

}  // namespace

std::filesystem::path demo_cache_path(const DemoRecipe& recipe) {
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  const std::string name =
      "demo-" + recipe.scenario + "-" + std::to_string(recipe.seed) + "-" + recipe.grade + ".bin";
  return std::filesystem::path(folder.toStdString()) / name;
}

std::optional<DiveData> read_demo_cache(const DemoRecipe& recipe) {
  QFile file(QString::fromStdString(demo_cache_path(recipe).string()));
  if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
  // Mapped, not read: the file is 100 MB, and each copy of it costs its page faults (on the
  // project's VM about as much as the parsing).
  const qint64 size = file.size();
  const uchar* bytes = size > 0 ? file.map(0, size) : nullptr;
  if (bytes == nullptr) return std::nullopt;
  try {
    return deserialise(executable_key(), reinterpret_cast<const char*>(bytes),
                       static_cast<std::size_t>(size), recipe);
  } catch (const std::exception&) {
    return std::nullopt;  // another build's, or damaged: made again and replaced
  }
}

void write_demo_cache(const DemoRecipe& recipe, const DiveData& data) {
  if (!data.log || !data.truth) return;
  const std::filesystem::path path = demo_cache_path(recipe);
  QDir().mkpath(QString::fromStdString(path.parent_path().string()));
  const std::vector<char> bytes = serialise(executable_key(), data);
  QSaveFile file(QString::fromStdString(path.string()));
  if (!file.open(QIODevice::WriteOnly)) return;
  file.write(bytes.data(), static_cast<qint64>(bytes.size()));
  file.commit();
}

DiveData cached_demo_dive(const DemoRecipe& recipe, const LoadProgress& progress,
                          const std::atomic<bool>* cancel) {
  if (progress) progress(0.0, "reading the demo dive from the cache");
  if (std::optional<DiveData> cached = read_demo_cache(recipe)) return std::move(*cached);
  if (cancel && cancel->load()) throw ProcessCancelled();
  DiveData data = make_demo_dive(recipe, progress, cancel);
  write_demo_cache(recipe, data);
  return data;
}

}  // namespace divenav::ui
