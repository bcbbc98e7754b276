# libFuzzer targets (clang only): `./run.sh fuzz [SECONDS]` configures build-fuzz/ with
# DIVENAV_BUILD_FUZZERS=ON and runs each for SECONDS on its corpus in tests/fuzz/corpus/NAME.
# The readers are all in core/io, which needs nothing else of core: the targets compile just it,
# so a fuzz build does not wait for the whole navigation library.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DIVENAV_BUILD_FUZZERS needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()
file(GLOB DIVENAV_IO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/io/*.cpp)
add_library(divenav_io_fuzz STATIC ${DIVENAV_IO_SOURCES})
target_include_directories(divenav_io_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(divenav_io_fuzz PUBLIC Eigen3::Eigen ZLIB::ZLIB)
foreach(target native_log xio_log)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE divenav_io_fuzz)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
