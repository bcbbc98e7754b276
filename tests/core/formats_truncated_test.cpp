// Truncated and corrupted variants of every real shared file: a cut file must give one
// InputError naming the file (and a position), a corrupted one an InputError or a clean read —
// never a crash or another exception.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "formats/dive_file_reader.hpp"
#include "io/input_error.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

const char* const kRealFiles[] = {
    "formats/subsurface/suunto_nautic_sidemount.json",
    "formats/subsurface/suunto_eon_core_nitrox.json",
    "formats/subsurface/garmin_2023-08-17-08-51-59.fit",
    "formats/subsurface/suunto_nautic_sidemount.xml",
    "formats/subsurface/test34.xml",
    "formats/subsurface/test30.xml",
    "formats/subsurface/test-apd-inspiration.uddf",
    "formats/seacraft/seacraft_enc3_bench.csv",
};

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(FormatsTruncated, EveryRealFileCutShortIsAnInputErrorWithPosition) {
  DIVENAV_REQUIRE_SHARED(root, "formats");
  const auto dir = test::scratch_dir("formats_truncated");
  for (const char* relative : kRealFiles) {
    const std::string bytes = bytes_of(test::shared_data(relative));
    for (const double fraction : {0.25, 0.5, 0.9}) {
      std::size_t cut = static_cast<std::size_t>(fraction * static_cast<double>(bytes.size()));
      // For the CSV, before a comma of the line, so the last row visibly lacks fields.
      const bool csv = std::filesystem::path(relative).extension() == ".csv";
      const auto rest_has_comma = [&](std::size_t at) {
        const std::size_t comma = bytes.find(',', at);
        return comma != std::string::npos && comma < bytes.find('\n', at);
      };
      while (csv && cut > 1 && (bytes[cut - 1] == '\n' || !rest_has_comma(cut))) --cut;
      const auto path = dir / (std::filesystem::path(relative).filename().string() + ".cut" +
                               std::to_string(static_cast<int>(fraction * 100)) +
                               std::filesystem::path(relative).extension().string());
      std::ofstream(path, std::ios::binary) << bytes.substr(0, cut);
      try {
        (void)read_dive_file(path);
        ADD_FAILURE() << path << " was read although cut at " << cut << " of " << bytes.size()
                      << " bytes";
      } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_EQ(message.rfind(path.string() + ":", 0), 0u) << message;
        EXPECT_TRUE(error.line() > 0 || message.find("byte offset") != std::string::npos)
            << message;
      }
    }
  }
}

TEST(FormatsTruncated, CorruptedBytesNeverCrash) {
  DIVENAV_REQUIRE_SHARED(root, "formats");
  const auto dir = test::scratch_dir("formats_corrupted");
  std::size_t errors = 0;
  std::size_t reads = 0;
  for (const char* relative : kRealFiles) {
    const std::string bytes = bytes_of(test::shared_data(relative));
    for (int k = 1; k <= 6; ++k) {
      std::string bad = bytes;
      const std::size_t at = bytes.size() * static_cast<std::size_t>(k) / 7;
      for (std::size_t i = at; i < at + 8 && i < bad.size(); ++i) bad[i] = "\x00<\"}9,\xff"[i % 7];
      const auto path =
          dir / (std::filesystem::path(relative).stem().string() + "_bad" + std::to_string(k));
      std::ofstream(path, std::ios::binary) << bad;
      try {
        (void)read_dive_file(path);
        ++reads;
      } catch (const InputError&) {
        ++errors;
      }
    }
  }
  EXPECT_GT(errors, 0u);
  EXPECT_EQ(errors + reads, 6u * std::size(kRealFiles));
}

}  // namespace
}  // namespace divenav
