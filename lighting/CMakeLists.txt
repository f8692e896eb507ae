# placeholder until the lighting module lands
gazelight_add_module(lighting SOURCES src/placeholder.cpp PUBLIC_DEPS glm::glm gazelight::core)
