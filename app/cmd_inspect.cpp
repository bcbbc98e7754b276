// divenav inspect: what an input holds (format, dives, fixes in degrees, route, sensors and
// rates), as text or --json, without processing it.
#include <filesystem>
#include <iostream>

#include "command_registry.hpp"
#include "formats/dive_file_reader.hpp"
#include "formats/dive_inspection.hpp"

namespace divenav::cli {
namespace {

struct InspectOptions {
  std::filesystem::path file;
  bool json = false;
};

void declare(CLI::App& app, InspectOptions& o) {
  app.add_option("FILE", o.file,
                 "FIT, Suunto JSON, Subsurface XML/.ssrf, UDDF, Seacraft CSV, a Sensor Logger or "
                 "phyphox folder/zip, or a DiveNav/x-io CSV (found from the content)")
      ->required()
      ->type_name("FILE");
  app.add_flag("--json", o.json, "print the inspection as JSON");
  app.footer("Fixes are in degrees; times in seconds from each dive's start.");
}

int run_inspect(const InspectOptions& o) {
  const nlohmann::json inspection = inspect_dive_file(read_dive_file(o.file));
  std::cout << (o.json ? inspection.dump(2) + "\n" : format_inspection(inspection));
  return 0;
}

const CommandRegistration kRegistration{
    "inspect", make_command("list the dives, fixes, route and sensors of any input file", declare,
                            run_inspect)};

}  // namespace
}  // namespace divenav::cli
