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
            src/vertex_pipeline.cpp)  # transform, lighting, rasterization of a draw
add_library(gazelight::gles1 ALIAS gazelight_gles1)
set_target_properties(gazelight_gles1 PROPERTIES OUTPUT_NAME GLESv1_CM SOVERSION 1 VERSION 1.1.0)
target_include_directories(gazelight_gles1 PUBLIC ${GAZELIGHT_GLES_INCLUDE_DIR} ${GAZELIGHT_EGL_INCLUDE_DIR})
target_link_libraries(gazelight_gles1 PRIVATE gazelight::raster gazelight::lighting glm::glm)
gazelight_configure_target(gazelight_gles1)

add_library(gazelight_egl SHARED src/egl.cpp)
add_library(gazelight::egl ALIAS gazelight_egl)
set_target_properties(gazelight_egl PROPERTIES OUTPUT_NAME EGL SOVERSION 1 VERSION 1.4.0)
target_include_directories(gazelight_egl PUBLIC ${GAZELIGHT_EGL_INCLUDE_DIR})
# The contexts and surfaces live in libGLESv1_CM (its thread's current context is GL's); EGL only
# names and binds them.
target_link_libraries(gazelight_egl PUBLIC gazelight_gles1 PRIVATE gazelight::raster gazelight::lighting glm::glm)
gazelight_configure_target(gazelight_egl)
install(TARGETS gazelight_gles1 gazelight_egl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gazelight)
