# Generator of the demo scenes' textures (scenes/textures/). tests/CMakeLists.txt checks that the
# committed files are what it makes.
add_executable(gazelight_make_textures make_textures.cpp)
target_link_libraries(gazelight_make_textures PRIVATE gazelight::platform glm::glm)
gazelight_configure_target(gazelight_make_textures)
