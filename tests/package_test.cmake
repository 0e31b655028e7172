# Installs quadsmc from the build tree into a scratch prefix and builds examples/consumer
# against it with find_package, then again with add_subdirectory; runs both.
# -DBUILD_DIR -DSOURCE_DIR -DWORK_DIR -DGENERATOR
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(file include/quadsmc/quadsmc.hpp include/quadsmc/c/quadsmc.h share/quadsmc/c_api/quadsmc_c.cpp share/cmake/quadsmc/quadsmcConfig.cmake
             share/cmake/quadsmc/quadsmcConfigVersion.cmake share/cmake/quadsmc/quadsmcTargets.cmake)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "install did not write ${file}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/installed -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/installed)
run(${WORK_DIR}/installed/hover_check)
run(${WORK_DIR}/installed/hover_c)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/subdir -G ${GENERATOR}
    -DQUADSMC_SOURCE_DIR=${SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/subdir)
run(${WORK_DIR}/subdir/hover_check)
run(${WORK_DIR}/subdir/hover_c)
# a subdirectory build must not have built quadsmc's tests or apps
if(EXISTS ${WORK_DIR}/subdir/quadsmc/tests OR EXISTS ${WORK_DIR}/subdir/quadsmc/apps)
  message(FATAL_ERROR "add_subdirectory(quadsmc) built its tests or apps")
endif()
