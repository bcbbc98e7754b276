cmake_minimum_required(VERSION 3.25)
# C is enabled before VTK is looked for: Debian's VTK config needs MPI::MPI_C (see docs/architecture.md).
project(DiveNav VERSION 0.1.0 DESCRIPTION "Dive track reconstruction from inertial logs" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(DIVENAV_BUILD_UI "Build the Qt6 + VTK desktop window" ON)
option(DIVENAV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DIVENAV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DIVENAV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (./run.sh sanitize)" OFF)
option(DIVENAV_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; ./run.sh fuzz)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core video ml)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
# Dive-log readers (core/formats): XML (Subsurface, UDDF) and zipped phone recordings.
find_package(pugixml REQUIRED)
# libzip through pkg-config: Debian's libzip CMake config also demands the zipcmp/zipmerge tools.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

add_compile_options(-Wall -Wextra -Wpedantic)
if(DIVENAV_SANITIZE OR DIVENAV_BUILD_FUZZERS)
  # Every object, so a bad access in core/ is caught wherever it is called from; UB aborts.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DIVENAV_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(core)
if(DIVENAV_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(DIVENAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DIVENAV_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(DIVENAV_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Install rules, the manual page and the package's tests; then the Debian package:
# `cpack -G DEB` in the build directory (packaging/README.md).
add_subdirectory(packaging)
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "divenav")
set(CPACK_PACKAGE_CONTACT "DiveNav engineers <divenav@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Reconstruct a SCUBA diver's 3-D track from an inertial log")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The long description; CPack puts the summary above it and indents every line.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "DiveNav turns the log of a small inertial device (accelerometer, gyroscope,
magnetometer, pressure sensor) into a 3-D track with error ellipses, and simulates dives with
ground truth. It has a Qt window with a 3-D view and headless commands for scripts.")
set(CPACK_STRIP_FILES ON)
include(CPack)
