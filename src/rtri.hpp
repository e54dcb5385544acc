// rtri.hpp — robust ray/triangle intersection, single header, C++17, standard library only.
// SPDX-License-Identifier: MIT
//
// ============================================================================================
//  WHAT IT DOES
// ============================================================================================
//  Solves  Ray(t) = Triangle(u, v)  for the ray  S + t·D  and the triangle  v0 + u·e0 + v·e1,
//  e0 = v1 − v0, e1 = v2 − v0, i.e. the 3×3 linear system
//
//        u·e0 + v·e1 − t·D = S − v0 =: b
//
//  by Cramer's rule with scalar triple products (Möller–Trumbore 1997):
//
//        P = D × e1      det = e0 · P      u = (b · P) / det
//        Q = b × e0      v   = (D · Q) / det      t = (e1 · Q) / det
//
//  and reports a hit when det passes the det test, u ≥ 0, v ≥ 0, u + v ≤ 1 (the closed
//  triangle) and tmin ≤ t ≤ tmax (the closed interval of the ray). Derivations: proofs/.
//
// ============================================================================================
//  API
// ============================================================================================
//    rtri::vec3<T>      { T x, y, z; }                       T = float or double
//    rtri::ray<T>       { vec3<T> origin, dir; T tmin = 0, tmax = +inf; }   (an aggregate)
//    rtri::hit<T>       { bool hit; T t, u, v; }             on a miss: hit = false, t = u = v = 0
//    rtri::triangle<T>  { vec3<T> v0, e0, e1; }              precomputed form, see rtri::precompute
//
//    rtri::intersect<Options>(ray, v0, v1, v2)   -> hit<T>   /// the test on three vertices
//    rtri::intersect<Options>(ray, triangle)     -> hit<T>   /// the same test, edges precomputed:
//                                                            /// bitwise the same result
//    rtri::precompute(v0, v1, v2)                -> triangle<T>
//    rtri::terms_of(ray, v0, v1, v2)             -> terms<T> /// every intermediate of the solve
//
//    u is the weight of v1, v the weight of v2, so the hit point is (1−u−v)·v0 + u·v1 + v·v2.
//    det > 0 means front-facing: the ray travels against the normal e0 × e1 (counter-clockwise
//    winding seen from the ray origin).
//
//  Usage:
//    #include "rtri.hpp"
//    rtri::ray<float> r{{0, 0, -1}, {0, 0, 1}};                       // tmin = 0, tmax = +inf
//    rtri::hit<float> h = rtri::intersect(r, {-1, -1, 0}, {1, -1, 0}, {0, 1, 0});
//    if (h.hit) shade(h.t, h.u, h.v);
//
//    struct shadow : rtri::defaults { static constexpr bool barycentrics = false; };
//    bool blocked = rtri::intersect<shadow>(r, a, b, c).hit;
//
// ============================================================================================
//  OPTIONS  (compile time; derive from rtri::defaults and override what you need)
// ============================================================================================
//    mode              rtri::mode::fast        fast: Möller–Trumbore in T, the proven error band
//                                              of proofs/03-fast-mode.md. watertight and exact are
//                                              reserved names; selecting them does not compile yet.
//    cull              rtri::cull::none        none | back (reject det < 0) | front (reject det > 0).
//                                              det = 0 is a miss under every option.
//    edges             rtri::edges::closed     closed: a point on an edge or vertex is a hit.
//                                              (unique is reserved for the robust modes.)
//    epsilon           rtri::epsilon::relative how the det test treats "det ≈ 0":
//                        none      det ≠ 0 exactly (with culling: det > 0 or det < 0).
//                        absolute  |det| > absolute_epsilon, the 1997 paper's test. NOT scale
//                                  invariant: det scales with |e0|·|e1|·|D|, so small triangles
//                                  and short directions are rejected. Provided for comparison.
//                        relative  |det| > fast_det<T> · M, M = |e0|·(|D| ×abs |e1|): rejects
//                                  exactly when rounding could have decided the sign of det
//                                  (proofs/03-fast-mode.md, lemma fast_det). Invariant under
//                                  scaling of the scene and of D; every accepted hit is on the
//                                  right side for culling; zero-area triangles, zero directions
//                                  and rays in the triangle's plane are always misses.
//                      No epsilon option moves the edge tests (exact comparisons of the
//                      computed numerators) or the t test (use tmin against self-intersection).
//    absolute_epsilon  1e-6                    the threshold of epsilon::absolute, in units of det.
//    barycentrics      true                    false: u and v are not computed (reported as 0);
//                                              the decision is unchanged.
//    reject_nonfinite  true                    a NaN or ±Inf in any input coordinate is a miss.
//                                              false: the caller promises finite inputs; a hit
//                                              still never reports a non-finite t, u or v.
//
// ============================================================================================
//  GUARANTEES (fast mode; proofs/ and tests/ hold the evidence)
// ============================================================================================
//  * Never UB, never a trap, no division by zero; every acceptance is an ordered comparison,
//    so NaN anywhere is a miss. A hit has finite t with tmin ≤ t ≤ tmax, and u, v ≥ 0.
//  * Outside the decision bands of proofs/03-fast-mode.md the decision equals the exact one,
//    and t, u, v are within the bounds E_t, E_u, E_v derived there, provided no intermediate
//    overflows or underflows. The bounds hold under -ffp-contract=fast and =off.
//  * -ffast-math / -ffinite-math-only let the compiler delete the NaN and Inf checks: this
//    header refuses to compile under them unless RTRI_ALLOW_FAST_MATH is defined, in which
//    case the guarantees about NaN and Inf input are void.
// ============================================================================================
#ifndef RTRI_HPP
#define RTRI_HPP

#if (defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)) && \
    !defined(RTRI_ALLOW_FAST_MATH)
#error "rtri: -ffast-math/-ffinite-math-only lets the compiler remove NaN and Inf checks, \
so rtri could report hits for NaN input. Compile rtri's callers without it, or define \
RTRI_ALLOW_FAST_MATH to accept that NaN/Inf input is then undefined."
#endif

#include <cmath>
#include <limits>
#include <type_traits>

namespace rtri {

template <class T>
struct vec3 {
  T x, y, z;
};

template <class T>
struct ray {
  vec3<T> origin, dir;
  T tmin = T(0);
  T tmax = std::numeric_limits<T>::infinity();
};

template <class T>
struct hit {
  bool hit;  ///< true when the ray meets the triangle under the chosen options
  T t;       ///< ray parameter of the hit point; 0 on a miss
  T u;       ///< weight of v1; 0 on a miss or when barycentrics are off
  T v;       ///< weight of v2; 0 on a miss or when barycentrics are off
};

/// The triangle in the form the kernel consumes: v0 and the two edges e0 = v1 − v0, e1 = v2 − v0.
template <class T>
struct triangle {
  vec3<T> v0, e0, e1;
};

enum class mode { fast, watertight, exact };
enum class cull { none, back, front };
enum class edges { closed, unique };
enum class epsilon { none, absolute, relative };

struct defaults {
  static constexpr rtri::mode mode = rtri::mode::fast;
  static constexpr rtri::cull cull = rtri::cull::none;
  static constexpr rtri::edges edges = rtri::edges::closed;
  static constexpr rtri::epsilon epsilon = rtri::epsilon::relative;
  static constexpr double absolute_epsilon = 1e-6;
  static constexpr bool barycentrics = true;
  static constexpr bool reject_nonfinite = true;
};

// --------------------------------------------------------------------------------------------
//  Error-bound constants. Each is proven in proofs/ under the same name, and checked by a
//  Gappa script run by ctest (proofs/check.sh), which fails if a constant here is smaller than
//  the proven one.
// --------------------------------------------------------------------------------------------
namespace bounds {

/// fast_det: |fl(det) − det| ≤ fl(fast_det<T> · fl(M)) for M = |e0| · (|D| ×abs |e1|), with or
/// without FMA contraction, when nothing overflows or underflows. It is
/// γ(7) / ((1 − γ(7))(1 − u)) rounded up, γ(n) = n·u / (1 − n·u), u = 2^-24 (float), 2^-53 (double).
/// proofs/03-fast-mode.md § fast_det; proofs/gappa/fast_det_float.g, fast_det_double.g.
template <class T>
inline constexpr T fast_det = T(0);
template <>
inline constexpr float fast_det<float> = 0x1.c01p-22f;
template <>
inline constexpr double fast_det<double> = 0x1.c0000000001p-51;

}  // namespace bounds

/// Every intermediate of the Cramer solve, as the fast kernel computes it (same operations, same
/// order). For tests, demos and debugging; intersect() does not call anything else.
template <class T>
struct terms {
  vec3<T> e0, e1;  ///< v1 − v0, v2 − v0
  vec3<T> P;       ///< D × e1
  T det;           ///< e0 · P = det[e0, e1, −D]
  vec3<T> b;       ///< S − v0
  T nu;            ///< b · P  = u·det
  vec3<T> Q;       ///< b × e0
  T nv;            ///< D · Q  = v·det
  T nt;            ///< e1 · Q = t·det
};

namespace detail {

template <class T>
constexpr vec3<T> sub(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
constexpr T dot(const vec3<T>& a, const vec3<T>& b) noexcept {
  return (a.x * b.x + a.y * b.y) + a.z * b.z;
}
template <class T>
constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
inline vec3<T> abs(const vec3<T>& a) noexcept {
  return {std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)};
}
/// The cross product with every subtraction made an addition: for |a|, |b| it bounds each
/// component of a × b and sums the magnitudes of its monomials.
template <class T>
constexpr vec3<T> cross_abs(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {a.y * b.z + a.z * b.y, a.z * b.x + a.x * b.z, a.x * b.y + a.y * b.x};
}
/// 0 when every component is finite, NaN otherwise: x − x is NaN exactly for NaN and ±Inf,
/// and a NaN survives every addition.
template <class T>
constexpr T nonfinite_probe(const vec3<T>& a) noexcept {
  return ((a.x - a.x) + (a.y - a.y)) + (a.z - a.z);
}

template <class T>
terms<T> solve(const vec3<T>& S, const vec3<T>& D, const vec3<T>& v0, const vec3<T>& e0,
               const vec3<T>& e1) noexcept {
  terms<T> k;
  k.e0 = e0;
  k.e1 = e1;
  k.P = cross(D, e1);
  k.det = dot(e0, k.P);
  k.b = sub(S, v0);
  k.nu = dot(k.b, k.P);
  k.Q = cross(k.b, e0);
  k.nv = dot(D, k.Q);
  k.nt = dot(e1, k.Q);
  return k;
}

template <class O>
constexpr void check_options() noexcept {
  static_assert(std::is_base_of_v<defaults, O>,
                "rtri: an Options type derives from rtri::defaults and overrides members");
  static_assert(O::mode == mode::fast,
                "rtri: mode::watertight and mode::exact are not implemented yet (issue 4)");
  static_assert(O::edges == edges::closed,
                "rtri: edges::unique needs a robust mode, which is not implemented yet (issue 4)");
}

/// Fast mode (Möller–Trumbore in T). Returns the hit under Options O; see the header comment.
/// Branch-free: every test is evaluated and the conditions are combined with `&`.
template <class O, class T>
hit<T> fast_kernel(const ray<T>& r, const vec3<T>& v0, const vec3<T>& e0,
                   const vec3<T>& e1) noexcept {
  const vec3<T>& D = r.dir;
  const terms<T> k = solve(r.origin, D, v0, e0, e1);

  // det test. `>` and `<` are false on NaN, so a NaN det (or threshold) is a miss.
  //   relative: |det| > fast_det·M certifies the sign of det (proofs/03-fast-mode.md § fast_det)
  T thr = T(0);
  if constexpr (O::epsilon == epsilon::absolute) {
    thr = T(O::absolute_epsilon);
  } else if constexpr (O::epsilon == epsilon::relative) {
    const T M = dot(abs(e0), cross_abs(abs(D), abs(e1)));
    thr = bounds::fast_det<T> * M;
  }
  bool ok;
  if constexpr (O::cull == cull::back) {
    ok = k.det > thr;  // front-facing only: the ray comes against the normal e0 × e1
  } else if constexpr (O::cull == cull::front) {
    ok = k.det < -thr;
  } else {
    ok = std::fabs(k.det) > thr;
  }

  // Edge tests on the numerators, after making det positive (negation is exact):
  //   u ≥ 0  ⇔  nu·sign(det) ≥ 0,   v ≥ 0 likewise,   u + v ≤ 1  ⇔  (nu + nv)·sign(det) ≤ |det|.
  // Deciding before the division keeps underflow of u and v out of the decision.
  const bool neg = k.det < T(0);
  const T adet = neg ? -k.det : k.det;
  const T au = neg ? -k.nu : k.nu;
  const T av = neg ? -k.nv : k.nv;
  // A finite |det| bounds au + av, so u and v are finite too; an overflowed det would let
  // inf ≤ inf through.
  ok = ok & (au >= T(0)) & (av >= T(0)) & (au + av <= adet) &
       (adet <= std::numeric_limits<T>::max());

  // t on the closed interval [tmin, tmax], tested on the value reported; it must be finite
  // (tmax may be +inf, an overflowed t may not). det is replaced by 1 when rejected, so no
  // division by zero happens.
  const T dd = ok ? k.det : T(1);
  const T t = k.nt / dd;
  ok = ok & (t >= r.tmin) & (t <= r.tmax) & (std::fabs(t) <= std::numeric_limits<T>::max());

  if constexpr (O::reject_nonfinite) {
    // Every input coordinate enters one of e0, e1, b, D (v0 through b, v1 through e0, v2
    // through e1), and a difference with a NaN or Inf operand is NaN or Inf.
    const T probe = (nonfinite_probe(e0) + nonfinite_probe(e1)) +
                    (nonfinite_probe(k.b) + nonfinite_probe(D));
    ok = ok & (probe == T(0));
  }

  hit<T> h{ok, ok ? t : T(0), T(0), T(0)};
  if constexpr (O::barycentrics) {
    h.u = ok ? k.nu / dd : T(0);
    h.v = ok ? k.nv / dd : T(0);
  }
  return h;
}

}  // namespace detail

/// Returns the edges form {v0, v1 − v0, v2 − v0} of a triangle, for static geometry: the
/// precomputed overload of intersect() then gives bitwise the same results, with three
/// fewer subtractions per test.
template <class T>
constexpr triangle<T> precompute(const vec3<T>& v0, const vec3<T>& v1, const vec3<T>& v2) noexcept {
  return {v0, detail::sub(v1, v0), detail::sub(v2, v0)};
}

/// Returns every intermediate of the solve for the ray and the triangle (v0, v1, v2), computed
/// exactly as intersect() computes them in fast mode.
template <class T>
terms<T> terms_of(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1, const vec3<T>& v2) noexcept {
  return detail::solve(r.origin, r.dir, v0, detail::sub(v1, v0), detail::sub(v2, v0));
}

/// Returns whether the ray r meets the precomputed triangle tri, under Options, and on a hit
/// the ray parameter t and the weights u (of v1) and v (of v2).
template <class Options = defaults, class T>
hit<T> intersect(const ray<T>& r, const triangle<T>& tri) noexcept {
  static_assert(std::is_floating_point_v<T>, "rtri: T is float or double");
  detail::check_options<Options>();
  return detail::fast_kernel<Options>(r, tri.v0, tri.e0, tri.e1);
}

/// Returns whether the ray r meets the triangle (v0, v1, v2), under Options, and on a hit the
/// ray parameter t and the weights u (of v1) and v (of v2). Bitwise the same as
/// intersect(r, precompute(v0, v1, v2)).
template <class Options = defaults, class T>
hit<T> intersect(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1, const vec3<T>& v2) noexcept {
  return intersect<Options>(r, precompute(v0, v1, v2));
}

}  // namespace rtri

#endif  // RTRI_HPP
