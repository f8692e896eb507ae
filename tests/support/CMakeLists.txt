# Test helpers: image comparison with diff PNGs, golden files, and an OSMesa (Mesa software GL)
# context for reference renderings.
add_library(gazelight_test_support STATIC image_compare.cpp)
target_include_directories(gazelight_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelight_test_support PUBLIC gazelight::raster gazelight::platform)
target_compile_definitions(gazelight_test_support PUBLIC
  GAZELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GAZELIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")
gazelight_configure_target(gazelight_test_support)

if(GAZELIGHT_WITH_OSMESA)
  add_library(gazelight_mesa_reference STATIC mesa_context.cpp)
  target_include_directories(gazelight_mesa_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(gazelight_mesa_reference PUBLIC PkgConfig::OSMESA gazelight::core)
  gazelight_configure_target(gazelight_mesa_reference)
endif()

# The CLI tests' runner: a command line through the shell, its exit code, stdout and stderr.
add_library(gazelight_test_cli STATIC cli_run.cpp)
target_include_directories(gazelight_test_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelight_test_cli PUBLIC GTest::gtest)
target_compile_definitions(gazelight_test_cli PRIVATE GAZELIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")
gazelight_configure_target(gazelight_test_cli)

# Bit-exactness helpers: random triangles, a test texture, frame hash and first differing pixel.
add_library(gazelight_test_frames STATIC frame_compare.cpp)
target_include_directories(gazelight_test_frames PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelight_test_frames PUBLIC gazelight::raster GTest::gtest)
gazelight_configure_target(gazelight_test_frames)
