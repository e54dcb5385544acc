# The property suite (RapidCheck + GoogleTest, against the exact oracle) and the accuracy report.
# Needs the targets rtri_oracle (tests/oracle) and rtri_warnings (tests/CMakeLists.txt).
find_package(rapidcheck CONFIG REQUIRED)
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(fast_mode_properties fast_mode_properties.cpp)
target_link_libraries(fast_mode_properties PRIVATE rtri_oracle rtri_warnings rapidcheck GTest::gtest)
# One ctest test per (mode, claim, precision, family). RTRI_PROPERTY_SCALE (environment) multiplies
# every property's case count; see fast_mode_properties.cpp.
gtest_discover_tests(fast_mode_properties TEST_PREFIX "property." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)

if(RTRI_BUILD_TOOLS)
  # accuracy_report [--cases N] [--seed S] [--out FILE]: writes the Markdown table of docs/accuracy.md.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _rtri_bt)
  set(_rtri_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_rtri_bt}}")
  string(STRIP "${_rtri_flags}" _rtri_flags)
  add_executable(accuracy_report accuracy_report.cpp)
  target_link_libraries(accuracy_report PRIVATE rtri_oracle rtri_warnings rapidcheck)
  target_compile_definitions(accuracy_report PRIVATE
    RTRI_BUILD_TYPE="${CMAKE_BUILD_TYPE}" RTRI_CXX_FLAGS="${_rtri_flags}")
  # The report program itself must keep working: a small run in every ctest that builds it.
  add_test(NAME property.accuracy_report_runs
           COMMAND accuracy_report --cases 20 --out ${CMAKE_CURRENT_BINARY_DIR}/accuracy_smoke.md)
endif()
