// bands.hpp — fast mode's decision bands, output bounds and no-overflow/underflow hypothesis, in
// exact arithmetic, for the property suite and the accuracy report.
//
// The formulas are those of proofs/03-fast-mode.md (names shared with .notes and the proofs):
//   u_T = 2^-24 (float), 2^-53 (double);   gamma(n) = n·u_T / (1 − n·u_T)
//   det, N_u, N_v, N_t: the exact Cramer terms; A_d, A_u, A_v, A_t: sums of |monomials|.
//   |det^ − det| ≤ gamma(7)·A_d, |N_u^ − N_u| ≤ gamma(7)·A_u, |N_v^ − N_v| ≤ gamma(7)·A_v, and
//   |N_t^ − N_t| ≤ gamma(8)·A_t: a monomial of N_t = e1·(b×e0) meets three rounded differences,
//   so eight roundings (proofs/03-fast-mode.md, Theorem 3.2; `numerator_gamma` below).
//   Decision bands — fast mode can disagree with the exact decision only if one of them holds:
//     det band  |det| ≤ gamma(7)·A_d + thr_bound, thr_bound = 0 (epsilon::none),
//               T(absolute_epsilon) (absolute), thr_rel of proofs/03 § 3.4 (relative: the relative
//               part and the absolute underflow term fast_det_tiny·(‖e0‖₁ + 2))
//     u band    |N_u| ≤ gamma(7)·A_u            v band  |N_v| ≤ gamma(7)·A_v
//     w band    |det − N_u − N_v| ≤ gamma(7)·A_d + gamma(8)·(A_u + A_v)
//     t band    |t − tmin| ≤ E_t or |t − tmax| ≤ E_t   (finite bounds only)
//   Output bound for q in {t, u, v}, valid when |det| > gamma(7)·A_d, with ε_u = gamma(7)·A_u,
//   ε_v = gamma(7)·A_v, ε_t = gamma(8)·A_t (proofs/03-fast-mode.md § 3.4):
//     E1_q = (ε_q + |q|·gamma(7)·A_d) / (|det| − gamma(7)·A_d)
//     E_q  = E1_q + u_T·(|q| + E1_q) + denorm_min/2
//   The last term is this suite's addition to the proofs' E_q: a quotient in the subnormal range
//   is rounded with an absolute error up to half the smallest subnormal, not u_T relative.
//
// The proofs' hypothesis (H1) "no intermediate overflows or underflows" is checked through
// sufficient conditions S1–S4 on the exact inputs, with margins that make it hold for the computed
// values too, with or without FMA contraction (p = significand bits, emin/emax = exponent range
// of normal numbers):
//   S1  every exact difference e0, e1, b has magnitude < 2^(emax−3) (no overflow in them);
//   S2  every nonzero exact two-factor monomial of P = D×e1 and Q = b×e0 (D_y·e1_z, ...) has
//       magnitude in [2^(emin+2p+4), 2^(emax−7)): these products, and a fused a·b − c·d, stay
//       normal (a nonzero a·b − fl(c·d) is at least about 2^-2p·|a·b|);
//   S3  every nonzero exact three-factor monomial of det, N_u, N_v, N_t is at least
//       2^(emin+2p+8), and A_d, A_u, A_v, A_t < 2^(emax−7): the products of a level-one value by
//       a (possibly cancelled) P or Q component stay normal, the sums stay finite;
//   S4  |q| + E_q ≤ the largest finite value for q = t, u, v (no quotient overflows).
// Additions never underflow harmfully (a sum in the subnormal range is exact).
#pragma once

#include <array>
#include <string>
#include <type_traits>
#include <vector>

#include "generators.hpp"
#include "rtri.hpp"
#include "rtri_oracle.hpp"

namespace rtri_test {

using rational = rtri_oracle::rational;
using integer = rtri_oracle::integer;

template <class T>
using fmt = rtri_oracle::format<T>;

/// 2^k as a rational.
inline rational pow2(long k) {
  return k >= 0 ? rational(integer(1) << static_cast<unsigned>(k))
                : rational(integer(1), integer(1) << static_cast<unsigned>(-k));
}
template <class T>
rational unit_roundoff() {
  return pow2(-fmt<T>::p);
}
/// gamma(n) = n·u / (1 − n·u), exactly.
template <class T>
rational gamma(int n) {
  const rational nu = n * unit_roundoff<T>();
  return nu / (1 - nu);
}
template <class T>
rational max_finite() {
  return rtri_oracle::to_rational(std::numeric_limits<T>::max());
}
template <class T>
rational denorm_min() {
  return pow2(fmt<T>::emin - fmt<T>::p + 1);
}
inline rational abs(const rational& x) { return x < 0 ? rational(-x) : x; }

// ---- The exact expression tree of fast mode ------------------------------------------------
/// Every node of the kernel's computation (the order of .notes/helpers-common.md and src/rtri.hpp)
/// with the exact inputs, as integers: the value of a node of level k is n·2^(k·scale).
template <class T>
struct exact_tree {
  bool finite = false;  ///< every coordinate finite (otherwise nothing below is computed)
  long scale = 0;
  struct node {
    integer n;
    int level;
  };
  std::vector<node> nodes;     ///< every value the kernel computes (before the quotients)
  std::vector<node> two;       ///< the two-factor monomials of P and Q
  std::vector<node> three;     ///< the three-factor monomials of det, N_u, N_v, N_t
  integer e0[3], e1[3], b[3];  ///< level 1
  integer M;                   ///< level 3: M = |e0| · (|D| ×abs |e1|)

  /// The value of the level-k integer n (for logs and the relative threshold).
  rational value(const integer& n, int level) const {
    return rtri_oracle::dyadic_to_rational(n, level * scale);
  }
};

template <class T>
exact_tree<T> tree_of(const tri_case<T>& c) {
  exact_tree<T> t;
  const T in[15] = {c.r.origin.x, c.r.origin.y, c.r.origin.z, c.r.dir.x, c.r.dir.y,
                    c.r.dir.z,    c.v0.x,       c.v0.y,       c.v0.z,    c.v1.x,
                    c.v1.y,       c.v1.z,       c.v2.x,       c.v2.y,    c.v2.z};
  for (T x : in)
    if (!std::isfinite(x)) return t;
  t.finite = true;
  rtri_oracle::dyadic64 d[15];
  long lo = 0;
  bool any = false;
  for (int i = 0; i < 15; ++i) {
    d[i] = rtri_oracle::to_dyadic(in[i]);
    if (d[i].m != 0 && (!any || d[i].e < lo)) {
      lo = d[i].e;
      any = true;
    }
  }
  t.scale = lo;
  integer v[15];
  for (int i = 0; i < 15; ++i)
    v[i] = d[i].m == 0 ? integer(0) : integer(integer(d[i].m) << static_cast<unsigned>(d[i].e - lo));
  const integer *S = v, *D = v + 3, *V0 = v + 6, *V1 = v + 9, *V2 = v + 12;
  using node = typename exact_tree<T>::node;
  const auto add = [&t](const integer& n, int level) -> const integer& {
    t.nodes.push_back(node{n, level});
    return t.nodes.back().n;
  };
  for (int i = 0; i < 3; ++i) {
    t.e0[i] = add(V1[i] - V0[i], 1);
    t.e1[i] = add(V2[i] - V0[i], 1);
    t.b[i] = add(S[i] - V0[i], 1);
  }
  // cross(a, b) = (a.y·b.z − a.z·b.y, a.z·b.x − a.x·b.z, a.x·b.y − a.y·b.x)
  const int I[3] = {1, 2, 0}, J[3] = {2, 0, 1};
  const auto cross = [&](const integer* a, const integer* bb, integer* out, bool abs_sum) {
    for (int k = 0; k < 3; ++k) {
      integer p = a[I[k]] * bb[J[k]], q = a[J[k]] * bb[I[k]];
      if (abs_sum) {
        p = boost::multiprecision::abs(p);
        q = boost::multiprecision::abs(q);
      } else {
        t.two.push_back(node{p, 2});
        t.two.push_back(node{q, 2});
      }
      add(p, 2);
      add(q, 2);
      out[k] = add(abs_sum ? integer(p + q) : integer(p - q), 2);
    }
  };
  // dot(a, b) = (a.x·b.x + a.y·b.y) + a.z·b.z
  const auto dot = [&](const integer* a, const integer* bb) {
    const integer x = add(a[0] * bb[0], 3), y = add(a[1] * bb[1], 3), z = add(a[2] * bb[2], 3);
    const integer xy = add(x + y, 3);
    return add(xy + z, 3);
  };
  // The three-factor monomials: f_k times each of the two products of the cross component k.
  const auto monomials = [&](const integer* f, const integer* a, const integer* bb) {
    for (int k = 0; k < 3; ++k) {
      t.three.push_back(node{f[k] * a[I[k]] * bb[J[k]], 3});
      t.three.push_back(node{f[k] * a[J[k]] * bb[I[k]], 3});
    }
  };
  integer P[3], Q[3], CA[3];
  cross(D, t.e1, P, false);
  const integer det = dot(t.e0, P);
  const integer nu = dot(t.b, P);
  cross(t.b, t.e0, Q, false);
  const integer nv = dot(D, Q);
  dot(t.e1, Q);  // nt
  add(nu + nv, 3);  // ±(au + av) of the edge test
  monomials(t.e0, D, t.e1);
  monomials(t.b, D, t.e1);
  monomials(D, t.b, t.e0);
  monomials(t.e1, t.b, t.e0);
  // M = |e0| · (|D| ×abs |e1|), the relative threshold's scale
  integer aD[3], ae1[3], ae0[3];
  for (int i = 0; i < 3; ++i) {
    aD[i] = boost::multiprecision::abs(D[i]);
    ae1[i] = boost::multiprecision::abs(t.e1[i]);
    ae0[i] = boost::multiprecision::abs(t.e0[i]);
  }
  cross(aD, ae1, CA, true);
  t.M = dot(ae0, CA);
  (void)det;
  return t;
}

/// floor(log2 |n|) for n ≠ 0.
inline long msb(const integer& n) { return static_cast<long>(boost::multiprecision::msb(boost::multiprecision::abs(n))); }

/// Whether n·2^e is exactly a value of T (finite).
template <class T>
bool representable(const integer& n, long e) {
  if (n == 0) return true;
  const integer a = boost::multiprecision::abs(n);
  const long hi = static_cast<long>(boost::multiprecision::msb(a));
  const long z = static_cast<long>(boost::multiprecision::lsb(a));
  return hi - z + 1 <= fmt<T>::p && z + e >= fmt<T>::emin - fmt<T>::p + 1 && hi + e <= fmt<T>::emax;
}

/// Every node of the tree is exactly representable, so fast mode computes every intermediate
/// exactly, with or without FMA contraction (a fused operation rounds an exact node value).
template <class T>
bool every_intermediate_representable(const exact_tree<T>& t) {
  if (!t.finite) return false;
  for (const auto& nd : t.nodes)
    if (!representable<T>(nd.n, nd.level * t.scale)) return false;
  return true;
}

/// S1–S3 (see the top of this file); nullptr when they hold, else the first condition that fails.
template <class T>
const char* products_stay_normal(const exact_tree<T>& t, const rtri_oracle::exact_terms& x) {
  if (!t.finite) return "non-finite input";
  constexpr long p = fmt<T>::p, emin = fmt<T>::emin, emax = fmt<T>::emax;
  const long s = t.scale;
  for (int i = 0; i < 3; ++i)
    for (const integer* n : {&t.e0[i], &t.e1[i], &t.b[i]})
      if (*n != 0 && msb(*n) + s > emax - 4) return "S1: a difference near overflow";
  for (const auto& nd : t.two) {
    if (nd.n == 0) continue;
    const long m = msb(nd.n) + 2 * s;
    if (m < emin + 2 * p + 4) return "S2: a two-factor product near underflow";
    if (m > emax - 8) return "S2: a two-factor product near overflow";
  }
  for (const auto& nd : t.three)
    if (nd.n != 0 && msb(nd.n) + 3 * s < emin + 2 * p + 8) return "S3: a three-factor monomial near underflow";
  const rational big = pow2(emax - 7);
  for (const rational* A : {&x.ad, &x.au, &x.av, &x.at})
    if (*A >= big) return "S3: an absolute sum near overflow";
  return nullptr;
}

// ---- Bands and bounds ----------------------------------------------------------------------
template <class T>
struct fast_bands {
  bool quotients_defined = false;  ///< |det| > gamma(7)·A_d, so E_t, E_u, E_v hold
  rational E_t, E_u, E_v;
  bool det[3] = {true, true, true};  ///< det band, indexed by rtri::epsilon (none, absolute, relative)
  bool u = true, v = true, w = true, t = true;

  bool any(rtri::epsilon e) const { return det[static_cast<int>(e)] || u || v || w || t; }
  std::string names(rtri::epsilon e) const {
    std::string s;
    if (det[static_cast<int>(e)]) s += " det";
    if (u) s += " u";
    if (v) s += " v";
    if (w) s += " w";
    if (t) s += " t";
    return s.empty() ? " none" : s;
  }
};

/// The n of the bound gamma(n)·A of each computed term: 7 for det, N_u, N_v; 8 for N_t.
inline int numerator_gamma(char q) { return q == 't' ? 8 : 7; }

/// E_q for q = x.t ('t'), x.u ('u') or x.v ('v').
template <class T>
rational output_bound(char which, const rational& q, const rational& Aq, const rtri_oracle::exact_terms& x) {
  const rational g7 = gamma<T>(7);
  const rational e1 = (gamma<T>(numerator_gamma(which)) * Aq + abs(q) * g7 * x.ad) / (abs(x.det) - g7 * x.ad);
  return e1 + unit_roundoff<T>() * (abs(q) + e1) + denorm_min<T>() / 2;
}

/// The largest threshold epsilon::relative can compute (proofs/03-fast-mode.md § 3.4, thr_rel):
/// c·(1 + gamma(9))·A_d + (tau + c·λ)·(1 + gamma(7))·(‖e0‖₁ + 2) + (1 + u)·λ, with c = fast_det,
/// tau = fast_det_tiny, λ the smallest subnormal and ‖e0‖₁ of the exact difference v1 − v0.
template <class T>
rational relative_threshold_bound(const tri_case<T>& c, const rtri_oracle::exact_terms& x) {
  using rtri_oracle::to_rational;
  const rational cd = to_rational(rtri::bounds::fast_det<T>);
  const rational tau = to_rational(rtri::bounds::fast_det_tiny<T>);
  const rational lambda = to_rational(std::numeric_limits<T>::denorm_min());
  const rational e0_l1 = abs(to_rational(c.v1.x) - to_rational(c.v0.x)) +
                         abs(to_rational(c.v1.y) - to_rational(c.v0.y)) +
                         abs(to_rational(c.v1.z) - to_rational(c.v0.z));
  return cd * (1 + gamma<T>(9)) * x.ad + (tau + cd * lambda) * (1 + gamma<T>(7)) * (e0_l1 + 2) +
         (1 + unit_roundoff<T>()) * lambda;
}

template <class T>
fast_bands<T> bands_of(const tri_case<T>& c, const rtri_oracle::exact_terms& x, double absolute_epsilon) {
  fast_bands<T> b;
  const rational g7 = gamma<T>(7), g8 = gamma<T>(8), u = unit_roundoff<T>();
  const rational err_d = g7 * x.ad;
  const rational adet = abs(x.det);
  const rational thr_bound[3] = {
      rational(0), rtri_oracle::to_rational(static_cast<T>(absolute_epsilon)),
      relative_threshold_bound<T>(c, x)};
  for (int e = 0; e < 3; ++e) b.det[e] = adet <= err_d + thr_bound[e];
  b.u = abs(x.nu) <= g7 * x.au;
  b.v = abs(x.nv) <= g7 * x.av;
  b.w = abs(x.det - x.nu - x.nv) <= err_d + g8 * (x.au + x.av);
  b.quotients_defined = adet > err_d;
  if (!b.quotients_defined) return b;  // the det band holds for every epsilon: t band moot
  b.E_t = output_bound<T>('t', x.t, x.at, x);
  b.E_u = output_bound<T>('u', x.u, x.au, x);
  b.E_v = output_bound<T>('v', x.v, x.av, x);
  b.t = false;
  for (T bound : {c.r.tmin, c.r.tmax})
    if (std::isfinite(bound) && abs(x.t - rtri_oracle::to_rational(bound)) <= b.E_t) b.t = true;
  return b;
}

/// Everything the properties need to know about one case in fast mode.
template <class T>
struct fast_analysis {
  exact_tree<T> tree;
  fast_bands<T> band;
  const char* outside = nullptr;  ///< the first hypothesis condition violated, nullptr if none
  bool hypothesis() const { return outside == nullptr; }
};

template <class T>
fast_analysis<T> analyse_fast(const tri_case<T>& c, const rtri_oracle::solution<T>& s,
                              double absolute_epsilon = rtri::defaults::absolute_epsilon) {
  fast_analysis<T> a;
  a.tree = tree_of(c);
  if (s.v == rtri_oracle::verdict::invalid || !a.tree.finite) {
    a.outside = "non-finite input";
    return a;
  }
  a.band = bands_of(c, s.x, absolute_epsilon);
  a.outside = products_stay_normal(a.tree, s.x);
  if (!a.outside && a.band.quotients_defined) {
    const rational big = max_finite<T>();
    if (abs(s.x.t) + a.band.E_t > big || abs(s.x.u) + a.band.E_u > big || abs(s.x.v) + a.band.E_v > big)
      a.outside = "S4: a quotient near overflow";
  }
  return a;
}

}  // namespace rtri_test
