# placeholder until the scene module lands
gazelight_add_module(scene SOURCES src/placeholder.cpp PUBLIC_DEPS gazelight::raster gazelight::lighting gazelight::hmd gazelight::platform)
