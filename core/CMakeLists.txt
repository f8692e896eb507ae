# Header-only vocabulary shared by every module (Result, Error) and the vector-lane layer of the
# rasterizer and lighting kernels (simd.hpp).
add_library(gazelight_core INTERFACE)
add_library(gazelight::core ALIAS gazelight_core)
set_target_properties(gazelight_core PROPERTIES EXPORT_NAME core)
target_include_directories(gazelight_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(gazelight_core INTERFACE cxx_std_20)
install(TARGETS gazelight_core EXPORT gazelightTargets COMPONENT dev)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)

add_subdirectory(allocation_counter)
