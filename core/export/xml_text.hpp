#pragma once
// Escaping for the XML exports (GPX, KML, Subsurface, UDDF).
#include <string>

namespace divenav {

// &, <, >, " and ' as entities; control characters other than tab/newline dropped (not XML 1.0).
[[nodiscard]] std::string xml_escape(const std::string& text);

}  // namespace divenav
