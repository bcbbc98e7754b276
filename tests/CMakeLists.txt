find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of core/ and end-to-end tests of the CLI, one executable so the link happens once.
file(GLOB_RECURSE DIVENAV_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(divenav_tests ${DIVENAV_TEST_SOURCES})
target_include_directories(divenav_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(divenav_tests PRIVATE divenav_core GTest::gtest GTest::gtest_main)
add_dependencies(divenav_tests divenav)
# Real recordings live beside the repository in ../shared/data; tests skip when it is absent.
get_filename_component(DIVENAV_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
target_compile_definitions(divenav_tests PRIVATE
  DIVENAV_EXECUTABLE="$<TARGET_FILE:divenav>"
  DIVENAV_PROJECT_VERSION="${PROJECT_VERSION}"
  DIVENAV_SHARED_DATA="${DIVENAV_SHARED_DATA}"
  DIVENAV_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
  DIVENAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DIVENAV_HAS_WINDOW=$<BOOL:${DIVENAV_BUILD_UI}>)
gtest_discover_tests(divenav_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The window's widget and rendering tests, only when the window is built.
if(DIVENAV_BUILD_UI)
  add_subdirectory(ui)
endif()
