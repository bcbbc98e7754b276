#include "io/sensor_range.hpp"

#include <cstdio>

namespace divenav {

SensorRange physical_range(Channel channel) {
  switch (channel) {
    case Channel::accel:  // high-g MEMS parts (e.g. ±400 g) are the widest made
      return {-4000.0, 4000.0, "m/s²", "about ±400 g, the widest accelerometer range made"};
    case Channel::gyro:  // ±4000 °/s parts are the widest MEMS gyroscopes
      return {-80.0, 80.0, "rad/s", "about ±4600 °/s, beyond the widest gyroscope range made"};
    case Channel::mag:  // phone magnetometers saturate near ±4900 µT; the Earth's field is < 70 µT
      return {-5000.0, 5000.0, "µT", "phone magnetometers saturate near ±4900 µT"};
    case Channel::pressure:  // 2000 m of sea water is about 200000 hPa
      return {0.0, 200000.0, "hPa", "0 to 2000 m of water"};
    case Channel::depth:  // above the surface (negative) up to the deepest ocean trench
      return {-1000.0, 11000.0, "m", "the deepest ocean is 11 km"};
    case Channel::temperature:
      return {-80.0, 150.0, "°C", "beyond what a logger survives"};
    case Channel::time:
      break;
  }
  return {1.0, 0.0, "", ""};
}

std::string out_of_range_reason(Channel channel, double value) {
  const SensorRange range = physical_range(channel);
  if (range.min > range.max || (value >= range.min && value <= range.max)) return "";
  char text[300];
  std::snprintf(text, sizeof text,
                "%.6g %s is outside what the %s can read (%g to %g %s: %s); a corrupt row or a "
                "wrong unit?",
                value, range.unit, channel_name(channel).c_str(), range.min, range.max, range.unit,
                range.reason);
  return text;
}

}  // namespace divenav
