#include "io/log_columns.hpp"

#include <array>
#include <cctype>
#include <numbers>
#include <stdexcept>

#include "geo/earth_model.hpp"

namespace divenav {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

struct UnitFactor {
  std::string_view unit;  // lower case, no blanks
  double scale;
  double offset;
};

struct Quantity {
  Channel channel;
  std::array<std::string_view, 5> names;  // lower case, blanks and '_' removed; empty = unused
  std::string_view default_unit_hint;
};

constexpr std::array<UnitFactor, 5> kTimeUnits{
    {{"s", 1.0, 0}, {"sec", 1.0, 0}, {"ms", 1e-3, 0}, {"us", 1e-6, 0}, {"µs", 1e-6, 0}}};
constexpr std::array<UnitFactor, 6> kAccelUnits{{{"m/s^2", 1.0, 0},
                                                 {"m/s2", 1.0, 0},
                                                 {"m/s²", 1.0, 0},
                                                 {"ms^-2", 1.0, 0},
                                                 {"g", kStandardGravity_mps2, 0},
                                                 {"mg", 1e-3 * kStandardGravity_mps2, 0}}};
constexpr std::array<UnitFactor, 6> kGyroUnits{{{"rad/s", 1.0, 0},
                                                {"deg/s", kDegToRad, 0},
                                                {"°/s", kDegToRad, 0},
                                                {"dps", kDegToRad, 0},
                                                {"mrad/s", 1e-3, 0},
                                                {"rps", 2 * std::numbers::pi, 0}}};
constexpr std::array<UnitFactor, 7> kMagUnits{{{"ut", 1.0, 0},
                                               {"µt", 1.0, 0},
                                               {"μt", 1.0, 0},
                                               {"nt", 1e-3, 0},
                                               {"mt", 1e3, 0},
                                               {"g", 100.0, 0},
                                               {"mg", 0.1, 0}}};
constexpr std::array<UnitFactor, 7> kPressureUnits{{{"hpa", 1.0, 0},
                                                    {"mbar", 1.0, 0},
                                                    {"pa", 0.01, 0},
                                                    {"kpa", 10.0, 0},
                                                    {"bar", 1000.0, 0},
                                                    {"psi", 68.9475729, 0},
                                                    {"atm", 1013.25, 0}}};
constexpr std::array<UnitFactor, 3> kDepthUnits{{{"m", 1.0, 0}, {"ft", 0.3048, 0}, {"cm", 0.01, 0}}};
constexpr std::array<UnitFactor, 6> kTemperatureUnits{{{"c", 1.0, 0},
                                                       {"degc", 1.0, 0},
                                                       {"°c", 1.0, 0},
                                                       {"k", 1.0, -273.15},
                                                       {"f", 5.0 / 9.0, -32.0 * 5.0 / 9.0},
                                                       {"degf", 5.0 / 9.0, -32.0 * 5.0 / 9.0}}};

constexpr std::array<Quantity, 7> kQuantities{{
    {Channel::time, {"time", "timestamp", "t"}, "s"},
    {Channel::accel, {"accelerometer", "accel", "acceleration", "acc"}, "m/s^2"},
    {Channel::gyro, {"gyroscope", "gyro", "angularrate", "angularvelocity"}, "rad/s"},
    {Channel::mag, {"magnetometer", "mag", "magneticfield"}, "uT"},
    {Channel::pressure, {"pressure", "barometer", "baro"}, "hPa"},
    {Channel::depth, {"depth"}, "m"},
    {Channel::temperature, {"temperature", "temp"}, "degC"},
}};

struct NativeName {
  std::string_view name;
  Channel channel;
  int axis;
};
// The native format's short names carry fixed units (docs/formats.md).
constexpr std::array<NativeName, 13> kNativeNames{{{"t", Channel::time, 0},
                                                   {"ax", Channel::accel, 0},
                                                   {"ay", Channel::accel, 1},
                                                   {"az", Channel::accel, 2},
                                                   {"gx", Channel::gyro, 0},
                                                   {"gy", Channel::gyro, 1},
                                                   {"gz", Channel::gyro, 2},
                                                   {"mx", Channel::mag, 0},
                                                   {"my", Channel::mag, 1},
                                                   {"mz", Channel::mag, 2},
                                                   {"p_hpa", Channel::pressure, 0},
                                                   {"depth_m", Channel::depth, 0},
                                                   {"temp_c", Channel::temperature, 0}}};

std::string squeeze_lower(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == ' ' || c == '_' || c == '\t') continue;
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

template <std::size_t N>
std::optional<UnitFactor> find_unit(const std::array<UnitFactor, N>& table, const std::string& unit) {
  for (const auto& entry : table) {
    if (entry.unit == unit) return entry;
  }
  return std::nullopt;
}

std::optional<UnitFactor> unit_factor(Channel channel, const std::string& unit) {
  switch (channel) {
    case Channel::time: return find_unit(kTimeUnits, unit);
    case Channel::accel: return find_unit(kAccelUnits, unit);
    case Channel::gyro: return find_unit(kGyroUnits, unit);
    case Channel::mag: return find_unit(kMagUnits, unit);
    case Channel::pressure: return find_unit(kPressureUnits, unit);
    case Channel::depth: return find_unit(kDepthUnits, unit);
    case Channel::temperature: return find_unit(kTemperatureUnits, unit);
  }
  return std::nullopt;
}

bool is_vector_channel(Channel channel) {
  return channel == Channel::accel || channel == Channel::gyro || channel == Channel::mag;
}

// Splits "Accelerometer X (g)" into quantity "accelerometerx" and unit "g".
void split_name_and_unit(std::string_view header, std::string& quantity, std::string& unit) {
  const std::size_t open = header.rfind('(');
  const std::size_t close = header.rfind(')');
  if (open != std::string_view::npos && close != std::string_view::npos && close > open) {
    quantity = squeeze_lower(header.substr(0, open));
    unit = squeeze_lower(header.substr(open + 1, close - open - 1));
  } else {
    quantity = squeeze_lower(header);
    unit.clear();
  }
}

}  // namespace

std::string channel_name(Channel channel) {
  switch (channel) {
    case Channel::time: return "time";
    case Channel::accel: return "accelerometer";
    case Channel::gyro: return "gyroscope";
    case Channel::mag: return "magnetometer";
    case Channel::pressure: return "pressure";
    case Channel::depth: return "depth";
    case Channel::temperature: return "temperature";
  }
  return "?";
}

std::optional<ColumnMeaning> interpret_column(std::string_view header_name) {
  for (const auto& native : kNativeNames) {
    if (native.name == header_name) return ColumnMeaning{native.channel, native.axis, 1.0, 0.0};
  }
  std::string quantity;
  std::string unit;
  split_name_and_unit(header_name, quantity, unit);
  for (const auto& known : kQuantities) {
    for (const auto name : known.names) {
      if (name.empty()) continue;
      int axis = 0;
      if (is_vector_channel(known.channel)) {
        if (quantity.size() != name.size() + 1 || quantity.compare(0, name.size(), name) != 0) {
          continue;
        }
        const char letter = quantity.back();
        if (letter < 'x' || letter > 'z') continue;
        axis = letter - 'x';
      } else if (quantity != name) {
        continue;
      }
      if (unit.empty()) {
        throw std::invalid_argument("column '" + std::string(header_name) + "' names " +
                                    channel_name(known.channel) + " but no unit; expected e.g. '" +
                                    std::string(header_name) + " (" +
                                    std::string(known.default_unit_hint) + ")'");
      }
      const auto factor = unit_factor(known.channel, unit);
      if (!factor) {
        throw std::invalid_argument("column '" + std::string(header_name) + "': unit '" + unit +
                                    "' is not a " + channel_name(known.channel) + " unit we know");
      }
      return ColumnMeaning{known.channel, axis, factor->scale, factor->offset};
    }
  }
  return std::nullopt;
}

}  // namespace divenav
