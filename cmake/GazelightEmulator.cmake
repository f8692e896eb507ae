# Programs that a test starts by path (through the shell, execute_process) rather than through ctest.
# In a cross build (cmake/toolchains/) ctest runs test binaries under CMAKE_CROSSCOMPILING_EMULATOR,
# but a target binary started from inside a test would fail with "Exec format error": without
# binfmt_misc the kernel cannot run it. gazelight_runnable_path() gives such tests a path the build
# machine can execute: the target's own file natively, a small shell script that execs it under the
# emulator when cross-compiling.

# Runs any target program under the emulator: `${GAZELIGHT_EMULATOR_SCRIPT} program args...`; empty
# in a native build (so `${GAZELIGHT_EMULATOR_SCRIPT} program` just runs the program).
set(GAZELIGHT_EMULATOR_SCRIPT "")
if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "' '" gazelight_emulator_words)
  set(GAZELIGHT_EMULATOR_SCRIPT ${PROJECT_BINARY_DIR}/emulated/run)
  file(GENERATE OUTPUT ${GAZELIGHT_EMULATOR_SCRIPT}
       CONTENT "#!/bin/sh\nexec '${gazelight_emulator_words}' \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endif()

# gazelight_runnable_path(OUT_VAR TARGET): OUT_VAR = a path that runs TARGET on the build machine.
function(gazelight_runnable_path out_var target)
  if(NOT GAZELIGHT_EMULATOR_SCRIPT)
    set(${out_var} $<TARGET_FILE:${target}> PARENT_SCOPE)
    return()
  endif()
  set(script ${PROJECT_BINARY_DIR}/emulated/${target})
  file(GENERATE OUTPUT ${script}
       CONTENT "#!/bin/sh\nexec '${GAZELIGHT_EMULATOR_SCRIPT}' '$<TARGET_FILE:${target}>' \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(${out_var} ${script} PARENT_SCOPE)
endfunction()
