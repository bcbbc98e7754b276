// Writes the FIT seeds of tests/fuzz/corpus/fit/ with the tests' own FIT writer
// (tests/support/fit_writer: the dive the FIT tests decode, with the session in either byte
// order). Built in the fuzz build; run once:
//   build-fuzz/tests/fuzz/fuzz_fit_seed tests/fuzz/corpus/fit
#include <filesystem>
#include <fstream>
#include <iostream>

#include "support/fit_writer.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_fit_seed FOLDER\n";
    return 2;
  }
  const std::filesystem::path folder = argv[1];
  std::ofstream(folder / "dive_little_endian.fit", std::ios::binary)
      << divenav::test::crafted_dive(false);
  std::ofstream(folder / "dive_big_endian_session.fit", std::ios::binary)
      << divenav::test::crafted_dive(true);
  return 0;
}
