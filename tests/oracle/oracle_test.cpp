// The oracle's own tests: the worked example, the two exact solvers agree, exact conversion,
// correct rounding, and the classification of every verdict under every cull option.
#include "rtri_oracle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../support/show.hpp"

namespace {

using rtri_oracle::integer;
using rtri_oracle::rational;
using rtri_oracle::verdict;
using rtri_test::show;
using rtri_test::show_case;

template <class T>
using V = rtri::vec3<T>;

/// Case counts of the randomised tests. The defaults take a few seconds per test in an optimised
/// build; unoptimised and sanitizer builds (about 10 times slower with Boost.Multiprecision) run
/// a tenth of them. The environment variable RTRI_ORACLE_SCALE (a positive number) multiplies
/// the count in every build, e.g. RTRI_ORACLE_SCALE=100 for a campaign.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define RTRI_ORACLE_SLOW_BUILD 1
#endif
#endif
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
#define RTRI_ORACLE_SLOW_BUILD 1
#endif
long scaled(long n) {
#ifdef RTRI_ORACLE_SLOW_BUILD
  const double build = 0.1;
#else
  const double build = 1.0;
#endif
  const char* s = std::getenv("RTRI_ORACLE_SCALE");
  const double k = s ? std::atof(s) : 1.0;
  return std::max(1L, static_cast<long>(static_cast<double>(n) * build * (k > 0 ? k : 1.0)));
}

rational pow2(long k) {
  return k >= 0 ? rational(integer(1) << static_cast<unsigned>(k))
                : rational(integer(1), integer(1) << static_cast<unsigned>(-k));
}

integer mp_pow10(int n) {
  integer r = 1;
  for (int i = 0; i < n; ++i) r *= 10;
  return r;
}

std::string str(const rational& q) {
  std::ostringstream o;
  o << q;
  return o.str();
}

/// Bitwise equality (distinguishes +0 from -0; NaN never expected here).
template <class T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

#define EXPECT_SAME_FLOAT(actual, expected)                                              \
  EXPECT_TRUE(same_bits((actual), (expected)))                                           \
      << "  actual   " << show(actual) << "\n  expected " << show(expected)

template <class T>
class Oracle : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Oracle, Precisions, );

// ---------------------------------------------------------------------------------------------
//  (a) The worked example
// ---------------------------------------------------------------------------------------------

template <class T>
struct worked {
  // S = (2,1,1), D = (2,1,0), v0 = (5,-2,3), e0 = (-1,6,-1), e1 = (1,2,-5).
  rtri::ray<T> r{{2, 1, 1}, {2, 1, 0}};
  V<T> v0{5, -2, 3}, v1{4, 4, 2}, v2{6, 0, -2};
};

TYPED_TEST(Oracle, WorkedExampleIntermediatesAreTheHandComputedOnes) {
  using T = TypeParam;
  const worked<T> w;
  const auto k = rtri_oracle::intermediates(w.r, w.v0, w.v1, w.v2);
  const auto expect_vec = [](const rtri_oracle::rvec3& a, int x, int y, int z, const char* name) {
    EXPECT_TRUE(a.x == x && a.y == y && a.z == z)
        << name << " = (" << a.x << ", " << a.y << ", " << a.z << "), expected (" << x << ", " << y
        << ", " << z << ")";
  };
  expect_vec(k.e0, -1, 6, -1, "e0");
  expect_vec(k.e1, 1, 2, -5, "e1");
  expect_vec(k.P, -5, 10, 3, "P");
  expect_vec(k.b, -3, 3, -2, "b");
  expect_vec(k.Q, 9, -1, -15, "Q");
  EXPECT_EQ(k.det, 62);
  EXPECT_EQ(k.nu, 39);
  EXPECT_EQ(k.nv, 17);
  EXPECT_EQ(k.nt, 82);
}

TYPED_TEST(Oracle, WorkedExampleSolvesToTheHandComputedHit) {
  using T = TypeParam;
  const worked<T> w;
  const auto s = rtri_oracle::solve(w.r, w.v0, w.v1, w.v2, rtri::cull::none);
  EXPECT_EQ(s.v, verdict::hit) << to_string(s.v);
  EXPECT_EQ(s.x.det, 62);
  EXPECT_EQ(s.x.nu, 39);
  EXPECT_EQ(s.x.nv, 17);
  EXPECT_EQ(s.x.nt, 82);
  EXPECT_EQ(s.x.u, rational(39, 62));
  EXPECT_EQ(s.x.v, rational(17, 62));
  EXPECT_EQ(s.x.t, rational(82, 62));
  EXPECT_EQ(s.x.t, rational(41, 31));
  // Absolute monomial sums, by hand: |D| ×abs |e1| = (5,10,5), |b| ×abs |e0| = (15,5,21).
  EXPECT_EQ(s.x.ad, 70);
  EXPECT_EQ(s.x.au, 55);
  EXPECT_EQ(s.x.av, 35);
  EXPECT_EQ(s.x.at, 130);
  // IEEE division of exact integers is correctly rounded: an independent expectation.
  EXPECT_SAME_FLOAT(s.t_rounded, T(41) / T(31));
  EXPECT_SAME_FLOAT(s.u_rounded, T(39) / T(62));
  EXPECT_SAME_FLOAT(s.v_rounded, T(17) / T(62));
  // decide(): the same verdict and rounded values, the terms as integers times 2^exponent.
  const auto d = rtri_oracle::decide(w.r, w.v0, w.v1, w.v2);
  EXPECT_EQ(d.v, verdict::hit);
  EXPECT_EQ(rtri_oracle::dyadic_to_rational(d.d.det, d.d.exponent), 62);
  EXPECT_EQ(rtri_oracle::dyadic_to_rational(d.d.nt, d.d.exponent), 82);
  EXPECT_SAME_FLOAT(d.t_rounded, T(41) / T(31));
}

TYPED_TEST(Oracle, WorkedExampleIsFrontFacing) {
  using T = TypeParam;
  const worked<T> w;
  EXPECT_EQ(rtri_oracle::solve(w.r, w.v0, w.v1, w.v2, rtri::cull::back).v, verdict::hit);
  EXPECT_EQ(rtri_oracle::solve(w.r, w.v0, w.v1, w.v2, rtri::cull::front).v, verdict::culled);
}

TYPED_TEST(Oracle, WorkedExampleByGaussianElimination) {
  using T = TypeParam;
  const worked<T> w;
  const auto g = rtri_oracle::solve_gauss(w.r, w.v0, w.v1, w.v2);
  EXPECT_FALSE(g.singular);
  EXPECT_EQ(g.det, 62);
  EXPECT_EQ(g.u, rational(39, 62));
  EXPECT_EQ(g.v, rational(17, 62));
  EXPECT_EQ(g.t, rational(41, 31));
}

// ---------------------------------------------------------------------------------------------
//  (b) Cramer's rule and Gaussian elimination agree
// ---------------------------------------------------------------------------------------------

/// Random inputs of one family. Each returns a case; the ray's tmin/tmax are left at defaults.
template <class T>
struct gen {
  std::mt19937_64 rng;
  explicit gen(std::uint64_t seed) : rng(seed) {}

  using bits_t = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

  T small_int() { return T(std::uniform_int_distribution<int>(-4, 4)(rng)); }
  T unit() { return T(std::uniform_real_distribution<double>(-1, 1)(rng)); }
  /// A random finite bit pattern: every exponent, subnormals and zeros included.
  T any_finite() {
    for (;;) {
      const bits_t b = static_cast<bits_t>(rng());
      T x;
      std::memcpy(&x, &b, sizeof x);
      if (std::isfinite(x)) return x;
    }
  }
  /// A value of random sign with a random exponent from [lo, hi] (ldexp saturates/underflows).
  T scaled_unit(int lo, int hi) {
    const T m = unit();  // drawn first: argument evaluation order is unspecified
    return std::ldexp(m, std::uniform_int_distribution<int>(lo, hi)(rng));
  }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }

  template <class F>
  V<T> vec(F f) {
    const T x = f(), y = f(), z = f();
    return {x, y, z};
  }
};

template <class T>
struct tcase {
  rtri::ray<T> r;
  V<T> v0, v1, v2;
};

template <class T>
std::string show_tcase(const tcase<T>& c) {
  return show_case(c.r, c.v0, c.v1, c.v2);
}

/// The families used by the agreement tests: small integers (many singular and degenerate
/// systems), unit-scale reals, wide exponents, raw bit patterns, and structured singular cases.
template <class T>
tcase<T> family_case(gen<T>& g, int family) {
  // |unit| < 1, so ldexp(unit, k) is finite for k <= emax + 1 (and may underflow for small k).
  constexpr int wide_lo = sizeof(T) == 4 ? -160 : -1090;
  constexpr int wide_hi = std::numeric_limits<T>::max_exponent;
  tcase<T> c;
  const auto si = [&] { return g.small_int(); };
  const auto un = [&] { return g.unit(); };
  const auto wd = [&] { return g.scaled_unit(wide_lo, wide_hi); };
  const auto bp = [&] { return g.any_finite(); };
  switch (family) {
    case 0:
      c = {{g.vec(si), g.vec(si)}, g.vec(si), g.vec(si), g.vec(si)};
      break;
    case 1:
      c = {{g.vec(un), g.vec(un)}, g.vec(un), g.vec(un), g.vec(un)};
      break;
    case 2:
      c = {{g.vec(wd), g.vec(wd)}, g.vec(wd), g.vec(wd), g.vec(wd)};
      break;
    case 3:
      c = {{g.vec(bp), g.vec(bp)}, g.vec(bp), g.vec(bp), g.vec(bp)};
      break;
    default: {
      // Structured: integer triangle scaled by 2^k, with the ray coplanar, parallel, a zero
      // direction, or the triangle degenerate (repeated or collinear vertices).
      const int k = std::uniform_int_distribution<int>(-60, 60)(g.rng);
      const auto sc = [&](V<T> a) { return V<T>{std::ldexp(a.x, k), std::ldexp(a.y, k), std::ldexp(a.z, k)}; };
      V<T> v0 = g.vec(si), v1 = g.vec(si), v2 = g.vec(si), S = g.vec(si), D = g.vec(si);
      const V<T> e0{v1.x - v0.x, v1.y - v0.y, v1.z - v0.z}, e1{v2.x - v0.x, v2.y - v0.y, v2.z - v0.z};
      const T a = si(), b = si();
      switch (g.pick(5)) {
        case 0:  // D in the plane's direction space: parallel or coplanar
          D = {a * e0.x + b * e1.x, a * e0.y + b * e1.y, a * e0.z + b * e1.z};
          if (g.pick(2)) S = {v0.x + b * e0.x, v0.y + b * e0.y, v0.z + b * e0.z};
          break;
        case 1:
          D = {0, 0, 0};
          break;
        case 2:  // collinear vertices
          v2 = {v0.x + a * e0.x, v0.y + a * e0.y, v0.z + a * e0.z};
          break;
        case 3:
          v1 = g.pick(2) ? v0 : v2;
          break;
        default:
          break;
      }
      c = {{sc(S), sc(D)}, sc(v0), sc(v1), sc(v2)};
    }
  }
  return c;
}

/// Checks that both exact methods agree on the case; returns whether it is singular.
template <class T>
bool expect_cramer_equals_gauss(const tcase<T>& c, const char* family) {
  const auto s = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
  const auto g = rtri_oracle::solve_gauss(c.r, c.v0, c.v1, c.v2);
  EXPECT_EQ(g.singular, s.x.det == 0) << family << "\n" << show_tcase(c) << "\n  det " << str(s.x.det);
  EXPECT_EQ(g.det, s.x.det) << family << "\n" << show_tcase(c);
  if (!g.singular) {
    EXPECT_EQ(g.u, s.x.u) << family << "\n" << show_tcase(c);
    EXPECT_EQ(g.v, s.x.v) << family << "\n" << show_tcase(c);
    EXPECT_EQ(g.t, s.x.t) << family << "\n" << show_tcase(c);
  }
  return s.x.det == 0;
}

const char* const family_names[] = {"small integers", "unit reals", "wide exponents", "bit patterns",
                                    "structured singular"};

TYPED_TEST(Oracle, CramerAndGaussAgreeOnSingularityDetAndSolution) {
  using T = TypeParam;
  gen<T> g(0x5eed0001u + sizeof(T));
  // Wide exponents make both methods slow for double (numbers of thousands of bits).
  const long wide_count = sizeof(T) == 4 ? 500 : 80;
  const long counts[5] = {2000, 2000, wide_count, wide_count, 2000};
  long singular = 0, regular = 0, total = 0;
  for (int family = 0; family < 5; ++family) {
    for (long i = 0; i < scaled(counts[family]); ++i) {
      const tcase<T> c = family_case(g, family);
      (expect_cramer_equals_gauss(c, family_names[family]) ? singular : regular)++;
      ++total;
      if (::testing::Test::HasFailure()) return;
    }
  }
  // Both outcomes must actually occur, or the agreement on singularity is untested.
  EXPECT_GT(singular, total / 20);
  EXPECT_GT(regular, total / 4);
}

TYPED_TEST(Oracle, CramerTripleProductsAreTheDeterminantsOfTheSystem) {
  // Cramer's numerators against Gaussian elimination: nu = u·det, nv = v·det, nt = t·det, and the
  // absolute monomial sums bound the numerators.
  using T = TypeParam;
  gen<T> g(0x5eed0002u + sizeof(T));
  for (long i = 0; i < scaled(600); ++i) {
    const tcase<T> c = family_case(g, g.pick(5));
    const auto s = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
    const auto g2 = rtri_oracle::solve_gauss(c.r, c.v0, c.v1, c.v2);
    ASSERT_TRUE(abs(s.x.det) <= s.x.ad && abs(s.x.nu) <= s.x.au && abs(s.x.nv) <= s.x.av &&
                abs(s.x.nt) <= s.x.at)
        << show_tcase(c);
    if (g2.singular) continue;
    ASSERT_EQ(s.x.nu, g2.u * g2.det) << show_tcase(c);
    ASSERT_EQ(s.x.nv, g2.v * g2.det) << show_tcase(c);
    ASSERT_EQ(s.x.nt, g2.t * g2.det) << show_tcase(c);
  }
}

template <class T>
void expect_same_decision(const tcase<T>& c, const char* what) {
  for (rtri::cull cu : {rtri::cull::none, rtri::cull::back, rtri::cull::front}) {
    const auto a = rtri_oracle::decide(c.r, c.v0, c.v1, c.v2, cu, rtri_oracle::arithmetic::automatic);
    const auto b = rtri_oracle::decide(c.r, c.v0, c.v1, c.v2, cu, rtri_oracle::arithmetic::unbounded);
    ASSERT_EQ(a.v, b.v) << what << "\n" << show_tcase(c);
    ASSERT_TRUE(a.d.exponent == b.d.exponent && a.d.det == b.d.det && a.d.nu == b.d.nu &&
                a.d.nv == b.d.nv && a.d.nt == b.d.nt && a.d.ad == b.d.ad && a.d.au == b.d.au &&
                a.d.av == b.d.av && a.d.at == b.d.at)
        << what << "\n" << show_tcase(c);
    ASSERT_TRUE(same_bits(a.t_rounded, b.t_rounded) && same_bits(a.u_rounded, b.u_rounded) &&
                same_bits(a.v_rounded, b.v_rounded))
        << what << "\n" << show_tcase(c);
  }
}

/// Inputs at the edge of the fixed-width path: full-precision significands with exponents spread
/// over `spread` binades, most coordinates of the largest magnitude with random signs (which
/// maximises the intermediates).
template <class T>
tcase<T> near_fixed_width_limit(gen<T>& g, int spread) {
  constexpr int p = std::numeric_limits<T>::digits;
  const int lo = std::numeric_limits<T>::min_exponent - p;  // exponent of the smallest subnormal
  const int base = std::uniform_int_distribution<int>(lo, std::numeric_limits<T>::max_exponent - p - spread)(g.rng);
  const auto coord = [&]() -> T {
    const T full = std::ldexp(T(1), p) - 1;  // 2^p − 1
    const T sign = g.pick(2) ? T(1) : T(-1);
    switch (g.pick(6)) {
      case 0: return sign * std::ldexp(full, base);       // the smallest magnitude
      case 1: return sign * std::ldexp(g.unit(), base + spread + p);
      default: return sign * std::ldexp(full, base + spread);  // the largest magnitude
    }
  };
  tcase<T> c;
  c.r.origin = g.vec(coord);
  c.r.dir = g.vec(coord);
  c.v0 = g.vec(coord);
  c.v1 = g.vec(coord);
  c.v2 = g.vec(coord);
  return c;
}

template <class T>
bool takes_fixed_width_path(const tcase<T>& c) {
  namespace d = rtri_oracle::detail;
  return d::fits_1024(d::scale_of(d::make_inputs(c.r, c.v0, c.v1, c.v2, false)).second);
}

TYPED_TEST(Oracle, FixedWidthAndUnboundedArithmeticAgree) {
  using T = TypeParam;
  gen<T> g(0x5eed0003u + sizeof(T));
  for (long i = 0; i < scaled(3000); ++i) {
    expect_same_decision(family_case(g, g.pick(5)), "random family");
    if (::testing::Test::HasFatalFailure()) return;
  }
  // At the size limit of the fixed-width integers (always taken for float, whose largest spread
  // is 277 binades; for double it straddles the limit).
  long fixed = 0, unbounded = 0;
  const long n = scaled(3000);
  const int max_spread = sizeof(T) == 4 ? 277 - std::numeric_limits<T>::digits : 300;
  for (long i = 0; i < n; ++i) {
    const int spread = std::uniform_int_distribution<int>(max_spread - 40, max_spread)(g.rng);
    const tcase<T> c = near_fixed_width_limit(g, spread);
    (takes_fixed_width_path(c) ? fixed : unbounded)++;
    expect_same_decision(c, "near the fixed-width limit");
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(fixed, n / 10);
  if (sizeof(T) == 8) {
    EXPECT_GT(unbounded, n / 10);
  }
}

/// A ray aimed at a point of the triangle. Half the cases on small integers with t exactly
/// 1/2, 1, 2, 3 or -1; half on unit reals with D = X − S rounded (t near 1, any rational).
template <class T>
tcase<T> aimed_case(gen<T>& g) {
  tcase<T> c;
  const auto si = [&] { return g.small_int(); };
  const auto un = [&] { return g.unit(); };
  const bool ints = g.pick(2);
  c.v0 = ints ? g.vec(si) : g.vec(un);
  c.v1 = ints ? g.vec(si) : g.vec(un);
  c.v2 = ints ? g.vec(si) : g.vec(un);
  const int a = g.pick(5), b = g.pick(5 - a);  // a, b >= 0, a + b <= 4
  const auto at = [&](T p0, T p1, T p2) { return p0 + (T(a) * (p1 - p0) + T(b) * (p2 - p0)) / 4; };
  const V<T> X{at(c.v0.x, c.v1.x, c.v2.x), at(c.v0.y, c.v1.y, c.v2.y), at(c.v0.z, c.v1.z, c.v2.z)};
  if (ints) {
    const T ks[5] = {T(0.5), T(1), T(2), T(3), T(-1)};
    const T k = ks[g.pick(5)];
    c.r.dir = g.vec(si);
    c.r.origin = {X.x - k * c.r.dir.x, X.y - k * c.r.dir.y, X.z - k * c.r.dir.z};
  } else {
    c.r.origin = g.vec(un);
    c.r.dir = {X.x - c.r.origin.x, X.y - c.r.origin.y, X.z - c.r.origin.z};
  }
  return c;
}

TYPED_TEST(Oracle, IntervalTestIsTheExactComparisonOfTWithTheBounds) {
  // decide() compares t = nt/det with tmin, tmax by integer cross-multiplication; here the
  // expectation is the rational comparison, with bounds on, next to and far from t.
  using T = TypeParam;
  using rtri_oracle::to_rational;
  gen<T> g(0x5eed0007u + sizeof(T));
  const T inf = std::numeric_limits<T>::infinity();
  long inside = 0, outside = 0, equal = 0;
  const long n = scaled(3000);
  for (long i = 0; i < n; ++i) {
    tcase<T> c = aimed_case(g);
    const auto s0 = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
    if (s0.v != verdict::hit && s0.v != verdict::outside_interval) continue;
    const T t = s0.t_rounded;
    const auto bound = [&]() -> T {
      switch (g.pick(7)) {
        case 0: return t;
        case 1: return std::nextafter(t, inf);
        case 2: return std::nextafter(t, -inf);
        case 3: return inf;
        case 4: return -inf;
        case 5: return T(0);
        default: return g.small_int();
      }
    };
    c.r.tmin = bound();
    c.r.tmax = bound();
    const auto s = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
    const bool lo_ok = c.r.tmin == -inf || (c.r.tmin != inf && s0.x.t >= to_rational(c.r.tmin));
    const bool hi_ok = c.r.tmax == inf || (c.r.tmax != -inf && s0.x.t <= to_rational(c.r.tmax));
    ASSERT_EQ(s.v, lo_ok && hi_ok ? verdict::hit : verdict::outside_interval)
        << show_tcase(c) << "\n  exact t " << s0.x.t;
    (lo_ok && hi_ok ? inside : outside)++;
    const auto on = [&](T b) { return std::isfinite(b) && s0.x.t == to_rational(b); };
    if (on(c.r.tmin) || on(c.r.tmax)) ++equal;
  }
  EXPECT_GT(inside, n / 10);
  EXPECT_GT(outside, n / 10);
  EXPECT_GT(equal, n / 30);  // t exactly on a bound
}

TYPED_TEST(Oracle, EdgeFormEqualsVertexFormWhenTheEdgesAreExact) {
  using T = TypeParam;
  gen<T> g(0x5eed0004u + sizeof(T));
  long compared = 0;
  const long n = scaled(2000);
  for (long i = 0; i < n; ++i) {
    const tcase<T> c = family_case(g, g.pick(5));
    const rtri::triangle<T> tri = rtri::precompute(c.v0, c.v1, c.v2);
    const auto exact = [&](T a, T b, T d) {
      return std::isfinite(d) &&
             rtri_oracle::to_rational(d) == rtri_oracle::to_rational(a) - rtri_oracle::to_rational(b);
    };
    if (!(exact(c.v1.x, c.v0.x, tri.e0.x) && exact(c.v1.y, c.v0.y, tri.e0.y) &&
          exact(c.v1.z, c.v0.z, tri.e0.z) && exact(c.v2.x, c.v0.x, tri.e1.x) &&
          exact(c.v2.y, c.v0.y, tri.e1.y) && exact(c.v2.z, c.v0.z, tri.e1.z)))
      continue;
    ++compared;
    const auto a = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
    const auto b = rtri_oracle::solve(c.r, tri);
    ASSERT_EQ(a.v, b.v) << show_tcase(c);
    ASSERT_TRUE(a.x.det == b.x.det && a.x.u == b.x.u && a.x.v == b.x.v && a.x.t == b.x.t) << show_tcase(c);
    const auto ga = rtri_oracle::solve_gauss(c.r, tri);
    ASSERT_EQ(ga.det, a.x.det) << show_tcase(c);
  }
  EXPECT_GT(compared, n / 4);
}

// ---------------------------------------------------------------------------------------------
//  (c) to_rational is exact
// ---------------------------------------------------------------------------------------------

TEST(ToRational, FloatHandMadeValues) {
  using rtri_oracle::to_rational;
  EXPECT_EQ(to_rational(0x1p-149f), pow2(-149));                              // smallest subnormal
  EXPECT_EQ(to_rational(0x1.fffffcp-127f), (pow2(23) - 1) * pow2(-149));      // largest subnormal
  EXPECT_EQ(to_rational(0x1p-126f), pow2(-126));                              // smallest normal
  EXPECT_EQ(to_rational(std::numeric_limits<float>::max()), (pow2(24) - 1) * pow2(104));
  EXPECT_EQ(to_rational(0.1f), rational(0xcccccd, integer(1) << 27));         // 0x1.99999ap-4
  EXPECT_EQ(to_rational(-1.5f), rational(-3, 2));
  EXPECT_EQ(to_rational(-0.0f), 0);
  EXPECT_EQ(to_rational(0.0f), 0);
  EXPECT_EQ(to_rational(-0x1p-149f), -pow2(-149));
  EXPECT_EQ(to_rational(16777216.0f), 16777216);
}

TEST(ToRational, DoubleHandMadeValues) {
  using rtri_oracle::to_rational;
  EXPECT_EQ(to_rational(0x1p-1074), pow2(-1074));
  EXPECT_EQ(to_rational(0x0.fffffffffffffp-1022), (pow2(52) - 1) * pow2(-1074));
  EXPECT_EQ(to_rational(0x1p-1022), pow2(-1022));
  EXPECT_EQ(to_rational(std::numeric_limits<double>::max()), (pow2(53) - 1) * pow2(971));
  EXPECT_EQ(to_rational(1e308), rational(integer(0x11ccf385ebc8aULL)) * pow2(1023 - 48));
  EXPECT_EQ(to_rational(1e-308), rational(integer(0x730d67819e8d2ULL)) * pow2(-1074));
  EXPECT_EQ(to_rational(0.1), rational(integer(0xccccccccccccdULL), integer(1) << 55));
  EXPECT_EQ(to_rational(-0.0), 0);
  EXPECT_EQ(to_rational(-3.0), -3);
  EXPECT_EQ(to_rational(9007199254740993.0), 9007199254740992);  // 2^53 + 1 is not a double
}

TYPED_TEST(Oracle, ToRationalRejectsNonFinite) {
  using T = TypeParam;
  EXPECT_THROW(rtri_oracle::to_rational(std::numeric_limits<T>::quiet_NaN()), std::domain_error);
  EXPECT_THROW(rtri_oracle::to_rational(std::numeric_limits<T>::infinity()), std::domain_error);
  EXPECT_THROW(rtri_oracle::to_rational(-std::numeric_limits<T>::infinity()), std::domain_error);
}

TYPED_TEST(Oracle, ToRationalAgreesWithBoostsConversionAndRoundsBack) {
  // Boost's own double-to-rational conversion is an independent implementation; round_to of the
  // exact value must give back the same bits (-0 comes back as +0).
  using T = TypeParam;
  gen<T> g(0x5eed0005u + sizeof(T));
  for (long i = 0; i < scaled(20000); ++i) {
    const T x = g.any_finite();
    const rational q = rtri_oracle::to_rational(x);
    ASSERT_EQ(q, rational(static_cast<double>(x))) << show(x);
    ASSERT_EQ(rtri_oracle::to_rational(-x), -q) << show(x);
    const T back = rtri_oracle::round_to<T>(q);
    ASSERT_TRUE(same_bits(back, x == 0 ? T(0) : x)) << show(x) << " came back as " << show(back);
  }
}

// ---------------------------------------------------------------------------------------------
//  (d) round_to: correctly rounded, ties to even
// ---------------------------------------------------------------------------------------------

template <class T>
struct fmt {
  static constexpr int p = std::numeric_limits<T>::digits;
  static constexpr int emin = std::numeric_limits<T>::min_exponent - 1;
  static constexpr int emax = std::numeric_limits<T>::max_exponent - 1;
  static T up(T x) { return std::nextafter(x, std::numeric_limits<T>::infinity()); }
  static T down(T x) { return std::nextafter(x, -std::numeric_limits<T>::infinity()); }
};

#define EXPECT_ROUNDS_TO(q, expected)                                                         \
  do {                                                                                        \
    const rational q_ = (q);                                                                  \
    const T e_ = (expected);                                                                  \
    EXPECT_SAME_FLOAT(rtri_oracle::round_to<T>(q_), e_) << "\n  for " << #q;                  \
    EXPECT_SAME_FLOAT(rtri_oracle::round_to<T>(rational(-q_)), T(-e_)) << "\n  for -(" << #q << ")"; \
  } while (0)

TYPED_TEST(Oracle, RoundToExactTiesGoToEven) {
  using T = TypeParam;
  using F = fmt<T>;
  // 1 + 2^-p is halfway between 1 (even) and 1 + 2^(1-p) (odd): down.
  EXPECT_ROUNDS_TO(1 + pow2(-F::p), T(1));
  // 1 + 3·2^-p is halfway between 1 + 2^(1-p) (odd) and 1 + 2^(2-p) (even): up.
  EXPECT_ROUNDS_TO(1 + 3 * pow2(-F::p), F::up(F::up(T(1))));
  // 1 − 2^-(p+1) is halfway between 1 − 2^-p (odd, all ones) and 1 (even): up across the binade.
  EXPECT_ROUNDS_TO(1 - pow2(-F::p - 1), T(1));
  // 3 + 2^(1-p): halfway between 3 (significand 1.1000...0, even) and its successor (ulp 2^(2-p)).
  EXPECT_ROUNDS_TO(3 + pow2(1 - F::p), T(3));
  EXPECT_ROUNDS_TO(3 + 3 * pow2(1 - F::p), T(3) + std::ldexp(T(1), 3 - F::p));
  // A large tie: 2^(p+1) + 2 is halfway between 2^(p+1) and 2^(p+1) + 4.
  EXPECT_ROUNDS_TO(pow2(F::p + 1) + 2, std::ldexp(T(1), F::p + 1));
  EXPECT_ROUNDS_TO(pow2(F::p + 1) + 6, std::ldexp(T(1), F::p + 1) + T(8));
}

TYPED_TEST(Oracle, RoundToJustOffATieGoesToTheNearer) {
  using T = TypeParam;
  using F = fmt<T>;
  const rational tiny = pow2(-F::p - 70);
  EXPECT_ROUNDS_TO(1 + pow2(-F::p) + tiny, F::up(T(1)));
  EXPECT_ROUNDS_TO(1 + pow2(-F::p) - tiny, T(1));
  EXPECT_ROUNDS_TO(1 + 3 * pow2(-F::p) - tiny, F::up(T(1)));
  EXPECT_ROUNDS_TO(1 + 3 * pow2(-F::p) + tiny, F::up(F::up(T(1))));
  EXPECT_ROUNDS_TO(1 - pow2(-F::p - 1) - tiny, F::down(T(1)));
}

TYPED_TEST(Oracle, RoundToNonDyadicQuotientsMatchIeeeDivision) {
  using T = TypeParam;
  EXPECT_ROUNDS_TO(rational(1, 3), T(1) / T(3));
  EXPECT_ROUNDS_TO(rational(2, 3), T(2) / T(3));
  EXPECT_ROUNDS_TO(rational(1, 10), T(1) / T(10));
  EXPECT_ROUNDS_TO(rational(41, 31), T(41) / T(31));
  // Huge numerator and denominator, value 1 + 10^-30: 1.
  const integer big = mp_pow10(30);
  EXPECT_ROUNDS_TO(rational(big + 1, big), T(1));
  if constexpr (sizeof(T) == 4) {
    EXPECT_SAME_FLOAT(rtri_oracle::round_to<T>(rational(1, 3)), 0x1.555556p-2f);
  } else {
    EXPECT_SAME_FLOAT(rtri_oracle::round_to<T>(rational(1, 3)), 0x1.5555555555555p-2);
  }
}

TYPED_TEST(Oracle, RoundToSubnormalsUnderflowGradually) {
  using T = TypeParam;
  using F = fmt<T>;
  const T dmin = std::numeric_limits<T>::denorm_min();
  const rational s = pow2(F::emin - F::p + 1);  // the smallest subnormal, exactly
  EXPECT_ROUNDS_TO(s, dmin);
  EXPECT_ROUNDS_TO(s / 2, T(0));  // a tie between 0 (even) and dmin: 0, with the sign kept
  EXPECT_FALSE(std::signbit(rtri_oracle::round_to<T>(s / 2)));
  EXPECT_TRUE(std::signbit(rtri_oracle::round_to<T>(-s / 2)));
  EXPECT_ROUNDS_TO(s / 2 + s * pow2(-60), dmin);
  EXPECT_ROUNDS_TO(s / 2 - s * pow2(-60), T(0));
  EXPECT_ROUNDS_TO(s * pow2(-500), T(0));
  EXPECT_ROUNDS_TO(3 * s / 2, 2 * dmin);  // 1.5 quanta: to 2 (even)
  EXPECT_ROUNDS_TO(5 * s / 2, 2 * dmin);  // 2.5 quanta: to 2 (even)
  EXPECT_ROUNDS_TO(7 * s / 2, 4 * dmin);  // 3.5 quanta: to 4 (even)
  EXPECT_ROUNDS_TO(rational(1, 3) * s * 2, dmin);  // 2/3 of a quantum
  EXPECT_ROUNDS_TO(s * 12345, 12345 * dmin);
}

TYPED_TEST(Oracle, RoundToCrossesFromSubnormalIntoNormal) {
  using T = TypeParam;
  using F = fmt<T>;
  const T nmin = std::numeric_limits<T>::min();
  const T largest_sub = F::down(nmin);
  const rational half_quantum = pow2(F::emin - F::p);
  // 2^emin − half a quantum: a tie between the largest subnormal (odd) and 2^emin (even).
  EXPECT_ROUNDS_TO(pow2(F::emin) - half_quantum, nmin);
  EXPECT_ROUNDS_TO(pow2(F::emin) - half_quantum - half_quantum * pow2(-50), largest_sub);
  EXPECT_ROUNDS_TO(pow2(F::emin) - half_quantum * rational(1, 3), nmin);
  EXPECT_ROUNDS_TO(pow2(F::emin), nmin);
  EXPECT_ROUNDS_TO(rtri_oracle::to_rational(largest_sub), largest_sub);
}

TYPED_TEST(Oracle, RoundToOverflowsExactlyAtMaxPlusHalfUlp) {
  using T = TypeParam;
  using F = fmt<T>;
  const T inf = std::numeric_limits<T>::infinity();
  const T max = std::numeric_limits<T>::max();
  const rational threshold = pow2(F::emax + 1) - pow2(F::emax - F::p);  // max + half an ulp
  EXPECT_EQ(rtri_oracle::to_rational(max) + pow2(F::emax - F::p), threshold);
  EXPECT_ROUNDS_TO(threshold, inf);  // a tie; max is odd, so it goes up, to infinity
  EXPECT_ROUNDS_TO(threshold - 1, max);
  EXPECT_ROUNDS_TO(threshold - pow2(F::emax - F::p - 40), max);
  EXPECT_ROUNDS_TO(rtri_oracle::to_rational(max), max);
  EXPECT_ROUNDS_TO(pow2(F::emax + 1), inf);
  EXPECT_ROUNDS_TO(pow2(F::emax + 900), inf);
  EXPECT_ROUNDS_TO(pow2(F::emax), std::ldexp(T(1), F::emax));
}

TYPED_TEST(Oracle, RoundToExactZeroIsPositiveZero) {
  using T = TypeParam;
  EXPECT_SAME_FLOAT(rtri_oracle::round_to<T>(rational(0)), T(0));
  EXPECT_SAME_FLOAT(rtri_oracle::round_to<T>(rational(-0)), T(0));
}

TYPED_TEST(Oracle, RoundToAgreesWithIeeeArithmeticOnRandomOperands) {
  // Hardware +, −, ×, ÷ are correctly rounded (round to nearest even, gradual underflow, overflow
  // to inf): rounding the exact rational result must give the same bits. An exact zero result is
  // +0 for the oracle but may be −0 in hardware (e.g. −0·5), so zeros are compared by value.
  using T = TypeParam;
  using rtri_oracle::to_rational;
  gen<T> g(0x5eed0006u + sizeof(T));
  for (long i = 0; i < scaled(20000); ++i) {
    // Half the operands from raw bit patterns, half with nearby exponents (so sums round).
    const T x = g.any_finite();
    const T y = g.pick(2) ? g.any_finite() : T(x * g.unit());
    const rational qx = to_rational(x), qy = to_rational(y);
    const auto check = [&](const rational& exact, T hw, const char* op) {
      const T o = rtri_oracle::round_to<T>(exact);
      if (exact == 0)
        ASSERT_TRUE(o == 0 && !std::signbit(o)) << show(x) << op << show(y);
      else
        ASSERT_TRUE(same_bits(o, hw)) << show(x) << op << show(y) << "\n  oracle " << show(o)
                                      << "\n  ieee   " << show(hw);
    };
    check(qx + qy, T(x + y), " + ");
    check(qx - qy, T(x - y), " - ");
    check(qx * qy, T(x * y), " * ");
    if (y != 0) check(qx / qy, T(x / y), " / ");
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// ---------------------------------------------------------------------------------------------
//  (e) Classification
// ---------------------------------------------------------------------------------------------

/// One hand-made case: the expected verdict under cull none, back and front.
template <class T>
struct expectation {
  const char* name;
  tcase<T> c;
  verdict none, back, front;
};

template <class T>
void expect_verdicts(const expectation<T>& e) {
  const rtri::cull culls[3] = {rtri::cull::none, rtri::cull::back, rtri::cull::front};
  const verdict want[3] = {e.none, e.back, e.front};
  const char* names[3] = {"none", "back", "front"};
  for (int i = 0; i < 3; ++i) {
    const auto s = rtri_oracle::solve(e.c.r, e.c.v0, e.c.v1, e.c.v2, culls[i]);
    EXPECT_EQ(s.v, want[i]) << e.name << ", cull " << names[i] << ": got " << to_string(s.v)
                            << ", expected " << to_string(want[i]) << "\n" << show_tcase(e.c);
    // The precomputed form gives the same verdict (the edges here are exact).
    const auto p = rtri_oracle::solve(e.c.r, rtri::precompute(e.c.v0, e.c.v1, e.c.v2), culls[i]);
    EXPECT_EQ(p.v, want[i]) << e.name << " (edge form), cull " << names[i] << ": got " << to_string(p.v);
  }
}

/// The unit right triangle in z = 0 with normal +z; a ray from z = 1 going down is front-facing.
template <class T>
tcase<T> down_at(T x, T y, T tmin = 0, T tmax = std::numeric_limits<T>::infinity()) {
  return {{{x, y, 1}, {0, 0, -1}, tmin, tmax}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
}
template <class T>
tcase<T> up_at(T x, T y, T tmin = 0, T tmax = std::numeric_limits<T>::infinity()) {
  return {{{x, y, -1}, {0, 0, 1}, tmin, tmax}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
}

TYPED_TEST(Oracle, ClassifiesFrontAndBackFacingHitsUnderEachCull) {
  using T = TypeParam;
  const T q = T(0.25);
  expect_verdicts<T>({"front-facing interior hit", down_at(q, q), verdict::hit, verdict::hit, verdict::culled});
  expect_verdicts<T>({"back-facing interior hit", up_at(q, q), verdict::hit, verdict::culled, verdict::hit});
  const auto s = rtri_oracle::solve(down_at(q, q).r, down_at(q, q).v0, down_at(q, q).v1, down_at(q, q).v2);
  EXPECT_EQ(s.x.det, 1);
  EXPECT_TRUE(s.x.u == rational(1, 4) && s.x.v == rational(1, 4) && s.x.t == 1);
  const auto b = rtri_oracle::solve(up_at(q, q).r, up_at(q, q).v0, up_at(q, q).v1, up_at(q, q).v2);
  EXPECT_EQ(b.x.det, -1);
  EXPECT_TRUE(b.x.u == rational(1, 4) && b.x.v == rational(1, 4) && b.x.t == 1);
}

TYPED_TEST(Oracle, ClassifiesAnyNonFiniteCoordinateOrNanBoundAsInvalid) {
  using T = TypeParam;
  const T specials[3] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                         -std::numeric_limits<T>::infinity()};
  for (const tcase<T>& base : {down_at(T(0.25), T(0.25)),
                               tcase<T>{{{0, 0, 1}, {0, 0, -1}}, {0, 0, 0}, {1, 1, 1}, {2, 2, 2}}}) {
    for (int slot = 0; slot < 15; ++slot) {
      for (T sp : specials) {
        tcase<T> c = base;
        T* coords[15] = {&c.r.origin.x, &c.r.origin.y, &c.r.origin.z, &c.r.dir.x, &c.r.dir.y,
                         &c.r.dir.z,    &c.v0.x,       &c.v0.y,       &c.v0.z,    &c.v1.x,
                         &c.v1.y,       &c.v1.z,       &c.v2.x,       &c.v2.y,    &c.v2.z};
        *coords[slot] = sp;
        expect_verdicts<T>({"non-finite coordinate (also beats degenerate)", c, verdict::invalid,
                            verdict::invalid, verdict::invalid});
      }
    }
    tcase<T> c = base;
    c.r.tmin = std::numeric_limits<T>::quiet_NaN();
    expect_verdicts<T>({"NaN tmin", c, verdict::invalid, verdict::invalid, verdict::invalid});
    c = base;
    c.r.tmax = std::numeric_limits<T>::quiet_NaN();
    expect_verdicts<T>({"NaN tmax", c, verdict::invalid, verdict::invalid, verdict::invalid});
  }
}

TYPED_TEST(Oracle, ClassifiesInfiniteBoundsAsOrdinaryBounds) {
  using T = TypeParam;
  const T inf = std::numeric_limits<T>::infinity(), q = T(0.25);
  expect_verdicts<T>({"tmin = -inf, tmax = +inf", down_at(q, q, -inf, inf), verdict::hit, verdict::hit,
                      verdict::culled});
  expect_verdicts<T>({"tmin = +inf", down_at(q, q, inf, inf), verdict::outside_interval,
                      verdict::outside_interval, verdict::culled});
  expect_verdicts<T>({"tmax = -inf", down_at(q, q, -inf, -inf), verdict::outside_interval,
                      verdict::outside_interval, verdict::culled});
}

TYPED_TEST(Oracle, ClassifiesZeroAreaTrianglesAsDegenerateBeforeParallel) {
  using T = TypeParam;
  const rtri::ray<T> down{{T(0.25), T(0.25), 1}, {0, 0, -1}};
  const rtri::ray<T> still{{0, 0, 0}, {0, 0, 0}};
  const V<T> a{0, 0, 0}, b{1, 0, 0}, c{2, 0, 0}, d{T(0.5), 1, 3};
  const verdict D = verdict::degenerate;
  expect_verdicts<T>({"v1 == v0", {down, a, a, d}, D, D, D});
  expect_verdicts<T>({"v2 == v0", {down, a, d, a}, D, D, D});
  expect_verdicts<T>({"v1 == v2", {down, a, d, d}, D, D, D});
  expect_verdicts<T>({"all vertices equal", {down, d, d, d}, D, D, D});
  expect_verdicts<T>({"collinear vertices, ray crossing the line", {{{1, 1, 0}, {0, -1, 0}}, a, b, c}, D, D, D});
  expect_verdicts<T>({"collinear vertices, zero direction", {still, a, b, c}, D, D, D});
}

TYPED_TEST(Oracle, ClassifiesZeroDetWithNonzeroAreaAsParallelUnderEveryCull) {
  using T = TypeParam;
  const V<T> v0{0, 0, 0}, v1{1, 0, 0}, v2{0, 1, 0};
  const verdict P = verdict::parallel;
  expect_verdicts<T>({"ray above the plane, parallel to it", {{{0, 0, 1}, {1, 0, 0}}, v0, v1, v2}, P, P, P});
  expect_verdicts<T>({"coplanar ray through the triangle", {{{-1, T(0.25), 0}, {1, 0, 0}}, v0, v1, v2}, P, P, P});
  expect_verdicts<T>({"zero direction, origin on the triangle", {{{T(0.25), T(0.25), 0}, {0, 0, 0}}, v0, v1, v2},
                      P, P, P});
  expect_verdicts<T>({"zero direction, origin off the plane", {{{T(0.25), T(0.25), 1}, {0, 0, 0}}, v0, v1, v2},
                      P, P, P});
}

TYPED_TEST(Oracle, ClassifiesCullingBeforeTheTriangleAndIntervalTests) {
  using T = TypeParam;
  expect_verdicts<T>({"back-facing, outside the triangle", up_at(T(2), T(2)), verdict::outside_triangle,
                      verdict::culled, verdict::outside_triangle});
  expect_verdicts<T>({"back-facing, outside the interval", up_at(T(0.25), T(0.25), T(0), T(0.5)),
                      verdict::outside_interval, verdict::culled, verdict::outside_interval});
  expect_verdicts<T>({"front-facing, outside the triangle", down_at(T(2), T(2)), verdict::outside_triangle,
                      verdict::outside_triangle, verdict::culled});
}

TYPED_TEST(Oracle, ClassifiesPointsOutsideTheClosedTriangle) {
  using T = TypeParam;
  const T q = T(0.25), h = T(0.5);
  const verdict O = verdict::outside_triangle, C = verdict::culled;
  expect_verdicts<T>({"u < 0", down_at(-q, q), O, O, C});
  expect_verdicts<T>({"v < 0", down_at(q, -q), O, O, C});
  expect_verdicts<T>({"u + v > 1", down_at(3 * q, 3 * q), O, O, C});
  expect_verdicts<T>({"u < 0 by 2^-60", down_at(T(-0x1p-60), q), O, O, C});
  expect_verdicts<T>({"v < 0 by 2^-60, back-facing", up_at(q, T(-0x1p-60)), O, C, O});
  expect_verdicts<T>({"u + v > 1 by one ulp", down_at(h, fmt<T>::up(h)), O, O, C});
  expect_verdicts<T>({"u + v > 1 by one ulp, back-facing", up_at(fmt<T>::up(h), h), O, C, O});
  expect_verdicts<T>({"outside the triangle beats outside the interval", down_at(T(2), T(2), T(0), q), O, O, C});
}

TYPED_TEST(Oracle, ClassifiesBoundaryPointsAsHits) {
  using T = TypeParam;
  const T h = T(0.5);
  const verdict H = verdict::hit, C = verdict::culled;
  struct point {
    const char* name;
    T x, y;
  };
  for (const point& p : {point{"vertex v0", 0, 0}, point{"vertex v1", 1, 0}, point{"vertex v2", 0, 1},
                         point{"edge v0-v1", h, 0}, point{"edge v0-v2", 0, h}, point{"edge v1-v2", h, h},
                         point{"just inside edge v1-v2", h, fmt<T>::down(h)}}) {
    expect_verdicts<T>({p.name, down_at(p.x, p.y), H, H, C});
    expect_verdicts<T>({p.name, up_at(p.x, p.y), H, C, H});
    const tcase<T> c = down_at(p.x, p.y);
    const auto s = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
    EXPECT_TRUE(s.x.u == rtri_oracle::to_rational(p.x) && s.x.v == rtri_oracle::to_rational(p.y) && s.x.t == 1)
        << p.name << ": u " << s.x.u << ", v " << s.x.v << ", t " << s.x.t;
  }
}

TYPED_TEST(Oracle, ClassifiesTheClosedInterval) {
  using T = TypeParam;
  using F = fmt<T>;
  const T q = T(0.25);
  const verdict H = verdict::hit, I = verdict::outside_interval, C = verdict::culled;
  expect_verdicts<T>({"t == tmin", down_at(q, q, T(1)), H, H, C});
  expect_verdicts<T>({"t == tmax", down_at(q, q, T(0), T(1)), H, H, C});
  expect_verdicts<T>({"t == tmin == tmax", down_at(q, q, T(1), T(1)), H, H, C});
  expect_verdicts<T>({"t one ulp below tmin", down_at(q, q, F::up(T(1))), I, I, C});
  expect_verdicts<T>({"t one ulp above tmax", down_at(q, q, T(0), F::down(T(1))), I, I, C});
  expect_verdicts<T>({"tmin > tmax", down_at(q, q, T(2), T(0.5)), I, I, C});
  expect_verdicts<T>({"t == tmax, back-facing", up_at(q, q, T(0), T(1)), H, C, H});
  expect_verdicts<T>({"t one ulp above tmax, back-facing", up_at(q, q, T(0), F::down(T(1))), I, C, I});
  // Behind the origin: t = -1 < tmin = 0.
  tcase<T> behind = down_at(q, q);
  behind.r.origin.z = -1;
  expect_verdicts<T>({"triangle behind the origin", behind, I, I, C});
  behind.r.tmin = T(-1);
  expect_verdicts<T>({"triangle behind the origin, tmin == t == -1", behind, H, H, C});
}

TYPED_TEST(Oracle, ClassifiesAGeneralTriangleExactlyAtItsCentroid) {
  // A non-axis-aligned triangle; the ray passes through the centroid, which is inexact in T,
  // so it is aimed at 3·centroid with the triangle scaled by 3.
  using T = TypeParam;
  const V<T> v0{3, -6, 9}, v1{-3, 12, 6}, v2{9, 3, -3};  // centroid (3, 3, 4)
  const rtri::ray<T> r{{0, 0, 0}, {3, 3, 4}};            // hits at t = 1
  const auto s = rtri_oracle::solve(r, v0, v1, v2);
  EXPECT_EQ(s.v, verdict::hit);
  EXPECT_TRUE(s.x.u == rational(1, 3) && s.x.v == rational(1, 3) && s.x.t == 1)
      << "u " << s.x.u << ", v " << s.x.v << ", t " << s.x.t;
  EXPECT_SAME_FLOAT(s.u_rounded, T(1) / T(3));
  EXPECT_SAME_FLOAT(s.t_rounded, T(1));
  const auto g = rtri_oracle::solve_gauss(r, v0, v1, v2);
  EXPECT_EQ(g.det, s.x.det);
}

}  // namespace
