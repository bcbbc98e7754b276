find_package(benchmark REQUIRED)
file(GLOB DIVENAV_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cpp)
foreach(source ${DIVENAV_BENCHMARK_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  # The program's allocator (large blocks on huge pages), so the figures are the program's.
  add_executable(${name} ${source} ${PROJECT_SOURCE_DIR}/app/huge_page_allocation.cpp)
  target_link_libraries(${name} PRIVATE divenav_core benchmark::benchmark benchmark::benchmark_main)
endforeach()
