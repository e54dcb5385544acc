// mt_branchfree.hpp — a reference for kernels_bench: Möller–Trumbore in T with no branch at all.
//
// The issue that set exact mode's speed target (≤ 1.3× fast float) gave, for scale, a branch-free
// float Möller–Trumbore. rtri's fast mode is written branch-free too, but GCC 12 turns its
// combined conditions and its selections into jumps (src/rtri.hpp, fast_kernel), so its time
// depends on whether the branch predictor can learn the outcomes (kernels_bench --order). This
// reference cannot branch: every value is computed, the conditions are combined with `&`, and
// the outputs are chosen with integer masks on their bits, which compilers do not turn into
// jumps. The order of the tests then changes its time only through memory access (0.5–1.7 ns
// per test slower in varied order, docs/robustness.md § 1.2), and it shows what rtri's modes cost
// against Möller–Trumbore arithmetic alone: fast mode's own solve, without its
// relative threshold, its non-finite probe and its three divisions (one reciprocal here).
//
// Not a robust test and not part of rtri: no epsilon, no scaling, no handling of underflow or
// non-finite input beyond what the comparisons do (a NaN fails each of them, so NaN values give
// misses). An overflowed det (±inf) has the reciprocal ±0, so u = v = t = ±0 and the test can
// report a hit at t = 0 (with tmin ≤ 0): wrong, and left so, as the benchmark wants the plain
// arithmetic (on the property suite's typical cases det never overflows). The arithmetic is the
// worked example's, in T (rtri::detail::solve):
//     e0 = v1 − v0, e1 = v2 − v0, P = D × e1, det = e0·P, b = S − v0, Q = b × e0,
//     u = (b·P)/det, v = (D·Q)/det, t = (e1·Q)/det,
// with one reciprocal, and a hit when u ≥ 0, v ≥ 0, u + v ≤ 1, tmin ≤ t ≤ tmax (det = 0 fails
// them, below).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "rtri.hpp"

namespace rtri_bench {

/// x when keep, else +0: a mask on the bits, so no branch and no select a compiler could make one.
template <class T>
inline T keep_or_zero(bool keep, T x) noexcept {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "float or double only");
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  U bits;
  std::memcpy(&bits, &x, sizeof x);
  bits &= U(0) - U(keep);
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

/// The branch-free Möller–Trumbore test above: the hit and its t, u, v (all 0 on a miss).
template <class T>
inline rtri::hit<T> mt_branchfree(const rtri::ray<T>& r, const rtri::vec3<T>& v0,
                                  const rtri::vec3<T>& v1, const rtri::vec3<T>& v2) noexcept {
  // Division by zero below is IEEE's ±inf, which ISO C++ leaves undefined.
  static_assert(std::numeric_limits<T>::is_iec559, "IEEE arithmetic");
  // The solve of fast mode itself (rtri::detail::solve, the worked example's order).
  const rtri::terms<T> k =
      rtri::detail::solve(r.origin, r.dir, v0, rtri::detail::sub(v1, v0), rtri::detail::sub(v2, v0));
  const T det = k.det, nu = k.nu, nv = k.nv, nt = k.nt;
  // No guard on det = 0: then 1/det is ±inf, so u and v are each ±inf or NaN (0·inf), and one of
  // u ≥ 0, v ≥ 0, u + v ≤ 1 fails (IEEE arithmetic; this file is built without -ffast-math, and
  // not under UBSan's float-divide-by-zero). The same happens when 1/det overflows (|det| below
  // about 1/max of T): then a true hit is reported as a miss. A guard in front of the division
  // (det + (det == 0)) made the chain into it longer, and cost this loop 2.2×: 5.9–6.0 against
  // 13.0–13.3 ns per typical float test (a scratch loop over the property suite's typical cases,
  // both forms in one binary, GCC 12 -O3 -march=x86-64-v3, minimum of 40 rounds, two runs).
  const T inv = T(1) / det;
  const T t = nt * inv, u = nu * inv, v = nv * inv;
  const bool h = (u >= T(0)) & (v >= T(0)) & (u + v <= T(1)) & (t >= r.tmin) & (t <= r.tmax);
  return {h, keep_or_zero(h, t), keep_or_zero(h, u), keep_or_zero(h, v)};
}

}  // namespace rtri_bench
