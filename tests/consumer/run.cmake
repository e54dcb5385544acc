# cmake -DMODE=find_package|subdirectory -DSRC=<rtri source> -DWORK=<scratch dir> -P run.cmake
# find_package: configure rtri alone, install it into WORK/prefix, build the consumer against it.
# subdirectory: build the consumer with add_subdirectory(SRC).
file(REMOVE_RECURSE ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
endfunction()
set(consumer ${SRC}/tests/consumer)
if(MODE STREQUAL "find_package")
  run(${CMAKE_COMMAND} -S ${SRC} -B ${WORK}/rtri -G Ninja -DRTRI_BUILD_TESTS=OFF -DRTRI_BUILD_EXAMPLES=OFF)
  run(${CMAKE_COMMAND} --install ${WORK}/rtri --prefix ${WORK}/prefix)
  if(NOT EXISTS ${WORK}/prefix/include/rtri.hpp)
    message(FATAL_ERROR "the header was not installed")
  endif()
  run(${CMAKE_COMMAND} -S ${consumer} -B ${WORK}/consumer -G Ninja -DRTRI_CONSUME=find_package
      -DCMAKE_PREFIX_PATH=${WORK}/prefix)
elseif(MODE STREQUAL "subdirectory")
  run(${CMAKE_COMMAND} -S ${consumer} -B ${WORK}/consumer -G Ninja -DRTRI_CONSUME=subdirectory
      -DRTRI_SOURCE_DIR=${SRC})
else()
  message(FATAL_ERROR "MODE must be find_package or subdirectory")
endif()
run(${CMAKE_COMMAND} --build ${WORK}/consumer)
run(${WORK}/consumer/consumer)
message(STATUS "consumer via ${MODE}: ok")
