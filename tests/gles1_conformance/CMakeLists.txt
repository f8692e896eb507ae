# OpenGL ES 1.1 conformance (label gles1): small programs written against the plain EGL 1.4 and
# GLES 1.1 C API (conformance_program.hpp), each built twice: <name>_mesa against Mesa's system
# libraries, the reference, and <name>_gazelight against gazelight's own (the targets
# gazelight::gles1 and gazelight::egl, built before tests/). conformance_test runs both and compares
# their glGetError lines and images (where gazelight refuses a call by design, with the error it
# gives and with Mesa's image without that call); until the gazelight libraries exist it runs the
# Mesa build twice.
if(CMAKE_CROSSCOMPILING)
  message(STATUS "gazelight: GLES 1.1 conformance tests (label gles1) off in this cross build: Mesa's "
                 "llvmpipe under qemu-user is too slow; the x86 build runs them")
  return()
endif()

# Mesa's libraries by full path, looked up in the system library directories only (no CMake or
# environment search paths, no build tree), so that a library of the same name built here can never
# stand in for the reference. Debian's GLVND dispatch libraries (libGLESv1_CM, libEGL) hand the calls
# to Mesa's EGL vendor library, which renders with llvmpipe from libgl1-mesa-dri.
set(gles1_system_lib_dirs /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib /lib)
set(gles1_no_search_paths NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
find_library(GAZELIGHT_MESA_GLESV1_CM_LIBRARY NAMES GLESv1_CM PATHS ${gles1_system_lib_dirs} ${gles1_no_search_paths})
find_library(GAZELIGHT_MESA_EGL_LIBRARY NAMES EGL PATHS ${gles1_system_lib_dirs} ${gles1_no_search_paths})
# Run-time pieces, which nothing links: Mesa's EGL vendor library and llvmpipe (a DRI driver).
find_library(GAZELIGHT_MESA_EGL_VENDOR_LIBRARY NAMES libEGL_mesa.so.0 PATHS ${gles1_system_lib_dirs}
             ${gles1_no_search_paths})
find_file(GAZELIGHT_MESA_SWRAST_DRIVER swrast_dri.so PATHS ${gles1_system_lib_dirs} PATH_SUFFIXES dri
          ${gles1_no_search_paths})
find_path(GAZELIGHT_MESA_GLES_INCLUDE_DIR NAMES GLES/gl.h EGL/egl.h PATHS /usr/include ${gles1_no_search_paths})
set(gles1_missing "")
foreach(var GAZELIGHT_MESA_GLESV1_CM_LIBRARY GAZELIGHT_MESA_EGL_LIBRARY GAZELIGHT_MESA_EGL_VENDOR_LIBRARY
            GAZELIGHT_MESA_SWRAST_DRIVER GAZELIGHT_MESA_GLES_INCLUDE_DIR)
  if(NOT ${var} OR NOT EXISTS "${${var}}")  # also a cached path whose package was removed since
    list(APPEND gles1_missing ${var})
  endif()
endforeach()
if(gles1_missing)
  message(FATAL_ERROR "gazelight: the GLES 1.1 conformance tests need Mesa's OpenGL ES 1.1 and EGL as the "
                      "reference; not found: ${gles1_missing}. Install the Debian packages libgles-dev "
                      "libegl-dev libgles1 libegl-mesa0 libgl1-mesa-dri (tools/install-deps.sh)")
endif()
foreach(library ${GAZELIGHT_MESA_GLESV1_CM_LIBRARY} ${GAZELIGHT_MESA_EGL_LIBRARY})
  cmake_path(IS_PREFIX PROJECT_BINARY_DIR "${library}" NORMALIZE in_build_tree)
  cmake_path(IS_PREFIX PROJECT_SOURCE_DIR "${library}" NORMALIZE in_source_tree)
  if(in_build_tree OR in_source_tree)
    message(FATAL_ERROR "gazelight: the Mesa reference library ${library} is inside this project; "
                        "clear the cache variable so that the system's is found")
  endif()
endforeach()

set(gles1_programs lit_spheres color_material textured_quads blend_depth fixed_point errors fog_alpha_flat
                   multitexture_combine state_queries points_lines refused_features mipmaps)

if(TARGET gazelight::gles1)
  if(NOT TARGET gazelight::egl)
    message(FATAL_ERROR "gazelight: gazelight::gles1 exists but gazelight::egl does not; the GLES 1.1 "
                        "conformance programs need both")
  endif()
  set(gles1_have_gazelight 1)
else()
  set(gles1_have_gazelight 0)
  message(STATUS "gazelight: GLES 1.1 conformance tests compare Mesa with itself until the targets "
                 "gazelight::gles1 and gazelight::egl exist")
endif()

set(gles1_program_targets "")
foreach(program ${gles1_programs})
  add_executable(${program}_mesa ${program}.cpp)
  target_include_directories(${program}_mesa SYSTEM PRIVATE ${GAZELIGHT_MESA_GLES_INCLUDE_DIR})
  target_link_libraries(${program}_mesa PRIVATE ${GAZELIGHT_MESA_GLESV1_CM_LIBRARY} ${GAZELIGHT_MESA_EGL_LIBRARY})
  gazelight_configure_target(${program}_mesa)
  list(APPEND gles1_program_targets ${program}_mesa)
  if(gles1_have_gazelight)
    # The same source; the headers are gazelight::gles1's if it has its own, else the system's.
    add_executable(${program}_gazelight ${program}.cpp)
    target_link_libraries(${program}_gazelight PRIVATE gazelight::gles1 gazelight::egl)
    gazelight_configure_target(${program}_gazelight)
    list(APPEND gles1_program_targets ${program}_gazelight)
  endif()
endforeach()

gazelight_add_test(gles1_conformance_test SOURCES conformance_test.cpp
                   LIBS gazelight_test_cli gazelight::platform LABELS gles1 mesa)
target_compile_definitions(gles1_conformance_test PRIVATE
  GLES1_CONFORMANCE_BIN_DIR="$<TARGET_FILE_DIR:errors_mesa>"
  GLES1_CONFORMANCE_HAVE_GAZELIGHT=${gles1_have_gazelight})
add_dependencies(gles1_conformance_test ${gles1_program_targets})
