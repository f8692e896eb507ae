# Hardware-in-the-loop tests: Debian's kernel under qemu-system-x86_64 (TCG) with real drivers
# (bochs-drm, vfb; later vivid and the USB gadget stack). tests/hil/hil.py is the harness; see its
# docstring and docs/hmd-setup.md.
#
# A guest binary is a GoogleTest program that runs inside the VM:
#   gazelight_add_hil_guest(NAME SOURCES ... LIBS ... MODULES group... SUITES suite... [KERNEL_ARGS ...])
# MODULES are hil.py's module groups to load; SUITES become one ctest test each (hil.NAME.SUITE)
# that passes when that suite ran and passed in the guest. All guests share one boot (hil.boot).
#
# Sanitizer builds do not boot the VM: the guests would need the sanitizer runtime inside the
# initramfs and run several times slower under TCG. The release build runs them.
# Cross builds (cmake/toolchains/) do not either: the VM is an x86-64 guest.
if(GAZELIGHT_SANITIZE)
  return()
endif()
if(CMAKE_CROSSCOMPILING)
  message(STATUS "gazelight: HIL tests skipped in this ${CMAKE_SYSTEM_PROCESSOR} cross build (x86-64 guest VM only)")
  return()
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(GAZELIGHT_QEMU qemu-system-x86_64)
if(NOT GAZELIGHT_QEMU)
  message(FATAL_ERROR "qemu-system-x86_64 is needed for the HIL tests: run tools/install-deps.sh")
endif()

set(GAZELIGHT_HIL_CACHE "${PROJECT_BINARY_DIR}/hil-cache" CACHE PATH
    "Where the HIL harness keeps Debian's kernel package (fetched with apt-get download)")
set(HIL_OUT "${CMAKE_CURRENT_BINARY_DIR}/out")

add_library(gazelight_hil_common STATIC common/hil_patterns.cpp guest/hil_channel.cpp guest/guest_process.cpp)
target_include_directories(gazelight_hil_common PUBLIC common guest)
target_link_libraries(gazelight_hil_common PUBLIC gazelight::hmd gazelight::platform gazelight::raster)
gazelight_configure_target(gazelight_hil_common)

set(HIL_GUEST_ARGS "")
set(HIL_SUITE_TESTS "")
set(HIL_KERNEL_ARGS "")
set(HIL_MODULE_GROUPS "")

function(gazelight_add_hil_guest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;MODULES;SUITES;KERNEL_ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE gazelight_hil_common ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gazelight_configure_target(${name})
  set(HIL_GUEST_ARGS ${HIL_GUEST_ARGS} --guest ${name}=$<TARGET_FILE:${name}> PARENT_SCOPE)
  set(HIL_MODULE_GROUPS ${HIL_MODULE_GROUPS} ${ARG_MODULES} PARENT_SCOPE)
  set(HIL_KERNEL_ARGS ${HIL_KERNEL_ARGS} ${ARG_KERNEL_ARGS} PARENT_SCOPE)
  foreach(suite IN LISTS ARG_SUITES)
    add_test(NAME hil.${name}.${suite}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/hil.py check --log ${HIL_OUT}/console.log
                     --suite ${suite})
    set_tests_properties(hil.${name}.${suite} PROPERTIES LABELS hil FIXTURES_REQUIRED hil TIMEOUT 30)
  endforeach()
endfunction()

# --- guests ----------------------------------------------------------------------------------
pkg_check_modules(DRM REQUIRED IMPORTED_TARGET libdrm)
gazelight_add_hil_guest(hil_display_guest
  SOURCES guest/display_guest_test.cpp guest/run_guest_test.cpp guest/guest_display_state.cpp
          guest/gles1_guest_test.cpp
  LIBS PkgConfig::DRM
  MODULES bochs vfb
  SUITES FbdevBochs FbdevVfb KmsBochs PresentersKms KmsTwoHeads RunCliKms RunCliKmsSigterm RunCliFbdev GearsFbdev
  KERNEL_ARGS video=Virtual-1:1600x600)
# The display guest's run tests start the real CLI on its own scene: both go into the initramfs,
# the CLI with the few libraries it links (Mesa and SDL2 are only in the bench's Mesa program and
# the window module, which the guest does not use). A second bochs card (QEMU id eye2,
# /dev/dri/card1) is the other eye's output for the two-head tests.
# GearsFbdev runs the GL ES demo (with gazelight's libEGL and libGLESv1_CM, found through its
# RUNPATH like every build-tree library the harness copies).
add_dependencies(hil_display_guest gazelight gazelight-gears)
set(HIL_EXTRA_ARGS --file hil/bin/gazelight=$<TARGET_FILE:gazelight>
    --file hil/bin/gazelight-gears=$<TARGET_FILE:gazelight-gears>
    --file hil/scenes/run_guest_scene.json=${CMAKE_CURRENT_SOURCE_DIR}/guest/run_guest_scene.json
    --device bochs-display,id=eye2)
gazelight_add_hil_guest(hil_video_guest
  SOURCES guest/video_guest_test.cpp
  LIBS gazelight::engine nlohmann_json::nlohmann_json
  MODULES vivid
  SUITES VividCapture VividOutput VividLoopback VividFaults VividUnplug VividSceneTexture VividProbe VividBench)
# VividBench and VividProbe run the CLI's `gazelight bench --video` and `gazelight video probe` (the
# --file above puts it into the initramfs).
add_dependencies(hil_video_guest gazelight)
gazelight_add_hil_guest(hil_usb_guest
  SOURCES guest/usb_guest_test.cpp
  MODULES usb-gadget usb-hid-host
  SUITES UsbHidGadget)

# --- the boot ------------------------------------------------------------------------------
list(REMOVE_DUPLICATES HIL_MODULE_GROUPS)
set(HIL_MODULE_ARGS "")
foreach(group IN LISTS HIL_MODULE_GROUPS)
  list(APPEND HIL_MODULE_ARGS --modules ${group})
endforeach()
string(JOIN " " HIL_APPEND ${HIL_KERNEL_ARGS})
add_test(NAME hil.boot
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/hil.py boot --cache ${GAZELIGHT_HIL_CACHE}
                 --out ${HIL_OUT} ${HIL_GUEST_ARGS} ${HIL_MODULE_ARGS} ${HIL_EXTRA_ARGS} "--append=${HIL_APPEND}")
set_tests_properties(hil.boot PROPERTIES LABELS hil FIXTURES_SETUP hil TIMEOUT 600 COST 60)

# Host side: the screendumps the guests asked for must equal the frames they rendered.
add_executable(hil_screendump_check host/screendump_check_test.cpp)
target_link_libraries(hil_screendump_check PRIVATE gazelight_hil_common gazelight_test_support GTest::gtest
                                                   GTest::gtest_main)
target_compile_definitions(hil_screendump_check PRIVATE GAZELIGHT_HIL_OUT="${HIL_OUT}"
                           GAZELIGHT_CLI="$<TARGET_FILE:gazelight>"
                           GAZELIGHT_HIL_RUN_SCENE="${CMAKE_CURRENT_SOURCE_DIR}/guest/run_guest_scene.json")
add_dependencies(hil_screendump_check gazelight)
gazelight_configure_target(hil_screendump_check)
add_test(NAME hil.screendumps COMMAND hil_screendump_check)
# (It also runs gazelight on the host for the PNG frames the run dumps are compared with.)
set_tests_properties(hil.screendumps PROPERTIES LABELS hil FIXTURES_REQUIRED hil TIMEOUT 120)
