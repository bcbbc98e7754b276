# libFuzzer targets (clang only): `./run.sh fuzz [SECONDS]` configures build-fuzz/ with
# DIVENAV_BUILD_FUZZERS=ON and runs each fuzz_NAME for SECONDS on its corpus in
# tests/fuzz/corpus/NAME. The readers need only part of core (the formats, io, plan and what they
# call): the targets compile just that, so a fuzz build does not wait for the whole navigation
# library (and its sanitized Eigen code).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DIVENAV_BUILD_FUZZERS needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()
set(_core ${PROJECT_SOURCE_DIR}/core)
file(GLOB DIVENAV_READER_SOURCES CONFIGURE_DEPENDS
     ${_core}/io/*.cpp ${_core}/formats/*.cpp ${_core}/plan/*.cpp)
list(APPEND DIVENAV_READER_SOURCES ${_core}/geo/georeference.cpp
     ${_core}/pipeline/depth_from_pressure.cpp ${_core}/track/track.cpp
     ${_core}/position/route_drift.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/reader_input.cpp)
add_library(divenav_readers_fuzz STATIC ${DIVENAV_READER_SOURCES})
target_include_directories(divenav_readers_fuzz PUBLIC ${_core})
target_include_directories(divenav_readers_fuzz SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS}
                                                              ${OpenCV_INCLUDE_DIRS})
target_link_libraries(divenav_readers_fuzz PUBLIC Eigen3::Eigen ${GeographicLib_LIBRARIES}
                      ${OpenCV_LIBS} nlohmann_json::nlohmann_json ZLIB::ZLIB pugixml::pugixml
                      PkgConfig::LIBZIP)
foreach(target native_log xio_log suunto_json fit subsurface_xml uddf seacraft_csv
               sensor_logger_zip sensor_logger_csv phyphox_csv plan_file)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE divenav_readers_fuzz)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The window's session text: Qt-free (ui/models/session_text), with the track and summary readers
# and writers it embeds.
add_executable(fuzz_session_text ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_session_text.cpp
                                 ${PROJECT_SOURCE_DIR}/ui/models/session_text.cpp
                                 ${_core}/track/track_io.cpp
                                 ${_core}/pipeline/summary_reader.cpp
                                 ${_core}/pipeline/dive_summary.cpp
                                 ${_core}/modes/motion_mode.cpp ${_core}/math/rotation.cpp)
target_include_directories(fuzz_session_text PRIVATE ${PROJECT_SOURCE_DIR}/ui)
target_link_libraries(fuzz_session_text PRIVATE divenav_readers_fuzz)
target_link_options(fuzz_session_text PRIVATE -fsanitize=fuzzer)
# The FIT seed, written by the tests' own FIT writer (fit_seed.cpp says how).
add_executable(fuzz_fit_seed ${CMAKE_CURRENT_SOURCE_DIR}/fit_seed.cpp
                             ${PROJECT_SOURCE_DIR}/tests/support/fit_writer.cpp)
target_include_directories(fuzz_fit_seed PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fuzz_fit_seed PRIVATE divenav_readers_fuzz)
