# A user's own application that finds an installed gazelight with find_package (CI builds it against
# a fresh `cmake --install` of the project; see tests/CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)
project(gazelight_consumer LANGUAGES CXX)
find_package(gazelight 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gazelight::raster gazelight::platform)
