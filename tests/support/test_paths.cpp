#include "support/test_paths.hpp"

#include <sys/wait.h>
#include <array>
#include <cstdio>

namespace divenav::test {

std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(DIVENAV_TEST_OUTPUT) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path shared_data(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(DIVENAV_SHARED_DATA) / relative;
  return std::filesystem::exists(path) ? path : std::filesystem::path();
}

int run_divenav(const std::string& arguments, std::string* output, const std::string& environment) {
  const std::string command = environment + " '" + DIVENAV_EXECUTABLE + "' " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buffer{};
  std::string text;
  while (const std::size_t got = fread(buffer.data(), 1, buffer.size(), pipe)) {
    text.append(buffer.data(), got);
  }
  const int status = pclose(pipe);
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace divenav::test
