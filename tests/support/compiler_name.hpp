// The compiler's name and version, for the headers of generated reports (docs/report.md,
// docs/accuracy.md, docs/robustness.md § 3).
#pragma once

#include <string>

namespace rtri_test {

inline std::string compiler_name() {
#if defined(__clang__)
  return std::string("Clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("GCC ") + __VERSION__;
#else
  return "unknown compiler";
#endif
}

}  // namespace rtri_test
