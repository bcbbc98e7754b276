// divenav inspect: what an input holds (format, dives, fixes in degrees, route, sensors and
// rates), as text or --json, without processing it.
#include <iostream>

#include "arguments.hpp"
#include "command_registry.hpp"
#include "formats/dive_file_reader.hpp"
#include "formats/dive_inspection.hpp"

namespace divenav::cli {
namespace {

int run_inspect(const std::vector<std::string>& words) {
  const Arguments args(words, {}, {"json"});
  if (args.positional().size() != 1) throw std::invalid_argument("give exactly one FILE");
  const nlohmann::json inspection = inspect_dive_file(read_dive_file(args.positional()[0]));
  if (args.flag("json")) {
    std::cout << inspection.dump(2) << "\n";
  } else {
    std::cout << format_inspection(inspection);
  }
  return 0;
}

const CommandRegistration kRegistration{
    "inspect",
    {"list the dives, fixes, route and sensors of any input file",
     "divenav inspect FILE [--json]\n"
     "  FILE: FIT, Suunto JSON, Subsurface XML/.ssrf, UDDF, Seacraft CSV, a Sensor Logger or "
     "phyphox "
     "folder/zip, or a DiveNav/x-io CSV (found from the content). Fixes are in degrees; times in s "
     "from each dive's start.",
     run_inspect}};

}  // namespace
}  // namespace divenav::cli
