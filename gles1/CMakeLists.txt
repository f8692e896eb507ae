# OpenGL ES 1.1 (Common profile) and an EGL 1.4 subset over the rasterizer and the GL lighting, as
# the shared libraries GL ES programs link: libGLESv1_CM.so.1 and libEGL.so.1 (sonames as the
# Khronos ABI names them). The headers are Khronos' (Debian's libgles-dev and libegl-dev).
find_path(GAZELIGHT_GLES_INCLUDE_DIR GLES/gl.h)
find_path(GAZELIGHT_EGL_INCLUDE_DIR EGL/egl.h)
if(NOT GAZELIGHT_GLES_INCLUDE_DIR OR NOT GAZELIGHT_EGL_INCLUDE_DIR)
  message(FATAL_ERROR "gles1 needs the Khronos headers GLES/gl.h and EGL/egl.h: apt-get install libgles-dev libegl-dev (tools/install-deps.sh)")
endif()

add_library(gazelight_gles1 SHARED
            src/context.cpp
            src/gl_matrix.cpp  # matrix stacks
            src/gl_state.cpp  # capabilities, clear, viewport, depth, blend, read pixels
            src/gl_get.cpp  # state queries
            src/gl_lighting.cpp  # lights, materials, current attributes
            src/gl_texture.cpp  # texture objects and environment
            src/gl_arrays.cpp  # vertex arrays, buffer objects, draw calls
            src/gl_fixed.cpp  # the 16.16 fixed-point entry points
            src/vertex_pipeline.cpp  # transform, lighting, rasterization of a draw
            src/point_line_quads.cpp  # points and lines as triangles
            src/user_clip_planes.cpp)  # glClipPlane
add_library(gazelight::gles1 ALIAS gazelight_gles1)
set_target_properties(gazelight_gles1 PROPERTIES OUTPUT_NAME GLESv1_CM SOVERSION 1 VERSION 1.1.0)
target_include_directories(gazelight_gles1 PUBLIC ${GAZELIGHT_GLES_INCLUDE_DIR} ${GAZELIGHT_EGL_INCLUDE_DIR})
target_link_libraries(gazelight_gles1 PRIVATE gazelight::raster gazelight::lighting glm::glm)
gazelight_configure_target(gazelight_gles1)
# Each entry-point file brings GL's context functions into scope with the same using-declarations:
# compiled one by one, never in unity batches (where the presets that batch libraries would see them
# twice in one translation unit).
set_target_properties(gazelight_gles1 PROPERTIES UNITY_BUILD OFF)
# Only the GL ES API (and the hooks EGL uses) is exported: the static libraries inside stay local,
# so a program that links them too gets its own copy rather than two interposed ones.
target_link_options(gazelight_gles1 PRIVATE -Wl,--exclude-libs,ALL)

add_library(gazelight_egl SHARED src/egl.cpp)
add_library(gazelight::egl ALIAS gazelight_egl)
set_target_properties(gazelight_egl PROPERTIES OUTPUT_NAME EGL SOVERSION 1 VERSION 1.4.0)
target_include_directories(gazelight_egl PUBLIC ${GAZELIGHT_EGL_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The contexts and surfaces live in libGLESv1_CM (its thread's current context is GL's); EGL only
# names and binds them.
target_link_libraries(gazelight_egl PUBLIC gazelight_gles1 PRIVATE gazelight::platform gazelight::raster gazelight::lighting glm::glm)
gazelight_configure_target(gazelight_egl)
target_link_options(gazelight_egl PRIVATE -Wl,--exclude-libs,ALL)
install(TARGETS gazelight_gles1 gazelight_egl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gazelight)

# Both HMD eyes from one GL ES program (gazelight/gles1/stereo.h) and the view-dependent light
# controllers for its GL lights (view_dependent.h): a static library of its own, so
# that a program built against another GL ES (Mesa, for comparisons) can use it too.
add_library(gazelight_gles1_stereo STATIC src/stereo.cpp
            src/view_dependent_lights.cpp)  # the light controllers for GL lights (view_dependent.h)
add_library(gazelight::gles1_stereo ALIAS gazelight_gles1_stereo)
target_include_directories(gazelight_gles1_stereo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gazelight_gles1_stereo PRIVATE gazelight::hmd gazelight::lighting glm::glm)
gazelight_configure_target(gazelight_gles1_stereo)
install(FILES include/gazelight/gles1/egl_window.h include/gazelight/gles1/stereo.h
              include/gazelight/gles1/view_dependent.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gazelight/gles1)
