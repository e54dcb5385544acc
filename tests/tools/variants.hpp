// variants.hpp — the interface between failure_examples.cpp and the translation units that compile
// the same kernels under other floating-point flags:
//   mt_contract_on.cpp   -ffp-contract=fast, and -mfma on x86-64 (FMA contraction allowed)
//   mt_contract_off.cpp  -ffp-contract=off
//   fast_math_tu.cpp     -ffast-math -DRTRI_ALLOW_FAST_MATH
// Each of them compiles rtri.hpp and mt1997.hpp inside a namespace of its own (see mt1997.hpp for
// why). Plain types only here: this header includes neither rtri.hpp nor anything else of the
// project, so the variant units can wrap those headers.
#pragma once

namespace rtri_tools {

/// One input, coordinate by coordinate: origin, direction, v0, v1, v2, tmin, tmax.
template <class T>
struct flat_case {
  T s[3], d[3], a[3], b[3], c[3];
  T tmin, tmax;
};

/// What a kernel answered.
template <class T>
struct answer {
  bool hit;
  T t, u, v;
};

/// What the 1997 test answered and the values it decided on; stage is an mt1997_stage as int.
template <class T>
struct mt_answer {
  bool hit;
  int stage;
  T det, u, v, t;
};

/// rtri's intermediates as rtri::terms_of computes them in the variant's translation unit.
template <class T>
struct terms_answer {
  T det, nu, nv, nt;
};

/// Every kernel of one translation unit on one input.
template <class T>
struct variant_answers {
  mt_answer<T> mt1997;          ///< mt1997.hpp
  answer<T> fast_none;          ///< rtri fast mode, epsilon::none
  answer<T> fast_default;       ///< rtri fast mode, rtri::defaults
  answer<T> fast_no_probe;      ///< rtri fast mode, defaults with reject_nonfinite = false
  answer<T> exact;              ///< rtri exact mode (only when asked: it is the costly one)
  terms_answer<T> terms;        ///< rtri::terms_of
};

/// A variant translation unit: its kernels on one input, and a description of its flags.
struct variant {
  variant_answers<float> (*run_float)(const flat_case<float>&, bool with_exact);
  variant_answers<double> (*run_double)(const flat_case<double>&, bool with_exact);
  const char* flags;      ///< the options its CMakeLists.txt gives it
  bool fma_available;     ///< __FP_FAST_FMA / __FP_FAST_FMAF: the compiler may emit fused ops
  bool fast_math;         ///< __FAST_MATH__ was defined
};

const variant& contract_on_variant();
const variant& contract_off_variant();
const variant& fast_math_variant();

}  // namespace rtri_tools
