// rtri_oracle.hpp — the exact rational oracle for rtri (tests only; header-only Boost.Multiprecision).
//
// Ground truth for the kernel: it takes the kernel's own inputs (a float or double ray and three
// vertices), converts every coordinate exactly (every finite float and double is a dyadic
// rational m·2^e), and solves the 3×3 system
//
//        u·e0 + v·e1 − t·D = S − v0 =: b,      e0 = v1 − v0, e1 = v2 − v0 (exact differences)
//
// exactly, by two independent methods:
//   * solve():       Cramer's rule with the kernel's scalar triple products
//                      P = D × e1, det = e0·P, nu = b·P, Q = b × e0, nv = D·Q, nt = e1·Q,
//                    in exact integer arithmetic (every input is scaled to an integer by one
//                    common power of two), and the exact classification of the case;
//   * solve_gauss(): Gaussian elimination with exact pivoting on the rational matrix [e0 e1 −D | b].
// round_to<T>() rounds a rational correctly to T (round to nearest, ties to even, gradual
// underflow, overflow to ±inf).
//
// decide() is solve() without the rationals: the same verdict and correctly rounded t, u, v, with
// the exact terms as integers at one common power of two. Use it in bulk: Boost 1.74 normalises
// every cpp_rational with a binary gcd that is quadratic in the bit length, which makes solve()
// ~20x slower than decide() when the inputs' exponents spread over hundreds of binades.
//
// Throughput (GCC 12 -O3, one core of a lightly loaded machine; tests/oracle/oracle_bench):
// float unit-scale inputs: solve 130k/s, decide 310k/s; double unit-scale: solve 58k/s, decide
// 230k/s; double with exponents spread over the whole range (random bit patterns): solve 1.2k/s,
// decide 23k/s. An -O0 build is 5 to 10 times slower.
//
// Conventions are the kernel's: u is the weight of v1 (along e0), v the weight of v2 (along e1);
// det = e0 · (D × e1) = det[e0, e1, −D]; det > 0 is front-facing; cull::back rejects det < 0,
// cull::front rejects det > 0. The triangle and the t interval are closed.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <type_traits>
#include <utility>

// GCC 12 reports a false -Wmaybe-uninitialized inside boost::rational<cpp_int>::normalize() after
// inlining (a local `zero` that is initialised); silence it for Boost's code only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/multiprecision/cpp_int.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "rtri.hpp"

namespace rtri_oracle {

namespace mp = boost::multiprecision;
using integer = mp::cpp_int;
using rational = mp::cpp_rational;

/// The binary format of T: p significand bits (implicit bit included), exponents of normal
/// numbers in [emin, emax]; the smallest subnormal is 2^(emin − p + 1).
template <class T>
struct format {
  static_assert(std::is_floating_point_v<T> && std::numeric_limits<T>::is_iec559 &&
                    std::numeric_limits<T>::radix == 2 && std::numeric_limits<T>::digits <= 53,
                "rtri_oracle: T is an IEEE 754 binary32 or binary64 type (float or double)");
  static constexpr int p = std::numeric_limits<T>::digits;             // 24, 53
  static constexpr int emin = std::numeric_limits<T>::min_exponent - 1;  // -126, -1022
  static constexpr int emax = std::numeric_limits<T>::max_exponent - 1;  // 127, 1023
};

/// A finite binary floating-point value as m · 2^e with m odd (or m = 0, e = 0).
struct dyadic64 {
  std::int64_t m;
  long e;
};

/// Returns the exact dyadic form of a finite x (-0 gives 0). Throws std::domain_error on NaN/Inf.
template <class T>
dyadic64 to_dyadic(T x) {
  if (!std::isfinite(x)) throw std::domain_error("rtri_oracle::to_dyadic: non-finite input");
  if (x == T(0)) return {0, 0};
  int k = 0;
  const T f = std::frexp(x, &k);  // x = f·2^k, 1/2 <= |f| < 1, exact (also for subnormal x)
  std::int64_t m = static_cast<std::int64_t>(std::ldexp(f, format<T>::p));  // |m| < 2^p, exact
  long e = static_cast<long>(k) - format<T>::p;
  while (m % 2 == 0) {
    m /= 2;
    ++e;
  }
  return {m, e};
}

/// m · 2^e as a rational.
inline rational dyadic_to_rational(const integer& m, long e) {
  if (m == 0) return rational(0);
  if (e >= 0) return rational(integer(m << static_cast<unsigned>(e)));
  // Strip the factors of two first (Boost still normalises with a gcd).
  const unsigned z = std::min<unsigned>(static_cast<unsigned>(mp::lsb(mp::abs(m))),
                                        static_cast<unsigned>(-e));
  const unsigned k = static_cast<unsigned>(-e) - z;
  if (k == 0) return rational(integer(m >> z));
  return rational(integer(m >> z), integer(1) << k);
}

/// n/d as a rational, d != 0. (Boost 1.74's boost::rational<cpp_int> throws bad_rational for a
/// negative denominator, so the sign is moved to the numerator first.)
inline rational quotient(const integer& n, const integer& d) {
  if (d < 0) return rational(integer(-n), integer(-d));
  return rational(n, d);
}

/// Returns x exactly as a rational. Precondition: x finite (throws std::domain_error otherwise).
template <class T>
rational to_rational(T x) {
  const dyadic64 d = to_dyadic(x);
  return dyadic_to_rational(integer(d.m), d.e);
}

/// Returns the value of the quotient n/d correctly rounded to T: round to nearest, ties to even,
/// with gradual underflow to subnormals and overflow to ±inf. An exact zero gives +0; a nonzero
/// quotient that rounds to zero keeps its sign (−0 for a negative one), as IEEE 754 does.
/// Precondition: d != 0.
template <class T>
T round_quotient(const integer& n_in, const integer& d_in) {
  using F = format<T>;
  if (d_in == 0) throw std::domain_error("rtri_oracle::round_quotient: zero denominator");
  if (n_in == 0) return T(0);
  const bool negative = (n_in < 0) != (d_in < 0);
  const integer n = mp::abs(n_in);
  const integer d = mp::abs(d_in);
  const auto sign = [negative](T x) { return negative ? -x : x; };

  // E = floor(log2(n/d)): n/d lies in (2^(k-1), 2^(k+1)) for k = msb(n) − msb(d).
  const long k = static_cast<long>(mp::msb(n)) - static_cast<long>(mp::msb(d));
  const bool at_least_2k = k >= 0 ? n >= (d << static_cast<unsigned>(k))
                                  : (n << static_cast<unsigned>(-k)) >= d;
  const long E = at_least_2k ? k : k - 1;
  if (E > F::emax) return sign(std::numeric_limits<T>::infinity());  // >= 2^(emax+1)
  if (E < F::emin - F::p) return sign(T(0));  // < 2^(emin-p): below half the smallest subnormal

  // Quantum 2^qe of the result's binade (clamped at the subnormal quantum); m = n/d / 2^qe.
  const long qe = std::max<long>(E, F::emin) - (F::p - 1);
  integer num = n, den = d;
  if (qe >= 0)
    den <<= static_cast<unsigned>(qe);
  else
    num <<= static_cast<unsigned>(-qe);
  integer m, r;
  mp::divide_qr(num, den, m, r);
  r <<= 1;
  const int c = r.compare(den);  // compares the remainder with half a quantum
  if (c > 0 || (c == 0 && mp::bit_test(m, 0))) ++m;
  // m <= 2^p now; m = 2^p only after a carry into the next binade; m = 0 when q <= s/2.
  if (m == 0) return sign(T(0));
  if (qe + static_cast<long>(mp::msb(m)) > F::emax) return sign(std::numeric_limits<T>::infinity());
  const std::uint64_t mu = static_cast<std::uint64_t>(m);
  return sign(std::ldexp(static_cast<T>(mu), static_cast<int>(qe)));  // exact
}

/// Returns q correctly rounded to T (see round_quotient).
template <class T>
T round_to(const rational& q) {
  return round_quotient<T>(mp::numerator(q), mp::denominator(q));
}

enum class verdict { hit, invalid, degenerate, parallel, culled, outside_triangle, outside_interval };

inline const char* to_string(verdict v) {
  switch (v) {
    case verdict::hit: return "hit";
    case verdict::invalid: return "invalid";
    case verdict::degenerate: return "degenerate";
    case verdict::parallel: return "parallel";
    case verdict::culled: return "culled";
    case verdict::outside_triangle: return "outside_triangle";
    case verdict::outside_interval: return "outside_interval";
  }
  return "?";
}

inline std::ostream& operator<<(std::ostream& o, verdict v) { return o << to_string(v); }

/// The exact terms of the Cramer solve (exact differences e0, e1, b).
struct exact_terms {
  rational det, nu, nv, nt;  ///< det = e0·(D×e1), nu = b·(D×e1) = u·det, nv = D·(b×e0) = v·det, nt = e1·(b×e0) = t·det
  rational ad, au, av, at;   ///< A_d, A_u, A_v, A_t: the sums of the absolute values of the 6 monomials of each
  rational u, v, t;          ///< nu/det, nv/det, nt/det; 0 when det == 0
};

template <class T>
struct solution {
  verdict v;
  exact_terms x;
  T t_rounded, u_rounded, v_rounded;  ///< x.t, x.u, x.v correctly rounded to T; 0 when det == 0
};

/// The exact terms as integers at one common exponent: each value is (integer) · 2^exponent.
/// No rational is formed, so no gcd is computed (Boost 1.74 normalises every cpp_rational with
/// a binary gcd that costs O(bits^2), which dominates solve() when the inputs' exponents spread
/// over hundreds of binades). Signs and comparisons between these terms are integer operations.
struct exact_dyadic {
  integer det, nu, nv, nt, ad, au, av, at;
  long exponent;
};

/// What decide() returns: the verdict, the terms in dyadic form, the correctly rounded t, u, v.
template <class T>
struct decision {
  verdict v;
  exact_dyadic d;
  T t_rounded, u_rounded, v_rounded;  ///< nt/det, nu/det, nv/det correctly rounded; 0 when det == 0
};

template <class T>
struct gauss_result {
  bool singular;         ///< the matrix [e0 e1 −D] is singular (det == 0)
  rational det, u, v, t; ///< det[e0, e1, −D] and the solution; all 0 when singular
};

/// Every exact intermediate of the Cramer solve, as rationals (for tests and debugging).
struct rvec3 {
  rational x, y, z;
};
struct exact_intermediates {
  rvec3 e0, e1, b, P, Q, normal;  ///< normal = e0 × e1
  rational det, nu, nv, nt;
};

/// Which integer arithmetic solve() uses: automatic picks 1024-bit fixed-width integers when the
/// inputs' common integer scale fits (always for float), unbounded cpp_int otherwise.
/// `unbounded` forces cpp_int (tests compare both paths).
enum class arithmetic { automatic, unbounded };

namespace detail {

using int1024 = mp::int1024_t;

template <class I>
struct ivec {
  I x, y, z;
};
template <class I>
ivec<I> sub(const ivec<I>& a, const ivec<I>& b) {
  return {I(a.x - b.x), I(a.y - b.y), I(a.z - b.z)};
}
template <class I>
I dot(const ivec<I>& a, const ivec<I>& b) {
  return I(a.x * b.x + a.y * b.y + a.z * b.z);
}
template <class I>
ivec<I> cross(const ivec<I>& a, const ivec<I>& b) {
  return {I(a.y * b.z - a.z * b.y), I(a.z * b.x - a.x * b.z), I(a.x * b.y - a.y * b.x)};
}
template <class I>
ivec<I> cross_abs(const ivec<I>& a, const ivec<I>& b) {
  return {I(a.y * b.z + a.z * b.y), I(a.z * b.x + a.x * b.z), I(a.x * b.y + a.y * b.x)};
}
template <class I>
ivec<I> abs(const ivec<I>& a) {
  return {I(mp::abs(a.x)), I(mp::abs(a.y)), I(mp::abs(a.z))};
}
template <class I>
bool is_zero(const ivec<I>& a) {
  return a.x == 0 && a.y == 0 && a.z == 0;
}

/// The 15 input coordinates in exact dyadic form: S, D, v0, and either (v1, v2) or (e0, e1).
struct inputs {
  std::array<dyadic64, 15> c;
  bool edges_given;  ///< slots 9..14 hold e0, e1 instead of v1, v2
};

/// The Cramer terms in integers; every value below is (integer) · 2^(3·scale) for the
/// triple products, 2^scale for the vectors e0, e1, b, and 2^(2·scale) for P, Q, normal.
template <class I>
struct int_terms {
  ivec<I> e0, e1, b, D, P, Q, normal;
  I det, nu, nv, nt, ad, au, av, at;
};

template <class I>
int_terms<I> cramer(const inputs& in, long scale) {
  std::array<I, 15> v;
  for (std::size_t i = 0; i < 15; ++i) {
    const dyadic64& d = in.c[i];
    v[i] = d.m == 0 ? I(0) : I(I(d.m) << static_cast<unsigned>(d.e - scale));
  }
  const ivec<I> S{v[0], v[1], v[2]}, D{v[3], v[4], v[5]}, v0{v[6], v[7], v[8]};
  const ivec<I> a{v[9], v[10], v[11]}, c{v[12], v[13], v[14]};
  int_terms<I> k;
  k.e0 = in.edges_given ? a : sub(a, v0);
  k.e1 = in.edges_given ? c : sub(c, v0);
  k.b = sub(S, v0);
  k.D = D;
  k.P = cross(D, k.e1);
  k.det = dot(k.e0, k.P);
  k.nu = dot(k.b, k.P);
  k.Q = cross(k.b, k.e0);
  k.nv = dot(D, k.Q);
  k.nt = dot(k.e1, k.Q);
  k.normal = cross(k.e0, k.e1);
  const ivec<I> ae0 = abs(k.e0), ae1 = abs(k.e1), ab = abs(k.b), aD = abs(D);
  const ivec<I> cd = cross_abs(aD, ae1), cb = cross_abs(ab, ae0);
  k.ad = dot(ae0, cd);
  k.au = dot(ab, cd);
  k.av = dot(aD, cb);
  k.at = dot(ae1, cb);
  return k;
}

/// The common scale: the smallest exponent among nonzero inputs, and the bit length B of the
/// largest scaled input (every scaled input is an integer of magnitude < 2^B).
inline std::pair<long, long> scale_of(const inputs& in) {
  long lo = std::numeric_limits<long>::max();
  for (const dyadic64& d : in.c)
    if (d.m != 0) lo = std::min(lo, d.e);
  if (lo == std::numeric_limits<long>::max()) return {0, 0};
  long B = 0;
  for (const dyadic64& d : in.c) {
    if (d.m == 0) continue;
    long bits = 0;
    for (std::uint64_t a = d.m < 0 ? std::uint64_t(0) - std::uint64_t(d.m) : std::uint64_t(d.m); a != 0; a >>= 1)
      ++bits;
    B = std::max(B, bits + d.e - lo);
  }
  return {lo, B};
}

/// The fixed-width path is safe when every intermediate stays below 2^1023: inputs < 2^B,
/// differences < 2^(B+1), cross components < 2^(2B+3), triple products and absolute sums
/// < 3·2^(3B+4) < 2^(3B+6), det − nu − nv < 2^(3B+8).
inline bool fits_1024(long B) { return 3 * B + 8 <= 1020; }

template <class I>
integer to_integer(const I& x) {
  if constexpr (std::is_same_v<I, integer>)
    return x;
  else
    return integer(x);
}

/// The triple-product results as unbounded integers, with their common exponent 3·scale.
struct cramer_result {
  integer det, nu, nv, nt, ad, au, av, at;
  bool degenerate;  ///< e0 × e1 == 0 exactly
  long scale;       ///< each triple product above is (integer)·2^(3·scale)
};

template <class I>
cramer_result finish(const int_terms<I>& k, long scale) {
  return {to_integer(k.det), to_integer(k.nu), to_integer(k.nv), to_integer(k.nt),
          to_integer(k.ad),  to_integer(k.au), to_integer(k.av), to_integer(k.at),
          is_zero(k.normal), scale};
}

inline cramer_result run_cramer(const inputs& in, arithmetic a) {
  const auto [scale, B] = scale_of(in);
  if (a == arithmetic::automatic && fits_1024(B)) return finish(cramer<int1024>(in, scale), scale);
  return finish(cramer<integer>(in, scale), scale);
}

template <class T>
bool finite(const rtri::vec3<T>& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

template <class T>
inputs make_inputs(const rtri::ray<T>& r, const rtri::vec3<T>& v0, const rtri::vec3<T>& a,
                   const rtri::vec3<T>& c, bool edges_given) {
  const T xs[15] = {r.origin.x, r.origin.y, r.origin.z, r.dir.x, r.dir.y, r.dir.z, v0.x, v0.y,
                    v0.z,       a.x,        a.y,        a.z,        c.x,     c.y,     c.z};
  inputs in{};
  for (std::size_t i = 0; i < 15; ++i) in.c[i] = to_dyadic(xs[i]);
  in.edges_given = edges_given;
  return in;
}

inline int sgn(const integer& x) { return x.sign(); }

/// Compares the exact t = nt/det with a finite T bound: returns sign(t − bound), by integer
/// cross-multiplication (det != 0; nt and det share one exponent, which cancels).
template <class T>
int compare_t(const integer& nt, const integer& det, T bound) {
  const dyadic64 b = to_dyadic(bound);
  // t − bound = (nt − b.m·2^b.e·det) / det, so sign(t − bound) = sign(nt·s − b.m·2^b.e·|det|)·1
  // with s = sign(det).
  const integer lhs = det.sign() < 0 ? integer(-nt) : nt;
  const integer rhs = integer(b.m) * mp::abs(det);
  if (b.e >= 0) return lhs.compare(integer(rhs << static_cast<unsigned>(b.e)));
  return integer(lhs << static_cast<unsigned>(-b.e)).compare(rhs);
}

template <class T>
bool t_at_least(const integer& nt, const integer& det, T bound) {
  if (std::isinf(bound)) return bound < 0;
  return compare_t(nt, det, bound) >= 0;
}
template <class T>
bool t_at_most(const integer& nt, const integer& det, T bound) {
  if (std::isinf(bound)) return bound > 0;
  return compare_t(nt, det, bound) <= 0;
}

template <class T>
decision<T> decide_impl(const rtri::ray<T>& r, const rtri::vec3<T>& v0, const rtri::vec3<T>& a,
                        const rtri::vec3<T>& c, bool edges_given, rtri::cull cull, arithmetic arith) {
  decision<T> s{verdict::invalid, {}, T(0), T(0), T(0)};
  s.d.exponent = 0;
  if (!finite(r.origin) || !finite(r.dir) || !finite(v0) || !finite(a) || !finite(c) ||
      std::isnan(r.tmin) || std::isnan(r.tmax))
    return s;

  cramer_result k = run_cramer(make_inputs(r, v0, a, c, edges_given), arith);
  const int sd = sgn(k.det);
  if (sd != 0) {
    // The common exponent cancels in the quotients.
    s.u_rounded = round_quotient<T>(k.nu, k.det);
    s.v_rounded = round_quotient<T>(k.nv, k.det);
    s.t_rounded = round_quotient<T>(k.nt, k.det);
  }

  if (k.degenerate) {
    s.v = verdict::degenerate;
  } else if (sd == 0) {
    s.v = verdict::parallel;
  } else if ((cull == rtri::cull::back && sd < 0) || (cull == rtri::cull::front && sd > 0)) {
    s.v = verdict::culled;
  } else if (sgn(k.nu) * sd < 0 || sgn(k.nv) * sd < 0 || sgn(integer(k.det - k.nu - k.nv)) * sd < 0) {
    s.v = verdict::outside_triangle;  // u < 0, v < 0 or u + v > 1
  } else if (!t_at_least(k.nt, k.det, r.tmin) || !t_at_most(k.nt, k.det, r.tmax)) {
    s.v = verdict::outside_interval;
  } else {
    s.v = verdict::hit;
  }
  s.d = {std::move(k.det), std::move(k.nu), std::move(k.nv), std::move(k.nt), std::move(k.ad),
         std::move(k.au),  std::move(k.av), std::move(k.at), 3 * k.scale};
  return s;
}

template <class T>
solution<T> solve_impl(const rtri::ray<T>& r, const rtri::vec3<T>& v0, const rtri::vec3<T>& a,
                       const rtri::vec3<T>& c, bool edges_given, rtri::cull cull, arithmetic arith) {
  const decision<T> k = decide_impl(r, v0, a, c, edges_given, cull, arith);
  solution<T> s{k.v, {}, k.t_rounded, k.u_rounded, k.v_rounded};
  if (k.v == verdict::invalid) return s;
  const long e = k.d.exponent;
  s.x.det = dyadic_to_rational(k.d.det, e);
  s.x.nu = dyadic_to_rational(k.d.nu, e);
  s.x.nv = dyadic_to_rational(k.d.nv, e);
  s.x.nt = dyadic_to_rational(k.d.nt, e);
  s.x.ad = dyadic_to_rational(k.d.ad, e);
  s.x.au = dyadic_to_rational(k.d.au, e);
  s.x.av = dyadic_to_rational(k.d.av, e);
  s.x.at = dyadic_to_rational(k.d.at, e);
  if (k.d.det != 0) {
    s.x.u = quotient(k.d.nu, k.d.det);
    s.x.v = quotient(k.d.nv, k.d.det);
    s.x.t = quotient(k.d.nt, k.d.det);
  }
  return s;
}

template <class T>
gauss_result<T> gauss_impl(const rtri::ray<T>& r, const rtri::vec3<T>& v0, const rtri::vec3<T>& a,
                           const rtri::vec3<T>& c, bool edges_given) {
  const auto R = [](const rtri::vec3<T>& p) {
    return std::array<rational, 3>{to_rational(p.x), to_rational(p.y), to_rational(p.z)};
  };
  const auto S = R(r.origin), D = R(r.dir), V0 = R(v0), A = R(a), C = R(c);
  // Augmented matrix [e0 e1 −D | b], one row per coordinate.
  std::array<std::array<rational, 4>, 3> m;
  for (int i = 0; i < 3; ++i) {
    m[i][0] = edges_given ? A[i] : rational(A[i] - V0[i]);
    m[i][1] = edges_given ? C[i] : rational(C[i] - V0[i]);
    m[i][2] = -D[i];
    m[i][3] = S[i] - V0[i];
  }
  gauss_result<T> g{false, rational(1), rational(0), rational(0), rational(0)};
  for (int col = 0; col < 3; ++col) {
    int piv = -1;
    for (int row = col; row < 3; ++row)
      if (m[row][col] != 0) {
        piv = row;
        break;
      }
    if (piv < 0) return {true, rational(0), rational(0), rational(0), rational(0)};
    if (piv != col) {
      std::swap(m[piv], m[col]);
      g.det = -g.det;
    }
    g.det *= m[col][col];
    for (int row = col + 1; row < 3; ++row) {
      if (m[row][col] == 0) continue;
      const rational f = m[row][col] / m[col][col];
      for (int j = col; j < 4; ++j) m[row][j] -= f * m[col][j];
    }
  }
  std::array<rational, 3> x;
  for (int i = 2; i >= 0; --i) {
    rational acc = m[i][3];
    for (int j = i + 1; j < 3; ++j) acc -= m[i][j] * x[j];
    x[i] = acc / m[i][i];
  }
  g.u = x[0];
  g.v = x[1];
  g.t = x[2];
  return g;
}

}  // namespace detail

/// The exact solution and classification for the ray r and the triangle (v0, v1, v2), under the
/// cull option c. Order of the verdicts: invalid (NaN/Inf in any coordinate, or NaN tmin/tmax)
/// → degenerate (e0 × e1 == 0) → parallel (det == 0) → culled → outside_triangle (closed)
/// → outside_interval (closed [tmin, tmax], ±inf bounds allowed) → hit.
/// On invalid every field is 0.
template <class T>
solution<T> solve(const rtri::ray<T>& r, const rtri::vec3<T>& v0, const rtri::vec3<T>& v1,
                  const rtri::vec3<T>& v2, rtri::cull c = rtri::cull::none,
                  arithmetic a = arithmetic::automatic) {
  return detail::solve_impl(r, v0, v1, v2, false, c, a);
}

/// The same for the precomputed form: the triangle is v0 + u·e0 + v·e1 with the edges as given
/// (exact; v0 + e0 need not be representable).
template <class T>
solution<T> solve(const rtri::ray<T>& r, const rtri::triangle<T>& tri, rtri::cull c = rtri::cull::none,
                  arithmetic a = arithmetic::automatic) {
  return detail::solve_impl(r, tri.v0, tri.e0, tri.e1, true, c, a);
}

/// The verdict and the correctly rounded t, u, v exactly as solve() gives them, with the exact
/// terms in dyadic form instead of rationals: no gcd, much faster when exponents spread widely.
template <class T>
decision<T> decide(const rtri::ray<T>& r, const rtri::vec3<T>& v0, const rtri::vec3<T>& v1,
                   const rtri::vec3<T>& v2, rtri::cull c = rtri::cull::none,
                   arithmetic a = arithmetic::automatic) {
  return detail::decide_impl(r, v0, v1, v2, false, c, a);
}
template <class T>
decision<T> decide(const rtri::ray<T>& r, const rtri::triangle<T>& tri, rtri::cull c = rtri::cull::none,
                   arithmetic a = arithmetic::automatic) {
  return detail::decide_impl(r, tri.v0, tri.e0, tri.e1, true, c, a);
}

/// Gaussian elimination with exact pivoting on u·e0 + v·e1 − t·D = S − v0, in rationals.
/// Precondition: every coordinate finite (throws std::domain_error otherwise).
template <class T>
gauss_result<T> solve_gauss(const rtri::ray<T>& r, const rtri::vec3<T>& v0, const rtri::vec3<T>& v1,
                            const rtri::vec3<T>& v2) {
  return detail::gauss_impl(r, v0, v1, v2, false);
}
template <class T>
gauss_result<T> solve_gauss(const rtri::ray<T>& r, const rtri::triangle<T>& tri) {
  return detail::gauss_impl(r, tri.v0, tri.e0, tri.e1, true);
}

/// Every exact intermediate (e0, e1, b, P, Q, e0×e1, det, nu, nv, nt) of the Cramer solve.
/// Precondition: every coordinate finite.
template <class T>
exact_intermediates intermediates(const rtri::ray<T>& r, const rtri::vec3<T>& v0,
                                  const rtri::vec3<T>& v1, const rtri::vec3<T>& v2) {
  const detail::inputs in = detail::make_inputs(r, v0, v1, v2, false);
  const long scale = detail::scale_of(in).first;
  const detail::int_terms<integer> k = detail::cramer<integer>(in, scale);
  const auto R = [](const detail::ivec<integer>& a, long e) {
    return rvec3{dyadic_to_rational(a.x, e), dyadic_to_rational(a.y, e), dyadic_to_rational(a.z, e)};
  };
  return {R(k.e0, scale),     R(k.e1, scale),     R(k.b, scale),
          R(k.P, 2 * scale),  R(k.Q, 2 * scale),  R(k.normal, 2 * scale),
          dyadic_to_rational(k.det, 3 * scale), dyadic_to_rational(k.nu, 3 * scale),
          dyadic_to_rational(k.nv, 3 * scale),  dyadic_to_rational(k.nt, 3 * scale)};
}

}  // namespace rtri_oracle
