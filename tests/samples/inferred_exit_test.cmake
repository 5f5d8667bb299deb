# The inferred sample on a build that may or may not have the technique: it
# either renders (exit 0, a PNG) or stops before writing anything with the
# message that names the missing technique. Never a crash, never other errors.
# cmake -DSAMPLE=... -DWORK_DIR=... -P inferred_exit_test.cmake
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${SAMPLE} --frames 1 --width 64 --height 36 --atmosphere off --out ${WORK_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(rc EQUAL 0)
  if(NOT EXISTS ${WORK_DIR}/frame_0000.png)
    message(FATAL_ERROR "exit 0 but no frame_0000.png")
  endif()
elseif(rc EQUAL 1)
  if(NOT err MATCHES "technique 'inferred' is not available in this build")
    message(FATAL_ERROR "exit 1 without the missing-technique message")
  endif()
  if(EXISTS ${WORK_DIR})
    message(FATAL_ERROR "the sample wrote ${WORK_DIR} before finding the technique missing")
  endif()
else()
  message(FATAL_ERROR "the inferred sample exited with ${rc}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
