# The stereo frame loop of `gazelight run`, a library so that tests drive it in-process.
add_library(gazelight_run_loop STATIC run_loop.cpp run_pose_source.cpp run_tracker_source.cpp run_latency_chart.cpp)
target_include_directories(gazelight_run_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelight_run_loop PUBLIC gazelight::engine gazelight::hmd gazelight::platform)
# Live V4L2 video textures of `gazelight run --video`.
target_sources(gazelight_run_loop PRIVATE run_video_source.cpp)
gazelight_configure_target(gazelight_run_loop)
# Scene names and files: the resolver of every subcommand's scene argument (scene_lookup.hpp), a
# library so that tests check its rules in-process.
add_library(gazelight_scene_lookup STATIC scene_lookup.cpp)
target_include_directories(gazelight_scene_lookup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelight_scene_lookup PUBLIC gazelight::core)
gazelight_configure_target(gazelight_scene_lookup)
# Where the installed scenes are relative to the installed binary (../share/gazelight/scenes): a
# relative path, so an installed tree finds its scenes wherever its prefix is.
file(RELATIVE_PATH installed_scenes_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/gazelight/scenes)
target_compile_definitions(gazelight_scene_lookup
                           PRIVATE GAZELIGHT_INSTALLED_SCENES_FROM_BINDIR="${installed_scenes_from_bindir}")
# cli_app.cpp is the only TU that includes CLI11 (its headers are costly to compile, in every TU that
# includes them): the cmd_*.cpp subcommands take the plain option structs of their cmd_*.hpp.
add_executable(gazelight main.cpp cli_app.cpp text_input.cpp cmd_vdl_eval.cpp cmd_render.cpp cmd_light_eval.cpp cmd_track.cpp cmd_hmd.cpp cmd_run.cpp cmd_figure.cpp figure_lod.cpp cmd_video.cpp)
target_link_libraries(gazelight PRIVATE gazelight_run_loop gazelight_display_window gazelight::engine gazelight::scene gazelight::lighting gazelight::raster
                                        gazelight::platform gazelight::hmd CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
gazelight_configure_target(gazelight)
# `gazelight bench`: the frame-latency harness. Its Mesa rows run gazelight-bench-mesa (below), a
# program next to it; allocations are counted by the replacement operator new of
# core/allocation_counter (compiled out in sanitizer builds).
target_sources(gazelight PRIVATE cmd_bench.cpp bench_frames.cpp bench_report.cpp bench_mesa_process.cpp)
# --soak S: the frame loop for a long time, with the process's memory, files and threads sampled.
target_sources(gazelight PRIVATE bench_soak.cpp)
# --latency measures a Flock of Birds on a pty too: the project's bird emulator runs in-process.
target_sources(gazelight PRIVATE bench_latency.cpp)
# --video DEVICE: the live video texture section, through gazelight_run_loop's RunVideoSources.
target_sources(gazelight PRIVATE bench_video.cpp)
# --foveation: the foveated eyes against full-resolution renders of the same frames.
target_sources(gazelight PRIVATE bench_foveation.cpp)
# One view, foveated or display-in-display per eye, from the HMD profile (run and bench).
target_sources(gazelight PRIVATE eye_rendering.cpp)
target_link_libraries(gazelight PRIVATE gazelight_bird_emulator)
target_link_libraries(gazelight PRIVATE gazelight_allocation_counter)
target_link_libraries(gazelight PRIVATE gazelight_scene_lookup)
# Run from the build tree, the CLI finds the shipped scenes by name through a link next to it,
# <binary dir>/scenes -> the source tree's scenes/ (scene_lookup.hpp): no path is compiled in.
add_custom_command(TARGET gazelight POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E create_symlink ${PROJECT_SOURCE_DIR}/scenes
                           $<TARGET_FILE_DIR:gazelight>/scenes
                   VERBATIM)
if(GAZELIGHT_WITH_OSMESA)
  pkg_check_modules(OSMESA_BENCH_APP QUIET IMPORTED_TARGET osmesa)
endif()
# The Mesa rows of `gazelight bench`: gazelight-bench-mesa, the only program that links OSMesa (and
# through it LLVM), next to gazelight in the build tree and in the installed bin folder, where the
# bench looks for it (bench_mesa_process.hpp). Built with the CLI. Without OSMesa the rows say so.
if(GAZELIGHT_WITH_OSMESA AND OSMESA_BENCH_APP_FOUND)
  add_executable(gazelight-bench-mesa bench_mesa_main.cpp bench_mesa.cpp bench_frames.cpp)
  target_link_libraries(gazelight-bench-mesa PRIVATE gazelight::engine gazelight::scene gazelight::hmd
                                                     gazelight::platform gazelight_lighting_gl
                                                     PkgConfig::OSMESA_BENCH_APP CLI11::CLI11)
  gazelight_configure_target(gazelight-bench-mesa)
  add_dependencies(gazelight gazelight-bench-mesa)
  install(TARGETS gazelight-bench-mesa RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT bench)
  set_source_files_properties(bench_mesa_process.cpp PROPERTIES COMPILE_DEFINITIONS GAZELIGHT_HAS_OSMESA=1)
else()
  message(STATUS "gazelight bench: OSMesa not found, no Mesa rows (tools/install-deps.sh installs libosmesa6-dev)")
  set_source_files_properties(bench_mesa_process.cpp PROPERTIES COMPILE_DEFINITIONS GAZELIGHT_HAS_OSMESA=0)
endif()
# The preview window (`--display window`) is a module loaded at run time (platform/CMakeLists.txt),
# built with the CLI and put next to it, where a build tree's CLI finds it.
if(TARGET gazelight_display_sdl)
  set_target_properties(gazelight_display_sdl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(gazelight gazelight_display_sdl)
endif()
install(TARGETS gazelight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# The shipped scenes with their meshes, textures and head paths, where the installed CLI looks up
# scene names: <prefix>/share/gazelight/scenes (the Python generator scripts stay in the source tree).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gazelight/scenes
        COMPONENT runtime PATTERN "*.py" EXCLUDE PATTERN "__pycache__" EXCLUDE)

# A GL ES 1.1 demo program on the gles1 libraries (apps/gles1_gears).
add_subdirectory(gles1_gears)
