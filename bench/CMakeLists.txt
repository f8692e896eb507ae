# Google Benchmark micro-benchmarks. Run pinned to one CPU: taskset -c 1 build/release/bench/<name>
function(gazelight_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  gazelight_configure_target(${name})
endfunction()

gazelight_add_bench(raster_bench SOURCES raster_bench.cpp LIBS gazelight::raster)
gazelight_add_bench(lighting_bench SOURCES lighting_bench.cpp LIBS gazelight::lighting)
gazelight_add_bench(vdl_bench SOURCES vdl_bench.cpp LIBS gazelight::lighting gazelight::scene)

add_library(gazelight_bench_scene STATIC reference_scene.cpp)
target_include_directories(gazelight_bench_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelight_bench_scene PUBLIC glm::glm)
gazelight_configure_target(gazelight_bench_scene)
if(GAZELIGHT_WITH_OSMESA)
  pkg_check_modules(OSMESA_BENCH REQUIRED IMPORTED_TARGET osmesa)
  gazelight_add_bench(raster_mesa_bench SOURCES raster_mesa_bench.cpp
                      LIBS gazelight::raster gazelight_bench_scene PkgConfig::OSMESA_BENCH)
  # Instruction counts under callgrind (see the file's header); a plain program, not a benchmark.
  add_executable(raster_frames raster_frames.cpp)
  target_link_libraries(raster_frames PRIVATE gazelight::raster gazelight_bench_scene PkgConfig::OSMESA_BENCH)
  gazelight_configure_target(raster_frames)
endif()
gazelight_add_bench(frame_bench SOURCES frame_bench.cpp LIBS gazelight::engine)
target_compile_definitions(frame_bench PRIVATE GAZELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gazelight_add_bench(video_bench SOURCES video_bench.cpp LIBS gazelight::platform gazelight::engine ${GAZELIGHT_STB})
gazelight_add_bench(lod_selection_bench SOURCES lod_selection_bench.cpp LIBS gazelight::engine)
target_compile_definitions(lod_selection_bench PRIVATE GAZELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gazelight_add_bench(gles1_bench SOURCES gles1_bench.cpp
                    LIBS gazelight::egl gazelight::gles1 gazelight::gles1_stereo gazelight::lighting gazelight::raster)
target_include_directories(gles1_bench PRIVATE ${PROJECT_SOURCE_DIR}/apps/gles1_gears)
