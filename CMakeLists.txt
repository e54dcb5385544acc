cmake_minimum_required(VERSION 3.25)
project(rtri VERSION 0.1.0 DESCRIPTION "Robust ray/triangle intersection, single header" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- The library: one header, an INTERFACE target -------------------------------------------
add_library(rtri INTERFACE)
add_library(rtri::rtri ALIAS rtri)
target_include_directories(rtri INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rtri INTERFACE cxx_std_17)

option(RTRI_BUILD_TESTS    "Build rtri's tests"            ${PROJECT_IS_TOP_LEVEL})
option(RTRI_BUILD_FUZZ     "Build rtri's fuzz targets (clang)" OFF)
option(RTRI_BUILD_BENCH    "Build rtri's benchmarks"       OFF)
option(RTRI_BUILD_EXAMPLES "Build rtri's examples"         ${PROJECT_IS_TOP_LEVEL})
option(RTRI_BUILD_TOOLS    "With the tests: the measurement tools (failure_examples, accuracy_report) and their smoke runs" ON)
option(RTRI_TEST_PROOFS     "With the tests: the Gappa proofs and the header's constants (proofs/check.sh)" ON)
option(RTRI_INSTALL        "Generate rtri's install rules" ${PROJECT_IS_TOP_LEVEL})

# ---- Install rules and package config: find_package(rtri CONFIG) ----------------------------
if(RTRI_INSTALL)
  install(TARGETS rtri EXPORT rtriTargets)
  install(FILES src/rtri.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT rtriTargets NAMESPACE rtri:: DESTINATION ${CMAKE_INSTALL_DATADIR}/rtri/cmake)
  configure_package_config_file(cmake/rtriConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/rtriConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/rtri/cmake)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rtriConfigVersion.cmake
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rtriConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/rtriConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/rtri/cmake)
endif()

if(RTRI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RTRI_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(RTRI_BUILD_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(RTRI_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
