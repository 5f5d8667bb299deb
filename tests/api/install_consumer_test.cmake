# Installs the build tree to a fresh prefix, configures and builds the consumer
# project against it with find_package(Skyglass), and runs it on a glTF file.
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DSCENE=... -P install_consumer_test.cmake
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
foreach(f include/skyglass/engine.hpp lib/cmake/Skyglass/SkyglassConfig.cmake)
  if(NOT EXISTS ${WORK_DIR}/prefix/${f})
    message(FATAL_ERROR "install is missing ${f}")
  endif()
endforeach()
# Skyglass's warning flags (and -Werror with SKYGLASS_WERROR=ON) are PRIVATE:
# the exported target must not pass them on to the consumer's own code.
file(GLOB exports ${WORK_DIR}/prefix/lib/cmake/Skyglass/SkyglassTargets*.cmake)
if(NOT exports)
  message(FATAL_ERROR "install is missing lib/cmake/Skyglass/SkyglassTargets*.cmake")
endif()
foreach(f ${exports})
  file(STRINGS ${f} flags REGEX "INTERFACE_COMPILE_OPTIONS|-Werror")
  if(flags)
    message(FATAL_ERROR "${f} passes compile options to consumers: ${flags}")
  endif()
endforeach()
# The consumer sees only the prefix: no source tree, no build tree.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/api/consumer -B ${WORK_DIR}/build -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${SCENE})
file(REMOVE_RECURSE ${WORK_DIR})
