// Unit tests of mode::watertight: agreement with fast mode where both are accurate, culling and
// the axis swap, the closed triangle, the conservative interval, bad input, the exact signs of
// the edge functions, and the claim itself: no ray passes between triangles that share vertices.
// Each test is one claim of the header's documentation (MODE WATERTIGHT) or of
// proofs/05-watertight.md, named after it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/multiprecision/cpp_int.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "meshes.hpp"
#include "rtri.hpp"
#include "inputs.hpp"
#include "show.hpp"

namespace {

using rtri_test::PrecisionName;
using rtri_test::show;
using rtri_test::slot;
using rtri_test::specials;
using rtri_test::show_case;

template <class T>
using V = rtri::vec3<T>;

struct wt : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::watertight;
};
struct wt_back : wt {
  static constexpr rtri::cull cull = rtri::cull::back;
};
struct wt_front : wt {
  static constexpr rtri::cull cull = rtri::cull::front;
};
struct wt_no_bary : wt {
  static constexpr bool barycentrics = false;
};
struct wt_trusting : wt {
  static constexpr bool reject_nonfinite = false;
};
struct wt_eps_none : wt {
  static constexpr rtri::epsilon epsilon = rtri::epsilon::none;
};
struct wt_eps_absolute_big : wt {
  static constexpr rtri::epsilon epsilon = rtri::epsilon::absolute;
  static constexpr double absolute_epsilon = 1e3;
};
struct wt_lean : wt {
  static constexpr rtri::cull cull = rtri::cull::back;
  static constexpr bool barycentrics = false;
  static constexpr bool reject_nonfinite = false;
};

template <class T>
class Watertight : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Watertight, Precisions, PrecisionName);

// The worked example: S = (2,1,1), D = (2,1,0), v0 = (5,-2,3), e0 = (-1,6,-1), e1 = (1,2,-5).
template <class T>
struct worked {
  rtri::ray<T> r{{2, 1, 1}, {2, 1, 0}};
  V<T> v0{5, -2, 3};
  V<T> v1{4, 4, 2};
  V<T> v2{6, 0, -2};
};

template <class T>
bool within_ulps(T got, T want, int ulps) {
  T lo = want, hi = want;
  for (int i = 0; i < ulps; ++i) {
    lo = std::nextafter(lo, -std::numeric_limits<T>::infinity());
    hi = std::nextafter(hi, std::numeric_limits<T>::infinity());
  }
  return got >= lo && got <= hi;
}

template <class T>
V<T> add(const V<T>& a, const V<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
V<T> minus(const V<T>& a, const V<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

// ---- The worked example and agreement with fast mode ------------------------------------------

TYPED_TEST(Watertight, WorkedExampleHitsWithFastModesTUVWithinOneUlp) {
  using T = TypeParam;
  worked<T> w;
  const auto f = rtri::intersect(w.r, w.v0, w.v1, w.v2);
  const auto h = rtri::intersect<wt>(w.r, w.v0, w.v1, w.v2);
  ASSERT_TRUE(h.hit) << show(h);
  ASSERT_TRUE(f.hit) << show(f);
  EXPECT_TRUE(within_ulps(h.t, f.t, 1)) << show(h.t) << " vs fast " << show(f.t);
  EXPECT_TRUE(within_ulps(h.u, f.u, 1)) << show(h.u) << " vs fast " << show(f.u);
  EXPECT_TRUE(within_ulps(h.v, f.v, 1)) << show(h.v) << " vs fast " << show(f.v);
  // and of the exact values t = 41/31, u = 39/62, v = 17/62
  EXPECT_TRUE(within_ulps(h.t, T(41) / T(31), 1)) << show(h.t);
  EXPECT_TRUE(within_ulps(h.u, T(39) / T(62), 1)) << show(h.u);
  EXPECT_TRUE(within_ulps(h.v, T(17) / T(62), 1)) << show(h.v);
}

/// Well-shaped triangles (jittered equilateral, circumradius ~1, random plane), rays from 2..4
/// units away at a random interior point (barycentrics in [0.1, 0.8]), at least 60° from grazing.
template <class T>
struct typical_case {
  rtri::ray<T> r;
  V<T> a, b, c;
};
template <class T>
std::vector<typical_case<T>> typical_cases(int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  auto u = [&] {
    return static_cast<double>(static_cast<std::int64_t>(g() >> 11) - (1LL << 52)) * 0x1p-52;
  };
  std::vector<typical_case<T>> out;
  while (static_cast<int>(out.size()) < n) {
    double nz[3] = {u(), u(), u()};
    const double nn = std::sqrt(nz[0] * nz[0] + nz[1] * nz[1] + nz[2] * nz[2]);
    if (nn < 0.1) continue;
    for (double& q : nz) q /= nn;
    double t1[3] = {-nz[1], nz[0], 0};
    if (std::fabs(nz[2]) > 0.9) t1[0] = 0, t1[1] = -nz[2], t1[2] = nz[1];
    const double n1 = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
    for (double& q : t1) q /= n1;
    const double t2[3] = {nz[1] * t1[2] - nz[2] * t1[1], nz[2] * t1[0] - nz[0] * t1[2],
                          nz[0] * t1[1] - nz[1] * t1[0]};
    const double ctr[3] = {0.3 * u(), 0.3 * u(), 0.3 * u()};
    V<T> vs[3];
    for (int k = 0; k < 3; ++k) {
      const double ang = 2.0943951023931953 * k;
      const double x = std::cos(ang) + 0.1 * u(), y = std::sin(ang) + 0.1 * u();
      vs[k] = {T(ctr[0] + x * t1[0] + y * t2[0]), T(ctr[1] + x * t1[1] + y * t2[1]),
               T(ctr[2] + x * t1[2] + y * t2[2])};
    }
    const double bu = 0.1 + 0.35 * (u() + 1), bv = 0.1 + 0.35 * (u() + 1);
    if (bu + bv > 0.9) continue;
    const V<T>& a = vs[0];
    const V<T>& b = vs[1];
    const V<T>& c = vs[2];
    const double p[3] = {a.x + bu * (b.x - a.x) + bv * (c.x - a.x),
                         a.y + bu * (b.y - a.y) + bv * (c.y - a.y),
                         a.z + bu * (b.z - a.z) + bv * (c.z - a.z)};
    const double dist = 3 + u();
    const double dir[3] = {nz[0] + 0.5 * u(), nz[1] + 0.5 * u(), nz[2] + 0.5 * u()};
    const double dn = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    if (std::fabs(dir[0] * nz[0] + dir[1] * nz[1] + dir[2] * nz[2]) < 0.5 * dn) continue;
    const V<T> o{T(p[0] + dist * dir[0] / dn), T(p[1] + dist * dir[1] / dn),
                 T(p[2] + dist * dir[2] / dn)};
    out.push_back({{o, {T(p[0] - o.x), T(p[1] - o.y), T(p[2] - o.z)}}, a, b, c});
  }
  return out;
}

TYPED_TEST(Watertight, TypicalRaysHitAsInFastModeWithTWithin8UlpsAndUVWithin16Epsilon) {
  using T = TypeParam;
  const T eps = std::numeric_limits<T>::epsilon();
  for (const auto& k : typical_cases<T>(5000, 11)) {
    for (int winding = 0; winding < 2; ++winding) {
      const V<T>& b = winding ? k.c : k.b;
      const V<T>& c = winding ? k.b : k.c;
      const auto f = rtri::intersect(k.r, k.a, b, c);
      const auto h = rtri::intersect<wt>(k.r, k.a, b, c);
      ASSERT_TRUE(f.hit) << show_case(k.r, k.a, b, c);
      ASSERT_TRUE(h.hit) << show_case(k.r, k.a, b, c);
      EXPECT_TRUE(within_ulps(h.t, f.t, 8)) << show(h.t) << " vs " << show(f.t) << "\n"
                                            << show_case(k.r, k.a, b, c);
      EXPECT_LE(std::fabs(h.u - f.u), 16 * eps) << show(h.u) << " vs " << show(f.u);
      EXPECT_LE(std::fabs(h.v - f.v), 16 * eps) << show(h.v) << " vs " << show(f.v);
    }
  }
}

TYPED_TEST(Watertight, MissesAwayFromTheTriangleAgreeWithFastMode) {
  using T = TypeParam;
  // The typical rays, re-aimed 20% of the triangle's size beyond an edge: clearly outside.
  int checked = 0;
  for (const auto& k : typical_cases<T>(2000, 12)) {
    const V<T> mid{(k.b.x + k.c.x) / 2, (k.b.y + k.c.y) / 2, (k.b.z + k.c.z) / 2};
    const V<T> out = add(
        mid, V<T>{T(0.2) * (mid.x - k.a.x), T(0.2) * (mid.y - k.a.y), T(0.2) * (mid.z - k.a.z)});
    const rtri::ray<T> r{k.r.origin, minus(out, k.r.origin)};
    EXPECT_FALSE(rtri::intersect(r, k.a, k.b, k.c).hit) << show_case(r, k.a, k.b, k.c);
    EXPECT_FALSE(rtri::intersect<wt>(r, k.a, k.b, k.c).hit) << show_case(r, k.a, k.b, k.c);
    ++checked;
  }
  EXPECT_EQ(checked, 2000);
}

// ---- Culling, winding and the axis swap -------------------------------------------------------

TYPED_TEST(Watertight, CullingAgreesWithFastModesDetSignOnBothWindingsAndEveryAxis) {
  using T = TypeParam;
  // Typical rays, turned so that each of ±x, ±y, ±z is the dominant axis of D (coordinates
  // permuted and negated: the geometry stays typical).
  int front = 0, back = 0;
  for (const auto& k0 : typical_cases<T>(600, 13)) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int s = -1; s <= 1; s += 2) {
        auto tf = [&](const V<T>& p) {
          const T c[3] = {p.x, p.y, p.z};
          return V<T>{T(s) * c[axis], c[(axis + 1) % 3], c[(axis + 2) % 3]};
        };
        rtri::ray<T> r{tf(k0.r.origin), tf(k0.r.dir)};
        for (int winding = 0; winding < 2; ++winding) {
          const V<T> a = tf(k0.a), b = tf(winding ? k0.c : k0.b), c = tf(winding ? k0.b : k0.c);
          const T det = rtri::terms_of(r, a, b, c).det;
          ASSERT_NE(det, T(0));
          (det > 0 ? front : back)++;
          EXPECT_EQ(rtri::intersect<wt_back>(r, a, b, c).hit, det > 0) << show_case(r, a, b, c);
          EXPECT_EQ(rtri::intersect<wt_front>(r, a, b, c).hit, det < 0) << show_case(r, a, b, c);
          EXPECT_TRUE(rtri::intersect<wt>(r, a, b, c).hit) << show_case(r, a, b, c);
        }
      }
    }
  }
  EXPECT_GT(front, 1000);
  EXPECT_GT(back, 1000);
}

TYPED_TEST(Watertight, ANegativeDominantComponentKeepsTheCullingSide) {
  using T = TypeParam;
  // Counter-clockwise seen from +z: the normal (v1 − v0) × (v2 − v0) is +z. A ray travelling
  // towards −z comes against the normal: front-facing. Its dominant component D.z is negative;
  // without the swap of kx and ky the 2D winding, and so the culling side, would be reversed.
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const rtri::ray<T> down{{T(0.25), T(0.25), 1}, {T(0.01), T(-0.02), -1}};
  const rtri::ray<T> up{{T(0.25), T(0.25), -1}, {T(0.01), T(-0.02), 1}};
  ASSERT_GT(rtri::terms_of(down, a, b, c).det, T(0));
  ASSERT_LT(rtri::terms_of(up, a, b, c).det, T(0));
  EXPECT_TRUE(rtri::intersect<wt_back>(down, a, b, c).hit);
  EXPECT_FALSE(rtri::intersect<wt_front>(down, a, b, c).hit);
  EXPECT_FALSE(rtri::intersect<wt_back>(up, a, b, c).hit);
  EXPECT_TRUE(rtri::intersect<wt_front>(up, a, b, c).hit);
  // The same with x and then y dominant and negative (the triangle turned to face them).
  const V<T> ax{0, 0, 0}, bx{0, 1, 0}, cx{0, 0, 1};  // normal +x
  const rtri::ray<T> west{{1, T(0.25), T(0.25)}, {-1, T(0.03), T(0.01)}};
  EXPECT_TRUE(rtri::intersect<wt_back>(west, ax, bx, cx).hit);
  EXPECT_FALSE(rtri::intersect<wt_back>(west, ax, cx, bx).hit);
  const V<T> ay{0, 0, 0}, by{0, 0, 1}, cy{1, 0, 0};  // normal +y
  const rtri::ray<T> south{{T(0.25), 1, T(0.25)}, {T(-0.01), -1, T(0.02)}};
  EXPECT_TRUE(rtri::intersect<wt_back>(south, ay, by, cy).hit);
  EXPECT_FALSE(rtri::intersect<wt_back>(south, ay, cy, by).hit);
}

TYPED_TEST(Watertight, CullNoneKeepsBothWindingsAndSwapsUV) {
  using T = TypeParam;
  worked<T> w;
  const auto a = rtri::intersect<wt>(w.r, w.v0, w.v1, w.v2);
  const auto b = rtri::intersect<wt>(w.r, w.v0, w.v2, w.v1);
  ASSERT_TRUE(a.hit);
  ASSERT_TRUE(b.hit);
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.u, b.v);
  EXPECT_EQ(a.v, b.u);
}

// ---- The closed triangle ----------------------------------------------------------------------

template <class T>
rtri::ray<T> down_at(T x, T y) {
  return {{x, y, 1}, {0, 0, -1}};
}

TYPED_TEST(Watertight, VerticesAndEdgePointsAreHitsWithExactTUV) {
  using T = TypeParam;
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  for (auto [x, y] : std::vector<std::pair<T, T>>{{0, 0},
                                                  {1, 0},
                                                  {0, 1},
                                                  {T(0.5), 0},
                                                  {0, T(0.5)},
                                                  {T(0.5), T(0.5)},
                                                  {T(0.25), T(0.75)}}) {
    const auto h = rtri::intersect<wt>(down_at(x, y), a, b, c);
    EXPECT_TRUE(h.hit) << show(x) << " " << show(y);
    EXPECT_EQ(h.t, T(1));
    EXPECT_EQ(h.u, x);
    EXPECT_EQ(h.v, y);
  }
}

// A zero edge function's sign depends on the evaluation order (which product is rounded, which
// coordinate pair is exchanged for a negative dominant component), not on the geometry; the
// kernel reports every zero output as +0.
TYPED_TEST(Watertight, AZeroTUOrVIsReportedAsPlusZero) {
  using T = TypeParam;
  auto expect_plus_zeros = [](const rtri::ray<T>& r, const V<T>& a, const V<T>& b, const V<T>& c) {
    const auto h = rtri::intersect<wt>(r, a, b, c);
    ASSERT_TRUE(h.hit) << show_case(r, a, b, c);
    for (T x : {h.t, h.u, h.v}) {
      if (x == T(0)) {
        EXPECT_FALSE(std::signbit(x)) << show(x) << " in " << show_case(r, a, b, c);
      }
    }
  };
  // Vertices and edge points, t = 1, and origins on the triangle, t = 0, seen along each of the
  // six signed axes (the triangle's coordinates rotated with the ray's).
  const T pts[][2] = {
      {0, 0}, {1, 0}, {0, 1}, {T(0.5), 0}, {0, T(0.5)}, {T(0.5), T(0.5)}, {T(0.25), T(0.25)}};
  for (int axis = 0; axis < 3; ++axis)
    for (T s : {T(1), T(-1)})
      for (const auto& p : pts)
        for (T h : {T(1), T(0)}) {
          auto rot = [&](T x, T y, T z) {
            return axis == 0 ? V<T>{z, x, y} : (axis == 1 ? V<T>{y, z, x} : V<T>{x, y, z});
          };
          const rtri::ray<T> r{rot(p[0], p[1], s * h), rot(0, 0, -s)};
          expect_plus_zeros(r, rot(0, 0, 0), rot(1, 0, 0), rot(0, 1, 0));
        }
  // Float cases of the boundary family, where the point is on an edge after the float
  // translation (in double it is not: a miss), and where the previous kernel reported −0 (the
  // first two: its swap of the sheared coordinates) or the unswapped evaluation times the sign
  // of D[kz] gives −0 (the third).
  if constexpr (!std::is_same_v<T, float>) return;
  expect_plus_zeros(
      {{T(0x1.1p-9), T(0x1p-12), T(-0x1.ap-10)}, {T(-0x1.cp-10), T(-0x1.6p-9), T(-0x1p-12)}},
      {T(-0x1p-11), T(0x1.8p-10), T(-0x1.4p-9)}, {T(0x1.8p-9), T(-0x1.ep-9), T(-0x1p-10)},
      {T(0x1.ap-9), T(0x1p-8), T(0x1p-11)});
  expect_plus_zeros({{T(0x1.16fap+0), T(0x1.7628p-2), T(0x1.fd1p-3)},
                     {T(-0x1.c0b4p-1), T(-0x1.3684p-1), T(-0x1.89p-7)}},
                    {T(0x1.41p-2), T(-0x1.b7p-2), T(0x1.99p-2)},
                    {T(0x1.bdp-2), T(0x1.c8p-2), T(0x1.3p-6)},
                    {T(-0x1.64p-4), T(0x1.498p-2), T(-0x1.02p-2)});
  expect_plus_zeros({{T(-0x1.db8p-5), T(0x1.59p-5), T(0x1.ca4p-4)},
                     {T(0x1.948p-4), T(-0x1.57p-6), T(-0x1.c0cp-4)}},
                    {T(0x1.9cp-7), T(0x1.fdp-5), T(0x1.a1p-4)},
                    {T(0x1.1ap-4), T(-0x1.44p-6), T(-0x1.8ep-4)},
                    {T(0x1.c4p-5), T(-0x1.398p-4), T(-0x1.d9p-4)});
}

TYPED_TEST(Watertight, APointOutsideAnEdgeByFarLessThanAnUlpIsAMiss) {
  using T = TypeParam;
  // The edge functions have exact signs, so the closed triangle is exact for these sheared
  // coordinates (no shear here): a point outside is outside, unlike in fast mode. float: the
  // smallest subnormal (its products are exact in double); double: 2^-400, within the double
  // kernel's hypothesis (H2) (non-zero sheared coordinates at least 2^-430).
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const T below0 = std::is_same_v<T, float> ? -std::numeric_limits<T>::denorm_min()
                                            : -static_cast<T>(std::ldexp(1.0, -400));
  EXPECT_FALSE(rtri::intersect<wt>(down_at(T(0.5), below0), a, b, c).hit);
  EXPECT_FALSE(rtri::intersect<wt>(down_at(below0, T(0.5)), a, b, c).hit);
  const T above_half = std::nextafter(T(0.5), T(1));
  EXPECT_FALSE(rtri::intersect<wt>(down_at(T(0.5), above_half), a, b, c).hit);
  EXPECT_TRUE(rtri::intersect<wt>(down_at(T(0.5), T(0.5)), a, b, c).hit);
}

TYPED_TEST(Watertight, DegenerateTrianglesRaysInThePlaneAndZeroDirectionsAreMisses) {
  using T = TypeParam;
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const rtri::ray<T> in_plane{{T(-1), T(0.25), 0}, {1, 0, 0}};
  EXPECT_FALSE(rtri::intersect<wt>(in_plane, a, b, c).hit);
  const rtri::ray<T> zero{{T(0.25), T(0.25), 1}, {0, 0, 0}};
  EXPECT_FALSE(rtri::intersect<wt>(zero, a, b, c).hit);
  const rtri::ray<T> r = down_at(T(0.25), T(0.25));
  EXPECT_FALSE(rtri::intersect<wt>(r, a, a, a).hit) << "a point";
  EXPECT_FALSE(rtri::intersect<wt>(r, a, b, b).hit) << "a segment";
  const V<T> mid{T(0.5), T(0.5), 0};
  EXPECT_FALSE(rtri::intersect<wt>(down_at(T(0.5), T(0.5)), b, mid, c).hit) << "collinear";
}

// ---- The interval: closed and conservative ----------------------------------------------------

TYPED_TEST(Watertight, TheIntervalIsClosed) {
  using T = TypeParam;
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  rtri::ray<T> r = down_at(T(0.25), T(0.25));  // t = 1 exactly
  r.tmin = 1;
  EXPECT_TRUE(rtri::intersect<wt>(r, a, b, c).hit) << "t == tmin";
  r.tmin = 0;
  r.tmax = 1;
  EXPECT_TRUE(rtri::intersect<wt>(r, a, b, c).hit) << "t == tmax";
  r.tmax = T(1) - T(1) / 1024;
  EXPECT_FALSE(rtri::intersect<wt>(r, a, b, c).hit) << "t beyond tmax";
  r.tmax = std::numeric_limits<T>::infinity();
  r.tmin = T(1) + T(1) / 1024;
  EXPECT_FALSE(rtri::intersect<wt>(r, a, b, c).hit) << "t below tmin";
  r.tmin = 2;
  r.tmax = 0;
  EXPECT_FALSE(rtri::intersect<wt>(r, a, b, c).hit) << "empty interval";
  r.tmin = 1;
  r.tmax = std::nextafter(T(1), T(0));
  EXPECT_FALSE(rtri::intersect<wt>(r, a, b, c).hit) << "empty interval next to t";
}

TYPED_TEST(Watertight, AHitWithinTheErrorBoundOutsideTheIntervalIsKeptAndReportedClamped) {
  using T = TypeParam;
  // The exact t of this triangle is 1; the bound E = watertight_t · max|Z| / |Dz| ≈ 10u..12u
  // (u = 2^-53) exceeds one double ulp below 1 but not one float ulp below 1.
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  rtri::ray<T> r = down_at(T(0.25), T(0.25));
  r.tmax = std::nextafter(T(1), T(0));
  const auto h = rtri::intersect<wt>(r, a, b, c);
  if constexpr (std::is_same_v<T, double>) {
    EXPECT_TRUE(h.hit) << "t_K = 1 is within E of tmax = 1 − 2^-53";
    EXPECT_EQ(h.t, r.tmax) << show(h.t);
  } else {
    EXPECT_FALSE(h.hit) << "E ≈ 1e-15 is below one float ulp";
  }
  r.tmax = std::numeric_limits<T>::infinity();
  r.tmin = std::nextafter(T(1), T(2));
  const auto g = rtri::intersect<wt>(r, a, b, c);
  if constexpr (std::is_same_v<T, double>) {
    EXPECT_TRUE(g.hit);
    EXPECT_EQ(g.t, r.tmin) << show(g.t);
  } else {
    EXPECT_FALSE(g.hit);
  }
}

TYPED_TEST(Watertight, AReportedTIsFiniteAndWithinTheInterval) {
  using T = TypeParam;
  std::mt19937_64 g(21);
  int hits = 0;
  for (const auto& k : typical_cases<T>(3000, 14)) {
    const auto free_hit = rtri::intersect<wt>(k.r, k.a, k.b, k.c);
    ASSERT_TRUE(free_hit.hit);
    rtri::ray<T> r = k.r;
    // tmin, tmax within a few ulps of the hit, either side.
    const int lo = static_cast<int>(g() % 9) - 4, hi = static_cast<int>(g() % 9) - 4;
    r.tmin = free_hit.t, r.tmax = free_hit.t;
    for (int i = 0; i < std::abs(lo); ++i) r.tmin = std::nextafter(r.tmin, lo < 0 ? T(0) : T(10));
    for (int i = 0; i < std::abs(hi); ++i) r.tmax = std::nextafter(r.tmax, hi < 0 ? T(0) : T(10));
    const auto h = rtri::intersect<wt>(r, k.a, k.b, k.c);
    if (h.hit) {
      ++hits;
      EXPECT_TRUE(std::isfinite(h.t));
      EXPECT_GE(h.t, r.tmin) << show(h.t) << " " << show(r.tmin);
      EXPECT_LE(h.t, r.tmax) << show(h.t) << " " << show(r.tmax);
    }
  }
  EXPECT_GT(hits, 100);
}

// ---- Options ----------------------------------------------------------------------------------

TYPED_TEST(Watertight, EpsilonOptionsDoNotChangeAnyResult) {
  using T = TypeParam;
  // The det test in watertight mode is det ≠ 0 exactly; epsilon and absolute_epsilon are ignored.
  for (const auto& k : typical_cases<T>(500, 15)) {
    for (T s : {T(1), T(1e-6), T(1e6)}) {
      const V<T> a{k.a.x * s, k.a.y * s, k.a.z * s}, b{k.b.x * s, k.b.y * s, k.b.z * s},
          c{k.c.x * s, k.c.y * s, k.c.z * s};
      const rtri::ray<T> r{{k.r.origin.x * s, k.r.origin.y * s, k.r.origin.z * s}, k.r.dir};
      const auto d = rtri::intersect<wt>(r, a, b, c);
      const auto n = rtri::intersect<wt_eps_none>(r, a, b, c);
      const auto x = rtri::intersect<wt_eps_absolute_big>(r, a, b, c);
      EXPECT_TRUE(d.hit);
      EXPECT_EQ(d.hit, n.hit);
      EXPECT_EQ(d.hit, x.hit);
      EXPECT_EQ(d.t, n.t);
      EXPECT_EQ(d.t, x.t);
      EXPECT_EQ(d.u, x.u);
      EXPECT_EQ(d.v, x.v);
    }
  }
}

TYPED_TEST(Watertight, BarycentricsOffKeepsDecisionAndTAndReportsZeroUV) {
  using T = TypeParam;
  for (const auto& k : typical_cases<T>(300, 16)) {
    for (T dy : {T(0), T(0.3), T(-0.3), T(3)}) {
      rtri::ray<T> r = k.r;
      r.dir.y += dy;
      const auto full = rtri::intersect<wt>(r, k.a, k.b, k.c);
      const auto lean = rtri::intersect<wt_no_bary>(r, k.a, k.b, k.c);
      EXPECT_EQ(full.hit, lean.hit);
      EXPECT_EQ(full.t, lean.t);
      EXPECT_EQ(lean.u, T(0));
      EXPECT_EQ(lean.v, T(0));
    }
  }
}

TYPED_TEST(Watertight, AMissReportsZeros) {
  using T = TypeParam;
  const auto h =
      rtri::intersect<wt>(down_at(T(2), T(2)), V<T>{0, 0, 0}, V<T>{1, 0, 0}, V<T>{0, 1, 0});
  EXPECT_FALSE(h.hit);
  EXPECT_EQ(h.t, T(0));
  EXPECT_EQ(h.u, T(0));
  EXPECT_EQ(h.v, T(0));
}

// ---- Bad input --------------------------------------------------------------------------------


template <class F>
void for_each_options(F&& f) {
  f(wt{}, "watertight");
  f(wt_back{}, "cull_back");
  f(wt_front{}, "cull_front");
  f(wt_no_bary{}, "no_barycentrics");
  f(wt_trusting{}, "reject_nonfinite=false");
  f(wt_lean{}, "lean");
}


TYPED_TEST(Watertight, NaNOrInfInAnyCoordinateIsAMissEvenWithoutRejectNonfinite) {
  using T = TypeParam;
  // A NaN or Inf coordinate makes det or den NaN or infinite (proofs/05-watertight.md § NaN and
  // Inf), so the case is a miss under every option, reject_nonfinite = false included.
  for (int i = 0; i < 15; ++i) {
    for (T s : specials<T>()) {
      for_each_options([&](auto o, const char* name) {
        using O = decltype(o);
        for (int variant = 0; variant < 3; ++variant) {
          worked<T> w;
          if (variant == 1) w.r.dir = {T(0.5), T(-3), T(0.25)};  // y dominant, negative
          if (variant == 2) w.r.dir = {T(0.5), T(0.25), T(4)};   // z dominant
          slot(w.r, w.v0, w.v1, w.v2, i) = s;
          EXPECT_FALSE(rtri::intersect<O>(w.r, w.v0, w.v1, w.v2).hit)
              << name << " slot " << i << "\n"
              << show_case(w.r, w.v0, w.v1, w.v2);
        }
      });
    }
  }
}

TYPED_TEST(Watertight, NaNIntervalBoundsAreAMiss) {
  using T = TypeParam;
  for_each_options([](auto o, const char* name) {
    using O = decltype(o);
    worked<T> w;
    w.r.tmin = std::numeric_limits<T>::quiet_NaN();
    EXPECT_FALSE(rtri::intersect<O>(w.r, w.v0, w.v1, w.v2).hit) << name;
    w.r.tmin = 0;
    w.r.tmax = std::numeric_limits<T>::quiet_NaN();
    EXPECT_FALSE(rtri::intersect<O>(w.r, w.v0, w.v1, w.v2).hit) << name;
  });
}

TYPED_TEST(Watertight, HugeCoordinatesNeverReportANonFiniteHit) {
  using T = TypeParam;
  // Every finite slot value from a list of extremes, in every slot: a hit is always finite.
  const T big = std::numeric_limits<T>::max(), tiny = std::numeric_limits<T>::denorm_min();
  for (int i = 0; i < 15; ++i) {
    for (T s : {big, -big, big / 4, tiny, -tiny, T(0)}) {
      for_each_options([&](auto o, const char* name) {
        using O = decltype(o);
        worked<T> w;
        slot(w.r, w.v0, w.v1, w.v2, i) = s;
        const auto h = rtri::intersect<O>(w.r, w.v0, w.v1, w.v2);
        if (h.hit) {
          EXPECT_TRUE(std::isfinite(h.t) && std::isfinite(h.u) && std::isfinite(h.v))
              << name << " slot " << i << " " << show(h) << "\n"
              << show_case(w.r, w.v0, w.v1, w.v2);
          EXPECT_GE(h.t, w.r.tmin);
        }
      });
    }
  }
}

// ---- The bound constant -----------------------------------------------------------------------

// The margin often copied into implementations of this test does not change a float at all.
static_assert(1.0f + 2e-23f == 1.0f, "1 + 2e-23f rounds to 1.0f: it bounds nothing");

TYPED_TEST(Watertight, TheBoundConstantCoversItsDerivation) {
  using T = TypeParam;
  // proofs/05-watertight.md § 5, Theorem T: |t − t_K| ≤ K·max|Z|/|Dz| with
  // K = [g3·(1 + rt) + rt + rd] / (1 − rd), and the kernel's E is at least (1 − 5u)·c·max|Z|/|Dz|,
  // so c ≥ K / (1 − 5u). rt, rd: one term of Tn and of det (float input: the edge function is
  // rounded once; double input: Kahan, 2u); g3: den, q, t (proofs/gappa/watertight_*.g).
  using L = long double;
  static_assert(std::numeric_limits<L>::digits >= 64, "needs x87 long double");
  const L u = std::ldexp(L(1), -53);
  const bool f = std::is_same_v<T, float>;
  const L rt = f ? 4 * u + 7 * u * u : 5 * u + 10 * u * u;
  const L rd = f ? 3 * u + 4 * u * u : 4 * u + 6 * u * u;
  const L g3 = 3 * u + 5 * u * u;
  const L K = (g3 * (1 + rt) + rt + rd) / (1 - rd);
  const L c = K / (1 - 5 * u);
  EXPECT_GE(static_cast<L>(rtri::bounds::watertight_t<T>), c)
      << show(static_cast<double>(c)) << " needed";
  EXPECT_LE(static_cast<L>(rtri::bounds::watertight_t<T>), c * L(1.01)) << "no more than 1% slack";
}

// ---- Exact signs of the edge functions --------------------------------------------------------

namespace mp = boost::multiprecision;

/// The exact sign of a·b − c·d for finite doubles, by integer arithmetic on m·2^e.
int exact_sign(double a, double b, double c, double d) {
  auto split = [](double x, mp::cpp_int& m, int& e) {
    int ex = 0;
    const double f = std::frexp(x, &ex);
    m = static_cast<std::int64_t>(std::ldexp(f, 53));
    e = ex - 53;
  };
  mp::cpp_int ma, mb, mc, md;
  int ea, eb, ec, ed;
  split(a, ma, ea);
  split(b, mb, eb);
  split(c, mc, ec);
  split(d, md, ed);
  mp::cpp_int p = ma * mb, q = mc * md;
  const int ep = ea + eb, eq = ec + ed, e = ep < eq ? ep : eq;
  p <<= (ep - e);
  q <<= (eq - e);
  return p > q ? 1 : (p < q ? -1 : 0);
}
int sign_of(double x) {
  return x > 0 ? 1 : (x < 0 ? -1 : 0);
}

TEST(WatertightEdgeFunctions, DoubleKahanEdgeFunctionHasTheExactSign) {
  std::mt19937_64 g(3);
  auto unit = [&] {
    return static_cast<double>(static_cast<std::int64_t>(g() >> 11) - (1LL << 52)) * 0x1p-52;
  };
  int zeros = 0, rounded_equal = 0, checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const int k1 = static_cast<int>(g() % 120) - 60, k2 = static_cast<int>(g() % 120) - 60;
    double a = std::ldexp(unit(), k1), b = std::ldexp(unit(), k2), c, d;
    switch (i % 5) {
      case 0:  // independent
        c = std::ldexp(unit(), k2), d = std::ldexp(unit(), k1);
        break;
      case 1: {  // c·d within a few ulps of a·b
        const double s = 1 + std::ldexp(unit(), -30);
        c = a * s, d = b / s;
        break;
      }
      case 2: {  // exactly equal products, different factors
        const int k = static_cast<int>(g() % 20) - 10;
        c = std::ldexp(a, k), d = std::ldexp(b, -k);
        break;
      }
      case 3:  // the same products with the factors swapped
        c = b, d = a;
        break;
      default: {  // one ulp apart in one factor
        c = a, d = std::nextafter(b, g() % 2 ? 1.0 : -1.0);
        break;
      }
    }
    // wt_edge(ax, ay, bx, by) = ax·by − ay·bx: with (ax, ay, bx, by) = (a, c, d, b) it is a·b −
    // c·d.
    const double e = rtri::detail::wt_edge(a, c, d, b);
    const int want = exact_sign(a, b, c, d);
    ASSERT_EQ(sign_of(e), want) << "a·b − c·d with a " << show(a) << " b " << show(b) << " c "
                                << show(c) << " d " << show(d) << ": " << show(e);
    // Antisymmetry of the sign: the neighbouring triangle evaluates c·d − a·b.
    ASSERT_EQ(sign_of(rtri::detail::wt_edge(c, a, b, d)), -want);
    zeros += want == 0;
    rounded_equal += (a * b == c * d) && want != 0;
    ++checked;
  }
  EXPECT_EQ(checked, 200000);
  EXPECT_GT(zeros, 1000) << "the family no longer has exact zeros";
  EXPECT_GT(rounded_equal, 100) << "the family no longer has products that round equal";
}

TEST(WatertightEdgeFunctions, FloatEdgeFunctionIsTheExactValueRoundedOnceAndAntisymmetric) {
  std::mt19937_64 g(4);
  auto unit = [&] {
    return static_cast<float>(static_cast<std::int64_t>(g() >> 40) - (1LL << 23)) * 0x1p-23f;
  };
  int rounded_equal = 0;
  for (int i = 0; i < 200000; ++i) {
    const int k = static_cast<int>(g() % 60) - 30;
    const float a = std::ldexp(unit(), k), b = unit();
    const float s = 1 + std::ldexp(unit(), -12);
    const float c = i % 2 ? unit() : a * s, d = i % 2 ? std::ldexp(unit(), k) : b / s;
    const double e = rtri::detail::wt_edge(a, c, d, b);  // a·b − c·d
    ASSERT_EQ(sign_of(e), exact_sign(a, b, c, d)) << show(a) << show(b) << show(c) << show(d);
    // bitwise antisymmetric: the same rounding of the negated exact value
    const double n = rtri::detail::wt_edge(c, a, b, d);  // c·d − a·b
    ASSERT_EQ(e, -n);
    rounded_equal += (a * b == c * d) && (double(a) * b != double(c) * d);
  }
  EXPECT_GT(rounded_equal, 100) << "float products that round equal must still be separated";
}

// ---- The claim: no cracks between triangles that share vertices -------------------------------

template <class T>
V<long double> wide(const V<T>& v) {
  return {v.x, v.y, v.z};
}

/// +1 front-facing, −1 back-facing, 0 nearly edge-on (|cos| < 1e-3), for the ray direction d.
template <class T>
int facing(const rtri_test::mesh<T>& m, int f, const V<T>& d) {
  const auto& F = m.faces[f];
  const V<long double> a = wide(m.vertices[F[0]]), b = wide(m.vertices[F[1]]),
                       c = wide(m.vertices[F[2]]), dd = wide(d);
  const V<long double> e0{b.x - a.x, b.y - a.y, b.z - a.z}, e1{c.x - a.x, c.y - a.y, c.z - a.z};
  const V<long double> n{e0.y * e1.z - e0.z * e1.y, e0.z * e1.x - e0.x * e1.z,
                         e0.x * e1.y - e0.y * e1.x};
  const long double nd = n.x * dd.x + n.y * dd.y + n.z * dd.z;
  const long double cs = nd / std::sqrt((n.x * n.x + n.y * n.y + n.z * n.z) *
                                        (dd.x * dd.x + dd.y * dd.y + dd.z * dd.z));
  return std::fabs(cs) < 1e-3L ? 0 : (cs < 0 ? 1 : -1);
}

struct crack_count {
  long rays = 0, misses = 0, multi = 0;
  std::string first_miss;
};

/// Rays from each origin at every edge midpoint (computed in T) and every vertex, each tested
/// against the faces around its target. A target counts only when all those faces face the ray
/// the same way and none is edge-on: there the surface is crossed, not grazed (a ray at a
/// silhouette edge may legitimately miss both faces).
template <class O, class T>
crack_count shoot_at_edges_and_vertices(const rtri_test::mesh<T>& m,
                                        const std::vector<V<T>>& origins) {
  const auto edges = rtri_test::edges_of(m);
  const auto around = rtri_test::vertex_faces(m);
  crack_count k;
  auto shoot = [&](const V<T>& S, const V<T>& target, const std::vector<int>& faces) {
    const rtri::ray<T> r{S, minus(target, S)};
    const int f0 = facing(m, faces[0], r.dir);
    if (f0 == 0) return;
    for (int f : faces) {
      if (facing(m, f, r.dir) != f0) return;
    }
    ++k.rays;
    int hits = 0;
    for (int f : faces) {
      const auto& F = m.faces[f];
      hits += rtri::intersect<O>(r, m.vertices[F[0]], m.vertices[F[1]], m.vertices[F[2]]).hit;
    }
    if (hits == 0 && k.misses++ == 0) {
      k.first_miss = show(r) + " aimed at " + show(target);
    }
    if (hits > 1) ++k.multi;
  };
  for (const V<T>& S : origins) {
    for (const auto& e : edges) {
      const V<T>& a = m.vertices[e.a];
      const V<T>& b = m.vertices[e.b];
      const V<T> mid{(a.x + b.x) / T(2), (a.y + b.y) / T(2), (a.z + b.z) / T(2)};
      shoot(S, mid, {e.f0, e.f1});
    }
    for (std::size_t v = 0; v < m.vertices.size(); ++v) shoot(S, m.vertices[v], around[v]);
  }
  return k;
}

template <class T>
std::vector<V<T>> points(std::initializer_list<std::array<double, 3>> ps, double scale = 1,
                         std::array<double, 3> off = {0, 0, 0}) {
  std::vector<V<T>> out;
  for (const auto& p : ps) {
    out.push_back({T(p[0] * scale + off[0]), T(p[1] * scale + off[1]), T(p[2] * scale + off[2])});
  }
  return out;
}

template <class T>
std::vector<V<T>> outside_points(double scale = 1, std::array<double, 3> off = {0, 0, 0}) {
  return points<T>({{3, 0.5, 0.2},
                    {-2.2, 1.7, -2.9},
                    {0.1, -4, 0.3},
                    {1.3, 2.1, 3.7},
                    {-3.5, -0.5, 1.1},
                    {0.3, 0.2, -5}},
                   scale, off);
}
template <class T>
std::vector<V<T>> inside_sphere() {
  return points<T>({{0, 0, 0}, {0.3, -0.2, 0.1}, {-0.41, 0.13, -0.27}});
}
template <class T>
std::vector<V<T>> inside_torus() {
  return points<T>({{1, 0, 0}, {-0.1, 0.93, 0.05}, {-0.72, -0.66, -0.1}});
}

template <class T>
void expect_no_cracks(const char* name, const rtri_test::mesh<T>& m,
                      const std::vector<V<T>>& origins) {
  const crack_count w = shoot_at_edges_and_vertices<wt>(m, origins);
  EXPECT_GT(w.rays, 1000) << name;
  EXPECT_EQ(w.misses, 0) << name << ": " << w.misses << " of " << w.rays
                         << " rays passed between triangles; first: " << w.first_miss;
  std::printf(
      "[ watertight %-6s ] %-30s %6ld rays, misses %ld, hit two or more faces %ld (%.2f%%)\n",
      sizeof(T) == 4 ? "float" : "double", name, w.rays, w.misses, w.multi,
      100.0 * static_cast<double>(w.multi) / static_cast<double>(w.rays));
}

TYPED_TEST(Watertight, NoRayAimedAtAnEdgeOrVertexOfAnIcospherePassesBetweenItsTriangles) {
  using T = TypeParam;
  const auto s = rtri_test::icosphere<T>(3);
  ASSERT_EQ(s.faces.size(), 1280u);
  expect_no_cracks("icosphere(3), outside", s, outside_points<T>());
  expect_no_cracks("icosphere(3), inside", s, inside_sphere<T>());
}

TYPED_TEST(Watertight, NoRayPassesBetweenTrianglesWhoseSharedVerticesArePerturbed) {
  using T = TypeParam;
  const auto p = rtri_test::perturb(rtri_test::icosphere<T>(3), 42);
  expect_no_cracks("perturbed icosphere, outside", p, outside_points<T>());
  expect_no_cracks("perturbed icosphere, inside", p, inside_sphere<T>());
  const auto far = rtri_test::transformed(p, 100, {1000, -2000, 500});
  expect_no_cracks("perturbed icosphere x100, far", far,
                   outside_points<T>(100, {1000, -2000, 500}));
}

TYPED_TEST(Watertight, NoRayPassesBetweenTheTrianglesOfANonConvexTorus) {
  using T = TypeParam;
  const auto t = rtri_test::torus<T>(1, 0.4, 32, 16);
  expect_no_cracks("torus, outside", t, outside_points<T>());
  expect_no_cracks("torus, inside the tube", t, inside_torus<T>());
  const auto p = rtri_test::perturb(t, 7, 5e-3);
  expect_no_cracks("perturbed torus, outside", p, outside_points<T>());
  expect_no_cracks("perturbed torus, inside", p, inside_torus<T>());
}

TYPED_TEST(Watertight, FastModeCracksOnTheSameRays) {
  using T = TypeParam;
  // The rays above are demanding: the non-watertight test lets some of them through.
  const auto s = rtri_test::icosphere<T>(3);
  const crack_count f = shoot_at_edges_and_vertices<rtri::defaults>(s, outside_points<T>());
  EXPECT_GT(f.misses, 0) << "the family no longer separates watertight from fast mode";
  std::printf("[ fast       %-6s ] %-30s %6ld rays, misses %ld (%.2f%%)\n",
              sizeof(T) == 4 ? "float" : "double", "icosphere(3), outside", f.rays, f.misses,
              100.0 * static_cast<double>(f.misses) / static_cast<double>(f.rays));
}

/// The number of distinct crossings of the ray with the mesh: hits over all faces, grouped by t
/// (hits at one crossing point, e.g. on a shared edge, have t within rounding of each other).
template <class T>
int crossings(const rtri_test::mesh<T>& m, const rtri::ray<T>& r) {
  std::vector<T> ts;
  for (const auto& F : m.faces) {
    const auto h = rtri::intersect<wt>(r, m.vertices[F[0]], m.vertices[F[1]], m.vertices[F[2]]);
    if (h.hit) ts.push_back(h.t);
  }
  std::sort(ts.begin(), ts.end());
  int n = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (i == 0 || ts[i] - ts[i - 1] > T(1e-4) * ts[i]) ++n;
  }
  return n;
}

template <class T>
void expect_odd_crossings(const char* name, const rtri_test::mesh<T>& m,
                          const std::vector<V<T>>& inside, int exactly = 0) {
  const auto edges = rtri_test::edges_of(m);
  long rays = 0, bad = 0;
  std::string first;
  const auto around = rtri_test::vertex_faces(m);
  auto check = [&](const V<T>& S, const V<T>& target, const std::vector<int>& faces) {
    const rtri::ray<T> r{S, minus(target, S)};
    // Only targets where the ray crosses the surface (see shoot_at_edges_and_vertices): a
    // ray that grazes a non-convex mesh at a silhouette touches it without crossing.
    const int f0 = facing(m, faces[0], r.dir);
    if (f0 == 0) return;
    for (int f : faces) {
      if (facing(m, f, r.dir) != f0) return;
    }
    const int n = crossings(m, r);
    ++rays;
    if ((n % 2 == 0 || (exactly && n != exactly)) && bad++ == 0) {
      first = show(r) + ": " + std::to_string(n) + " crossings";
    }
  };
  for (const V<T>& S : inside) {
    for (std::size_t e = 0; e < edges.size(); e += 3) {  // every third edge: O(rays · faces)
      const V<T>& a = m.vertices[edges[e].a];
      const V<T>& b = m.vertices[edges[e].b];
      check(S, V<T>{(a.x + b.x) / T(2), (a.y + b.y) / T(2), (a.z + b.z) / T(2)},
            {edges[e].f0, edges[e].f1});
    }
    for (std::size_t v = 0; v < m.vertices.size(); v += 3) check(S, m.vertices[v], around[v]);
  }
  EXPECT_GT(rays, 300) << name;
  EXPECT_EQ(bad, 0) << name << ": " << bad << " of " << rays << " rays; first: " << first;
}

TYPED_TEST(Watertight, FromInsideAConvexMeshEveryRayAimedAtAnEdgeOrVertexCrossesItOnce) {
  using T = TypeParam;
  expect_odd_crossings("icosphere", rtri_test::icosphere<T>(3), inside_sphere<T>(), 1);
  expect_odd_crossings("perturbed icosphere", rtri_test::perturb(rtri_test::icosphere<T>(3), 42),
                       inside_sphere<T>(), 1);
}

TYPED_TEST(Watertight, FromInsideATorusEveryRayAimedAtAnEdgeOrVertexCrossesItAnOddNumberOfTimes) {
  using T = TypeParam;
  expect_odd_crossings("torus", rtri_test::torus<T>(1, 0.4, 32, 16), inside_torus<T>());
  expect_odd_crossings("perturbed torus",
                       rtri_test::perturb(rtri_test::torus<T>(1, 0.4, 32, 16), 7, 5e-3),
                       inside_torus<T>());
}

// ---- The test meshes themselves ---------------------------------------------------------------

TYPED_TEST(Watertight, TestMeshesAreClosedOrientedOutwardsWithTheRightEulerCharacteristic) {
  using T = TypeParam;
  auto check = [](const char* name, const rtri_test::mesh<T>& m, int euler) {
    const auto edges = rtri_test::edges_of(m);  // throws unless closed and consistently oriented
    const long chi = static_cast<long>(m.vertices.size()) - static_cast<long>(edges.size()) +
                     static_cast<long>(m.faces.size());
    EXPECT_EQ(chi, euler) << name;
    long double volume = 0;  // positive for outward orientation
    for (const auto& F : m.faces) {
      const V<long double> a = wide(m.vertices[F[0]]), b = wide(m.vertices[F[1]]),
                           c = wide(m.vertices[F[2]]);
      volume += a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) +
                a.z * (b.x * c.y - b.y * c.x);
    }
    EXPECT_GT(volume, 0) << name;
  };
  const auto s = rtri_test::icosphere<T>(3);
  EXPECT_EQ(s.vertices.size(), 642u);
  EXPECT_EQ(rtri_test::edges_of(s).size(), 1920u);
  check("icosphere(3)", s, 2);
  check("perturbed icosphere", rtri_test::perturb(s, 42), 2);
  check("torus", rtri_test::torus<T>(1, 0.4, 32, 16), 0);
  // Perturbing moves the vertices (not nice numbers any more) but keeps them shared.
  const auto p = rtri_test::perturb(s, 42);
  int moved = 0;
  for (std::size_t i = 0; i < s.vertices.size(); ++i) moved += s.vertices[i].x != p.vertices[i].x;
  EXPECT_GT(moved, 600);
}

}  // namespace
