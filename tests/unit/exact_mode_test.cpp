// Unit tests of exact mode and edges::unique: exact decisions on boundary cases, correctly
// rounded outputs, the filter and the exact path agree, and each crossing of a closed mesh
// counts once. The comparison with the oracle on generated families is in tests/property/.
// Calls of the exact path (exact_slow), counted by the header (RTRI_FALLBACK_COUNTER).
static long g_exact_path_calls = 0;
#define RTRI_FALLBACK_COUNTER g_exact_path_calls
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rtri.hpp"
#include "inputs.hpp"
#include "meshes.hpp"
#include "show.hpp"

namespace {

using rtri_test::PrecisionName;
using rtri_test::show;
using rtri_test::slot;
using rtri_test::specials;
using rtri_test::show_case;

template <class T>
using V = rtri::vec3<T>;

struct exact : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::exact;
};
struct exact_unique : exact {
  static constexpr rtri::edges edges = rtri::edges::unique;
};
struct exact_back : exact {
  static constexpr rtri::cull cull = rtri::cull::back;
};
struct exact_front : exact {
  static constexpr rtri::cull cull = rtri::cull::front;
};
struct exact_no_bary : exact {
  static constexpr bool barycentrics = false;
};

template <class T>
class ExactMode : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ExactMode, Precisions, PrecisionName);

// The fast filter and the exact path must give bitwise the same answer.
template <class O, class T>
rtri::hit<T> both(const rtri::ray<T>& r, const V<T>& a, const V<T>& b, const V<T>& c) {
  const rtri::hit<T> h = rtri::intersect<O>(r, a, b, c);
  const rtri::hit<T> s = rtri::detail::exact_slow<O>(r, a, b, c);
  EXPECT_EQ(h.hit, s.hit) << show_case(r, a, b, c);
  EXPECT_EQ(h.t, s.t) << show_case(r, a, b, c);
  EXPECT_EQ(h.u, s.u) << show_case(r, a, b, c);
  EXPECT_EQ(h.v, s.v) << show_case(r, a, b, c);
  return h;
}

TYPED_TEST(ExactMode, WorkedExampleIsCorrectlyRounded) {
  using T = TypeParam;
  const rtri::ray<T> r{{2, 1, 1}, {2, 1, 0}};
  const auto h = both<exact>(r, V<T>{5, -2, 3}, V<T>{4, 4, 2}, V<T>{6, 0, -2});
  ASSERT_TRUE(h.hit);
  // IEEE division of exact integers is the correctly rounded quotient.
  EXPECT_EQ(h.u, T(39) / T(62)) << show(h);
  EXPECT_EQ(h.v, T(17) / T(62)) << show(h);
  EXPECT_EQ(h.t, T(41) / T(31)) << show(h);
}

TYPED_TEST(ExactMode, PointsOneUlpOutsideTheEdgeAreMisses) {
  using T = TypeParam;
  // Fast mode may round these onto the edge; exact mode may not.
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const T y = std::nextafter(T(0.5), T(1));
  const rtri::ray<T> r{{T(0.5), y, 1}, {0, 0, -1}};
  EXPECT_FALSE(both<exact>(r, a, b, c).hit);
  const rtri::ray<T> on{{T(0.5), T(0.5), 1}, {0, 0, -1}};
  EXPECT_TRUE(both<exact>(on, a, b, c).hit);
  const T neg = -std::numeric_limits<T>::denorm_min();
  const rtri::ray<T> below{{T(0.5), neg, 1}, {0, 0, -1}};
  EXPECT_FALSE(both<exact>(below, a, b, c).hit);
}

TYPED_TEST(ExactMode, VerticesAndEdgesOfTheClosedTriangleAreHits) {
  using T = TypeParam;
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  for (auto [x, y] : std::vector<std::pair<T, T>>{
           {0, 0}, {1, 0}, {0, 1}, {T(0.5), 0}, {0, T(0.5)}, {T(0.5), T(0.5)}, {T(0.25), T(0.75)}}) {
    const rtri::ray<T> r{{x, y, 1}, {0, 0, -1}};
    const auto h = both<exact>(r, a, b, c);
    EXPECT_TRUE(h.hit) << show(x) << " " << show(y);
    EXPECT_EQ(h.u, x);
    EXPECT_EQ(h.v, y);
  }
}

TYPED_TEST(ExactMode, TheIntervalIsClosedAndExact) {
  using T = TypeParam;
  // t = 1/3 is not a float: tmax = round(1/3) is either just above or just below it.
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  rtri::ray<T> r{{T(0.25), T(0.25), 1}, {0, 0, -3}};
  const T third = T(1) / T(3);
  const bool rounded_up = std::fma(double(third), 3.0, -1.0) > 0;  // sign of 3·third − 1, exactly
  r.tmax = third;
  EXPECT_EQ(both<exact>(r, a, b, c).hit, rounded_up) << show(third);
  r.tmax = std::nextafter(third, T(1));
  EXPECT_TRUE(both<exact>(r, a, b, c).hit);
  r.tmax = std::nextafter(third, T(0));
  EXPECT_FALSE(both<exact>(r, a, b, c).hit);
  r.tmax = std::numeric_limits<T>::infinity();
  r.tmin = third;
  EXPECT_EQ(both<exact>(r, a, b, c).hit, !rounded_up);
  // t = 1 exactly on both ends.
  rtri::ray<T> one{{T(0.25), T(0.25), 1}, {0, 0, -1}, 1, 1};
  EXPECT_TRUE(both<exact>(one, a, b, c).hit);
}

TYPED_TEST(ExactMode, CullingFollowsTheExactSignOfDet) {
  using T = TypeParam;
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const rtri::ray<T> down{{T(0.25), T(0.25), 1}, {0, 0, -1}};  // against the normal +z
  EXPECT_TRUE(both<exact_back>(down, a, b, c).hit);
  EXPECT_FALSE(both<exact_back>(down, a, c, b).hit);
  EXPECT_FALSE(both<exact_front>(down, a, b, c).hit);
  EXPECT_TRUE(both<exact_front>(down, a, c, b).hit);
  // A grazing ray whose det is a single tiny product: still culled on its exact side.
  const T tiny = std::numeric_limits<T>::denorm_min();
  const rtri::ray<T> graze{{T(0.25), T(0.25), tiny}, {T(0.25), 0, -tiny}};
  const auto h = both<exact_back>(graze, a, b, c);
  EXPECT_GT(rtri::terms_of(graze, a, b, c).det, T(0));
  EXPECT_TRUE(h.hit) << show(h);
  EXPECT_FALSE(both<exact_front>(graze, a, b, c).hit);
}

TYPED_TEST(ExactMode, DegenerateInputIsAMiss) {
  using T = TypeParam;
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const rtri::ray<T> r{{T(0.25), T(0.25), 1}, {0, 0, -1}};
  EXPECT_FALSE(both<exact>(r, a, a, c).hit);
  EXPECT_FALSE(both<exact>(r, a, b, b).hit);
  const V<T> mid{T(0.5), 0, 0};
  EXPECT_FALSE(both<exact>(r, a, b, mid).hit) << "collinear";
  const rtri::ray<T> zero{{T(0.25), T(0.25), 1}, {0, 0, 0}};
  EXPECT_FALSE(both<exact>(zero, a, b, c).hit);
  const rtri::ray<T> in_plane{{-1, T(0.25), 0}, {1, 0, 0}};
  EXPECT_FALSE(both<exact>(in_plane, a, b, c).hit);
}

TYPED_TEST(ExactMode, NonFiniteInputIsAMissInEverySlot) {
  using T = TypeParam;
  const T specials[] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                        -std::numeric_limits<T>::infinity()};
  for (int i = 0; i < 17; ++i) {
    for (T s : specials) {
      rtri::ray<T> r{{2, 1, 1}, {2, 1, 0}};
      V<T> v[3] = {{5, -2, 3}, {4, 4, 2}, {6, 0, -2}};
      T* slots[] = {&r.origin.x, &r.origin.y, &r.origin.z, &r.dir.x, &r.dir.y, &r.dir.z,
                    &v[0].x,     &v[0].y,     &v[0].z,     &v[1].x,  &v[1].y,  &v[1].z,
                    &v[2].x,     &v[2].y,     &v[2].z,     &r.tmin,  &r.tmax};
      if (i == 16 && s == std::numeric_limits<T>::infinity()) continue;  // tmax = +inf is valid
      if (i == 15 && s == -std::numeric_limits<T>::infinity()) continue;  // tmin = -inf is valid
      *slots[i] = s;
      EXPECT_FALSE(both<exact>(r, v[0], v[1], v[2]).hit) << "slot " << i << " " << show(s);
      EXPECT_FALSE(both<exact_unique>(r, v[0], v[1], v[2]).hit) << "slot " << i;
    }
  }
}

TYPED_TEST(ExactMode, HugeTinyAndSubnormalScenesHitExactly) {
  using T = TypeParam;
  // The unit scene scaled by 2^k: u, v, t are exactly those of the unit scene.
  const int kmax = std::numeric_limits<T>::max_exponent - 4;
  const int kmin = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits + 4;
  for (int k : {kmin, kmin / 2, -30, 0, 30, kmax / 2, kmax}) {
    auto s = [k](T x) { return std::ldexp(x, k); };
    const V<T> a{s(0), s(0), s(0)}, b{s(4), s(0), s(0)}, c{s(0), s(4), s(0)};
    const rtri::ray<T> r{{s(1), s(2), s(4)}, {0, 0, s(-2)}};
    const auto h = both<exact>(r, a, b, c);
    EXPECT_TRUE(h.hit) << "k = " << k;
    EXPECT_EQ(h.t, T(2)) << "k = " << k << " " << show(h);
    EXPECT_EQ(h.u, T(0.25)) << "k = " << k;
    EXPECT_EQ(h.v, T(0.5)) << "k = " << k;
  }
}

TYPED_TEST(ExactMode, ATBeyondTheTypesRangeIsAMiss) {
  using T = TypeParam;
  // t = 2^(emax) · 3 / 2 overflows T; with tmax = +inf it would be an infinite hit.
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const T big = std::numeric_limits<T>::max();
  const T small = std::ldexp(T(1), -4);
  const rtri::ray<T> r{{T(0.25), T(0.25), big}, {0, 0, -small}};
  const auto h = both<exact>(r, a, b, c);
  EXPECT_FALSE(h.hit) << show(h);
}

TYPED_TEST(ExactMode, BarycentricsOffKeepsTheDecisionAndT) {
  using T = TypeParam;
  std::mt19937 g(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const V<T> a{T(U(g)), T(U(g)), T(U(g))}, b{T(U(g)), T(U(g)), T(U(g))}, c{T(U(g)), T(U(g)), T(U(g))};
    const rtri::ray<T> r{{T(2 * U(g)), T(2 * U(g)), T(2 * U(g))}, {T(U(g)), T(U(g)), T(U(g))}};
    const auto full = both<exact>(r, a, b, c);
    const auto lean = both<exact_no_bary>(r, a, b, c);
    EXPECT_EQ(full.hit, lean.hit);
    EXPECT_EQ(full.t, lean.t);
    EXPECT_EQ(lean.u, T(0));
  }
}

TYPED_TEST(ExactMode, FilterAndExactPathAgreeOnRandomAndGridCases) {
  using T = TypeParam;
  std::mt19937 g(11);
  std::uniform_real_distribution<double> U(-1, 1);
  std::uniform_int_distribution<int> I(-3, 3);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    V<T> v[3];
    rtri::ray<T> r;
    if (i % 2) {
      for (auto& x : v) x = {T(U(g)), T(U(g)), T(U(g))};
      r.origin = {T(3 * U(g)), T(3 * U(g)), T(3 * U(g))};
      r.dir = {T(-r.origin.x + U(g)), T(-r.origin.y + U(g)), T(-r.origin.z + U(g))};
    } else {  // integer grid: rays through vertices, along edges, in planes
      for (auto& x : v) x = {T(I(g)), T(I(g)), T(I(g))};
      r.origin = {T(I(g)), T(I(g)), T(I(g))};
      r.dir = {T(I(g)), T(I(g)), T(I(g))};
    }
    hits += both<exact>(r, v[0], v[1], v[2]).hit;
    both<exact_unique>(r, v[0], v[1], v[2]);
    both<exact_back>(r, v[0], v[1], v[2]);
  }
  EXPECT_GT(hits, 150) << "the family no longer produces enough hits to mean anything";
}

TEST(ExactModeDouble, IntervalBoundsScaleTheUnderflowTermOfTheFilter) {
  // Found by the proof of the filter (proofs/06-exact.md § 6.1.7): det's products are
  // subnormal and tmin is huge, so det's absolute error times tmin exceeded the unscaled bound
  // and the filter certified a wrong miss. Exactly t = 2^999, u = v = 1/4.
  const double c = 0x1.0006p-60;
  const rtri::ray<double> r{{0x1p-2, -0x1p-1, c / 4}, {0, 0x1p-1000, 0}, 0x1.ffffep+998,
                            std::numeric_limits<double>::infinity()};
  const V<double> v0{0, 0, 0}, v1{1, 0, 0}, v2{0, 0, c};
  const auto h = both<exact>(r, v0, v1, v2);
  EXPECT_TRUE(h.hit) << show_case(r, v0, v1, v2);
  EXPECT_EQ(h.t, 0x1p999);
  EXPECT_EQ(h.u, 0.25);
  EXPECT_EQ(h.v, 0.25);
  // The mirror case through tmax.
  const double c2 = 0x1.0002p-60;
  const rtri::ray<double> r2{{0x1p-2, -0x1p-1, c2 / 4}, {0, 0x1p-1000, 0}, 0, 0x1.00001p+999};
  EXPECT_TRUE(both<exact>(r2, v0, v1, V<double>{0, 0, c2}).hit);
}

// ---- Double input: outputs from the double-word stage (proofs/06-exact.md § 6.3b) -----------

// The exact path's calls made by one intersect() call.
template <class O, class T>
long exact_path_calls(const rtri::ray<T>& r, const V<T>& a, const V<T>& b, const V<T>& c,
                      rtri::hit<T>& h) {
  const long before = g_exact_path_calls;
  h = rtri::intersect<O>(r, a, b, c);
  return g_exact_path_calls - before;
}

TEST(ExactModeDouble, ACertifiedHitTakesItsOutputsFromTheDoubleWordStage) {
  // The worked example: well inside the triangle, far from every rounding boundary.
  const rtri::ray<double> r{{2, 1, 1}, {2, 1, 0}};
  rtri::hit<double> h;
  EXPECT_EQ(exact_path_calls<exact>(r, {5, -2, 3}, {4, 4, 2}, {6, 0, -2}, h), 0);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.t, 41.0 / 31.0) << show(h);
  EXPECT_EQ(h.u, 39.0 / 62.0) << show(h);
  EXPECT_EQ(h.v, 17.0 / 62.0) << show(h);
}

// The plane z = 1 + 2^-51·x through (0,0,1), (1,0,1 + 2^-51), (0,1,1), met by a ray along +z
// from (x, 1/8, 0): exactly t = 1 + 2^-51·x, u = x, v = 1/8.
const V<double> tie_v0{0, 0, 1}, tie_v1{1, 0, 1 + 0x1p-51}, tie_v2{0, 1, 1};

TEST(ExactModeDouble, AQuotientOnARoundingTieGoesToTheExactPath) {
  // x = 3/4: t = 1 + 3·2^-53, the midpoint of 1 + 2^-52 and 1 + 2^-51. No enclosure of
  // positive width certifies a rounding there; the exact path rounds the tie to even.
  const rtri::ray<double> r{{0.75, 0.125, 0}, {0, 0, 1}};
  rtri::hit<double> h;
  EXPECT_EQ(exact_path_calls<exact>(r, tie_v0, tie_v1, tie_v2, h), 1);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.t, 1 + 0x1p-51) << show(h);
  EXPECT_EQ(h.u, 0.75) << show(h);
  EXPECT_EQ(h.v, 0.125) << show(h);
}

TEST(ExactModeDouble, AQuotientJustBelowATieIsCertifiedByTheDoubleWordStage) {
  // x = 3/4 − 2^-40: t = 1 + 3·2^-53 − 2^-91, 2^-91 below the tie, so it rounds down to
  // 1 + 2^-52; the double-word enclosure (about 2^-93 wide here) decides it without the exact path.
  const double x = 0.75 - 0x1p-40;
  const rtri::ray<double> r{{x, 0.125, 0}, {0, 0, 1}};
  rtri::hit<double> h;
  EXPECT_EQ(exact_path_calls<exact>(r, tie_v0, tie_v1, tie_v2, h), 0);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.t, 1 + 0x1p-52) << show(h);
  EXPECT_EQ(h.u, x) << show(h);
  EXPECT_EQ(h.v, 0.125) << show(h);
}

// The worked example with every coordinate (origin, direction, vertices) times 2^k: the same
// exact t, u, v (all terms scale by 2^{3k}).
void expect_worked_example_scaled(int k, long expected_exact_path_calls) {
  const double c = std::ldexp(1.0, k);
  const rtri::ray<double> r{{2 * c, 1 * c, 1 * c}, {2 * c, 1 * c, 0}};
  rtri::hit<double> h;
  EXPECT_EQ(exact_path_calls<exact>(r, {5 * c, -2 * c, 3 * c}, {4 * c, 4 * c, 2 * c}, {6 * c, 0, -2 * c}, h),
            expected_exact_path_calls)
      << "k = " << k;
  ASSERT_TRUE(h.hit) << "k = " << k;
  EXPECT_EQ(h.t, 41.0 / 31.0) << "k = " << k << ": " << show(h);
  EXPECT_EQ(h.u, 39.0 / 62.0) << "k = " << k << ": " << show(h);
  EXPECT_EQ(h.v, 17.0 / 62.0) << "k = " << k << ": " << show(h);
}

TEST(ExactModeDouble, HugeAndTinyInputIsRescaledIntoTheDoubleWordStagesRange) {
  // Max-norms near 2^600 (M overflows) or 2^-600 (M below 2^-500): rescaled by a power of two
  // (proofs/06-exact.md § 6.3c), then certified by the filter and the double-word stage.
  for (const int k : {600, 300, 151, -151, -300, -600, -1000}) expect_worked_example_scaled(k, 0);
}

TEST(ExactModeDouble, AnInexactRescalingIsNotUsed) {
  // The worked example times 2^900 with the direction's z set to 2^-1074 (the smallest
  // subnormal) instead of 0: scaling by 2^-900 would lose it, so the exact path decides on the
  // input as given, with the same result as the exact path called directly.
  const double c = 0x1p900;
  const rtri::ray<double> r{{2 * c, 1 * c, 1 * c}, {2 * c, 1 * c, 0x1p-1074}};
  const V<double> a{5 * c, -2 * c, 3 * c}, b{4 * c, 4 * c, 2 * c}, d{6 * c, 0, -2 * c};
  rtri::hit<double> h;
  EXPECT_EQ(exact_path_calls<exact>(r, a, b, d, h), 1);
  const rtri::hit<double> s = rtri::detail::exact_slow<exact>(r, a, b, d);
  EXPECT_TRUE(h.hit);
  EXPECT_EQ(h.hit, s.hit);
  EXPECT_EQ(h.t, s.t) << show(h);
  EXPECT_EQ(h.u, s.u) << show(h);
  EXPECT_EQ(h.v, s.v) << show(h);
}

// ---- Undecided by the filter: the double-word decision stage (proofs/06-exact.md § 6.3d) ----

// The ray along +z from (1/4, y, −1) and the triangle (0,0,0), (1,0,0), (0,1,0): exactly
// t = 1, u = 1/4, v = y, and v·det = y, far below the filter's bound (about 2^-47 here). The
// stage decides the sign of y either way; on the hit it certifies t, and the rounding of v to
// float (its error bound, 2^-94 against v = 2^-60, is far below half a float's ulp, though not
// below half a double's: a double v = 2^-60 takes the exact path for its rounding).
struct exact_t_only : exact {
  static constexpr bool barycentrics = false;
};
template <class O, class T>
void expect_edge_decided_by_the_double_word_stage() {
  const V<T> v0{0, 0, 0}, v1{1, 0, 0}, v2{0, 1, 0};
  for (const T y : {T(0x1p-60), T(-0x1p-60)}) {
    const rtri::ray<T> r{{T(0.25), y, T(-1)}, {0, 0, 1}};
    rtri::hit<T> h;
    EXPECT_EQ(exact_path_calls<O>(r, v0, v1, v2, h), 0) << show_case(r, v0, v1, v2);
    EXPECT_EQ(h.hit, y > 0) << show_case(r, v0, v1, v2);
    if (y > 0) {
      EXPECT_EQ(h.t, T(1)) << show(h);
      if (O::barycentrics) {
        EXPECT_EQ(h.u, T(0.25)) << show(h);
        EXPECT_EQ(h.v, y) << show(h);
      }
    }
  }
}
TEST(ExactModeDoubleWordStage, AnEdgeWithinTheFiltersBoundIsDecidedWithoutTheExactPathFloat) {
  expect_edge_decided_by_the_double_word_stage<exact, float>();
}
TEST(ExactModeDoubleWordStage, AnEdgeWithinTheFiltersBoundIsDecidedWithoutTheExactPathDouble) {
  expect_edge_decided_by_the_double_word_stage<exact_t_only, double>();
}

// The same ray through the edge itself: v·det = 0 exactly. Every coordinate is a multiple of
// 2^-2, so a non-zero v·det would be at least 2^-6 in magnitude; the stage's double-word and
// bound lie far below, which proves the zero (Lemma Z): a hit, v = +0, without the exact path.
// edges::unique needs the tie-break, which only the exact path has.
template <class T>
void expect_lattice_zero_decided_by_the_stage() {
  const V<T> v0{0, 0, 0}, v1{1, 0, 0}, v2{0, 1, 0};
  const rtri::ray<T> r{{T(0.25), T(0), T(-1)}, {0, 0, 1}};
  rtri::hit<T> h;
  EXPECT_EQ(exact_path_calls<exact>(r, v0, v1, v2, h), 0);
  ASSERT_TRUE(h.hit);  // the closed triangle
  EXPECT_EQ(h.t, T(1)) << show(h);
  EXPECT_EQ(h.u, T(0.25)) << show(h);
  EXPECT_EQ(h.v, T(0)) << show(h);
  EXPECT_FALSE(std::signbit(h.v)) << show(h);
  EXPECT_EQ(exact_path_calls<exact_unique>(r, v0, v1, v2, h), 1);
}
TEST(ExactModeDoubleWordStage, AZeroOnACoarseLatticeIsProvenWithoutTheExactPathFloat) {
  expect_lattice_zero_decided_by_the_stage<float>();
}
TEST(ExactModeDoubleWordStage, AZeroOnACoarseLatticeIsProvenWithoutTheExactPathDouble) {
  expect_lattice_zero_decided_by_the_stage<double>();
}

// The same zero with v2 lifted by `tiny` (the ray still meets the edge, v = 0): the lattice is
// now 2^-140 (float) or 2^-400 (double) fine, too fine for the stage's bound to prove a zero, so
// the exact path decides.
template <class T>
void expect_fine_lattice_zero_goes_to_the_exact_path(T tiny) {
  const V<T> v0{0, 0, 0}, v1{1, 0, 0}, v2{0, 1, tiny};
  const rtri::ray<T> r{{T(0.25), T(0), T(-1)}, {0, 0, 1}};
  rtri::hit<T> h;
  EXPECT_EQ(exact_path_calls<exact>(r, v0, v1, v2, h), 1);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.v, T(0)) << show(h);
}
TEST(ExactModeDoubleWordStage, AZeroOnAFineLatticeGoesToTheExactPathFloat) {
  expect_fine_lattice_zero_goes_to_the_exact_path<float>(0x1p-140f);
}
TEST(ExactModeDoubleWordStage, AZeroOnAFineLatticeGoesToTheExactPathDouble) {
  expect_fine_lattice_zero_goes_to_the_exact_path<double>(0x1p-400);
}

// Lemma Z at its limit (found by review fuzzing): unimodular float scenes whose weight u is a
// non-zero value just above the bound that the lattice would prove zero one bit coarser. A
// lattice exponent one too high reports u = +0; the right one leaves these to the exact path.
TEST(ExactModeDoubleWordStage, ANonZeroWeightAtTheLatticesLimitIsNotProvenZero) {
  struct scene {
    rtri::ray<float> r;
    V<float> a, b, c;
    float t, u, v;
  };
  const scene cases[] = {
      {{{0x1p+2f, -0x1p+3f, 0}, {-0x1p+0f, 0x1p+47f, 0x1.8p+48f}},
       {0x1p+2f, 0x1.72152p+22f, 0x1.a3abfcp+22f},
       {-0x1.8e858p+18f, 0x1.9db09cp+22f, -0x1.3f193cp+22f},
       {0x1p+2f, -0x1.e2b57p+20f, -0x1.11b178p+21f},
       0x1.1e421ap-71f, 0x1.6fc42ap-90f, 0x1.8219b2p-1f},
      {{{-0x1.8p-148f, 0x1p-149f, 0x1.cp-147f}, {-0x1.4p-102f, 0x1p-104f, 0x1p-149f}},
       {0x1.9c5714p-127f, 0x1.dc168p-127f, 0x1.cp-147f},
       {-0x1.47b09cp-127f, -0x1.25a8p-133f, 0x1.9d6504p-127f},
       {-0x1.3e81ap-129f, -0x1.6fbfp-129f, 0x1.cp-147f},
       0x1.3ab0b6p-71f, 0x1.85c0a8p-94f, 0x1.ad2192p-1f},
  };
  for (const scene& k : cases) {
    const rtri::hit<float> h = rtri::intersect<exact>(k.r, k.a, k.b, k.c);
    ASSERT_TRUE(h.hit) << show_case(k.r, k.a, k.b, k.c);
    EXPECT_EQ(h.t, k.t) << show(h);
    EXPECT_EQ(h.u, k.u) << show(h);
    EXPECT_EQ(h.v, k.v) << show(h);
    const rtri::hit<float> s = rtri::detail::exact_slow<exact>(k.r, k.a, k.b, k.c);
    EXPECT_EQ(h.u, s.u) << show(s);
  }
}

// t = 1.375 + 2^-70 (the plane z = 2^-68·y met at y = 1/4 from z = −1.375): the double nearest its
// enclosure's ends is 1.375 itself, so only the exact difference q0 − tmin (Sterbenz) places t
// against an end of 1.375. Above tmin = 1.375: a hit; above tmax = 1.375: a miss; no exact path.
TEST(ExactModeDoubleWordStage, ATNextToAnIntervalEndIsPlacedWithoutTheExactPath) {
  const V<double> v0{0, 0, 0}, v1{1, 0, 0}, v2{0, 1, 0x1p-68};
  const double inf = std::numeric_limits<double>::infinity();
  rtri::hit<double> h;
  const rtri::ray<double> above_min{{0.25, 0.25, -1.375}, {0, 0, 1}, 1.375, inf};
  EXPECT_EQ(exact_path_calls<exact>(above_min, v0, v1, v2, h), 0);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.t, 1.375) << show(h);
  EXPECT_EQ(h.u, 0.25) << show(h);
  EXPECT_EQ(h.v, 0.25) << show(h);
  const rtri::ray<double> above_max{{0.25, 0.25, -1.375}, {0, 0, 1}, 0, 1.375};
  EXPECT_EQ(exact_path_calls<exact>(above_max, v0, v1, v2, h), 0);
  EXPECT_FALSE(h.hit) << show(h);
}

// t exactly on an interval end (Lemma TE, proofs/06-exact.md § 6.3d): the plane z = 0 met from
// z = −1.375 along +z, so t = 1.375, a float and a double. The closed interval counts both ends;
// the stage proves t − e = 0 from the lattice (g = t·det − e·det, a multiple of 2^(3k + min(j, 0)),
// is smaller than that in magnitude) and reports t = e, without the exact path.
template <class T>
bool same_bits(const rtri::hit<T>& x, const rtri::hit<T>& y) {
  return x.hit == y.hit && std::memcmp(&x.t, &y.t, sizeof x.t) == 0 &&
         std::memcmp(&x.u, &y.u, sizeof x.u) == 0 && std::memcmp(&x.v, &y.v, sizeof x.v) == 0;
}
// The stage decides without the exact path: a hit with t (bitwise, so +0 is not −0) and the
// exact path's outputs, or a miss.
template <class T>
void expect_stage_hit(const rtri::ray<T>& r, const V<T>& a, const V<T>& b, const V<T>& c, T t) {
  rtri::hit<T> h;
  EXPECT_EQ(exact_path_calls<exact>(r, a, b, c, h), 0) << show_case(r, a, b, c);
  ASSERT_TRUE(h.hit) << show_case(r, a, b, c);
  EXPECT_TRUE(same_bits(h, rtri::hit<T>{true, t, h.u, h.v})) << show(h);
  const rtri::hit<T> s = rtri::detail::exact_slow<exact>(r, a, b, c);
  EXPECT_TRUE(same_bits(h, s)) << show(h) << " against exact_slow " << show(s);
}
template <class T>
void expect_stage_miss(const rtri::ray<T>& r, const V<T>& a, const V<T>& b, const V<T>& c) {
  rtri::hit<T> h;
  EXPECT_EQ(exact_path_calls<exact>(r, a, b, c, h), 0) << show_case(r, a, b, c);
  EXPECT_FALSE(h.hit) << show(h);
}
template <class T>
void expect_t_on_an_end_is_placed_by_the_stage() {
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const T inf = std::numeric_limits<T>::infinity(), t = T(1.375);
  const rtri::ray<T> rays[] = {{{T(0.25), T(0.25), -t}, {0, 0, 1}, t, inf},
                               {{T(0.25), T(0.25), -t}, {0, 0, 1}, 0, t},
                               {{T(0.25), T(0.25), -t}, {0, 0, 1}, t, t},
                               // a slanted ray, D = (0, 1, 1), to the same point
                               {{T(0.25), T(-1.125), -t}, {0, 1, 1}, t, t}};
  for (const rtri::ray<T>& r : rays) expect_stage_hit(r, a, b, c, t);
  // Just past an end: a miss, also without the exact path.
  expect_stage_miss(rtri::ray<T>{{T(0.25), T(0.25), -t}, {0, 0, 1}, 0, std::nextafter(t, T(0))}, a, b, c);
}
TEST(ExactModeDoubleWordStage, ATExactlyOnAnIntervalEndIsPlacedWithoutTheExactPathFloat) {
  expect_t_on_an_end_is_placed_by_the_stage<float>();
}
TEST(ExactModeDoubleWordStage, ATExactlyOnAnIntervalEndIsPlacedWithoutTheExactPathDouble) {
  expect_t_on_an_end_is_placed_by_the_stage<double>();
}

// t = 0 exactly: the origin on the triangle (t·det a proven zero, Lemma Z). In [0, inf] and
// [−0, inf] a hit with t = +0 (as exact_slow reports it), past tmin = the smallest subnormal a
// miss; no exact path.
template <class T>
void expect_origin_on_the_triangle_is_placed_by_the_stage() {
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const T inf = std::numeric_limits<T>::infinity();
  for (const T tmin : {T(0), T(-0.0), T(-1)}) {
    expect_stage_hit(rtri::ray<T>{{T(0.25), T(0.5), 0}, {0, T(0.5), 1}, tmin, inf}, a, b, c, T(0));
  }
  const T past = std::numeric_limits<T>::denorm_min();
  expect_stage_miss(rtri::ray<T>{{T(0.25), T(0.5), 0}, {0, T(0.5), 1}, past, inf}, a, b, c);
}
TEST(ExactModeDoubleWordStage, AnOriginOnTheTriangleIsPlacedWithoutTheExactPathFloat) {
  expect_origin_on_the_triangle_is_placed_by_the_stage<float>();
}
TEST(ExactModeDoubleWordStage, AnOriginOnTheTriangleIsPlacedWithoutTheExactPathDouble) {
  expect_origin_on_the_triangle_is_placed_by_the_stage<double>();
}

// t = 1.375 + 2^-100 (the plane z = 2^-98·y at y = 1/4): within the enclosure's width of 1.375,
// but not equal to it. The lattice (k = −98) is far too fine to prove t − 1.375 = 0, so the
// stage leaves the end to the exact path: above tmax = 1.375 a miss, above tmin = 1.375 a hit.
TEST(ExactModeDoubleWordStage, ATWithinTheEnclosureOfAnEndButNotOnItGoesToTheExactPath) {
  const V<double> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0x1p-98};
  const double inf = std::numeric_limits<double>::infinity();
  rtri::hit<double> h;
  const rtri::ray<double> above_max{{0.25, 0.25, -1.375}, {0, 0, 1}, 0, 1.375};
  EXPECT_EQ(exact_path_calls<exact>(above_max, a, b, c, h), 1);
  EXPECT_FALSE(h.hit) << show(h);
  const rtri::ray<double> above_min{{0.25, 0.25, -1.375}, {0, 0, 1}, 1.375, inf};
  EXPECT_EQ(exact_path_calls<exact>(above_min, a, b, c, h), 1);
  ASSERT_TRUE(h.hit) << show(h);
  EXPECT_EQ(h.t, 1.375) << show(h);  // 1.375 + 2^-100, correctly rounded
}

// Lemma TE at its limit (scenes from review fuzzing, a Bezout construction): t ≠ e, with
// g = t·det − e·det exactly one lattice quantum 2^(3k + min(j, 0)) and the bound U about twice
// that. The end e is tmax below t (a miss) or tmin below t (a hit with t rounded to e), and tmin
// above t (a miss). A lattice exponent k one too high, or a quantum four times too coarse,
// "proves" t = e and reports the wrong decision; the right one leaves these to the exact path.
template <class T>
struct end_scene {
  V<T> origin, dir, a, b, c;
  T e;
  bool t_above_e;  // the exact t is just above e (else just below)
};
template <class T>
void expect_one_quantum_from_an_end_is_not_equal(const end_scene<T>& k) {
  const T inf = std::numeric_limits<T>::infinity();
  // The end on the wrong side of t: a miss. On the right side: a hit, which rounds t to e.
  const rtri::ray<T> wrong = k.t_above_e ? rtri::ray<T>{k.origin, k.dir, -inf, k.e}
                                         : rtri::ray<T>{k.origin, k.dir, k.e, inf};
  const rtri::ray<T> right = k.t_above_e ? rtri::ray<T>{k.origin, k.dir, k.e, inf}
                                         : rtri::ray<T>{k.origin, k.dir, -inf, k.e};
  const rtri::hit<T> miss = rtri::intersect<exact>(wrong, k.a, k.b, k.c);
  EXPECT_FALSE(miss.hit) << show(miss) << "\n" << show_case(wrong, k.a, k.b, k.c);
  EXPECT_TRUE(same_bits(miss, rtri::detail::exact_slow<exact>(wrong, k.a, k.b, k.c)));
  const rtri::hit<T> hit = rtri::intersect<exact>(right, k.a, k.b, k.c);
  ASSERT_TRUE(hit.hit) << show_case(right, k.a, k.b, k.c);
  EXPECT_EQ(hit.t, k.e) << show(hit);
  const rtri::hit<T> s = rtri::detail::exact_slow<exact>(right, k.a, k.b, k.c);
  EXPECT_TRUE(same_bits(hit, s)) << show(hit) << " against exact_slow " << show(s);
}
TEST(ExactModeDoubleWordStage, ATOneLatticeQuantumFromAnEndIsNotProvenEqualFloat) {
  // t = 7 + about 9.6e-23, k = 0, j = 0.
  expect_one_quantum_from_an_end_is_not_equal<float>(
      {{0x1.9c7e3p+20f, 0x1.480ff8p+21f, -0x1.cp+2f}, {0, 0, 1}, {0, 0, 0},
       {0x1.3b624p+21f, 0x1.f5a8e8p+21f, 0}, {-0x1.93dccp+50f, 0x1.1140cp+50f, 1}, 0x1.cp+2f, true});
}
TEST(ExactModeDoubleWordStage, ATOneLatticeQuantumFromAnEndIsNotProvenEqualDouble) {
  // t = −4 + about 5.9e-19, k = 0, j = 0.
  expect_one_quantum_from_an_end_is_not_equal<double>(
      {{0x1.54b329e8p+29, 0x1.2d0ceb5p+29, 0x1.6bad974cp+30}, {-1, -1, 2}, {0, 0, 0},
       {0x1.9be14656p+31, 0x1.a1394c16p+31, 0x1.ede88p+17},
       {-0x1.368bd18cp+31, -0x1.551e7e58p+31, 0x1.b60f41dep+31}, -0x1p+2, true});
  // A fractional end (j = −20): t = e − about 2.7e-22.
  expect_one_quantum_from_an_end_is_not_equal<double>(
      {{-0x1.fd371cp+23, 0x1.ecb4eap+23, 0x1.601a96p+23}, {-1, -1, 2}, {0, 0, 0},
       {0x1.99e461p+24, 0x1.02d855p+25, 0x1.7185p+17},
       {-0x1.009356p+25, 0x1.902149p+24, 0x1.44a477p+24}, 0x1.c77b68p+1, false});
}

// det = 0 from a repeated vertex or a zero direction: coincident vertices (v1 = v0, v2 = v0,
// v2 = v1) and D = 0, with double coordinates whose lattice is far too fine for Lemma Z (0.1 and
// 0.7 have 52-bit significands). A miss without the exact path: the stage's first check decides
// it, and for double input with a zero edge or direction (where dw_in_range fails) the kernel.
template <class T>
void expect_repeated_vertex_or_zero_direction_is_a_stage_miss() {
  const V<T> p{T(0.1), T(0.7), T(-0.3)}, q{T(1.1), T(-0.2), T(0.3)};
  const rtri::ray<T> r{{T(0.25), T(0.25), T(-1.7)}, {T(0.1), T(0.05), T(1)}};
  expect_stage_miss(r, p, p, q);  // v1 = v0
  expect_stage_miss(r, p, q, p);  // v2 = v0
  expect_stage_miss(r, q, p, p);  // v2 = v1
  const V<T> c{T(0.1), T(1.7), T(0.3)};
  expect_stage_miss(rtri::ray<T>{{T(0.25), T(0.25), T(-1.7)}, {T(0), T(-0.0), T(0)}}, p, q, c);
}
TEST(ExactModeDoubleWordStage, ARepeatedVertexOrAZeroDirectionIsAMissWithoutTheExactPathFloat) {
  expect_repeated_vertex_or_zero_direction_is_a_stage_miss<float>();
}
TEST(ExactModeDoubleWordStage, ARepeatedVertexOrAZeroDirectionIsAMissWithoutTheExactPathDouble) {
  expect_repeated_vertex_or_zero_direction_is_a_stage_miss<double>();
}

// Float outputs next to a midpoint between floats. The ray along +z from (2^19, 2^19, 0); the
// triangles have det = ∓(2^44 ∓ 1) (products of floats near 2^22), and t is within 2^-68 of
// m = 1 + 2^-24, the midpoint between 1 and 1 + 2^-23: much closer than half a double's ulp, so
// the double nearest t is m itself and float(m) ties to even (1), whichever side of m t is.
TEST(ExactModeDoubleWordStage, AFloatQuotientJustAboveAMidpointGoesToTheExactPath) {
  // t = 1 + 2^20/(2^44 − 1) = m + about 2^-68: rounds up, to 1 + 2^-23. The enclosure contains m,
  // so the stage cannot certify it.
  const V<float> a{0, 0, 1}, b{0x1p22f - 1, 0, 2}, c{0, 0x1p22f + 1, 0};
  const rtri::ray<float> r{{0x1p19f, 0x1p19f, 0}, {0, 0, 1}};
  rtri::hit<float> h;
  EXPECT_EQ(exact_path_calls<exact>(r, a, b, c, h), 1);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.t, 1 + 0x1p-23f) << show(h);
  const rtri::hit<float> s = rtri::detail::exact_slow<exact>(r, a, b, c);
  EXPECT_EQ(h.u, s.u) << show(h);
  EXPECT_EQ(h.v, s.v) << show(h);
}
TEST(ExactModeDoubleWordStage, AFloatQuotientJustBelowAMidpointIsRoundedByTheStage) {
  // t = 1 + 2^20/(2^44 + 1) = m − about 2^-68: rounds down, to 1; the enclosure (about 2^-92
  // wide) lies below m, so the stage certifies it.
  const V<float> a{0, 0, 1}, b{0x1p22f, -1, 0}, c{1, 0x1p22f, 2};
  const rtri::ray<float> r{{0x1p19f, 0x1p19f, 0}, {0, 0, 1}};
  rtri::hit<float> h;
  EXPECT_EQ(exact_path_calls<exact>(r, a, b, c, h), 0);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.t, 1.0f) << show(h);
  const rtri::hit<float> s = rtri::detail::exact_slow<exact>(r, a, b, c);
  EXPECT_TRUE(s.hit);
  EXPECT_EQ(s.t, 1.0f) << show(s);
  EXPECT_EQ(h.u, s.u) << show(h);
  EXPECT_EQ(h.v, s.v) << show(h);
}

TEST(ExactModeFloat, ATinyPositiveWeightRoundsToPlusZero) {
  // Exactly u = 2^-249, which rounds to +0 in float; the filter's rounding test once accepted
  // -0 == +0 and reported u = -0.
  const V<float> v0{0, 0, 0}, v1{0x1p100f, 0, 0}, v2{0, 0x1p100f, 0};
  const rtri::ray<float> r{{0x1p-149f, 0x1p-140f, -0x1.53a06ep-102f}, {0, 0, 1}};
  const auto h = both<exact>(r, v0, v1, v2);
  ASSERT_TRUE(h.hit) << show(h);
  EXPECT_FALSE(std::signbit(h.u)) << show(h.u);
  EXPECT_EQ(h.u, 0.0f);
}

// The terms of a float case as exact float's filter evaluates them: the coordinates widened to
// double (exactly) and the worked example's solve in double.
rtri::terms<double> terms_in_double(const rtri::ray<float>& r, const V<float>& v0,
                                    const V<float>& v1, const V<float>& v2) {
  auto w = [](const V<float>& p) { return V<double>{p.x, p.y, p.z}; };
  const rtri::ray<double> rd{w(r.origin), w(r.dir)};
  return rtri::terms_of(rd, w(v0), w(v1), w(v2));
}

// The float filter's bounds (proofs/06-exact.md § 6.1.9) must cover the double evaluation's
// rounding. A ray through an edge point of the triangle, at t = 1: the edge value is exactly 0
// and t·det exactly det, but with coordinates of 20- to 23-bit significands the double
// evaluation of the dot products rounds, so the computed values are off by a little. Bounds too
// small certify the rounded signs: an edge "out" or t "beyond" tmax = 1 makes a miss, an edge
// "in" makes a certified hit whose weight is a tiny non-zero number. Half of the rays start
// next to the edge point (S − target about 2^-10), where t·det's error is large against
// t·det's share of det's error, so that t's own bound is needed. Exactly: a hit at t = 1 with
// that weight exactly 0 (u = 0, v = 0, or u + v = 1).
TEST(ExactModeFloatFilter, ARayThroughAnEdgePointIsAHitWhateverTheRoundingOfTheFilter) {
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> m20(0, (1 << 20) - 1), m23(0, (1 << 23) - 1), eighth(1, 7),
      which(0, 2), near(-(1 << 13), 1 << 13);
  // Coordinates in [1, 2), where floats are the multiples of 2^-23: vertices 1 + m·2^-20, the
  // origin 1 + m·2^-23. The edge point and D = target − S below are then exact in float.
  auto vc = [&] { return 1.0f + float(m20(rng)) * 0x1p-20f; };
  auto sc = [&] { return 1.0f + float(m23(rng)) * 0x1p-23f; };
  const int n = 4000;
  int hits = 0, rounded_edge = 0, rounded_t = 0;
  for (int i = 0; i < n; ++i) {
    const V<float> v0{vc(), vc(), vc()}, v1{vc(), vc(), vc()}, v2{vc(), vc(), vc()};
    // The target on edge v0v2 (u = 0), v0v1 (v = 0) or v1v2 (w = 0), at an eighth of the way:
    // A + (k/8)(B − A) is exact (B − A by Sterbenz, then at most 23 bits on the 2^-23 grid).
    const int e = which(rng);
    const V<float>& A = e == 2 ? v1 : v0;
    const V<float>& B = e == 1 ? v1 : v2;
    const float k = float(eighth(rng)) / 8.0f;
    const V<float> target{A.x + k * (B.x - A.x), A.y + k * (B.y - A.y), A.z + k * (B.z - A.z)};
    V<float> S{sc(), sc(), sc()};
    if (i % 2) {  // next to the target, on the 2^-23 grid (exact: both in [1, 2))
      S = {target.x + float(near(rng)) * 0x1p-23f, target.y + float(near(rng)) * 0x1p-23f,
           target.z + float(near(rng)) * 0x1p-23f};
    }
    const V<float> D{target.x - S.x, target.y - S.y, target.z - S.z};  // exact: Sterbenz
    rtri::ray<float> r{S, D};
    if (i % 4 < 2) r.tmax = 1.0f;  // t exactly at the interval's end; otherwise tmax = +inf
    const auto h = both<exact>(r, v0, v1, v2);
    hits += h.hit;
    if (h.hit) {
      EXPECT_EQ(h.t, 1.0f) << show_case(r, v0, v1, v2);
      if (e == 0) {
        EXPECT_EQ(h.u, 0.0f) << show_case(r, v0, v1, v2);
      }
      if (e == 1) {
        EXPECT_EQ(h.v, 0.0f) << show_case(r, v0, v1, v2);
      }
    }
    // The filter's own evaluation (in double) of the values that are exactly 0 and exactly det.
    const auto kd = terms_in_double(r, v0, v1, v2);
    const double zero = e == 0 ? kd.nu : e == 1 ? kd.nv : (kd.det - kd.nu) - kd.nv;
    rounded_edge += zero != 0.0;
    rounded_t += kd.nt != kd.det;
  }
  EXPECT_EQ(hits, n);
  // The test has teeth only if the double evaluation rounds on many of the cases.
  EXPECT_GE(rounded_edge, n / 4) << "edge values exactly 0 computed as non-zero";
  EXPECT_GE(rounded_t, n / 4) << "t·det exactly det computed otherwise";
}

// The mixed-sign test (proofs/06-exact.md § 6.2, Lemma M) takes a miss when one edge value is
// certified negative and one positive, and w·det's certificate needs w·det's own bound Bw. Far
// triangles seen from the world origin through a vertex (t exactly at tmin in the first case):
// two edge values are exactly 0 and the third equals det, but the double evaluation rounds the
// zeros to non-zero values. Their errors exceed det's bound Bd of the second tier (the
// max-norm filter, which decides far triangles: there Bd is far below Bw, while Bu, from the
// long b, is not). Found by helper-20's harness on a copy of the header with Bd in place of Bw
// in that test, which reported misses (the first case under -ffp-contract=fast, the others with
// contraction off); this test fails on that copy in both (and passes with Bu in place of Bw).
TEST(ExactModeFloatFilter, AFarTriangleSeenThroughItsVertexIsAHitWhateverTheRoundingOfTheEdgeValues) {
  struct vertex_case {
    rtri::ray<float> r;
    V<float> v0, v1, v2;
    float t, u, v;
  };
  const float inf = std::numeric_limits<float>::infinity();
  const vertex_case cases[] = {
      // Through v2 = 2·D at t = 2 = tmin (10^5 from the origin).
      {{{0, 0, 0},
        {0x1.2853e8p+13f /* 9482.48828 */, -0x1.df944ap+15f /* -61386.1445 */,
         0x1.43ab5p+15f /* 41429.6562 */},
        2.0f, inf},
       {0x1.2852c4p+14f /* 18964.6914 */, -0x1.df9418p+16f /* -122772.094 */,
        0x1.43ab6ep+16f /* 82859.4297 */},
       {0x1.28530ap+14f /* 18964.7598 */, -0x1.df943ep+16f /* -122772.242 */,
        0x1.43ab4ap+16f /* 82859.2891 */},
       {0x1.2853e8p+14f /* 18964.9766 */, -0x1.df944ap+16f /* -122772.289 */,
        0x1.43ab5p+16f /* 82859.3125 */},
       2.0f, 0.0f, 1.0f},
      // Through v2 = 2^-33·D (a triangle about 2^-74 from the origin and 2^-95 across).
      {{{0, 0, 0},
        {-0x1.e2ee38p-42f /* -4.28928486e-13 */, -0x1.5b47d6p-44f /* -7.71117857e-14 */,
         -0x1.8fe92ap-48f /* -5.54987718e-15 */}},
       {-0x1.e2ee32p-75f /* -4.99338382e-23 */, -0x1.5b47ep-77f /* -8.97699729e-24 */,
        -0x1.8fe828p-81f /* -6.46084378e-25 */},
       {-0x1.e2ee3cp-75f /* -4.9933854e-23 */, -0x1.5b47dap-77f /* -8.97699492e-24 */,
        -0x1.8fea52p-81f /* -6.46098035e-25 */},
       {-0x1.e2ee38p-75f /* -4.99338477e-23 */, -0x1.5b47d6p-77f /* -8.97699334e-24 */,
        -0x1.8fe92ap-81f /* -6.46090739e-25 */},
       0x1p-33f, 0.0f, 1.0f},
      // Through v1 = D at t = 1.
      {{{0, 0, 0},
        {-0x1.2c36a2p+16f /* -76854.6328 */, -0x1.91d3d2p+13f /* -12858.4775 */,
         -0x1.30b404p+11f /* -2437.62549 */},
        0.0f, inf},
       {-0x1.2c3672p+16f /* -76854.4453 */, -0x1.91d58ep+13f /* -12858.6943 */,
        -0x1.30ae5cp+11f /* -2437.44873 */},
       {-0x1.2c36a2p+16f /* -76854.6328 */, -0x1.91d3d2p+13f /* -12858.4775 */,
        -0x1.30b404p+11f /* -2437.62549 */},
       {-0x1.2c369ep+16f /* -76854.6172 */, -0x1.91d43ap+13f /* -12858.5283 */,
        -0x1.30ae9ep+11f /* -2437.45679 */},
       1.0f, 1.0f, 0.0f},
  };
  int rounded = 0;
  for (const vertex_case& c : cases) {
    const auto h = both<exact>(c.r, c.v0, c.v1, c.v2);
    ASSERT_TRUE(h.hit) << show_case(c.r, c.v0, c.v1, c.v2);
    EXPECT_EQ(h.t, c.t) << show(h);
    EXPECT_EQ(h.u, c.u) << show(h);
    EXPECT_EQ(h.v, c.v) << show(h);
    // The filter's evaluation (in double) of the two edge values that are exactly 0.
    const auto kd = terms_in_double(c.r, c.v0, c.v1, c.v2);
    const double nw = (kd.det - kd.nu) - kd.nv;
    rounded += (c.u == 0.0f ? kd.nu : kd.nv) != 0.0 || nw != 0.0;
  }
  // The test has teeth only if the double evaluation rounds: the second and third cases do in
  // every build (measured: GCC -O0, -O2, -O3 with contraction fast and off, Clang -O0 and -O3),
  // the first only where the compiler contracts to FMA.
  EXPECT_GE(rounded, 2) << "edge values exactly 0 computed exactly: the cases test nothing";
}

// ---- edges::unique: each crossing counts once ----------------------------------------------

template <class T>
struct mesh {
  std::vector<V<T>> p;
  std::vector<std::array<int, 3>> f;  // counter-clockwise seen from outside
};

// The closed surface of a set of unit voxels: squares between filled and empty cells, two
// triangles each, wound outwards. Non-convex for the shapes below, with many coplanar faces.
template <class T>
mesh<T> voxels(const std::vector<std::array<int, 3>>& cells) {
  auto filled = [&](int x, int y, int z) {
    for (auto& c : cells)
      if (c[0] == x && c[1] == y && c[2] == z) return true;
    return false;
  };
  mesh<T> m;
  auto quad = [&](V<T> a, V<T> b, V<T> c, V<T> d) {  // a b c d counter-clockwise
    const int i = static_cast<int>(m.p.size());
    m.p.insert(m.p.end(), {a, b, c, d});
    m.f.push_back({i, i + 1, i + 2});
    m.f.push_back({i, i + 2, i + 3});
  };
  for (auto& c : cells) {
    const T x = T(c[0]), y = T(c[1]), z = T(c[2]);
    if (!filled(c[0] + 1, c[1], c[2])) quad({x + 1, y, z}, {x + 1, y + 1, z}, {x + 1, y + 1, z + 1}, {x + 1, y, z + 1});
    if (!filled(c[0] - 1, c[1], c[2])) quad({x, y, z}, {x, y, z + 1}, {x, y + 1, z + 1}, {x, y + 1, z});
    if (!filled(c[0], c[1] + 1, c[2])) quad({x, y + 1, z}, {x, y + 1, z + 1}, {x + 1, y + 1, z + 1}, {x + 1, y + 1, z});
    if (!filled(c[0], c[1] - 1, c[2])) quad({x, y, z}, {x + 1, y, z}, {x + 1, y, z + 1}, {x, y, z + 1});
    if (!filled(c[0], c[1], c[2] + 1)) quad({x, y, z + 1}, {x + 1, y, z + 1}, {x + 1, y + 1, z + 1}, {x, y + 1, z + 1});
    if (!filled(c[0], c[1], c[2] - 1)) quad({x, y, z}, {x, y + 1, z}, {x + 1, y + 1, z}, {x + 1, y, z});
  }
  return m;
}

template <class T>
mesh<T> octahedron() {
  mesh<T> m;
  m.p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

// Crossings of the ray with the mesh: the number of hits and their signed sum (det > 0 counts
// +1: the ray enters against the outward normal).
template <class O, class T>
std::pair<int, int> crossings(const mesh<T>& m, const rtri::ray<T>& r) {
  int n = 0, signed_sum = 0;
  for (auto& f : m.f) {
    const auto h = rtri::intersect<O>(r, m.p[f[0]], m.p[f[1]], m.p[f[2]]);
    if (h.hit) {
      ++n;
      signed_sum += rtri::terms_of(r, m.p[f[0]], m.p[f[1]], m.p[f[2]]).det > 0 ? 1 : -1;
    }
  }
  return {n, signed_sum};
}

TYPED_TEST(ExactMode, UniqueEdgesGiveOneHitFromInsideAConvexMesh) {
  using T = TypeParam;
  const mesh<T> m = octahedron<T>();
  // From the centre towards every vertex, every edge midpoint, every face centroid, and
  // directions on a small integer grid (through vertices and along edges' planes).
  std::vector<V<T>> dirs;
  for (int x = -2; x <= 2; ++x)
    for (int y = -2; y <= 2; ++y)
      for (int z = -2; z <= 2; ++z)
        if (x || y || z) dirs.push_back({T(x), T(y), T(z)});
  int closed_multi = 0;
  for (const V<T>& origin : {V<T>{0, 0, 0}, V<T>{T(0.25), 0, 0}, V<T>{0, T(-0.125), T(0.25)}}) {
    for (const V<T>& d : dirs) {
      const rtri::ray<T> r{origin, d};
      const auto [n, s] = crossings<exact_unique>(m, r);
      EXPECT_EQ(n, 1) << show(r);
      EXPECT_EQ(s, -1) << "leaving: the ray goes with the outward normal " << show(r);
      closed_multi += crossings<exact>(m, r).first > 1;
    }
  }
  // The closed triangle counts vertex and edge crossings several times: that is what unique fixes.
  EXPECT_GT(closed_multi, 0);
}

// The meshes of the watertight tests (tests/support/meshes.hpp): an icosphere of 1280 faces, the
// same with every shared vertex perturbed, and a torus. From points inside, a ray is aimed at the
// midpoint of every edge (rounded to T: on the edge or a hair to either side) and at every
// vertex: with edges::unique it must cross a convex closed mesh exactly once, and any closed
// mesh an odd number of times — grazing rays included, since the perturbed ray of the tie-break
// either crosses the surface or does not.
template <class O, class T>
int mesh_crossings(const rtri_test::mesh<T>& m, const rtri::ray<T>& r) {
  int n = 0;
  for (const auto& f : m.faces) n += rtri::intersect<O>(r, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]).hit;
  return n;
}
template <class T>
void expect_crossings_from_inside(const char* name, const rtri_test::mesh<T>& m,
                                  const std::vector<V<T>>& inside, bool convex) {
  const auto edges = rtri_test::edges_of(m);
  long rays = 0, bad = 0, closed_multi = 0;
  std::string first;
  auto check = [&](const V<T>& S, const V<T>& target) {
    const rtri::ray<T> r{S, {target.x - S.x, target.y - S.y, target.z - S.z}};
    const int n = mesh_crossings<exact_unique>(m, r);
    ++rays;
    const bool ok = convex ? n == 1 : n % 2 == 1;
    if (!ok && bad++ == 0) first = show(r) + ": " + std::to_string(n) + " crossings";
    closed_multi += convex && mesh_crossings<exact>(m, r) > 1;
  };
  for (const V<T>& S : inside) {
    for (std::size_t e = 0; e < edges.size(); e += 2) {  // every other edge: O(rays · faces)
      const V<T>& a = m.vertices[edges[e].a];
      const V<T>& b = m.vertices[edges[e].b];
      check(S, V<T>{(a.x + b.x) / T(2), (a.y + b.y) / T(2), (a.z + b.z) / T(2)});
    }
    for (std::size_t v = 0; v < m.vertices.size(); v += 2) check(S, m.vertices[v]);
  }
  EXPECT_GT(rays, 1000) << name;
  EXPECT_EQ(bad, 0) << name << ": " << bad << " of " << rays << " rays; first: " << first;
  // The closed triangle counts a ray through a vertex or along an edge several times.
  if (convex) {
    EXPECT_GT(closed_multi, 0) << name;
  }
}

TYPED_TEST(ExactMode, UniqueEdgesGiveOneHitFromInsideAnIcosphereAimedAtEveryEdgeAndVertex) {
  using T = TypeParam;
  const std::vector<V<T>> inside{{0, 0, 0}, {T(0.3), T(-0.2), T(0.1)}, {T(-0.41), T(0.13), T(-0.27)}};
  expect_crossings_from_inside("icosphere(3)", rtri_test::icosphere<T>(3), inside, true);
  expect_crossings_from_inside("perturbed icosphere(3)", rtri_test::perturb(rtri_test::icosphere<T>(3), 42),
                               inside, true);
}

TYPED_TEST(ExactMode, UniqueEdgesGiveAnOddCountFromInsideATorusAimedAtEveryEdgeAndVertex) {
  using T = TypeParam;
  const std::vector<V<T>> inside{{1, 0, 0}, {T(-0.1), T(0.93), T(0.05)}};
  expect_crossings_from_inside("torus", rtri_test::torus<T>(1, 0.4, 32, 16), inside, false);
}

TYPED_TEST(ExactMode, UniqueEdgesGiveTheRightParityOnANonConvexMesh) {
  using T = TypeParam;
  // An L of three voxels plus a tower: coplanar faces, reflex edges, shared vertices of many faces.
  const mesh<T> m = voxels<T>({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 2}});
  std::vector<V<T>> dirs;
  for (int x = -2; x <= 2; ++x)
    for (int y = -2; y <= 2; ++y)
      for (int z = -2; z <= 2; ++z)
        if (x || y || z) dirs.push_back({T(x), T(y), T(z)});
  // Inside points: voxel centres, and points on interior planes (z = 1 between stacked voxels,
  // from which rays run inside face planes of the neighbouring voxels).
  const std::vector<V<T>> inside = {{T(0.5), T(0.5), T(0.5)}, {T(1.5), T(0.5), T(0.5)},
                                    {T(0.5), T(0.5), T(1)},   {T(0.5), T(0.5), T(2.5)},
                                    {T(1), T(0.5), T(0.5)},   {T(0.5), T(1), T(0.5)}};
  const std::vector<V<T>> outside = {{T(1.5), T(0.5), T(1.5)}, {T(1.5), T(1.5), T(0.5)},
                                     {T(-1), T(-1), T(-1)},    {T(1.25), T(1.25), T(1.25)},
                                     {T(3.5), T(1.5), T(0.5)}};
  int rays = 0;
  for (const V<T>& o : inside)
    for (const V<T>& d : dirs) {
      const auto [n, s] = crossings<exact_unique>(m, rtri::ray<T>{o, d});
      EXPECT_EQ(n % 2, 1) << "inside " << show(o) << " dir " << show(d) << " hits " << n;
      EXPECT_EQ(s, -1) << "winding number, inside " << show(o) << " dir " << show(d);
      ++rays;
    }
  for (const V<T>& o : outside)
    for (const V<T>& d : dirs) {
      const auto [n, s] = crossings<exact_unique>(m, rtri::ray<T>{o, d});
      EXPECT_EQ(n % 2, 0) << "outside " << show(o) << " dir " << show(d) << " hits " << n;
      EXPECT_EQ(s, 0) << "winding number, outside " << show(o) << " dir " << show(d);
      ++rays;
    }
  EXPECT_EQ(rays, 124 * 11);
}

TYPED_TEST(ExactMode, UniqueEdgesCountASharedEdgeOnceOnPerturbedVertices) {
  using T = TypeParam;
  // Two triangles sharing the edge (p, q), with coordinates that are not small integers; rays
  // aimed at points of the shared edge that are exactly representable (p + k·(q − p)/8 when
  // q − p is exact).
  std::mt19937 g(3);
  std::uniform_real_distribution<double> U(-1, 1);
  int aimed = 0;
  for (int i = 0; i < 300; ++i) {
    const V<T> p{T(std::ldexp(std::round(U(g) * 64), -6)), T(std::ldexp(std::round(U(g) * 64), -6)), T(0.5)};
    const V<T> q{T(p.x + 0.75), T(p.y + 0.25), T(0.5)};
    const V<T> a{T(p.x + 0.1 + U(g) * 0.01), T(p.y - 1), T(0.5 + U(g) * 0.3)};
    const V<T> b{T(p.x - 0.3), T(p.y + 1), T(0.5 + U(g) * 0.3)};
    const int k = 1 + i % 7;
    const V<T> target{p.x + T(k) * (q.x - p.x) / 8, p.y + T(k) * (q.y - p.y) / 8, T(0.5)};
    const rtri::ray<T> r{{T(U(g)), T(U(g)), 3}, {}};
    rtri::ray<T> aim = r;
    aim.dir = {target.x - r.origin.x, target.y - r.origin.y, target.z - r.origin.z};
    // Triangles (p, q, a) and (q, p, b): consistently oriented, sharing p-q in opposite order.
    const int n = rtri::intersect<exact_unique>(aim, p, q, a).hit + rtri::intersect<exact_unique>(aim, q, p, b).hit;
    EXPECT_EQ(n, 1) << show(aim) << "\n p " << show(p) << " q " << show(q);
    ++aimed;
  }
  EXPECT_EQ(aimed, 300);
}

}  // namespace

namespace {
// The exact path rounds a quotient by checking a candidate exactly against the two midpoints
// around it and moving it one ulp at a time (rtri::detail::dy_quotient_check_from). Its candidate
// is almost always right, so the moves, the renormalisation across a binade and the give-up
// after too many moves are exercised here with candidates placed wrong on purpose. Reference:
// for float operands, (float)((double)a / (double)b) is the correctly rounded float quotient
// (53 ≥ 2·24 + 2: rounding first to double is innocuous for division).
using big = rtri::detail::dyadic<rtri::detail::exact_limbs<float>>;
struct candidate {
  std::uint64_t m;
  int k;
};
candidate split(float x) {  // x = m·2^k, 2^23 ≤ m < 2^24 (x normal, positive)
  int e = 0;
  const float f = std::frexp(x, &e);
  return {static_cast<std::uint64_t>(std::ldexp(f, 24)), e - 24};
}
float step_ulps(float x, int n) {
  for (; n > 0; --n) x = std::nextafter(x, std::numeric_limits<float>::infinity());
  for (; n < 0; ++n) x = std::nextafter(x, 0.0f);
  return x;
}
}  // namespace

TEST(ExactQuotientCheck, MovesAWrongCandidateToTheCorrectlyRoundedQuotient) {
  // Quotients inside a binade, just above a power of two and just below one (where the spacing
  // below halves), positive and negative.
  const std::pair<float, float> cases[] = {
      {1.0f, 3.0f},        {0x1.fffffep-1f, 1.0f}, {1.0f, 0x1.fffffep-1f}, {0x1.000002p+0f, 1.0f},
      {-7.0f, 0x1.8p+3f},  {0x1.234566p+60f, 0x1.fffffcp-40f},            {1.0f, 0x1.000002p+0f},
      {0x1.fffffep+0f, 0x1.000002p+0f}};
  int moves = 0;
  for (const auto& [a, b] : cases) {
    const float want = static_cast<float>(double(a) / double(b));
    big num, den;
    rtri::detail::dy_set(num, a);
    rtri::detail::dy_set(den, b);
    for (int off = -3; off <= 3; ++off) {
      const float c = step_ulps(std::fabs(want), off);
      const candidate cd = split(c);
      float r = 0;
      const bool ok = rtri::detail::dy_quotient_check_from(num, den, cd.m, cd.k, 4, r);
      EXPECT_TRUE(ok && r == want) << show(a) << " / " << show(b) << ", candidate " << show(c)
                                   << " (" << off << " ulps): got " << show(r) << ", want " << show(want);
      moves += off != 0;
    }
  }
  EXPECT_GT(moves, 0);
}

TEST(ExactQuotientCheck, GivesUpWhenTheCandidateIsTooFarAndRenormalisesAnOverflowedSignificand) {
  big num, den;
  rtri::detail::dy_set(num, 1.0f);
  rtri::detail::dy_set(den, 3.0f);
  const float want = static_cast<float>(1.0 / 3.0);
  float r = 0;
  // Four moves are allowed; a candidate five ulps off is not reached: the caller then divides.
  const candidate far = split(step_ulps(want, 5));
  EXPECT_FALSE(rtri::detail::dy_quotient_check_from(num, den, far.m, far.k, 4, r));
  // m = 2^24 (a significand rounded up past its binade) is the same value as 2^23·2^(k+1).
  rtri::detail::dy_set(num, 0x1p-1f);
  rtri::detail::dy_set(den, 1.0f);
  EXPECT_TRUE(rtri::detail::dy_quotient_check_from(num, den, std::uint64_t(1) << 24, -25, 4, r));
  EXPECT_EQ(r, 0x1p-1f);
}
