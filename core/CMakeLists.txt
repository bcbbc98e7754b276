# The navigation library. Qt-free by design: Eigen, OpenCV, GeographicLib, zlib, nlohmann-json,
# pugixml and libzip only.
file(GLOB_RECURSE DIVENAV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(divenav_core STATIC ${DIVENAV_CORE_SOURCES})
target_include_directories(divenav_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(divenav_core SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(divenav_core PUBLIC Eigen3::Eigen ${GeographicLib_LIBRARIES} ${OpenCV_LIBS}
                                          nlohmann_json::nlohmann_json ZLIB::ZLIB
                                          pugixml::pugixml PkgConfig::LIBZIP)
