# Google Benchmark micro-benchmarks. Run pinned to one CPU: taskset -c 1 build/release/bench/<name>
function(gazelight_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  gazelight_configure_target(${name})
endfunction()

gazelight_add_bench(raster_bench SOURCES raster_bench.cpp LIBS gazelight::raster)
gazelight_add_bench(lighting_bench SOURCES lighting_bench.cpp LIBS gazelight::lighting)
