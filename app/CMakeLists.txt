# The one executable: headless sub-commands (no display needed) and, without one, the window.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# `divenav --version`: project(VERSION) and the git commit, refreshed at every build.
set(DIVENAV_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/version_info.hpp)
add_custom_target(divenav_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${DIVENAV_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${DIVENAV_VERSION_HEADER}
  COMMENT "Recording the git commit for divenav --version" VERBATIM)

file(GLOB DIVENAV_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(divenav ${DIVENAV_APP_SOURCES})
add_dependencies(divenav divenav_version_info)
target_include_directories(divenav PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(divenav PRIVATE divenav_core CLI11::CLI11 fmt::fmt)
if(DIVENAV_BUILD_UI)
  target_link_libraries(divenav PRIVATE divenav_ui)
  target_compile_definitions(divenav PRIVATE DIVENAV_HAS_UI=1)
endif()
install(TARGETS divenav RUNTIME DESTINATION bin)
