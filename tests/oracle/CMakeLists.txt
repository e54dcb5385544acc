# The exact rational oracle (header-only, Boost.Multiprecision) and its own tests.
find_package(Boost REQUIRED)  # headers only: Boost.Multiprecision needs no compiled library
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(rtri_oracle INTERFACE)
target_include_directories(rtri_oracle INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtri_oracle INTERFACE rtri::rtri Boost::headers)
target_compile_features(rtri_oracle INTERFACE cxx_std_17)

add_executable(oracle_test oracle_test.cpp)
target_link_libraries(oracle_test PRIVATE rtri_oracle GTest::gtest_main rtri_warnings)
gtest_discover_tests(oracle_test TEST_PREFIX "oracle." DISCOVERY_TIMEOUT 60)

# Throughput of the oracle (calls/s); not a test, not built by default:
#   cmake --build <dir> --target oracle_bench && <dir>/tests/oracle/oracle_bench [seconds]
add_executable(oracle_bench EXCLUDE_FROM_ALL oracle_bench.cpp)
target_link_libraries(oracle_bench PRIVATE rtri_oracle rtri_warnings)
