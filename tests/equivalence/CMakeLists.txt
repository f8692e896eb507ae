# Bit-exactness of every fill path against the scalar reference.
gazelight_add_test(fill_path_equivalence_test SOURCES fill_path_equivalence_test.cpp
                   LIBS gazelight::raster gazelight::scene gazelight_test_frames LABELS raster equivalence)
# Bit-exactness of the float lighting kernel in lanes against its scalar reference.
gazelight_add_test(lighting_lanes_equivalence_test SOURCES lighting_lanes_equivalence_test.cpp
                   LIBS gazelight::lighting LABELS lighting equivalence)
