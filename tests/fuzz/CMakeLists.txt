# The fuzz targets' seed corpora and regression inputs (fuzz/corpus, fuzz/regressions), replayed in
# every build through the targets' own sources (GAZELIGHT_FUZZ_REPLAY: no libFuzzer), one test per
# target. The fuzz build itself replays them through the libFuzzer binaries (fuzz/CMakeLists.txt).
include(${PROJECT_SOURCE_DIR}/fuzz/targets.cmake)
set(replay_sources)
set(replay_libs)
foreach(name IN LISTS GAZELIGHT_FUZZ_TARGETS)
  list(APPEND replay_sources ${GAZELIGHT_FUZZ_${name}_SOURCES})
  list(APPEND replay_libs ${GAZELIGHT_FUZZ_${name}_LIBS})
endforeach()
list(REMOVE_DUPLICATES replay_libs)
gazelight_add_test(fuzz_regression_test SOURCES fuzz_regression_test.cpp ${replay_sources} LIBS ${replay_libs}
                   LABELS fuzz)
target_include_directories(fuzz_regression_test PRIVATE ${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_SOURCE_DIR}/apps)
target_compile_definitions(fuzz_regression_test PRIVATE GAZELIGHT_FUZZ_REPLAY=1
                           GAZELIGHT_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
