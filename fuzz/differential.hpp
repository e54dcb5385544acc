// differential.hpp — fuzz target 2: every mode against the exact rational oracle
// (tests/oracle/rtri_oracle.hpp), on the structured inputs of fuzz_case.hpp.
//
// exact mode (every cull, edges::closed and ::unique, barycentrics on and off):
//   * edges::closed: the decision is the oracle's (an exact t that rounds to ±inf is a miss) and
//     t, u, v are the oracle's correctly rounded values, bitwise (sign of zero included);
//   * edges::unique: the same decision wherever no edge function is exactly 0; elsewhere a hit
//     only where the closed triangle hits; the same outputs.
// fast mode (every cull × epsilon × barycentrics, vertex and precomputed overloads), with the
// bands and bounds of tests/property/bands.hpp — the property suite's definitions:
//   * where the decision is certified (no-overflow/underflow hypothesis S1–S4 holds and no band
//     contains the case) it is the oracle's;
//   * a hit under cull::back (front) has exact det > 0 (< 0) where that is certified;
//   * a hit's t, u, v are within E_t, E_u, E_v of the exact values where those bounds exist.
// watertight mode (every cull, barycentrics on and off): proofs/05-watertight.md proves the
// decision exact for the *kernel's* triangle (the input moved by the roundings of the translation
// and the shear), and claims no band against the input triangle. This target derives one
// (docs/fuzzing.md § watertight band; it is this target's, not a claim of the header):
//   δ  = 6·u_T·m + λ·(m + 1)        bound on the error of each sheared coordinate X_p, Y_p,
//                                   m = max |v_i − S| over the 9 exact translated coordinates,
//                                   λ the smallest subnormal of T;
//   ε  = 2δ·(4m + δ)                bound on |U − U*| for each edge function, U* the exact value
//                                   for the exact shear: U* = n_w/|D_z|, V* = n_u/|D_z|,
//                                   W* = n_v/|D_z| (Lemma O), with n_w = det − n_u − n_v;
//   Δt = 1.01·(6.1·ε·m + s·u_T·m) / ((s − 3ε)·|D_z|),   s = |det|/|D_z|,
//   E  = watertight_t<T>·m_z/|D_z|·(1 + 2^-20), m_z = max |v_i − S| along the axis k_z;
//   X  = 2λ_d/den_lo + λ_d + λ_d/|D_z| for double input (results in the subnormal range; 0 for
//        float), den_lo = (s − 3ε)·|D_z|;  m_b = 2u_d·|b| + λ_d at each finite end b.
// Where every |U*|, |V*|, |W*| > ε (and, for double input, hypothesis H2 holds for the computed
// sheared coordinates, and 2^-1010 ≤ |D_z| ≤ 2^1010, den within [2^-1010, 2^1010] and
// (s + 3ε)·m_z ≤ 2^1010, so that den and q·det ≈ 1/D_z stay normal and T_n does not overflow;
// its underflow is covered by X), the triangle decision and culling are the exact ones; where
// moreover tmin + Δt + X ≤ t* ≤ tmax − Δt − X the case must hit, and where
// t* < tmin − Δt − 2E − 2X − m_b or t* > tmax + Δt + 2E + 2X + m_b it must miss. A watertight
// hit's t is within Δt + 2E + 2X (+ its rounding to T) of the exact t where that is defined.
// Invariants (finite t in the interval, u, v ≥ 0, NaN is a miss, ...) are the robustness target's.
// The checks are run-time loops over options.hpp's tables (fast_sets, set_of): only the kernel
// calls are compiled per option set.
#pragma once

#include <cmath>
#include <limits>
#include <string>

// GCC 12 warns (-Wmaybe-uninitialized) inside Boost's rational normalisation once inlined here;
// the oracle header silences it for its own include, the same for the band code below.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "bands.hpp"
#include "rtri_oracle.hpp"
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "fuzz_case.hpp"
#include "options.hpp"
#include "rtri.hpp"

namespace rtri_fuzz {

using rtri_oracle::rational;
using rtri_oracle::verdict;

template <class T>
std::string show_rational(const rational& q) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(q));
  return buf;
}

template <class T>
bool bit_equal(T a, T b) {
  return a == b && std::signbit(a) == std::signbit(b);
}

/// The exact decision under a cull option from the cull::none decision.
template <class T>
bool exact_hit(const rtri_oracle::decision<T>& d, rtri::cull c) {
  if (d.v != verdict::hit) return false;
  const int s = d.d.det.sign();
  return c == rtri::cull::none || (c == rtri::cull::back ? s > 0 : s < 0);
}

/// The same from the rational solution (the exact det's sign).
template <class T>
bool exact_hit(const rtri_oracle::solution<T>& s, rtri::cull c) {
  if (s.v != verdict::hit) return false;
  return c == rtri::cull::none || (c == rtri::cull::back ? s.x.det > 0 : s.x.det < 0);
}

template <class T>
rtri_test::tri_case<T> as_tri_case(const tri_input<T>& c) {
  return rtri_test::tri_case<T>{c.r, c.v0, c.v1, c.v2, "fuzz"};
}

// ---- exact mode ---------------------------------------------------------------------------------

template <class T>
void check_exact_vs_oracle(report& rep, const tri_input<T>& c, const rtri_oracle::decision<T>& d) {
  using M = rtri::mode;
  using E = rtri::epsilon;
  using Ed = rtri::edges;
  const bool on_boundary = d.v != verdict::invalid &&
                           (d.d.nu == 0 || d.d.nv == 0 || rtri_oracle::integer(d.d.det - d.d.nu - d.d.nv) == 0);
  const std::string verdict_text = std::string(" (oracle: ") + rtri_oracle::to_string(d.v) + ")";
  const auto outputs = [&](const rtri::hit<T>& h, bool bary, const std::string& n) {
    if (!h.hit) return;
    rep.expect(bit_equal(h.t, d.t_rounded), n + ": t is the exact t correctly rounded (oracle " +
                                                show_hit(rtri::hit<T>{true, d.t_rounded, d.u_rounded, d.v_rounded}) + ")");
    if (bary) {
      rep.expect(bit_equal(h.u, d.u_rounded) && bit_equal(h.v, d.v_rounded),
                 n + ": u, v are the exact values correctly rounded (oracle " +
                     show_hit(rtri::hit<T>{true, d.t_rounded, d.u_rounded, d.v_rounded}) + ")");
    }
  };
  for (const rtri::cull cu : every_cull) {
    const bool want = exact_hit(d, cu) && std::isfinite(d.t_rounded);
    const option_set<T>& O = set_of<T>(M::exact, cu, E::relative);
    const option_set<T>& OB = set_of<T>(M::exact, cu, E::relative, false);
    const option_set<T>& U = set_of<T>(M::exact, cu, E::relative, true, true, Ed::unique);
    const rtri::hit<T> h = O.intersect(c.r, c.v0, c.v1, c.v2);
    const rtri::hit<T> hb = OB.intersect(c.r, c.v0, c.v1, c.v2);
    const rtri::hit<T> hu = U.intersect(c.r, c.v0, c.v1, c.v2);
    rep.expect(h.hit == want, O.name + ": " + show_hit(h) + ": the decision is the exact one" + verdict_text);
    rep.expect(hb.hit == want, OB.name + ": " + show_hit(hb) + ": the decision is the exact one" + verdict_text);
    outputs(h, true, O.name + ": " + show_hit(h));
    outputs(hb, false, OB.name + ": " + show_hit(hb));
    if (!on_boundary) {
      rep.expect(hu.hit == want, U.name + ": " + show_hit(hu) + ": off the boundary the decision is the exact one" +
                                     verdict_text);
    } else {
      rep.expect(!hu.hit || want, U.name + ": " + show_hit(hu) +
                                      ": on the boundary a hit only where the closed triangle hits" + verdict_text);
    }
    outputs(hu, true, U.name + ": " + show_hit(hu));
  }
}

// ---- fast mode ----------------------------------------------------------------------------------

template <class T>
struct fast_oracle {
  rtri_oracle::solution<T> s;
  rtri_test::fast_analysis<T> a;
};

/// The claims about one fast-mode result h of option set o.
template <class T>
void check_fast_one(report& rep, const rtri::hit<T>& h, const fast_oracle<T>& o, const option_set<T>& set,
                    const std::string& where) {
  using rtri_test::abs;
  const std::string n = set.name + where + ": " + show_hit(h);
  const auto& a = o.a;
  const bool certain = a.hypothesis() && !a.band.any(set.epsilon);
  const bool want = exact_hit(o.s, set.cull);
  if (certain) {
    rep.expect(h.hit == want, n + ": outside the bands the decision is the exact one (oracle: " +
                                  rtri_oracle::to_string(o.s.v) + ")");
  }
  if (!h.hit) return;
  const bool det_certain =
      a.hypothesis() && (set.epsilon == rtri::epsilon::relative || !a.band.det[static_cast<int>(set.epsilon)]);
  if (det_certain && set.cull != rtri::cull::none) {
    rep.expect(set.cull == rtri::cull::back ? o.s.x.det > 0 : o.s.x.det < 0,
               n + ": a culled hit is on the right side of the exact det");
  }
  if (a.hypothesis() && a.band.quotients_defined) {
    const auto within = [&](T got, const rational& exact, const rational& bound, const char* q) {
      const rational err = abs(rtri_oracle::to_rational(got) - exact);
      rep.expect(err <= bound, n + ": " + q + " within its bound E_" + q + " (exact " + show_rational<T>(exact) +
                                   ", error " + show_rational<T>(err) + ", bound " + show_rational<T>(bound) + ")");
    };
    within(h.t, o.s.x.t, a.band.E_t, "t");
    if (set.barycentrics) {
      within(h.u, o.s.x.u, a.band.E_u, "u");
      within(h.v, o.s.x.v, a.band.E_v, "v");
    }
  }
}

template <class T>
void check_fast_vs_oracle(report& rep, const tri_input<T>& c, const rtri_oracle::decision<T>& d) {
  // The rational solution and the bands cost a gcd per term; they are needed only where fast mode
  // hits (output bounds, culling side) or disagrees with the exact decision.
  bool need = false;
  const auto tri = rtri::precompute(c.v0, c.v1, c.v2);
  for (const option_set<T>& o : fast_sets<T>()) {
    const rtri::hit<T> h = o.intersect(c.r, c.v0, c.v1, c.v2);
    const rtri::hit<T> hp = o.intersect_precomputed(c.r, tri);
    need = need || h.hit || hp.hit || h.hit != exact_hit(d, o.cull) || hp.hit != exact_hit(d, o.cull);
  }
  if (!need || d.v == verdict::invalid) return;
  fast_oracle<T> o;
  o.s = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
  o.a = rtri_test::analyse_fast(as_tri_case(c), o.s);
  for (const option_set<T>& set : fast_sets<T>()) {
    check_fast_one(rep, set.intersect(c.r, c.v0, c.v1, c.v2), o, set, "");
    check_fast_one(rep, set.intersect_precomputed(c.r, tri), o, set, " (precomputed)");
  }
}

// ---- watertight mode ----------------------------------------------------------------------------

/// The computed sheared coordinates of the three vertices (steps 1–3 of proofs/05-watertight.md,
/// the same operations as the kernel: one rounding each) and the axis k_z.
template <class T>
struct sheared {
  int kz;
  T X[3], Y[3];
};

template <class T>
sheared<T> shear_of(const tri_input<T>& c) {
  const auto& D = c.r.dir;
  const T adx = std::fabs(D.x), ady = std::fabs(D.y), adz = std::fabs(D.z);
  const bool zx = (adx > ady) & (adx > adz);
  const bool zy = !(adx > ady) & (ady > adz);
  sheared<T> s{};
  s.kz = zx ? 0 : (zy ? 1 : 2);
  const auto comp = [](const rtri::vec3<T>& v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); };
  const T Dz = comp(D, s.kz);
  const bool swap = Dz < T(0);
  const int kx = swap ? (s.kz + 2) % 3 : (s.kz + 1) % 3, ky = swap ? (s.kz + 1) % 3 : (s.kz + 2) % 3;
  const T dzs = Dz != T(0) ? Dz : T(1);
  const T Sx = comp(D, kx) / dzs, Sy = comp(D, ky) / dzs;
  const rtri::vec3<T>* vs[3] = {&c.v0, &c.v1, &c.v2};
  for (int i = 0; i < 3; ++i) {
    const rtri::vec3<T> p{vs[i]->x - c.r.origin.x, vs[i]->y - c.r.origin.y, vs[i]->z - c.r.origin.z};
    s.X[i] = std::fma(-Sx, comp(p, s.kz), comp(p, kx));
    s.Y[i] = std::fma(-Sy, comp(p, s.kz), comp(p, ky));
  }
  return s;
}

/// The kernel's hypothesis on the sheared coordinates (proofs/05-watertight.md): for float input
/// that they are finite (Lemma R; a translation v − S or a shear that overflows float makes one
/// infinite or NaN, and the kernel misses: found by a hunt for counterexamples, 2026-12-15,
/// tests/fuzz_replay FuzzBandWatertight.*); for double input (H2): every non-zero computed sheared
/// coordinate within [2^-430, 2^511], which also excludes ±inf and NaN.
template <class T>
bool watertight_hypothesis(const sheared<T>& s) {
  if constexpr (std::is_same_v<T, float>) {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(s.X[i]) || !std::isfinite(s.Y[i])) return false;
    return true;
  } else {
    for (int i = 0; i < 3; ++i)
      for (T x : {s.X[i], s.Y[i]})
        if (x != 0 && !(std::fabs(x) >= 0x1p-430 && std::fabs(x) <= 0x1p511)) return false;
    return true;
  }
}

template <class T>
struct watertight_band {
  bool decided = false;  ///< the triangle decision (and culling) is certified
  bool inside = false;   ///< ... and it is "inside the closed triangle, non-degenerate"
  rational t, dt, E;     ///< exact t, Δt, E (when inside)
  rational X = 0;        ///< the subnormal-range term X (double input; 0 for float, Lemma R)
};

template <class T>
watertight_band<T> watertight_band_of(const tri_input<T>& c, const rtri_oracle::decision<T>& d) {
  using rtri_oracle::to_rational;
  using rtri_test::abs;
  watertight_band<T> b;
  if (d.v == verdict::invalid || d.d.det == 0) return b;
  const sheared<T> sh = shear_of(c);
  if (!watertight_hypothesis(sh)) return b;
  const rtri::vec3<T>* vs[3] = {&c.v0, &c.v1, &c.v2};
  const rational S[3] = {to_rational(c.r.origin.x), to_rational(c.r.origin.y), to_rational(c.r.origin.z)};
  rational m = 0, mz = 0;
  for (const auto* v : vs) {
    const rational p[3] = {to_rational(v->x) - S[0], to_rational(v->y) - S[1], to_rational(v->z) - S[2]};
    for (int k = 0; k < 3; ++k) {
      m = std::max(m, abs(p[k]));
      if (k == sh.kz) mz = std::max(mz, abs(p[k]));
    }
  }
  const T dz = sh.kz == 0 ? c.r.dir.x : (sh.kz == 1 ? c.r.dir.y : c.r.dir.z);
  const rational Dz = abs(to_rational(dz));
  if (Dz == 0) return b;
  // (H2) also asks the step-6 values to be normal: among them fl(q·det) ≈ 1/D_z, from which the
  // kernel's t bound E is formed. Below |D_z| = 2^-1024 it overflows, E is +inf and the kernel
  // keeps any hit of the triangle with t clamped into the interval (found by this target,
  // 2026-12-15: tests/fuzz_replay, FuzzFindingDifferential); above 2^1022 it is subnormal and E
  // loses its relative accuracy. The margins 2^∓1010 are those of the den test below, as the
  // property suite's band has [2^-1020, 2^1020] (tests/property/watertight_band.hpp). Float input
  // always passes (2^-149 ≤ |D_z| < 2^128, Lemma R).
  const rational small = rtri_test::pow2(-1010), big = rtri_test::pow2(1010);  // the margins
  if (Dz < small || Dz > big) return b;
  const rational u = rtri_test::unit_roundoff<T>(), lambda = rtri_test::denorm_min<T>();
  const rational delta = 6 * u * m + lambda * (m + 1);
  const rational eps = 2 * delta * (4 * m + delta);
  const long e = d.d.exponent;
  const rational det = rtri_oracle::dyadic_to_rational(d.d.det, e);
  const int sd = det > 0 ? 1 : -1;
  // Sign-normalised exact edge functions of the exact shear.
  const rational V = sd * rtri_oracle::dyadic_to_rational(d.d.nu, e) / Dz;
  const rational W = sd * rtri_oracle::dyadic_to_rational(d.d.nv, e) / Dz;
  const rational U = sd * rtri_oracle::dyadic_to_rational(rtri_oracle::integer(d.d.det - d.d.nu - d.d.nv), e) / Dz;
  for (const rational* x : {&U, &V, &W})
    if (abs(*x) <= eps) return b;
  b.decided = true;
  b.inside = U > 0 && V > 0 && W > 0;
  if (!b.inside) return b;
  const rational s = abs(det) / Dz;
  if (s <= 3 * eps) {
    b.decided = false;
    return b;
  }
  // den = det_wt·D_z must be a normal double, det_wt finite (double input; float: Lemma R), and
  // T_n = U·Z_A + V·Z_B + W·Z_C must not overflow: its edge functions have one sign, so its terms
  // sum to at most (s + 3ε)·m_z (a missing condition found by review, 2026-12-15: T_n overflowed
  // while det and den were normal, and the kernel missed; tests/fuzz_replay,
  // FuzzBandWatertight.*; the property band's "(H2) step 6: T_n near overflow").
  const rational lo = (s - 3 * eps) * Dz, hi = (s + 3 * eps) * Dz;
  if (lo < small || hi > big || s + 3 * eps > big || (s + 3 * eps) * mz > big) {
    b.decided = false;
    return b;
  }
  b.t = rtri_oracle::quotient(d.d.nt, d.d.det);
  b.dt = rational(101, 100) * (rational(61, 10) * eps * m + s * u * m) / ((s - 3 * eps) * Dz);
  b.E = to_rational(rtri::bounds::watertight_t<T>) * mz * (1 + u) / Dz * (1 + rtri_test::pow2(-20));
  // X: absolute errors of results in double's subnormal range (proofs/05 § 5.10): three roundings
  // in T_n magnified by |q| ≤ 1.01/den, one in t, one in fl(c·m_z) times |q·det|. (H2) leaves
  // them out; the band allows them, as the property suite's does (found by the same review: with
  // every coordinate about 2^-400, T_n's products are below 2^-1074 and round to 0).
  if constexpr (std::is_same_v<T, double>) {
    const rational ld = rtri_test::denorm_min<double>();
    b.X = 2 * ld / lo + ld + ld / Dz;
  }
  return b;
}

template <class T>
void check_watertight_vs_oracle(report& rep, const tri_input<T>& c, const rtri_oracle::decision<T>& d) {
  using M = rtri::mode;
  using E = rtri::epsilon;
  using rtri_oracle::to_rational;
  using rtri_test::abs;
  bool any_hit = false;
  rtri::hit<T> hs[3], hbs[3];
  for (const rtri::cull cu : every_cull) {
    hs[static_cast<int>(cu)] = set_of<T>(M::watertight, cu, E::relative).intersect(c.r, c.v0, c.v1, c.v2);
    hbs[static_cast<int>(cu)] = set_of<T>(M::watertight, cu, E::relative, false).intersect(c.r, c.v0, c.v1, c.v2);
    any_hit = any_hit || hs[static_cast<int>(cu)].hit;
  }
  const bool disagree = any_hit != (d.v == verdict::hit);
  if (!any_hit && !disagree) return;  // nothing to bound, nothing to explain
  const watertight_band<T> b = watertight_band_of(c, d);
  if (!b.decided) return;
  const rational u = rtri_test::unit_roundoff<T>(), lambda = rtri_test::denorm_min<T>();
  const rational ud = rtri_test::unit_roundoff<double>(), ld = rtri_test::denorm_min<double>();
  const int sd = d.d.det.sign();
  for (int ci = 0; ci < 3; ++ci) {
    const auto cu = static_cast<rtri::cull>(ci);
    const bool side = cu == rtri::cull::none || (cu == rtri::cull::back ? sd > 0 : sd < 0);
    for (const rtri::hit<T>* h : {&hs[ci], &hbs[ci]}) {
      const std::string n = std::string("mode::watertight cull::") + name_of(cu) +
                            (h == &hbs[ci] ? " barycentrics=false" : "") + ": " + show_hit(*h);
      if (!b.inside || !side) {
        rep.expect(!h->hit, n + ": outside the band, a ray outside the triangle (or culled) misses (oracle: " +
                                rtri_oracle::to_string(d.v) + ")");
        continue;
      }
      const bool lower = std::isfinite(c.r.tmin), upper = std::isfinite(c.r.tmax);
      const rational tmin = lower ? to_rational(c.r.tmin) : rational(0), tmax = upper ? to_rational(c.r.tmax) : rational(0);
      // proofs/05 § 5.10: kept when t* ≥ tmin + Δt + X; dropped when t* < tmin − (Δt + 2E + 2X + m_b),
      // m_b = 2u_d·|b| + λ_d (what the double fl(t + E) ≥ b allows below b); likewise at tmax.
      const rational mb_lo = 2 * ud * abs(tmin) + ld, mb_hi = 2 * ud * abs(tmax) + ld;
      const bool surely_in = c.r.tmin <= c.r.tmax && (!lower || b.t >= tmin + b.dt + b.X) &&
                             (!upper || b.t <= tmax - b.dt - b.X) &&
                             abs(b.t) + b.dt + 2 * b.E + 2 * b.X < rtri_oracle::to_rational(std::numeric_limits<T>::max());
      const bool surely_out = c.r.tmin > c.r.tmax || (lower && b.t < tmin - b.dt - 2 * b.E - 2 * b.X - mb_lo) ||
                              (upper && b.t > tmax + b.dt + 2 * b.E + 2 * b.X + mb_hi);
      if (surely_in) rep.expect(h->hit, n + ": outside the band, a ray through the triangle with t in the interval hits");
      if (surely_out) rep.expect(!h->hit, n + ": outside the band, a t outside the interval misses");
      if (h->hit) {
        const rational err = abs(to_rational(h->t) - b.t);
        const rational bound = b.dt + 2 * b.E + 2 * b.X + u * (abs(b.t) + b.dt + 2 * b.E + 2 * b.X) + lambda;
        rep.expect(err <= bound, n + ": t within the band's bound of the exact t (exact " + show_rational<T>(b.t) +
                                     ", error " + show_rational<T>(err) + ", bound " + show_rational<T>(bound) + ")");
      }
    }
  }
}

/// Every differential claim for one input.
template <class T>
report check_differential(const tri_input<T>& c) {
  report rep;
  const rtri_oracle::decision<T> d = rtri_oracle::decide(c.r, c.v0, c.v1, c.v2);
  check_exact_vs_oracle(rep, c, d);
  check_fast_vs_oracle(rep, c, d);
  check_watertight_vs_oracle(rep, c, d);
  return rep;
}

}  // namespace rtri_fuzz
