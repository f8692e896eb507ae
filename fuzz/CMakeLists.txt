# libFuzzer targets, one per parser (docs/reliability.md), built by the fuzz preset (GAZELIGHT_FUZZ,
# clang): `tools/fuzz.sh TARGET SECONDS`. Each target is fuzz/<name>_fuzz.cpp; its seed corpus is
# fuzz/corpus/<name>/, its dictionary fuzz/dict/<name>.dict (when there is one) and the inputs that
# once failed are fuzz/regressions/<name>/. tests/fuzz replays the corpora and regressions through the
# same sources in the ordinary builds; here ctest replays them through the fuzz binaries (fuzz.<name>).
#
# These sources are outside tools/lint.sh's clang-tidy scope (it lints the modules and apps/); they
# are clang-formatted like every C++ file.

# gazelight_fuzz_sources(): name → sources and libraries, shared with tests/fuzz/CMakeLists.txt.
include(${CMAKE_CURRENT_LIST_DIR}/targets.cmake)

add_custom_target(gazelight_fuzzers)
foreach(name IN LISTS GAZELIGHT_FUZZ_TARGETS)
  add_executable(fuzz_${name} ${GAZELIGHT_FUZZ_${name}_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${GAZELIGHT_FUZZ_${name}_LIBS})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/apps)
  target_compile_definitions(fuzz_${name} PRIVATE GAZELIGHT_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  gazelight_configure_target(fuzz_${name})
  add_dependencies(gazelight_fuzzers fuzz_${name})
  # Every seed and regression input once (-runs=0 runs the given folders' files, no fuzzing).
  set(inputs)
  foreach(folder corpus regressions)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/${name})
    endif()
  endforeach()
  if(inputs)
    add_test(NAME fuzz.${name} COMMAND fuzz_${name} -runs=0 -timeout=10 -rss_limit_mb=2048 ${inputs})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
