// mt_contract_off.cpp — the kernels of failure_examples compiled with
// FMA contraction forbidden: -ffp-contract=off (CMakeLists.txt).
// The same source as mt_contract_on.cpp; only the flags differ. See variants.hpp.
#include "variant_prelude.hpp"

namespace rtri_tools_contract_off {
#include "rtri.hpp"
#include "mt1997.hpp"
#include "variant_body.hpp"
}  // namespace rtri_tools_contract_off

#ifndef RTRI_TOOLS_FLAGS
#define RTRI_TOOLS_FLAGS "unknown"
#endif

const rtri_tools::variant& rtri_tools::contract_off_variant() {
  static const variant v{&rtri_tools_contract_off::run_float, &rtri_tools_contract_off::run_double,
                         RTRI_TOOLS_FLAGS, RTRI_TOOLS_FMA_AVAILABLE, RTRI_TOOLS_FAST_MATH};
  return v;
}
