# The installed CLI finds scenes by name: installs the build tree into a scratch prefix (outside the
# build tree), then runs <prefix>/bin/gazelight from a fresh, unrelated folder. Invoked by ctest with
# -DBUILD_DIR, -DBIN_DIR, -DDATA_DIR and -DLIB_DIR (the install's folders, relative to the prefix),
# -DHAS_MESA_PROGRAM and -DHAS_WINDOW_MODULE (1 when the build has gazelight-bench-mesa and
# gazelight-display-sdl.so); a cross build also passes -DRUNNER (runs the target binary under the
# emulator).
execute_process(COMMAND mktemp -d -t gazelight-install-cli.XXXXXX OUTPUT_VARIABLE root
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE result)
if(result)
  message(FATAL_ERROR "mktemp -d failed: ${result}")
endif()
file(REAL_PATH ${root} root)
set(prefix ${root}/prefix)
set(installed_scenes ${prefix}/${DATA_DIR}/gazelight/scenes)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                RESULT_VARIABLE result OUTPUT_QUIET)
if(result)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif()

# The shipped scenes with their meshes, textures and head paths; not the generator scripts.
foreach(file helicopter.json tv-room.json demo.json lit-demo.json models/gem.obj textures/checker.png
             head-paths/office_lookaround.csv)
  if(NOT EXISTS ${installed_scenes}/${file})
    message(FATAL_ERROR "cmake --install did not install ${installed_scenes}/${file}")
  endif()
endforeach()
file(GLOB_RECURSE scripts ${installed_scenes}/*.py)
if(scripts)
  message(FATAL_ERROR "cmake --install installed the scene generator scripts: ${scripts}")
endif()

# gazelight(EXPECT_CODE ENV_ARG ARGS...): runs the installed CLI in ${root}/elsewhere with
# GAZELIGHT_SCENE_PATH set to ENV_ARG (unset when it is "-"), fails unless it exits with EXPECT_CODE;
# leaves its stderr in gazelight_err.
set(elsewhere ${root}/elsewhere)
file(MAKE_DIRECTORY ${elsewhere})
function(gazelight expect_code scene_path)
  if(scene_path STREQUAL "-")
    set(env_arg --unset=GAZELIGHT_SCENE_PATH)
  else()
    set(env_arg GAZELIGHT_SCENE_PATH=${scene_path})
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${env_arg} ${RUNNER} ${prefix}/${BIN_DIR}/gazelight ${ARGN}
                  WORKING_DIRECTORY ${elsewhere} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code STREQUAL expect_code)
    string(JOIN " " command ${ARGN})
    message(FATAL_ERROR "gazelight ${command} (GAZELIGHT_SCENE_PATH ${scene_path}, in ${elsewhere}) exited "
                        "with ${code}, not ${expect_code}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(gazelight_err "${err}" PARENT_SCOPE)
endfunction()

function(expect_in text piece)
  string(FIND "${text}" "${piece}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected \"${piece}\" in:\n${text}")
  endif()
endfunction()

# A shipped scene by name, from the installed data folder: 5 PNG frames.
gazelight(0 - run helicopter --frames 5 --display png:${root}/frames)
file(GLOB frames ${root}/frames/frame-*.png)
list(LENGTH frames frame_count)
if(NOT frame_count EQUAL 5)
  message(FATAL_ERROR "gazelight run helicopter --frames 5 wrote ${frame_count} frames, not 5: ${frames}")
endif()
# figure finds its scenes the same way.
gazelight(0 - figure 5 --out ${root}/figures)
if(NOT EXISTS ${root}/figures/figure5.png)
  message(FATAL_ERROR "gazelight figure 5 wrote no ${root}/figures/figure5.png")
endif()

# GAZELIGHT_SCENE_PATH's folders come first, in order: "mine" holds a copy of the shipped scenes with
# helicopter.json as copter.json, "first" a broken helicopter.json that hides the installed one.
file(COPY ${installed_scenes}/ DESTINATION ${root}/mine)
file(RENAME ${root}/mine/helicopter.json ${root}/mine/copter.json)
file(MAKE_DIRECTORY ${root}/first)
file(WRITE ${root}/first/helicopter.json "{ not a scene")
set(scene_path "${root}/first:${root}/mine")
gazelight(0 ${scene_path} render copter --out ${root}/copter.png --width 64 --height 48)
if(NOT EXISTS ${root}/copter.png)
  message(FATAL_ERROR "gazelight render copter wrote no ${root}/copter.png")
endif()
file(WRITE ${root}/small-hmd.json
     [[{"name": "small", "eye_width": 64, "eye_height": 48, "fov_diagonal_deg": 40, "stereo": "side-by-side"}]])
gazelight(0 ${scene_path} bench --scene copter --hmd ${root}/small-hmd.json --no-mesa --frames 2 --warmup 0
          --rounds 1)
# The bench's Mesa rows run <prefix>/bin/gazelight-bench-mesa: measured, no row "not measured".
if(HAS_MESA_PROGRAM)
  if(NOT EXISTS ${prefix}/${BIN_DIR}/gazelight-bench-mesa)
    message(FATAL_ERROR "cmake --install did not install ${prefix}/${BIN_DIR}/gazelight-bench-mesa")
  endif()
  gazelight(0 ${scene_path} bench --scene copter --hmd ${root}/small-hmd.json --frames 1 --warmup 0
            --rounds 1 --json ${root}/bench.json)
  file(READ ${root}/bench.json bench_json)
  string(JSON renderer_count LENGTH "${bench_json}" renderers)
  if(NOT renderer_count EQUAL 4)
    message(FATAL_ERROR "the installed bench reported ${renderer_count} renderers, not 4:\n${bench_json}")
  endif()
  expect_in("${bench_json}" "Mesa softpipe")
  string(FIND "${bench_json}" "\"failure\"" failure_at)
  if(NOT failure_at EQUAL -1)
    message(FATAL_ERROR "the installed bench did not measure every Mesa row:\n${bench_json}")
  endif()
endif()
# `--display window` loads <prefix>/lib/gazelight/gazelight-display-sdl.so (SDL's dummy video driver
# needs no desktop).
if(HAS_WINDOW_MODULE)
  if(NOT EXISTS ${prefix}/${LIB_DIR}/gazelight/gazelight-display-sdl.so)
    message(FATAL_ERROR "cmake --install did not install ${prefix}/${LIB_DIR}/gazelight/gazelight-display-sdl.so")
  endif()
  set(ENV{SDL_VIDEODRIVER} dummy)
  gazelight(0 - run helicopter --frames 1 --display window --out ${root}/window-run)
  expect_in("${gazelight_err}" "SDL2 dummy window")
  unset(ENV{SDL_VIDEODRIVER})
endif()
gazelight(2 ${scene_path} run helicopter --frames 1 --display png:${root}/hidden)
expect_in("${gazelight_err}" "${root}/first/helicopter.json")

# An unknown name: bad input, naming the folders searched and the scenes they hold.
gazelight(2 ${root}/mine run no-such-scene --frames 1 --display png:${root}/unknown)
expect_in("${gazelight_err}" "no scene named \"no-such-scene\"")
expect_in("${gazelight_err}" "${root}/mine (GAZELIGHT_SCENE_PATH)")
expect_in("${gazelight_err}" "${installed_scenes} (installed)")
expect_in("${gazelight_err}" "copter, demo, helicopter, lit-demo, tv-room")

file(REMOVE_RECURSE ${root})
