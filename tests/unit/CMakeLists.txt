add_executable(fast_mode_test fast_mode_test.cpp)
target_include_directories(fast_mode_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(fast_mode_test PRIVATE rtri::rtri rtri_warnings GTest::gtest_main)
gtest_discover_tests(fast_mode_test TEST_PREFIX unit.)

add_executable(exact_mode_test exact_mode_test.cpp)
target_include_directories(exact_mode_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(exact_mode_test PRIVATE rtri::rtri rtri_warnings GTest::gtest_main)
gtest_discover_tests(exact_mode_test TEST_PREFIX unit.)

# Subnormal operands in the hot path (MXCSR flags): a speed hazard caught without a clock. The
# flags are x86's, so the test exists on x86 only (elsewhere there is nothing it could read).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
  add_executable(subnormal_hazard_test subnormal_hazard_test.cpp)
  target_include_directories(subnormal_hazard_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
  target_link_libraries(subnormal_hazard_test PRIVATE rtri::rtri rtri_warnings GTest::gtest_main)
  gtest_discover_tests(subnormal_hazard_test TEST_PREFIX unit.)
endif()

# mode::watertight: Boost.Multiprecision (headers only) is the exact-sign reference of two tests.
find_package(Boost REQUIRED)
add_executable(watertight_test watertight_test.cpp)
target_include_directories(watertight_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(watertight_test PRIVATE rtri::rtri rtri_warnings GTest::gtest_main Boost::headers)
gtest_discover_tests(watertight_test TEST_PREFIX unit. DISCOVERY_TIMEOUT 60)

# Compile-time contracts: each of these translation units must be refused by the compiler with
# the header's own message (a refusal for any other reason does not match the expression).
set(_rtri_cc ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/src)
add_test(NAME compile.fast_math_is_refused
  COMMAND ${_rtri_cc} -ffast-math ${CMAKE_CURRENT_SOURCE_DIR}/compile/include_only.cpp)
set_tests_properties(compile.fast_math_is_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "rtri: -ffast-math/-ffinite-math-only lets the compiler remove")
add_test(NAME compile.finite_math_only_is_refused
  COMMAND ${_rtri_cc} -ffinite-math-only ${CMAKE_CURRENT_SOURCE_DIR}/compile/include_only.cpp)
set_tests_properties(compile.finite_math_only_is_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "rtri: -ffast-math/-ffinite-math-only lets the compiler remove")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # Clang does not define these two macros
  add_test(NAME compile.associative_math_is_refused
    COMMAND ${_rtri_cc} -fassociative-math -fno-signed-zeros -fno-trapping-math
            ${CMAKE_CURRENT_SOURCE_DIR}/compile/include_only.cpp)
  add_test(NAME compile.reciprocal_math_is_refused
    COMMAND ${_rtri_cc} -freciprocal-math ${CMAKE_CURRENT_SOURCE_DIR}/compile/include_only.cpp)
  set_tests_properties(compile.associative_math_is_refused compile.reciprocal_math_is_refused
    PROPERTIES PASS_REGULAR_EXPRESSION "rtri: -ffast-math/-ffinite-math-only lets the compiler remove")
endif()
add_test(NAME compile.fast_math_opt_in_compiles
  COMMAND ${_rtri_cc} -ffast-math -DRTRI_ALLOW_FAST_MATH -Wall -Wextra -Wpedantic -Werror
          ${CMAKE_CURRENT_SOURCE_DIR}/compile/include_only.cpp)
add_test(NAME compile.plain_build_compiles
  COMMAND ${_rtri_cc} -Wall -Wextra -Wpedantic -Werror ${CMAKE_CURRENT_SOURCE_DIR}/compile/include_only.cpp)
add_test(NAME compile.options_must_derive_from_defaults
  COMMAND ${_rtri_cc} ${CMAKE_CURRENT_SOURCE_DIR}/compile/not_derived.cpp)
set_tests_properties(compile.options_must_derive_from_defaults PROPERTIES
  PASS_REGULAR_EXPRESSION "an Options type derives from rtri::defaults")
add_test(NAME compile.watertight_precomputed_is_refused
  COMMAND ${_rtri_cc} ${CMAKE_CURRENT_SOURCE_DIR}/compile/watertight_precomputed.cpp)
set_tests_properties(compile.watertight_precomputed_is_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "the precomputed triangle form is for mode::fast")
