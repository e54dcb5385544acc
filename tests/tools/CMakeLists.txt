# Measurement tools (not tests). Needs the targets rtri::rtri, rtri_warnings (tests/CMakeLists.txt)
# and rtri_oracle (tests/oracle), and the generators of tests/property.
#
# failure_examples [--cases N] [--search M] [--seed S] [--out FILE]: how plain Möller–Trumbore
# fails, per failure class, against the exact oracle (the measurements of docs/robustness.md).
find_package(rapidcheck CONFIG REQUIRED)

string(TOUPPER "${CMAKE_BUILD_TYPE}" _rtri_tools_bt)
set(_rtri_tools_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_rtri_tools_bt}}")
string(STRIP "${_rtri_tools_flags}" _rtri_tools_flags)

# The same kernels under other floating-point flags, one translation unit each. The options are
# appended after CMAKE_CXX_FLAGS, so they override a preset's -ffp-contract.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
  set(_rtri_contract_on -ffp-contract=fast -mfma)
else()
  set(_rtri_contract_on -ffp-contract=fast)  # AArch64 and others: FMA is in the base ISA
endif()
set(_rtri_contract_off -ffp-contract=off)
# The -ffast-math unit shows on purpose what the compiler does once NaN "cannot" happen: with the
# NaN tests folded away it divides by a zero det, which the sanitize preset would report; that
# division is the demonstrated failure, so this one unit is built without that check.
set(_rtri_fast_math -ffast-math -DRTRI_ALLOW_FAST_MATH -fno-sanitize=float-divide-by-zero)
set_source_files_properties(mt_contract_on.cpp PROPERTIES COMPILE_OPTIONS "${_rtri_contract_on}")
set_source_files_properties(mt_contract_off.cpp PROPERTIES COMPILE_OPTIONS "${_rtri_contract_off}")
set_source_files_properties(fast_math_tu.cpp PROPERTIES COMPILE_OPTIONS "${_rtri_fast_math}")
# Each unit reports its own flags in the output.
foreach(_unit contract_on contract_off fast_math)
  list(JOIN _rtri_${_unit} " " _joined)
  set(_rtri_${_unit}_text "${_rtri_tools_flags} ${_joined}")
  string(STRIP "${_rtri_${_unit}_text}" _rtri_${_unit}_text)
endforeach()
set_property(SOURCE mt_contract_on.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             RTRI_TOOLS_FLAGS="${_rtri_contract_on_text}")
set_property(SOURCE mt_contract_off.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             RTRI_TOOLS_FLAGS="${_rtri_contract_off_text}")
set_property(SOURCE fast_math_tu.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             RTRI_TOOLS_FLAGS="${_rtri_fast_math_text}")

add_executable(failure_examples failure_examples.cpp mt_contract_on.cpp mt_contract_off.cpp fast_math_tu.cpp)
target_include_directories(failure_examples PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/../property)
target_link_libraries(failure_examples PRIVATE rtri::rtri rtri_oracle rtri_warnings rapidcheck)
target_compile_definitions(failure_examples PRIVATE
  RTRI_BUILD_TYPE="${CMAKE_BUILD_TYPE}" RTRI_CXX_FLAGS="${_rtri_tools_flags}")

# The program must keep working, and finds no unexplained disagreement (exit status 3 otherwise):
# a small run in every ctest that builds the tools (a few seconds; RTRI_BUILD_TOOLS).
add_test(NAME tools.failure_examples_runs
         COMMAND failure_examples --cases 300 --search 300 --out ${CMAKE_CURRENT_BINARY_DIR}/failure_examples_smoke.md)
