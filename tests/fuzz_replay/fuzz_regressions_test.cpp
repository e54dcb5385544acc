// fuzz_regressions_test.cpp — one GoogleTest case per fuzz finding (docs/fuzzing.md § findings).
//
// Each finding is kept twice: as the raw input in fuzz/findings/<target>/ (replayed by
// fuzz.replay.<target>) and here, reduced by hand to a minimal case in hex floats, as the claim
// of the header it violated. The tests call rtri directly, and also run the fuzz target's whole
// check on the case, so a fix must satisfy every claim the target checks, not only the one that
// failed first.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "differential.hpp"
#include "robustness.hpp"
#include "rtri.hpp"
#include "show.hpp"

namespace {

using rtri_test::show;
using rtri_test::show_case;

struct watertight : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::watertight;
};
struct exact : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::exact;
};

// ---- Finding 1 (robustness target, 2026-12-13, about 30 s into the first campaign) -------------
// mode::watertight, double input outside hypothesis H2 of proofs/05-watertight.md: the triangle's
// sheared edge functions are about 2^-1040 (subnormal) and its det with them, while the dominant
// direction component D_z = 2^20 keeps den = det·D_z at the smallest normal double, so the
// den test passes. The reported barycentrics are V·(q·D_z) with q = 1/den: q·D_z = 1/det
// overflows to +inf, and u = v = +inf (NaN when an edge function is exactly 0).
// The header's claim (README, "never reports a non-finite t, u or v"; proofs/05 § 5.0: outside
// (H2) "a crack is possible, never a non-finite hit") is violated.
TEST(FuzzFindingWatertight, ADoubleHitWithASubnormalDetStillReportsFiniteBarycentrics) {
  const double a = 0x1p-520;  // 8.8e-157: the triangle's half-size; its edge functions ~ a² = 2^-1040
  const rtri::ray<double> r{{0x0p+0, 0x0p+0, 0x0p+0}, {0x1p+20 /* 1048576 */, 0x0p+0, 0x0p+0}};
  const rtri::vec3<double> v0{0x1p+0, -a, -a}, v1{0x1p+0, a, -a}, v2{0x1p+0, 0x0p+0, a};
  const rtri::hit<double> h = rtri::intersect<watertight>(r, v0, v1, v2);
  // Fast mode decides this case certainly (t = 2^-20, u = 1/4, v = 1/2 exactly); watertight may
  // hit or miss outside H2, but a hit must report finite weights.
  if (h.hit) {
    EXPECT_TRUE(std::isfinite(h.u) && std::isfinite(h.v)) << show(h) << "\n" << show_case(r, v0, v1, v2);
    EXPECT_TRUE(h.u >= 0 && h.v >= 0 && h.u + h.v <= 1 + 1e-15) << show(h);
  }
}

// The input the fuzzer found (raw bit patterns; its u is NaN), through every robustness claim.
TEST(FuzzFindingWatertight, TheFuzzersOriginalInputSatisfiesEveryRobustnessClaim) {
  rtri_fuzz::tri_input<double> c{};
  c.r.origin = {0x1.7ac6116cb8035p+48 /* 416466091161603.31 */, 0x1.f04b96e23d88dp-1019 /* 3.45e-307 */, 0x0p+0};
  c.r.dir = {-0x1.a00408p+602 /* -2.70e+181 */, 0x1.2a75c11c67b3p-32 /* 2.71e-10 */,
             0x0.00194691ed388p-1022 /* 8.58e-312 */};
  c.r.tmin = 0x0p+0;
  c.r.tmax = 0x0p+0;
  c.v0 = {-0x1.aff0fp-683 /* -4.20e-206 */, -0x1.4190cc1762bep-265 /* -2.12e-80 */, 0x1.c7126dbb045fap-900 /* 2.10e-271 */};
  c.v1 = {0x1.4c97e33e89d52p+498 /* 1.06e+150 */, -0x1.c21d68b40f5aap-137 /* -1.01e-41 */,
          0x1.4792ee3984d02p-771 /* 1.03e-232 */};
  c.v2 = {0x1.f800001f0a55ap-72 /* 4.17e-22 */, -0x1.8fdb2671cd186p-715 /* -9.06e-216 */,
          0x0.0000abf7429dep-1022 /* 2.28e-313 */};
  const rtri_fuzz::report rep = rtri_fuzz::check_robustness(c);
  EXPECT_TRUE(rep.ok()) << rtri_fuzz::show_input(c) << rep.text();
}

// ---- Finding 3 (differential target, 2026-12-15, 17 s into a CI fuzz smoke) ---------------------
// mode::watertight, double input outside hypothesis H2 of proofs/05-watertight.md: every direction
// component is subnormal, and the dominant one, D_z = 1.34e-309, is below 1/DBL_MAX, so the step-6
// value fl(q·det) ≈ 1/D_z overflows to +inf while det and den = det·D_z are normal. The t bound
// E = fl(c·m_z)·fl(q·det) is then +inf, the interval test keeps the hit, and t is clamped to
// tmin = 0; the exact t is −1.82e305 (exact mode: a miss). The header claims nothing outside (H2)
// but finite outputs ("a crack is possible, never a non-finite hit"), and those hold. The
// target's watertight band was wrong: it checked H2 on the sheared coordinates only, not that the
// step-6 values are normal, and so required a miss here. Fixed in the check (fuzz/differential.hpp:
// the band now requires |D_z| ≥ 2^-1010, the margin of its other step-6 tests).
// The fuzzer's input as it found it (the raw input kept in fuzz/corpus/differential/), unreduced;
// both tests below use it.
rtri_fuzz::tri_input<double> finding3_input() {
  rtri_fuzz::tri_input<double> c{};
  c.r.origin = {0x1p+1, 0x1p-12, 0x0.0007ff8p-1022};
  c.r.dir = {0x0.0004014p-1022 /* 1.36e-312 */, 0x0.0f6cp-1022 /* 1.34e-309 */,
             0x0.0004008p-1022 /* 1.36e-312 */};
  c.r.tmin = 0x0p+0;
  c.r.tmax = std::numeric_limits<double>::infinity();
  c.v0 = {0x0.000401p-1022, 0x0.000401p-1022, 0x0.0004p-1022};
  c.v1 = {0x1.5aa5f14c97ep+16 /* 88741.94 */, -0x1.d02b76c21d68bp-635, 0x0.0000fc4792ee3p-1022};
  c.v2 = {0x1.8p+2, 0x0p+0, -0x1p+1};
  return c;
}

TEST(FuzzFindingDifferential, AWatertightDoubleRayWithASubnormalDominantDirectionIsOutsideH2AndReportsFiniteValues) {
  const rtri_fuzz::tri_input<double> c = finding3_input();
  // Outside H2: the step-6 value q·det ≈ 1/D_z is not a finite double.
  EXPECT_FALSE(std::isfinite(1.0 / c.r.dir.y)) << show_case(c.r, c.v0, c.v1, c.v2);
  const rtri::hit<double> h = rtri::intersect<watertight>(c.r, c.v0, c.v1, c.v2);
  if (h.hit) {
    EXPECT_TRUE(std::isfinite(h.t) && std::isfinite(h.u) && std::isfinite(h.v)) << show(h);
    EXPECT_TRUE(h.t >= c.r.tmin && h.t <= c.r.tmax) << show(h);
  }
}

// The input the fuzzer found, through every differential claim.
TEST(FuzzFindingDifferential, TheFuzzersOriginalInputSatisfiesEveryDifferentialClaim) {
  const rtri_fuzz::tri_input<double> c = finding3_input();
  const rtri_fuzz::report rep = rtri_fuzz::check_differential(c);
  EXPECT_TRUE(rep.ok()) << rtri_fuzz::show_input(c) << rep.text();
}

// ---- Two more gaps of the differential target's watertight band (review, 2026-12-15) ------------
// Not found by the fuzzer: a review of the band against proofs/05's (H2) and the property suite's
// band (tests/property/watertight_band.hpp) after finding 3. Both are wrong checks, not header
// bugs: the inputs are outside (H2) (a step-6 rounding overflows or underflows), where the header
// claims only finite outputs. (1) T_n = U·Z_A + V·Z_B + W·Z_C overflowed while det and den were
// normal, so t = inf and the kernel missed, where the band required a hit; the band now requires
// (s + 3ε)·m_z ≤ 2^1010. (2) With every coordinate about 2^-400, T_n's products are below 2^-1074
// and round to 0: the kernel's t is 0 (or, with tmin > 0, a miss) where the exact t is 2^-400, far
// outside the band's Δt + 2E; the band now adds the subnormal term X of proofs/05 § 5.10, as the
// property band does. Each check below failed before the band's fix.

// Origin 0, the triangle (−a, −a, z0), (a, −a, z1), (0, a, z2) around the z axis, direction
// (0, 0, dz), interval [tmin, tmax].
rtri_fuzz::tri_input<double> centred_triangle(double a, double z0, double z1, double z2, double dz,
                                              double tmin, double tmax) {
  rtri_fuzz::tri_input<double> c{};
  c.r.origin = {0x0p+0, 0x0p+0, 0x0p+0};
  c.r.dir = {0x0p+0, 0x0p+0, dz};
  c.r.tmin = tmin;
  c.r.tmax = tmax;
  c.v0 = {-a, -a, z0};
  c.v1 = {a, -a, z1};
  c.v2 = {0x0p+0, a, z2};
  return c;
}

void expect_every_differential_claim(const rtri_fuzz::tri_input<double>& c) {
  const rtri_fuzz::report rep = rtri_fuzz::check_differential(c);
  EXPECT_TRUE(rep.ok()) << rtri_fuzz::show_input(c) << rep.text();
}

template <class T>
rtri_fuzz::watertight_band<T> band_of(const rtri_fuzz::tri_input<T>& c) {
  return rtri_fuzz::watertight_band_of(c, rtri_oracle::decide(c.r, c.v0, c.v1, c.v2));
}

// What pins each case below to its claim: the kernel does what the comment says (so the case
// still reaches the gap), the oracle hits, and the band excuses it for the stated reason.
void expect_tn_overflow_case(const rtri_fuzz::tri_input<double>& c) {
  EXPECT_EQ(rtri_oracle::decide(c.r, c.v0, c.v1, c.v2).v, rtri_oracle::verdict::hit);
  EXPECT_FALSE(rtri::intersect<watertight>(c.r, c.v0, c.v1, c.v2).hit);
  EXPECT_FALSE(band_of(c).decided) << "the band must leave T_n's overflow undecided";
  expect_every_differential_claim(c);
}

constexpr double inf = std::numeric_limits<double>::infinity();

// Exact t = 2^23 inside [2^22, 2^24]; det = 2^686 and den = 2^1006 are normal, fl(U·Z_A) = +inf.
TEST(FuzzBandWatertight, TnOverflowingWhileDetAndDenAreNormalIsOutsideTheBand) {
  expect_tn_overflow_case(centred_triangle(0x1p342, 0x1p343, 0x1p343, 0x1p343, 0x1p320, 0x1p22, 0x1p24));
}

// One term of T_n overflows although the exact T_n is 0 (exact t = 0 inside [−1, 1]).
TEST(FuzzBandWatertight, ATermOfTnOverflowingWhileTnIsZeroIsOutsideTheBand) {
  expect_tn_overflow_case(centred_triangle(0x1p342, 0x1p345, -0x1p345, 0x0p+0, 0x1p320, -0x1p+0, 0x1p+0));
}

// Exact t = 2^30 with an unbounded interval: T_n ≈ det·2^30 = 2^1032 overflows.
TEST(FuzzBandWatertight, TnOverflowingWithAnUnboundedIntervalIsOutsideTheBand) {
  expect_tn_overflow_case(centred_triangle(0x1p500, 0x1p30, 0x1p30, 0x1p30, 0x1p+0, -inf, inf));
}

// Exact t = 2^-400: T_n's products (about 2^-1200) round to 0, the kernel's t is 0.
TEST(FuzzBandWatertight, TnUnderflowingToZeroIsWithinTheSubnormalTerm) {
  const auto c = centred_triangle(0x1p-400, 0x1p-400, 0x1p-400, 0x1p-400, 0x1p+0, 0x0p+0, inf);
  const rtri::hit<double> h = rtri::intersect<watertight>(c.r, c.v0, c.v1, c.v2);
  EXPECT_TRUE(h.hit && h.t == 0) << show(h);
  const auto b = band_of(c);
  EXPECT_TRUE(b.decided && b.inside && b.X > 0) << "the band decides it, with its subnormal term";
  expect_every_differential_claim(c);
}

// The same with tmin = 2^-401 below the exact t: the kernel misses (t + E ≈ 2^-449 < tmin).
TEST(FuzzBandWatertight, TnUnderflowingToZeroNearTminIsWithinTheSubnormalTerm) {
  const auto c = centred_triangle(0x1p-400, 0x1p-400, 0x1p-400, 0x1p-400, 0x1p+0, 0x1p-401, inf);
  EXPECT_EQ(rtri_oracle::decide(c.r, c.v0, c.v1, c.v2).v, rtri_oracle::verdict::hit);
  EXPECT_FALSE(rtri::intersect<watertight>(c.r, c.v0, c.v1, c.v2).hit);
  const auto b = band_of(c);
  EXPECT_TRUE(b.decided && b.inside && b.X > 0) << "the band decides it, with its subnormal term";
  expect_every_differential_claim(c);
}

// Found by a hunt for counterexamples among 13 million extreme inputs (2026-12-15; exact mode had
// none): float input whose translation v − S overflows float (2^127 − (−2^127)), so a sheared
// coordinate is infinite and the kernel misses, where the band required the oracle's hit
// (t = 2^28). The band's float hypothesis now requires finite sheared coordinates (Lemma R's
// premise). This check failed before that.
TEST(FuzzBandWatertight, AFloatTranslationThatOverflowsIsOutsideTheBand) {
  rtri_fuzz::tri_input<float> c{};
  c.r.origin = {-0x1p127f, 0x0p+0f, 0x0p+0f};
  c.r.dir = {0x1p100f, 0x0p+0f, 0x0p+0f};
  c.r.tmin = 0x0p+0f;
  c.r.tmax = std::numeric_limits<float>::infinity();
  c.v0 = {0x1p127f, -0x1p126f, -0x1p126f};
  c.v1 = {0x1p127f, 0x1p127f, -0x1p126f};
  c.v2 = {0x1p127f, -0x1p126f, 0x1p127f};
  EXPECT_FALSE(rtri::intersect<watertight>(c.r, c.v0, c.v1, c.v2).hit);
  EXPECT_FALSE(band_of(c).decided) << "an overflowing translation is outside the band";
  const rtri_fuzz::report rep = rtri_fuzz::check_differential(c);
  EXPECT_TRUE(rep.ok()) << rtri_fuzz::show_input(c) << rep.text();
  // Exact mode, which needs no hypothesis, hits at the oracle's t.
  const rtri::hit<float> h = rtri::intersect<exact>(c.r, c.v0, c.v1, c.v2);
  EXPECT_TRUE(h.hit && h.t == 0x1p28f) << show(h);
}

}  // namespace
