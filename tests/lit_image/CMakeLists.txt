# A lit scene rendered by gazelight and by Mesa's fixed-function GL, compared as images.
if(GAZELIGHT_WITH_OSMESA)
  gazelight_add_test(lit_scene_mesa_test SOURCES lit_scene_mesa_test.cpp
                     LIBS gazelight::scene gazelight_lighting_gl gazelight_test_support gazelight_mesa_reference LABELS lighting mesa)
endif()
