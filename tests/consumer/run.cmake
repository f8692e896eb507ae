# Installs the build tree into a scratch prefix, then configures, builds and runs tests/consumer
# against it. Invoked by ctest with -DBUILD_DIR, -DSOURCE_DIR, -DWORK_DIR; a cross build also passes
# -DTOOLCHAIN_FILE (the consumer is cross-compiled too) and -DRUNNER (runs it under the emulator).
file(REMOVE_RECURSE ${WORK_DIR})
set(toolchain_arg "")
if(TOOLCHAIN_FILE)
  set(toolchain_arg -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN_FILE})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE result OUTPUT_QUIET)
if(result)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build -G Ninja
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release ${toolchain_arg}
                RESULT_VARIABLE result)
if(result)
  message(FATAL_ERROR "configuring the consumer project failed: ${result}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE result)
if(result)
  message(FATAL_ERROR "building the consumer project failed: ${result}")
endif()
execute_process(COMMAND ${RUNNER} ${WORK_DIR}/build/consumer RESULT_VARIABLE result)
if(result)
  message(FATAL_ERROR "the consumer program failed: ${result}")
endif()
