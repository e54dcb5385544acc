// robustness.hpp — the claims every option set makes for every input, checked without an oracle.
//
// For each of the option sets that exist (options.hpp: 36 fast × 2 overloads, 15 watertight,
// 15 exact; float and double):
//   * a hit has finite t with tmin ≤ t ≤ tmax, finite u, v ≥ 0 and u + v ≤ 1 + slack
//     (fast: 2u_T/(1 − u_T) + the smallest subnormal, kernels.hpp's range_slack; exact: u_T +
//     the smallest subnormal; watertight claims no bound: 8u_T is this target's sanity limit);
//     with barycentrics off u = v = 0; a miss reports t = u = v = 0;
//   * NaN or ±Inf in any coordinate, a NaN bound, an empty interval, a repeated vertex or a zero
//     direction is a miss (under reject_nonfinite = false as well: proofs/04-nan-inf.md § 4.4) —
//     except v1 = v2 in fast mode with epsilon::none or ::absolute, which test the computed det
//     (e0·fl(D × e0) need not be 0) and claim nothing about zero-area triangles;
//   * the same input gives bitwise the same output (two calls);
//   * options that claim to change nothing change nothing: epsilon in exact and watertight mode,
//     reject_nonfinite in watertight mode and for finite input everywhere, barycentrics for the
//     decision and t; cull::none hits exactly when back or front does (not both);
//     the precomputed overload equals the vertex one (fast mode);
//   * exact mode: the filter and the exact path give bitwise the same result
//     (rtri::detail::exact_slow), and edges::unique hits only where edges::closed hits, with the
//     same t, u, v.
// Bitwise comparisons between fast-mode option sets are made only on builds without FMA
// contraction (options.hpp, fast_bitwise_across_calls).
// The checks are run-time loops over options.hpp's tables (fast_sets, set_of): only the kernel
// calls are compiled per option set.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "fuzz_case.hpp"
#include "options.hpp"
#include "rtri.hpp"

namespace rtri_fuzz {

template <class T>
struct input_facts {
  bool nonfinite = false;  ///< NaN or ±Inf in a coordinate
  bool nan_bound = false;
  bool empty = false;      ///< tmin > tmax
  bool zero_det = false;   ///< v0 = v1, v0 = v2 or D = 0: every mode computes det = 0 exactly
  bool v1_is_v2 = false;   ///< v1 = v2 ≠ v0: e0 = e1, but fl(D × e1) is not exactly orthogonal to e0
  /// The inputs every option set must miss. A zero-area triangle with v1 = v2 is a miss by claim
  /// in exact and watertight mode and under epsilon::relative; fast mode with epsilon::none or
  /// ::absolute tests the computed det, which rounding can make non-zero (no claim).
  bool must_miss(rtri::mode m, rtri::epsilon e) const {
    const bool degenerate_claimed = zero_det || (v1_is_v2 && (m != rtri::mode::fast || e == rtri::epsilon::relative));
    return nonfinite || nan_bound || empty || degenerate_claimed;
  }
};

template <class T>
input_facts<T> facts_of(const tri_input<T>& c) {
  input_facts<T> f;
  const rtri::vec3<T>* vs[5] = {&c.r.origin, &c.r.dir, &c.v0, &c.v1, &c.v2};
  for (const auto* v : vs)
    if (!std::isfinite(v->x) || !std::isfinite(v->y) || !std::isfinite(v->z)) f.nonfinite = true;
  f.nan_bound = std::isnan(c.r.tmin) || std::isnan(c.r.tmax);
  f.empty = c.r.tmin > c.r.tmax;
  const auto eq = [](const rtri::vec3<T>& a, const rtri::vec3<T>& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  };
  f.zero_det = !f.nonfinite && (eq(c.v0, c.v1) || eq(c.v0, c.v2) || eq(c.r.dir, rtri::vec3<T>{0, 0, 0}));
  f.v1_is_v2 = !f.nonfinite && eq(c.v1, c.v2);
  return f;
}

/// The u + v slack each mode claims (or, for watertight, this target's sanity limit).
template <class T>
long double range_slack(rtri::mode m) {
  const long double u = std::ldexp(1.0L, -std::numeric_limits<T>::digits);
  const long double sub = std::numeric_limits<T>::denorm_min();
  if (m == rtri::mode::fast) return 2 * u / (1 - u) + sub;
  if (m == rtri::mode::exact) return u + sub;
  return 8 * u;
}

/// The claims about one result h of option set o.
template <class T>
void check_result(report& rep, const tri_input<T>& c, const input_facts<T>& f, const option_set<T>& o,
                  const rtri::hit<T>& h, const std::string& where) {
  const std::string w = o.name + where + ": " + show_hit(h) + ": ";
  if (f.must_miss(o.mode, o.epsilon)) {
    rep.expect(!h.hit, w + "NaN/Inf input, a NaN bound, an empty interval, a repeated vertex or a zero "
                           "direction is a miss");
  }
  if (h.hit) {
    rep.expect(std::isfinite(h.t) && h.t >= c.r.tmin && h.t <= c.r.tmax, w + "a hit has finite t in [tmin, tmax]");
    rep.expect(std::isfinite(h.u) && std::isfinite(h.v) && h.u >= 0 && h.v >= 0, w + "a hit has finite u, v >= 0");
    const long double s = static_cast<long double>(h.u) + static_cast<long double>(h.v);
    rep.expect(s <= 1 + range_slack<T>(o.mode) + 0x1p-62L, w + "a hit has u + v <= 1 (+ the mode's slack)");
    if (!o.barycentrics) rep.expect(h.u == 0 && h.v == 0, w + "barycentrics off reports u = v = 0");
  } else {
    rep.expect(h.t == 0 && h.u == 0 && h.v == 0, w + "a miss reports t = u = v = 0");
  }
}

/// Calls o's kernel twice (determinism) and checks the result.
template <class T>
rtri::hit<T> run(report& rep, const tri_input<T>& c, const input_facts<T>& f, const option_set<T>& o) {
  const rtri::hit<T> h = o.intersect(c.r, c.v0, c.v1, c.v2);
  const rtri::hit<T> again = o.intersect(c.r, c.v0, c.v1, c.v2);
  rep.expect(same(h, again), o.name + ": the same input gives bitwise the same output");
  check_result(rep, c, f, o, h, "");
  return h;
}

template <class T>
void check_cull_relation(report& rep, const rtri::hit<T>& none, const rtri::hit<T>& back,
                         const rtri::hit<T>& front, const std::string& what) {
  rep.expect(!(back.hit && front.hit), what + ": back and front culling never both hit");
  rep.expect(none.hit == (back.hit || front.hit), what + ": cull::none hits exactly when back or front does");
  if (back.hit) rep.expect(same(none, back), what + ": a back-culled hit equals the cull::none result");
  if (front.hit) rep.expect(same(none, front), what + ": a front-culled hit equals the cull::none result");
}

template <class T>
void check_fast(report& rep, const tri_input<T>& c, const input_facts<T>& f) {
  using M = rtri::mode;
  using C = rtri::cull;
  using E = rtri::epsilon;
  const auto tri = rtri::precompute(c.v0, c.v1, c.v2);
  for (const option_set<T>& o : fast_sets<T>()) {
    const rtri::hit<T> h = run(rep, c, f, o);
    const rtri::hit<T> hp = o.intersect_precomputed(c.r, tri);
    check_result(rep, c, f, o, hp, " (precomputed)");
    if (fast_bitwise_across_calls) {
      rep.expect(same(h, hp), o.name + ": the precomputed overload gives the vertex overload's result");
      // barycentrics and reject_nonfinite (finite input) do not change the decision or t.
      const option_set<T>& base = set_of<T>(M::fast, o.cull, o.epsilon);
      const rtri::hit<T> b = base.intersect(c.r, c.v0, c.v1, c.v2);
      rep.expect(h.hit == b.hit && (!h.hit || h.t == b.t),
                 o.name + ": barycentrics do not change the decision or t (vs " + base.name + ")");
      if (!f.nonfinite && o.barycentrics) {
        rep.expect(same(h, b), o.name + ": reject_nonfinite changes nothing for finite input");
      }
    }
  }
  if (fast_bitwise_across_calls) {
    for (const E eps : {E::none, E::absolute, E::relative}) {
      check_cull_relation(rep, set_of<T>(M::fast, C::none, eps).intersect(c.r, c.v0, c.v1, c.v2),
                          set_of<T>(M::fast, C::back, eps).intersect(c.r, c.v0, c.v1, c.v2),
                          set_of<T>(M::fast, C::front, eps).intersect(c.r, c.v0, c.v1, c.v2),
                          std::string("mode::fast epsilon::") + name_of(eps));
    }
  }
}

template <class T>
void check_watertight(report& rep, const tri_input<T>& c, const input_facts<T>& f) {
  using M = rtri::mode;
  using E = rtri::epsilon;
  rtri::hit<T> by_cull[3];
  for (const rtri::cull cu : every_cull) {
    const option_set<T>& o = set_of<T>(M::watertight, cu, E::relative);
    const rtri::hit<T> h = run(rep, c, f, o);
    by_cull[static_cast<int>(cu)] = h;
    const std::string& n = o.name;
    // epsilon, absolute_epsilon and reject_nonfinite are ignored: bitwise the same results.
    rep.expect(same(h, run(rep, c, f, set_of<T>(M::watertight, cu, E::none))), n + ": epsilon::none changes nothing");
    rep.expect(same(h, run(rep, c, f, set_of<T>(M::watertight, cu, E::absolute))),
               n + ": epsilon::absolute changes nothing");
    rep.expect(same(h, run(rep, c, f, set_of<T>(M::watertight, cu, E::relative, true, false))),
               n + ": reject_nonfinite=false changes nothing");
    const rtri::hit<T> nb = run(rep, c, f, set_of<T>(M::watertight, cu, E::relative, false));
    rep.expect(nb.hit == h.hit && nb.t == h.t && std::signbit(nb.t) == std::signbit(h.t),
               n + ": barycentrics off keeps the decision and t bitwise");
  }
  check_cull_relation(rep, by_cull[0], by_cull[1], by_cull[2], "mode::watertight");
}

template <class T>
void check_exact(report& rep, const tri_input<T>& c, const input_facts<T>& f) {
  using M = rtri::mode;
  using C = rtri::cull;
  using E = rtri::epsilon;
  using Ed = rtri::edges;
  rtri::hit<T> closed[3], unique[3];
  for (const C cu : every_cull) {
    const option_set<T>& O = set_of<T>(M::exact, cu, E::relative);
    const option_set<T>& U = set_of<T>(M::exact, cu, E::relative, true, true, Ed::unique);
    const option_set<T>& OB = set_of<T>(M::exact, cu, E::relative, false);
    const option_set<T>& UB = set_of<T>(M::exact, cu, E::relative, false, true, Ed::unique);
    const rtri::hit<T> h = run(rep, c, f, O), hu = run(rep, c, f, U);
    const rtri::hit<T> hb = run(rep, c, f, OB), hub = run(rep, c, f, UB);
    closed[static_cast<int>(cu)] = h;
    unique[static_cast<int>(cu)] = hu;
    const std::string& n = O.name;
    // The filter and the exact path agree bitwise.
    rep.expect(same(h, O.exact_slow(c.r, c.v0, c.v1, c.v2)), n + ": the filter equals the exact path");
    rep.expect(same(hu, U.exact_slow(c.r, c.v0, c.v1, c.v2)), U.name + ": the filter equals the exact path");
    rep.expect(same(hb, OB.exact_slow(c.r, c.v0, c.v1, c.v2)), OB.name + ": the filter equals the exact path");
    rep.expect(same(hub, UB.exact_slow(c.r, c.v0, c.v1, c.v2)), UB.name + ": the filter equals the exact path");
    // edges::unique is a tie-break of the closed triangle: a subset of its hits, same outputs.
    if (hu.hit) rep.expect(same(h, hu), U.name + ": a unique-edges hit is a closed hit with the same t, u, v");
    rep.expect(hb.hit == h.hit && hb.t == h.t && std::signbit(hb.t) == std::signbit(h.t),
               n + ": barycentrics off keeps the decision and t bitwise");
    rep.expect(hub.hit == hu.hit && hub.t == hu.t, U.name + ": barycentrics off keeps the decision and t");
    if (cu == C::none) {
      rep.expect(same(h, run(rep, c, f, set_of<T>(M::exact, cu, E::none))), n + ": epsilon::none changes nothing");
      rep.expect(same(h, run(rep, c, f, set_of<T>(M::exact, cu, E::absolute))), n + ": epsilon::absolute changes nothing");
      rep.expect(same(h, run(rep, c, f, set_of<T>(M::exact, cu, E::relative, true, false))),
                 n + ": reject_nonfinite=false changes nothing");
    }
  }
  check_cull_relation(rep, closed[0], closed[1], closed[2], "mode::exact");
  check_cull_relation(rep, unique[0], unique[1], unique[2], "mode::exact edges::unique");
}

/// Every robustness claim for one input.
template <class T>
report check_robustness(const tri_input<T>& c) {
  report rep;
  const input_facts<T> f = facts_of(c);
  check_fast(rep, c, f);
  check_watertight(rep, c, f);
  check_exact(rep, c, f);
  return rep;
}

}  // namespace rtri_fuzz
