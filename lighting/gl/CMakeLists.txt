# Lighting state loaded into Mesa's fixed-function GL (the reference in the Mesa tests and the
# `gazelight bench` Mesa rows). Only where OSMesa is found; a static library that is not installed.
if(GAZELIGHT_WITH_OSMESA)
  pkg_check_modules(OSMESA_GL_STATE QUIET IMPORTED_TARGET osmesa)
endif()
if(GAZELIGHT_WITH_OSMESA AND OSMESA_GL_STATE_FOUND)
  add_library(gazelight_lighting_gl STATIC gl_state.cpp)
  target_include_directories(gazelight_lighting_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gazelight_lighting_gl PUBLIC gazelight::lighting PkgConfig::OSMESA_GL_STATE)
  gazelight_configure_target(gazelight_lighting_gl)
endif()
