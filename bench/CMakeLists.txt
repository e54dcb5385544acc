# Benchmarks (Google Benchmark, Debian libbenchmark-dev). Speed claims live here as ratios
# measured side by side in one run, never in timed tests.
find_package(benchmark REQUIRED)
find_package(rapidcheck REQUIRED)
add_executable(kernels_bench kernels_bench.cpp)
target_include_directories(kernels_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/property)
target_compile_features(kernels_bench PRIVATE cxx_std_17)
target_compile_options(kernels_bench PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(kernels_bench PRIVATE rtri::rtri benchmark::benchmark rapidcheck)

# A smoke run keeps the benchmark from rotting (every kernel, in every order); it asserts
# nothing about speed.
if(RTRI_BUILD_TESTS)
  add_test(NAME bench.smoke COMMAND kernels_bench --cases 64 --order all --benchmark_min_time=0.001
                                    --benchmark_filter=typical)
endif()

# The same kernels in a renderer's loop: the tests a BVH traversal of the example renderer's scene
# makes, in its order (examples/bvh.hpp, examples/meshes.hpp).
add_executable(scene_bench scene_bench.cpp)
target_include_directories(scene_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/property ${PROJECT_SOURCE_DIR}/examples)
target_compile_features(scene_bench PRIVATE cxx_std_17)
target_compile_options(scene_bench PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(scene_bench PRIVATE rtri::rtri benchmark::benchmark rapidcheck)
if(RTRI_BUILD_TESTS)
  add_test(NAME bench.scene_smoke COMMAND scene_bench --size 16 --benchmark_min_time=0.001)
endif()

# bench/instructions.sh runs this under callgrind: instructions per test, repeatable under load.
add_executable(instructions instructions.cpp)
target_include_directories(instructions PRIVATE ${PROJECT_SOURCE_DIR}/tests/property)
target_compile_features(instructions PRIVATE cxx_std_17)
target_compile_options(instructions PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(instructions PRIVATE rtri::rtri rapidcheck)
add_subdirectory(report)
