# Bit-exactness of every fill path against the scalar reference.
gazelight_add_test(fill_path_equivalence_test SOURCES fill_path_equivalence_test.cpp
                   LIBS gazelight::raster gazelight::scene gazelight_test_frames LABELS raster equivalence)
