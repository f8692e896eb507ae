# The Flock of Birds emulator (a test tool): a library for the tracking tests and a small executable
# for trying `gazelight track` without a bird. Not installed.
add_library(gazelight_bird_emulator STATIC bird_emulator.cpp)
target_include_directories(gazelight_bird_emulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelight_bird_emulator PUBLIC glm::glm Threads::Threads)
target_compile_features(gazelight_bird_emulator PUBLIC cxx_std_20)
gazelight_configure_target(gazelight_bird_emulator)

add_executable(bird-emulator main.cpp)
target_link_libraries(bird-emulator PRIVATE gazelight_bird_emulator)
gazelight_configure_target(bird-emulator)
