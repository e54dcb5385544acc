// A speed hazard a unit test can see without a clock: an arithmetic operation with a subnormal
// operand or result costs on the order of a hundred cycles on common x86 cores. rtri's fast mode
// once paid that on every call — first through the subnormal term of its relative threshold
// (16.3 against 7.3 ns per test), then, under Clang only, because Clang evaluated both arms of the
// shortcut that avoids the term (26 against 9 ns; proofs/03-fast-mode.md § 3.3′ "Evaluation").
//
// On x86 the MXCSR register keeps sticky flags: DE (bit 1) is set by any SSE/AVX operation with
// a subnormal operand, UE (bit 4) by a result that underflows. These tests clear the flags, run
// one mode over unit-scale inputs, whose every intermediate is far from the subnormal range, and
// require both flags to be clear afterwards. They are about the generated code, so they run in
// every preset, GCC and Clang, at every optimisation level.
//
// Exact mode on double input used to add an underflow term of about 2^-1067·Σ on every call; it
// is now left out where the constants' slack covers it (proofs/06-exact.md § 6.1.7).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "inputs.hpp"
#include "rtri.hpp"
#include "show.hpp"

// tests/unit/CMakeLists.txt builds this test on x86 only: the flags it reads are x86's.
#if !(defined(__x86_64__) || defined(_M_X64) || defined(__i386__))
#error "subnormal_hazard_test reads the x86 MXCSR register; CMake builds it on x86 only"
#endif
#include <xmmintrin.h>

namespace {

using rtri_test::show;

constexpr unsigned kDenormalOperand = 1u << 1;  // MXCSR.DE
constexpr unsigned kUnderflow = 1u << 4;        // MXCSR.UE

template <class T>
struct input {
  rtri::ray<T> r;
  rtri::vec3<T> v0, v1, v2;
};

/// Unit-scale cases like the property suite's typical family: vertices in [-1, 1]^3, the origin in
/// [-4, 4]^3, the ray aimed near the triangle with |D| scaled by 1/8 to 8, t ∈ [0, +inf).
template <class T>
std::vector<input<T>> unit_scale_cases(int n) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> cube(-1, 1), around(-0.2, 1.2), scale(-3, 3);
  auto point = [&](double s) { return rtri::vec3<T>{T(s * cube(rng)), T(s * cube(rng)), T(s * cube(rng))}; };
  std::vector<input<T>> cs;
  for (int i = 0; i < n; ++i) {
    input<T> c;
    c.v0 = point(1);
    c.v1 = point(1);
    c.v2 = point(1);
    const rtri::vec3<T> S = point(4);
    const double a = around(rng), b = around(rng), lambda = std::exp2(scale(rng));
    auto aim = [&](T p0, T p1, T p2) { return T(p0 + a * (p1 - p0) + b * (p2 - p0)); };
    const rtri::vec3<T> target{aim(c.v0.x, c.v1.x, c.v2.x), aim(c.v0.y, c.v1.y, c.v2.y),
                               aim(c.v0.z, c.v1.z, c.v2.z)};
    c.r = {S, {T(lambda * (target.x - S.x)), T(lambda * (target.y - S.y)), T(lambda * (target.z - S.z))},
           T(0), std::numeric_limits<T>::infinity()};
    cs.push_back(c);
  }
  return cs;
}

/// Runs O over the cases and returns the MXCSR flags DE and UE that the calls raised, with the
/// first case that raised one in `first` (or -1).
template <class O, class T>
unsigned hazard_flags(const std::vector<input<T>>& cs, int& first, int& hits) {
  first = -1;
  hits = 0;
  unsigned raised = 0;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const input<T>& c = cs[i];
    _mm_setcsr(_mm_getcsr() & ~0x3Fu);  // clear the six sticky exception flags
    const rtri::hit<T> h = rtri::intersect<O>(c.r, c.v0, c.v1, c.v2);
    volatile T sink = h.t + h.u + h.v;  // the outputs are used, so they are computed here
    static_cast<void>(sink);
    const unsigned f = _mm_getcsr() & (kDenormalOperand | kUnderflow);
    hits += h.hit;
    if (f != 0 && first < 0) first = int(i);
    raised |= f;
  }
  return raised;
}

template <class T>
class SubnormalHazard : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SubnormalHazard, Precisions, rtri_test::PrecisionName);

struct fast_back : rtri::defaults {
  static constexpr rtri::cull cull = rtri::cull::back;
};
struct fast_shadow : rtri::defaults {
  static constexpr bool barycentrics = false;
};
struct watertight : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::watertight;
};
struct exact : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::exact;
};
struct exact_unique : exact {
  static constexpr rtri::edges edges = rtri::edges::unique;
};

template <class O, class T>
void expect_no_hazard(const char* name) {
  const auto cs = unit_scale_cases<T>(4000);
  int first = -1, hits = 0;
  const unsigned f = hazard_flags<O>(cs, first, hits);
  EXPECT_GT(hits, 200) << name << ": the cases must include hits, so that every output is computed";
  if (f != 0) {
    const input<T>& c = cs[std::size_t(first)];
    ADD_FAILURE() << name << " raised" << ((f & kDenormalOperand) ? " denormal-operand" : "")
                  << ((f & kUnderflow) ? " underflow" : "") << " on unit-scale input, first at case "
                  << first << ": S = " << show(c.r.origin) << ", D = " << show(c.r.dir)
                  << ", v0 = " << show(c.v0) << ", v1 = " << show(c.v1) << ", v2 = " << show(c.v2);
  }
}

TYPED_TEST(SubnormalHazard, FastModeDefaultsTouchNoSubnormalOnUnitScaleInput) {
  expect_no_hazard<rtri::defaults, TypeParam>("fast, defaults");
}

TYPED_TEST(SubnormalHazard, FastModeBackfaceCullingTouchesNoSubnormalOnUnitScaleInput) {
  expect_no_hazard<fast_back, TypeParam>("fast, cull::back");
}

TYPED_TEST(SubnormalHazard, FastModeWithoutBarycentricsTouchesNoSubnormalOnUnitScaleInput) {
  expect_no_hazard<fast_shadow, TypeParam>("fast, barycentrics = false");
}

TYPED_TEST(SubnormalHazard, WatertightModeTouchesNoSubnormalOnUnitScaleInput) {
  expect_no_hazard<watertight, TypeParam>("watertight");
}

TYPED_TEST(SubnormalHazard, ExactModeTouchesNoSubnormalOnUnitScaleInput) {
  expect_no_hazard<exact, TypeParam>("exact");
  expect_no_hazard<exact_unique, TypeParam>("exact, edges::unique");
}

}  // namespace
