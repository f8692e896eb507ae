# gazelight-gears: a fixed-function GL ES 1.1 program on gazelight's libGLESv1_CM and libEGL.
add_executable(gazelight-gears gears.cpp)
target_compile_definitions(gazelight-gears PRIVATE GEARS_GAZELIGHT_WINDOW)
target_link_libraries(gazelight-gears PRIVATE gazelight::egl gazelight::gles1 gazelight::gles1_stereo)
gazelight_configure_target(gazelight-gears)
# Installed, it finds gazelight's libGLESv1_CM and libEGL in <prefix>/lib/gazelight, never Mesa's.
file(RELATIVE_PATH gears_gles_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/gazelight)
set_target_properties(gazelight-gears PROPERTIES INSTALL_RPATH "$ORIGIN/${gears_gles_from_bindir}")
install(TARGETS gazelight-gears RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gles)

# The same program on Mesa's GL ES 1.1 (pbuffer, EGL_PLATFORM=surfaceless), for the benchmark's
# comparison: Mesa's libraries by full path from the system's library directory, so that the build
# tree's libGLESv1_CM/libEGL can never be picked instead. Native builds only (Mesa is the host's).
if(NOT CMAKE_CROSSCOMPILING)
  find_library(GAZELIGHT_MESA_GLES1 NAMES libGLESv1_CM.so.1 GLESv1_CM
               PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
  find_library(GAZELIGHT_MESA_EGL NAMES libEGL.so.1 EGL
               PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
  if(NOT GAZELIGHT_MESA_GLES1 OR NOT GAZELIGHT_MESA_EGL)
    message(FATAL_ERROR "Mesa's GL ES 1.1 and EGL are missing: apt-get install libgles1 libegl1 libegl-mesa0 (tools/install-deps.sh)")
  endif()
  add_executable(gazelight-gears-mesa gears.cpp)
  target_link_libraries(gazelight-gears-mesa PRIVATE ${GAZELIGHT_MESA_EGL} ${GAZELIGHT_MESA_GLES1} gazelight::gles1_stereo)
  target_include_directories(gazelight-gears-mesa PRIVATE ${GAZELIGHT_GLES_INCLUDE_DIR} ${GAZELIGHT_EGL_INCLUDE_DIR})
  gazelight_configure_target(gazelight-gears-mesa)
endif()
