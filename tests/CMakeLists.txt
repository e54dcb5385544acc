# Everything here is built as ISO C++17 (no GNU extensions), warnings as errors.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Warnings are errors for everything the project builds itself (not for consumers of rtri).
add_library(rtri_warnings INTERFACE)
target_compile_options(rtri_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(unit)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/CMakeLists.txt)
  add_subdirectory(oracle)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/property/CMakeLists.txt)
  add_subdirectory(property)
endif()
# The measurement tools are not tests of the kernel; CI builds them (with their smoke runs) in the
# presets whose output the docs quote or that check them hardest: release, gcc-o2, clang, sanitize.
if(RTRI_BUILD_TOOLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_replay/CMakeLists.txt)
  add_subdirectory(fuzz_replay)
endif()

# The machine-checked error bounds: every Gappa script passes, and the header's constants are
# the proven ones (or weaker). Nothing in it depends on the compiler or its flags, so CI runs it
# in one preset (debug sets RTRI_TEST_PROOFS=ON over the presets' base, which sets it OFF).
if(RTRI_TEST_PROOFS AND EXISTS ${PROJECT_SOURCE_DIR}/proofs/check.sh)
  add_test(NAME proofs.gappa COMMAND bash ${PROJECT_SOURCE_DIR}/proofs/check.sh ${PROJECT_SOURCE_DIR})
endif()

# Packaging: find_package(rtri CONFIG) after cmake --install, and add_subdirectory, each used
# by a tiny consumer project that must build and run.
option(RTRI_TEST_PACKAGING "Test install + find_package and add_subdirectory" OFF)
if(RTRI_TEST_PACKAGING)
  foreach(mode find_package subdirectory)
    add_test(NAME package.${mode}
      COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSRC=${PROJECT_SOURCE_DIR}
              -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  endforeach()
endif()
