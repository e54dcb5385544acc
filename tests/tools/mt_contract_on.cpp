// mt_contract_on.cpp — the kernels of failure_examples compiled with
// FMA contraction allowed: -ffp-contract=fast, and -mfma on x86-64 (CMakeLists.txt).
// The same source as mt_contract_off.cpp; only the flags differ. See variants.hpp.
#include "variant_prelude.hpp"

namespace rtri_tools_contract_on {
#include "rtri.hpp"
#include "mt1997.hpp"
#include "variant_body.hpp"
}  // namespace rtri_tools_contract_on

#ifndef RTRI_TOOLS_FLAGS
#define RTRI_TOOLS_FLAGS "unknown"
#endif

const rtri_tools::variant& rtri_tools::contract_on_variant() {
  static const variant v{&rtri_tools_contract_on::run_float, &rtri_tools_contract_on::run_double,
                         RTRI_TOOLS_FLAGS, RTRI_TOOLS_FMA_AVAILABLE, RTRI_TOOLS_FAST_MATH};
  return v;
}
