# Lighting: unit tests (hand-computed values, validation), the Mesa conformance test, the float
# kernel's lanes against its scalar reference (label equivalence) and the view-dependent light
# controllers (label vdl, docs/view-dependent-lighting.md). The JSON form of the lighting types is
# scene code (tests/scene/lighting_json_test.cpp), the light-eval and vdl-eval commands are tested
# with the CLI (tests/apps).
gazelight_add_test(lighting_unit_test
  SOURCES lighting_unit_test.cpp
  LIBS gazelight::lighting
  LABELS lighting)

if(GAZELIGHT_WITH_OSMESA)
  gazelight_add_test(lighting_mesa_test
    SOURCES lighting_mesa_test.cpp
    LIBS gazelight::lighting gazelight_lighting_gl gazelight_mesa_reference
    LABELS lighting mesa)
endif()

# Bit-exactness of the float lighting kernel in lanes against its scalar reference.
gazelight_add_test(lighting_lanes_equivalence_test SOURCES lighting_lanes_equivalence_test.cpp
                   LIBS gazelight::lighting LABELS lighting equivalence)

gazelight_add_test(view_dependent_test SOURCES view_dependent_test.cpp LIBS gazelight::lighting LABELS lighting vdl)
gazelight_add_test(view_dependent_vector_test SOURCES view_dependent_vector_test.cpp LIBS gazelight::lighting
                   LABELS lighting vdl)
