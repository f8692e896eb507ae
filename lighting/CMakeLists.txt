# Per-vertex GL 1.x lighting: float (reference) and fixed-point (integer-only) paths.
gazelight_add_module(lighting
  SOURCES src/validation.cpp src/transform.cpp src/prepare.cpp src/batch.cpp src/float_kernel.cpp
          src/float_lanes_kernel.cpp src/fixed_kernel.cpp src/fixed_tables.cpp
          src/view_dependent.cpp  # the view-dependent controllers (lead; docs/view-dependent-lighting.md)
  PUBLIC_DEPS glm::glm gazelight::core)

# The fixed kernel must not need an FPU: where the compiler can forbid FPU/SIMD registers, it does.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mgeneral-regs-only GAZELIGHT_HAS_GENERAL_REGS_ONLY)
# 32-bit ARM's hard-float ABI rejects every float parameter under the flag, even in the standard
# headers: there the integer-only guarantee rests on the x86-64 and aarch64 builds. Clang (the fuzz
# build) rejects libstdc++'s long double declarations under the flag, so only GCC gets it.
if(GAZELIGHT_HAS_GENERAL_REGS_ONLY AND NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^arm"
   AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/fixed_kernel.cpp PROPERTIES COMPILE_OPTIONS -mgeneral-regs-only)
endif()

add_subdirectory(gl)
