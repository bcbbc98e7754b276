# The navigation library. Qt-free by design: Eigen, OpenCV, GeographicLib, zlib, nlohmann-json,
# pugixml and libzip only.
file(GLOB_RECURSE DIVENAV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(divenav_core STATIC ${DIVENAV_CORE_SOURCES})
target_include_directories(divenav_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(divenav_core SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(divenav_core PUBLIC Eigen3::Eigen ${GeographicLib_LIBRARIES} ${OpenCV_LIBS}
                                          nlohmann_json::nlohmann_json ZLIB::ZLIB
                                          pugixml::pugixml PkgConfig::LIBZIP)
# The World Magnetic Model's coefficients in the source tree, found by the build tree's binaries
# (core/geo/geomagnetic_model); installed next to the executable's prefix.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/geo/geomagnetic_model.cpp PROPERTIES
  COMPILE_DEFINITIONS DIVENAV_SOURCE_MAGNETIC_DIR="${PROJECT_SOURCE_DIR}/resources/magnetic")
install(FILES ${PROJECT_SOURCE_DIR}/resources/magnetic/wmm2025.wmm
              ${PROJECT_SOURCE_DIR}/resources/magnetic/wmm2025.wmm.cof
        DESTINATION share/divenav/magnetic)
# The learned motion-mode classifier's forest (scripts/train_mode_forest.sh), found the same way
# (core/modes/learned_mode_classifier).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/modes/learned_mode_classifier.cpp PROPERTIES
  COMPILE_DEFINITIONS DIVENAV_SOURCE_MODES_DIR="${PROJECT_SOURCE_DIR}/resources/modes")
install(FILES ${PROJECT_SOURCE_DIR}/resources/modes/mode_forest.yml.gz DESTINATION share/divenav/modes)
