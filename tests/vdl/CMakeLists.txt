# The view-dependent light controllers (docs/view-dependent-lighting.md).
gazelight_add_test(view_dependent_test SOURCES view_dependent_test.cpp LIBS gazelight::lighting LABELS lighting vdl)
