// fast_math_tu.cpp — the kernels of failure_examples compiled with -ffast-math
// -DRTRI_ALLOW_FAST_MATH (CMakeLists.txt): what happens to NaN and Inf input when the compiler
// may assume there is none. Only this object is compiled so; the program is linked without
// -ffast-math, so no flush-to-zero start-up code (crtfastmath.o) is linked in. See variants.hpp.
#include "variant_prelude.hpp"

namespace rtri_tools_fast_math {
#include "rtri.hpp"
#include "mt1997.hpp"
#include "variant_body.hpp"
}  // namespace rtri_tools_fast_math

#ifndef RTRI_TOOLS_FLAGS
#define RTRI_TOOLS_FLAGS "unknown"
#endif

const rtri_tools::variant& rtri_tools::fast_math_variant() {
  static const variant v{&rtri_tools_fast_math::run_float, &rtri_tools_fast_math::run_double,
                         RTRI_TOOLS_FLAGS, RTRI_TOOLS_FMA_AVAILABLE, RTRI_TOOLS_FAST_MATH};
  return v;
}
