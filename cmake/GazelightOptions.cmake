# Compiler options shared by every gazelight target, applied through gazelight_configure_target().

# The rasterizer's float attribute interpolation is part of its specification: the same operations
# in the same order give the same bits on every path and every CPU. Fused multiply-add would change
# rounding, so contraction is off everywhere.
add_compile_options(-ffp-contract=off)
# No code reads errno after a maths call; without errno, lrint() and sqrt() compile to single
# instructions instead of library calls.
add_compile_options(-fno-math-errno)

if(GAZELIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(gazelight_configure_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion $<$<CONFIG:Debug>:-O0 -g>)
endfunction()

# Declares a module library gazelight_<name> with alias gazelight::<name>, public headers in
# <module>/include, exported for find_package(gazelight).
function(gazelight_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(gazelight_${name} ${ARG_SOURCES})
  add_library(gazelight::${name} ALIAS gazelight_${name})
  set_target_properties(gazelight_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME gazelight_${name})
  target_include_directories(gazelight_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(gazelight_${name} PUBLIC cxx_std_20)
  target_link_libraries(gazelight_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  gazelight_configure_target(gazelight_${name})
  install(TARGETS gazelight_${name} EXPORT gazelightTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
