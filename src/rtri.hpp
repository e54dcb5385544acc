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
//                                                            /// the same operations (fast mode)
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
//                                              of proofs/03-fast-mode.md.
//                                              exact: the decision equals the exact rational one
//                                              for every finite input; t, u, v are the exact
//                                              values correctly rounded to T. A double filter
//                                              with proven bounds, and an exact fallback in
//                                              dyadic big-integer arithmetic (proofs/06-exact.md).
//                                              epsilon has no effect; non-finite input is always
//                                              a miss; an exact t beyond T's range is a miss.
//                                              Option sets that differ only in options a robust
//                                              mode ignores share one instantiation of it.
//                      rtri::mode::watertight  Woop–Benthin–Wald 2013 with exactly signed edge
//                                              functions: no cracks between triangles that
//                                              share vertices; vertex overload only. See
//                                              MODE WATERTIGHT below.
//    cull              rtri::cull::none        none | back (reject det < 0) | front (reject det > 0).
//                                              det = 0 is a miss under every option.
//    edges             rtri::edges::closed     closed: a point on an edge or vertex is a hit.
//                                              unique (exact mode): an edge function that is
//                                              exactly 0 takes the sign it has when the ray origin
//                                              moves by (ε, ε², ε³), so on a closed, consistently
//                                              oriented mesh every crossing counts exactly once —
//                                              through vertices, along edges, in face planes.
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
//                                  and rays in the triangle's plane are always misses (an
//                                  absolute term, fast_det_tiny, covers underflowing products).
//                      No epsilon option moves the edge tests (exact comparisons of the
//                      computed numerators) or the t test (use tmin against self-intersection).
//    absolute_epsilon  1e-6                    the threshold of epsilon::absolute, in units of det.
//    barycentrics      true                    false: u and v are not computed (reported as 0);
//                                              the decision is unchanged.
//    reject_nonfinite  true                    a NaN or ±Inf in any input coordinate is a miss,
//                                              by an explicit probe of det and u·det, which such
//                                              input always makes non-finite. false: the probe is
//                                              left out; the same input is still a miss through
//                                              the det and edge tests (proofs/04-nan-inf.md § 4.4).
//
// ============================================================================================
//  GUARANTEES (fast mode; proofs/ and tests/ hold the evidence)
// ============================================================================================
//  * Never UB, never a trap, no division by zero; every acceptance is an ordered comparison,
//    so NaN anywhere is a miss. A hit has finite t with tmin ≤ t ≤ tmax, and u, v ≥ 0.
//  * Outside the decision bands of proofs/03-fast-mode.md the decision equals the exact one,
//    and t, u, v are within the bounds E_t, E_u, E_v derived there, provided no intermediate
//    overflows or underflows. The bounds hold under -ffp-contract=fast and =off.
//  * Exact mode: the decision is the exact one for every finite input (huge, tiny and subnormal
//    included), under every cull option and interval; t, u, v are correctly rounded. What the
//    double filter cannot certify goes to a double-word stage (about 2^-94 of the magnitudes;
//    it decides rays near an edge, slivers, far triangles, and exact zeros and t on an interval
//    end on a coarse lattice such as grid geometry), and what that cannot certify (zeros on a
//    fine lattice, disparate magnitudes, roundings next to a tie) to the exact path, which uses
//    about 60 KiB of stack for double input and 6 KiB for float. Define RTRI_FALLBACK_COUNTER as
//    an integer lvalue to count the exact path's calls.
//  * -ffast-math / -ffinite-math-only let the compiler delete the NaN and Inf checks: this
//    header refuses to compile under them unless RTRI_ALLOW_FAST_MATH is defined, in which
//    case the guarantees about NaN and Inf input are void.
// ============================================================================================
//  MODE WATERTIGHT  (proofs/05-watertight.md; vertex overload only)
// ============================================================================================
//  Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013: translate the
//  vertices to the ray origin; take the axis kz of the largest |D| component as z, kx = kz+1,
//  ky = kx+1 (mod 3), and swap kx and ky when D[kz] < 0 so that the winding, hence culling, is
//  kept; shear so that the ray becomes the z axis; decide by the signs of the 2D edge functions
//  U, V, W of the sheared vertices. What this header adds to the paper:
//  * Every sheared coordinate p[kx] − S·p[kz] is one explicit std::fma: one rounding on every
//    build, so a vertex shared by two triangles has the same sheared bits in both.
//  * Every edge function has the EXACT sign for those sheared coordinates, so a shared edge
//    gets opposite signs in its two triangles whatever the compiler contracts or reorders:
//      float input:  a·b − c·d is evaluated in double, where both products of floats are exact:
//                    one rounding of the exact value, the same bits with or without FMA
//                    contraction, bitwise antisymmetric. No hypothesis but finite translated
//                    and sheared coordinates: a difference v − S or a shear that overflows
//                    float (coordinates near ±2^127) makes the test a miss.
//      double input: Kahan's 2×2 determinant with explicit std::fma, relative error ≤ 2u
//                    (Jeannerod, Louvet, Muller 2013), hence the exact sign. Hypothesis: every
//                    non-zero sheared coordinate lies in [2^-430, 2^511] in magnitude (nothing
//                    in the edge functions overflows or underflows).
//    The paper's "recompute in double when an edge function is 0" is not needed: an edge
//    function is 0 exactly when its exact value is.
//  * No cracks: on a mesh whose triangles share vertices bitwise, a ray that crosses the
//    sheared mesh at an edge or a vertex hits at least one of the triangles there, under
//    -ffp-contract=fast and =off alike. With edges::closed it may hit several.
//  * t is decided conservatively: a hit is kept when the exact t of the sheared triangle may
//    lie in [tmin, tmax] (error bound rtri::bounds::watertight_t), and t is reported clamped to
//    [tmin, tmax], always finite. Double input: the bound needs, beyond the hypothesis above,
//    that no rounding of t's computation (T_n, den = det·D[kz], 1/den, t, the bound's q·det
//    and c·max|Z|, t ± E) overflows or underflows (proofs/05-watertight.md (H2)); outside it t
//    may be far off or the triangle missed (e.g. coordinates near 2^-400, whose T_n rounds to
//    0), never a non-finite output. u, v as in fast mode (weights of v1, v2); det > 0 is
//    front-facing as in fast mode, so culling agrees. A zero t, u or v is reported as +0
//    (not under -fno-signed-zeros, which lets the compiler drop the x + 0 that does it).
//  * Options: epsilon and absolute_epsilon are ignored (the det test is det ≠ 0 exactly; a
//    threshold would reopen cracks at slivers); NaN or ±Inf input is a miss whatever
//    reject_nonfinite says (it always reaches det or den); edges::unique is refused.
//  * Cost: std::fma is one instruction with FMA hardware (-mfma, -march=x86-64-v3) and a
//    library call without it: build with FMA for speed.
// ============================================================================================
#ifndef RTRI_HPP
#define RTRI_HPP

#if (defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__) || \
     defined(__ASSOCIATIVE_MATH__) || defined(__RECIPROCAL_MATH__)) &&                       \
    !defined(RTRI_ALLOW_FAST_MATH)
#error "rtri: -ffast-math/-ffinite-math-only lets the compiler remove NaN and Inf checks, \
so rtri could report hits for NaN input (and -fassociative-math/-freciprocal-math void the \
proven error bounds). Compile rtri's callers without them, or define RTRI_ALLOW_FAST_MATH to \
accept that NaN/Inf input and the bounds are then unspecified."
#endif

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <type_traits>

// The error bounds assume every operation rounds once to its type (no excess precision).
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0 && !defined(RTRI_ALLOW_EXCESS_PRECISION)
#error "rtri: FLT_EVAL_METHOD != 0 (excess precision, e.g. x87): the proven error bounds assume \
float and double operations round to their own type. Use SSE2 (-mfpmath=sse) or define \
RTRI_ALLOW_EXCESS_PRECISION to accept weaker, unproven behaviour."
#endif

// RTRI_INLINE: the kernels and the solve are forced inline into the caller's loop (GCC's
// heuristics otherwise keep exact mode's filter out of line and pass the solve's terms through
// memory); RTRI_COLD keeps the exact fallback out of it, RTRI_NOINLINE exact float's second
// filter (without `cold`'s optimisation for size: far triangles call it often).
#if defined(__GNUC__) || defined(__clang__)
#define RTRI_INLINE inline __attribute__((always_inline))
#define RTRI_COLD __attribute__((noinline, cold))
#define RTRI_NOINLINE __attribute__((noinline))
#else
#define RTRI_INLINE inline
#define RTRI_COLD
#define RTRI_NOINLINE
#endif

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

/// fast_det_tiny: the absolute part of the same bound, for products that underflow:
/// |fl(det) − det| ≤ fl(fast_det·fl(M)) + fast_det_tiny · (‖e0‖₁ + 2) for every finite input
/// whose evaluation does not overflow. Twice the smallest subnormal.
/// proofs/03-fast-mode.md § fast_det_tiny; proofs/gappa/fast_det_tiny_float.g, _double.g.
template <class T>
inline constexpr T fast_det_tiny = T(0);
template <>
inline constexpr float fast_det_tiny<float> = 0x1p-148f;
template <>
inline constexpr double fast_det_tiny<double> = 0x1p-1073;

/// exact_filter: for exact mode's double evaluation of det, u·det, v·det, t·det from float or
/// double input, |fl(x) − x| ≤ exact_filter · fl(M), M the product of the max-norms of the
/// three vectors of x's triple product (6 monomials, ≤ 8 stacked roundings): at least
/// 6·γ(8)/(1 − u)^6, u = 2^-53 (the literal is 48u(1 + 21.3u)).
/// proofs/06-exact.md § filter; proofs/gappa/exact_filter.g, exact_filter_lemma.g.
inline constexpr double exact_filter = 0x1.8000000000010p-48;
/// exact_filter_sum: the same for (det − u·det) − v·det and t·det − tmin·det, against the sum
/// of the M of their parts (≤ 9 roundings): at least 6·γ(9)/(1 − u)^8 (the literal is
/// 60u + 2^-96). proofs/06-exact.md § filter; proofs/gappa/exact_filter_sum.g.
inline constexpr double exact_filter_sum = 0x1.e000000000010p-48;
/// exact_sq, exact_sq_sum, exact_sq_t: the bounds of exact mode's filter for float input, from
/// one sum of squares s = fl(‖ê0‖² + ‖ê1‖² + ‖b̂‖²) of the rounded differences and the exact
/// max-norms m_D = ‖D‖∞, m_b = ‖b̂‖∞:
///   |fl(x) − x| ≤ fl(s·fl(m_D·exact_sq))      for det, u·det, v·det    (≥ γ(7)/(1 − u)^9),
///   |fl(x) − x| ≤ fl(s·fl(m_D·exact_sq_sum))  for (det − u·det) − v·det  (≥ 2γ(9)/(1 − u)^9),
///   |fl(x) − x| ≤ fl(s·fl(m_b·exact_sq_t))    for t·det                (≥ γ(8)/(1 − u)^10),
/// u = 2^-53: a triple product's monomials sum to at most ‖D‖∞·Σ (‖b‖∞·Σ for t·det), Σ the
/// exact sum of squares. proofs/06-exact.md § 6.1.9; proofs/gappa/exact_sq.g, exact_sq_lemma.g.
inline constexpr double exact_sq = 0x1.c000000000020p-51;
inline constexpr double exact_sq_sum = 0x1.2000000000020p-49;
inline constexpr double exact_sq_t = 0x1.0000000000020p-50;
/// exact_output_slack and exact_output_rel: the float output test's error interval is
/// E = (B_n + |q|·B_det)·(exact_output_slack/|det|) + exact_output_rel·|q| around
/// q = fl(n·fl(1/det)); 1.01 (≥ 1.00098 needed) and 2^-51 (≥ about 3u needed).
/// proofs/06-exact.md § 6.3; proofs/gappa/exact_output_div.g, exact_output_q.g.
inline constexpr double exact_output_slack = 0x1.028f5c28f5c29p+0;
inline constexpr double exact_output_rel = 0x1p-51;
/// exact_dw: for exact mode's double-word evaluation of det, u·det, v·det, t·det from double
/// input (after a certified hit), |hi + lo − x| ≤ exact_dw · fl(M), M the filter's product of
/// max-norms, when dw_in_range holds: fl(M) ≥ 2^-500 for all four and every max-norm ≤ 2^150.
/// proofs/06-exact.md § 6.3b; proofs/gappa/exact_dw.g.
inline constexpr double exact_dw = 0x1p-94;
/// exact_dw_rel: the relative part of the double-word quotient's enclosure,
/// E = (B_n + |q0|·B_det)·(exact_output_slack/|d_hi|) + exact_dw_rel·|q0|, d_hi the leading
/// double of the renormalised det.
/// proofs/06-exact.md § 6.3b (Theorem R2); proofs/gappa/exact_dw_div.g.
inline constexpr double exact_dw_rel = 0x1p-96;
/// exact_end_slack: the double-word stage proves t equal to an interval end e when
/// U = fl(fl(A·D)·exact_end_slack) is below the lattice quantum of t·det − e·det, A and D the
/// rounded bounds of |t − e| and |det|; 1 + 2^-50 covers their five roundings ((1 − u)^-5).
/// proofs/06-exact.md § 6.3d (Lemma TE); proofs/gappa/exact_end_slack.g.
inline constexpr double exact_end_slack = 0x1.0000000000004p+0;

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
template <class T>
RTRI_INLINE terms<T> solve(const vec3<T>& S, const vec3<T>& D, const vec3<T>& v0, const vec3<T>& e0,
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
  static_assert(O::mode == mode::fast || O::mode == mode::exact || O::mode == mode::watertight,
                "rtri: unknown mode");
  static_assert(O::edges == edges::closed || O::mode == mode::exact,
                "rtri: edges::unique needs mode::exact: fast mode cannot count a crossing once");
}

/// The relative threshold's shortcut (fast_kernel): for a ≥ thr_shortcut_a and s2 <
/// thr_shortcut_s2, fl(fast_det_tiny·s2) ≤ ulp(a)/4, hence fl(a + fl(fast_det_tiny·s2)) = a.
///   float:  ulp(a) ≥ 2^-123 for a ≥ 2^-100;  fast_det_tiny·s2 < 2^-148·2^20 = 2^-128.
///   double: ulp(a) ≥ 2^-952 for a ≥ 2^-900;  fast_det_tiny·s2 < 2^-1073·2^100 = 2^-973.
template <class T>
inline constexpr T thr_shortcut_a = std::is_same_v<T, float> ? T(0x1p-100) : T(0x1p-900);
template <class T>
inline constexpr T thr_shortcut_s2 = std::is_same_v<T, float> ? T(0x1p20) : T(0x1p100);

/// Fast mode (Möller–Trumbore in T). Returns the hit under Options O; see the header comment.
/// Written branch-free: every test is evaluated and the conditions are combined with `&`, never
/// short-circuited. A compiler may still branch on them (GCC 12 at -O3 branches past the
/// division when the edge tests reject), which changes the cost, never a value.
template <class O, class T>
RTRI_INLINE hit<T> fast_kernel(const ray<T>& r, const vec3<T>& v0, const vec3<T>& e0,
                   const vec3<T>& e1) noexcept {
  const vec3<T>& D = r.dir;
  const terms<T> k = solve(r.origin, D, v0, e0, e1);

  // det test. `>` and `<` are false on NaN, so a NaN det (or threshold) is a miss.
  //   relative: |det| > fast_det·M certifies the sign of det (proofs/03-fast-mode.md § fast_det)
  T thr = T(0);
  if constexpr (O::epsilon == epsilon::absolute) {
    thr = T(O::absolute_epsilon);
  } else if constexpr (O::epsilon == epsilon::relative) {
    // The second term covers products that underflow (absolute errors up to half the smallest
    // subnormal each, proofs/03-fast-mode.md § fast_det_tiny); it keeps the lemma true for
    // every finite input, so zero-area triangles stay misses even in the subnormal range.
    const vec3<T> a0 = abs(e0);
    const T M = dot(a0, cross_abs(abs(D), abs(e1)));
    const T s2 = ((a0.x + a0.y) + a0.z) + T(2);
    const T a = bounds::fast_det<T> * M;
    // thr = fl(a + fl(fast_det_tiny·s2)). When a ≥ thr_shortcut_a and s2 < thr_shortcut_s2 the
    // second term is below a quarter of an ulp of a, so the sum rounds to a: the shortcut gives
    // the same bits (proofs/03-fast-mode.md § 3.3′, "Evaluation"). It is not a speed trick of
    // convenience: fast_det_tiny is subnormal and so is its product with s2, and an operation
    // with a subnormal operand or result costs about a hundred cycles on common x86 cores (the
    // full sum more than doubled the time per test). The shortcut selects the factor, 0 or
    // fast_det_tiny, rather than the result: a compiler may evaluate both arms of a select, and
    // Clang did, computing the subnormal product on every call (fast float 26 ns per test
    // instead of 9); with the factor selected, the shortcut's arm multiplies by 0.
    const bool shortcut = (a >= thr_shortcut_a<T>) & (s2 < thr_shortcut_s2<T>);
    const T tau = shortcut ? T(0) : bounds::fast_det_tiny<T>;
    thr = a + tau * s2;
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
  const T sgn = std::copysign(T(1), k.det);  // ±1; multiplying by it is exact
  const T adet = k.det * sgn;
  const T au = k.nu * sgn;
  const T av = k.nv * sgn;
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
    // A NaN or Inf input coordinate makes det or nu NaN or Inf (proofs/04-nan-inf.md § 4.4:
    // a non-finite e0, e1 or D reaches every term of det; a non-finite b, every term of nu),
    // and x − x is NaN exactly for those. Probing the two results instead of the twelve
    // inputs gives the same decisions (§ 4.4) at a sixth of the cost.
    const T probe = (k.det - k.det) + (k.nu - k.nu);
    ok = ok & (probe == T(0));
  }

  hit<T> h{ok, ok ? t : T(0), T(0), T(0)};
  if constexpr (O::barycentrics) {
    h.u = ok ? k.nu / dd : T(0);
    h.v = ok ? k.nv / dd : T(0);
  }
  return h;
}

// ============================================================================================
//  Exact mode: a floating-point filter with an exact fallback.
//
//  The hit/miss decision is a conjunction of signs of exact polynomials in the inputs:
//      det,  nu = u·det,  nv = v·det,  nw = det − nu − nv = (1 − u − v)·det,
//      nt − tmin·det,  tmax·det − nt.
//  The filter evaluates them in double with proven error bounds (proofs/06-exact.md): exact_sq*
//  from one sum of squares for float input (§ 6.1.9), exact_filter* from max-norms for double;
//  a sign it certifies is the exact sign. Only when a needed sign is not certified, or when the
//  rounding of an output is not certified, does exact_slow() evaluate everything with exact
//  dyadic arithmetic (big integers times powers of two), standard library only.
// ============================================================================================

// GCC's -Wmaybe-uninitialized cannot follow the limb counts of the big integers below: only
// limbs below n are ever read, and each is written first (valgrind's memcheck finds no read of
// an uninitialised value in exact mode's unit tests and its decision and output properties),
// but at -O3, with constants propagated into the loops, GCC 12 warns about reads it cannot rule
// out. Off for this part of the header only, so that a user's -Werror build does not fail on it.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

/// Magnitude-and-sign big integer with N 32-bit limbs, little-endian, no heap. Only the limbs
/// below n are meaningful; s is -1, 0 or +1 and is 0 exactly when n == 0.
template <int N>
struct bigint {
  std::uint32_t w[N];
  int n;
  int s;
};

template <int N>
inline void big_copy(bigint<N>& r, const bigint<N>& a) noexcept {
  for (int i = 0; i < a.n; ++i) r.w[i] = a.w[i];
  r.n = a.n;
  r.s = a.s;
}
template <int N>
inline void big_set_u64(bigint<N>& r, std::uint64_t m) noexcept {
  r.w[0] = static_cast<std::uint32_t>(m);
  r.w[1] = static_cast<std::uint32_t>(m >> 32);
  r.n = r.w[1] ? 2 : (r.w[0] ? 1 : 0);
  r.s = r.n ? 1 : 0;
}
template <int N>
inline int big_cmp_mag(const bigint<N>& a, const bigint<N>& b) noexcept {
  if (a.n != b.n) return a.n < b.n ? -1 : 1;
  for (int i = a.n - 1; i >= 0; --i) {
    if (a.w[i] != b.w[i]) return a.w[i] < b.w[i] ? -1 : 1;
  }
  return 0;
}
template <int N>
inline void big_trim(bigint<N>& r) noexcept {
  while (r.n > 0 && r.w[r.n - 1] == 0) --r.n;
  if (r.n == 0) r.s = 0;
}
/// r = |a| + |b| (r may alias neither).
template <int N>
inline void big_add_mag(bigint<N>& r, const bigint<N>& a, const bigint<N>& b) noexcept {
  const bigint<N>& x = a.n >= b.n ? a : b;
  const bigint<N>& y = a.n >= b.n ? b : a;
  std::uint64_t carry = 0;
  int i = 0;
  for (; i < y.n; ++i) {
    carry += std::uint64_t(x.w[i]) + y.w[i];
    r.w[i] = static_cast<std::uint32_t>(carry);
    carry >>= 32;
  }
  for (; i < x.n; ++i) {
    carry += x.w[i];
    r.w[i] = static_cast<std::uint32_t>(carry);
    carry >>= 32;
  }
  r.n = x.n;
  if (carry) r.w[r.n++] = static_cast<std::uint32_t>(carry);
}
/// r = |a| − |b| for |a| ≥ |b| (r may alias neither).
template <int N>
inline void big_sub_mag(bigint<N>& r, const bigint<N>& a, const bigint<N>& b) noexcept {
  std::int64_t borrow = 0;
  int i = 0;
  for (; i < b.n; ++i) {  // b.n ≤ a.n, since |a| ≥ |b|
    const std::int64_t d = std::int64_t(a.w[i]) - std::int64_t(b.w[i]) - borrow;
    borrow = d < 0;
    r.w[i] = static_cast<std::uint32_t>(d + (borrow << 32));
  }
  for (; i < a.n; ++i) {
    const std::int64_t d = std::int64_t(a.w[i]) - borrow;
    borrow = d < 0;
    r.w[i] = static_cast<std::uint32_t>(d + (borrow << 32));
  }
  r.n = a.n;
  r.s = 1;
  big_trim(r);
}
/// r = a + b·sb (sb = ±1), signed (r may alias neither).
template <int N>
inline void big_add(bigint<N>& r, const bigint<N>& a, const bigint<N>& b, int sb) noexcept {
  const int bs = b.s * sb;
  if (b.s == 0) {
    big_copy(r, a);
  } else if (a.s == 0) {
    big_copy(r, b);
    r.s = bs;
  } else if (a.s == bs) {
    big_add_mag(r, a, b);
    r.s = a.s;
  } else {
    const int c = big_cmp_mag(a, b);
    if (c == 0) {
      r.n = 0;
      r.s = 0;
    } else if (c > 0) {
      big_sub_mag(r, a, b);
      r.s = a.s;
    } else {
      big_sub_mag(r, b, a);
      r.s = bs;
    }
  }
}
/// r = a · b (r may alias neither).
template <int N>
inline void big_mul(bigint<N>& r, const bigint<N>& a, const bigint<N>& b) noexcept {
  if (a.s == 0 || b.s == 0) {
    r.n = 0;
    r.s = 0;
    return;
  }
  const int n = a.n + b.n;
  // Row 0 writes limbs 0 .. b.n; row i adds into limbs i .. i + b.n − 1 and writes limb i + b.n,
  // so nothing needs clearing first.
  {
    std::uint64_t carry = 0;
    const std::uint64_t a0 = a.w[0];
    for (int j = 0; j < b.n; ++j) {
      carry += a0 * b.w[j];
      r.w[j] = static_cast<std::uint32_t>(carry);
      carry >>= 32;
    }
    r.w[b.n] = static_cast<std::uint32_t>(carry);
  }
  for (int i = 1; i < a.n; ++i) {
    std::uint64_t carry = 0;
    const std::uint64_t ai = a.w[i];
    for (int j = 0; j < b.n; ++j) {
      carry += ai * b.w[j] + r.w[i + j];
      r.w[i + j] = static_cast<std::uint32_t>(carry);
      carry >>= 32;
    }
    r.w[i + b.n] = static_cast<std::uint32_t>(carry);
  }
  r.n = n;
  r.s = a.s * b.s;
  big_trim(r);
}
/// r = a · 2^k, k ≥ 0 (r may alias a).
template <int N>
inline void big_shl(bigint<N>& r, const bigint<N>& a, int k) noexcept {
  if (a.s == 0) {
    r.n = 0;
    r.s = 0;
    return;
  }
  const int limbs = k / 32, bits = k % 32;
  const int n = a.n;
  const int s = a.s;
  // From the top down, so that r may alias a: limb j of the result takes the low bits of a's
  // limb j − limbs and the high bits of the limb below it.
  if (bits == 0) {
    for (int i = n - 1; i >= 0; --i) r.w[i + limbs] = a.w[i];
    r.w[n + limbs] = 0;
  } else {
    r.w[n + limbs] = a.w[n - 1] >> (32 - bits);
    for (int i = n - 1; i > 0; --i) r.w[i + limbs] = (a.w[i] << bits) | (a.w[i - 1] >> (32 - bits));
    r.w[limbs] = a.w[0] << bits;
  }
  for (int i = 0; i < limbs; ++i) r.w[i] = 0;
  r.n = n + limbs + 1;
  r.s = s;
  big_trim(r);
}
/// The number of significant bits of m (0 for m = 0).
inline int bit_length(std::uint64_t m) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  return m == 0 ? 0 : 64 - __builtin_clzll(m);
#else
  int n = 0;
  for (; m != 0; m >>= 1) ++n;
  return n;
#endif
}

template <int N>
inline int big_bitlen(const bigint<N>& a) noexcept {
  return a.n == 0 ? 0 : 32 * (a.n - 1) + bit_length(a.w[a.n - 1]);
}

/// m · 2^e, exactly.
template <int N>
struct dyadic {
  bigint<N> m;
  int e;
};

/// The number of trailing zero bits of m ≠ 0.
inline int trailing_zeros(std::uint64_t m) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctzll(m);
#else
  int n = 0;
  for (; (m & 1u) == 0; m >>= 1) ++n;
  return n;
#endif
}

/// The fields of finite x: |x| = m·2^e with m odd (m = 0, e = 0 for ±0), and its sign bit,
/// read from the encoding.
struct fp_fields {
  std::uint64_t m;
  int e;
  bool neg;
};
template <class T>
inline fp_fields fp_decode(T x) noexcept {
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  constexpr int p = std::numeric_limits<T>::digits;         // 24 or 53, with the hidden bit
  constexpr int bias = std::numeric_limits<T>::max_exponent - 1;  // 127 or 1023
  constexpr int width = int(sizeof(T)) * 8;
  static_assert(std::numeric_limits<T>::is_iec559 && (p == 24 || p == 53),
                "rtri: the exact path reads IEEE 754 binary32 and binary64 encodings");
  U b;
  std::memcpy(&b, &x, sizeof b);
  const int biased = int((b >> (p - 1)) & ((U(1) << (width - p)) - 1));
  std::uint64_t m = std::uint64_t(b & ((U(1) << (p - 1)) - 1));
  // Normal: the hidden bit and exponent biased − bias; subnormal: exponent 1 − bias.
  if (biased != 0) m |= std::uint64_t(1) << (p - 1);
  const bool neg = (b >> (width - 1)) != 0;
  if (m == 0) return {0, 0, neg};
  const int tz = trailing_zeros(m);
  return {m >> tz, (biased != 0 ? biased : 1) - bias - (p - 1) + tz, neg};
}
/// r = x exactly (finite x), read from x's bits: x = ±m·2^e with m odd (or x = 0).
template <int N, class T>
inline void dy_set(dyadic<N>& r, T x) noexcept {
  const fp_fields f = fp_decode(x);
  big_set_u64(r.m, f.m);
  if (f.m == 0) {
    r.e = 0;
    return;
  }
  r.m.s = f.neg ? -1 : 1;
  r.e = f.e;
}
/// r = a + sb·b for a, b ≠ 0 in 64-bit integers, when both significands have at most two limbs
/// and the aligned magnitudes stay below 2^62 (so their sum is below 2^63). Returns false, r
/// untouched, otherwise. Most sums of the exact path are of this kind: differences of two inputs, and sums
/// of products of float inputs.
template <int N>
inline bool dy_add_small(dyadic<N>& r, const dyadic<N>& a, const dyadic<N>& b, int sb) noexcept {
  if (a.m.n > 2 || b.m.n > 2) return false;
  auto value = [](const bigint<N>& x) {
    return std::uint64_t(x.w[0]) | (x.n > 1 ? std::uint64_t(x.w[1]) << 32 : 0u);
  };
  std::uint64_t x = value(a.m), y = value(b.m);
  // Align to the smaller exponent (x, y ≠ 0, so a bit length of at most 62 bounds the shift).
  const int d = a.e - b.e;
  if (d >= 0) {
    if (bit_length(x) + d > 62 || bit_length(y) > 62) return false;
    x <<= d;
  } else {
    if (bit_length(y) - d > 62 || bit_length(x) > 62) return false;
    y <<= -d;
  }
  const int sa = a.m.s, sy = b.m.s * sb;
  std::uint64_t m;
  int s;
  if (sa == sy) {
    m = x + y;
    s = sa;
  } else if (x >= y) {
    m = x - y;
    s = m == 0 ? 0 : sa;
  } else {
    m = y - x;
    s = sy;
  }
  big_set_u64(r.m, m);
  r.m.s = s;
  r.e = d >= 0 ? b.e : a.e;
  return true;
}

/// r = a + sb·b (r may alias neither).
template <int N>
inline void dy_add(dyadic<N>& r, const dyadic<N>& a, const dyadic<N>& b, int sb) noexcept {
  if (a.m.s != 0 && b.m.s != 0 && dy_add_small(r, a, b, sb)) return;
  if (b.m.s == 0) {
    big_copy(r.m, a.m);
    r.e = a.e;
    return;
  }
  if (a.m.s == 0) {
    big_copy(r.m, b.m);
    r.m.s *= sb;
    r.e = b.e;
    return;
  }
  if (a.e == b.e) {
    big_add(r.m, a.m, b.m, sb);
    r.e = a.e;
  } else if (a.e > b.e) {
    bigint<N> t;
    big_shl(t, a.m, a.e - b.e);
    big_add(r.m, t, b.m, sb);
    r.e = b.e;
  } else {
    bigint<N> t;
    big_shl(t, b.m, b.e - a.e);
    big_add(r.m, a.m, t, sb);
    r.e = a.e;
  }
}
template <int N>
inline void dy_mul(dyadic<N>& r, const dyadic<N>& a, const dyadic<N>& b) noexcept {
  big_mul(r.m, a.m, b.m);
  r.e = a.e + b.e;
}
template <int N>
inline int dy_sign(const dyadic<N>& a) noexcept {
  return a.m.s;
}

template <int N>
struct dvec {
  dyadic<N> x, y, z;
};
template <int N, class T>
inline void dv_set(dvec<N>& r, const vec3<T>& a) noexcept {
  dy_set(r.x, a.x);
  dy_set(r.y, a.y);
  dy_set(r.z, a.z);
}
template <int N>
inline void dv_sub(dvec<N>& r, const dvec<N>& a, const dvec<N>& b) noexcept {
  dy_add(r.x, a.x, b.x, -1);
  dy_add(r.y, a.y, b.y, -1);
  dy_add(r.z, a.z, b.z, -1);
}
/// r = a·b − c·d
template <int N>
inline void dy_cross_term(dyadic<N>& r, const dyadic<N>& a, const dyadic<N>& b,
                          const dyadic<N>& c, const dyadic<N>& d) noexcept {
  dyadic<N> p, q;
  dy_mul(p, a, b);
  dy_mul(q, c, d);
  dy_add(r, p, q, -1);
}
template <int N>
inline void dv_cross(dvec<N>& r, const dvec<N>& a, const dvec<N>& b) noexcept {
  dy_cross_term(r.x, a.y, b.z, a.z, b.y);
  dy_cross_term(r.y, a.z, b.x, a.x, b.z);
  dy_cross_term(r.z, a.x, b.y, a.y, b.x);
}
template <int N>
inline void dv_dot(dyadic<N>& r, const dvec<N>& a, const dvec<N>& b) noexcept {
  dyadic<N> p, q, s;
  dy_mul(p, a.x, b.x);
  dy_mul(q, a.y, b.y);
  dy_add(s, p, q, 1);
  dy_mul(p, a.z, b.z);
  dy_add(r, s, p, 1);
}

/// The top bits of |a|: x = floor(|a| / 2^s) < 2^64 with s = max(0, bitlen(a) − 64).
template <int N>
inline std::uint64_t big_top64(const bigint<N>& a, int& s) noexcept {
  const int L = big_bitlen(a);
  s = L > 64 ? L - 64 : 0;
  // Bits s .. s + 63 come from limbs s/32 .. s/32 + 2 (those below n).
  const int i = s / 32, sh = s % 32;
  auto limb = [&](int j) -> std::uint64_t { return j < a.n ? a.w[j] : 0u; };
  const std::uint64_t lo = limb(i) | (limb(i + 1) << 32);
  const std::uint64_t x = sh ? (lo >> sh) | (limb(i + 2) << (64 - sh)) : lo;
  return x;
}

/// |x| (r may not alias x).
template <int N>
inline void dy_abs(dyadic<N>& r, const dyadic<N>& x) noexcept {
  big_copy(r.m, x.m);
  r.m.s = x.m.s != 0;
  r.e = x.e;
}

/// sign(a − m·2^k·b), exactly, for a, b ≥ 0 (m > 0 an integer below 2^62).
template <int N>
inline int dy_cmp_scaled(const dyadic<N>& a, const dyadic<N>& b, std::uint64_t m, int k) noexcept {
  dyadic<N> c, prod, diff;
  big_set_u64(c.m, m);
  c.e = k;
  dy_mul(prod, c, b);
  dy_add(diff, a, prod, -1);
  return dy_sign(diff);
}

/// The check of dy_quotient_by_check, from a given candidate significand m (p bits) and
/// exponent k, value m·2^k: r = RN(num/den) when the quotient lies strictly between the midpoints
/// below and above the candidate; otherwise the candidate moves by one ulp towards the quotient,
/// at most `steps` times. Returns false for a tie or when the moves do not settle it.
template <class T, int N>
inline bool dy_quotient_check_from(const dyadic<N>& num, const dyadic<N>& den, std::uint64_t m, int k,
                                   int steps, T& r) noexcept {
  constexpr int p = std::numeric_limits<T>::digits;
  dyadic<N> a, b;  // |num| and |den|, once for every comparison below
  dy_abs(a, num);
  dy_abs(b, den);
  for (int step = 0; step < steps; ++step) {
    if (m == (std::uint64_t(1) << p)) {  // rounded or moved up into the next binade
      m >>= 1;
      ++k;
    }
    if (m < (std::uint64_t(1) << (p - 1))) {  // moved down out of the binade
      m = (m << 1) | 1u;
      --k;
    }
    // Midpoints: above (2m + 1)·2^(k−1); below (2m − 1)·2^(k−1), or (4m − 1)·2^(k−2) at the
    // bottom of a binade, where the spacing below halves.
    const bool bottom = m == (std::uint64_t(1) << (p - 1));
    const int hi = dy_cmp_scaled(a, b, 2 * m + 1, k - 1);
    const int lo = bottom ? dy_cmp_scaled(a, b, 4 * m - 1, k - 2) : dy_cmp_scaled(a, b, 2 * m - 1, k - 1);
    if (hi == 0 || lo == 0) return false;  // a tie: the long division rounds it to even
    if (hi < 0 && lo > 0) {
      const T sign = (num.m.s * den.m.s) < 0 ? T(-1) : T(1);
      r = sign * std::ldexp(static_cast<T>(m), k);
      return true;
    }
    if (hi > 0) {
      ++m;
    } else {
      --m;
    }
  }
  return false;
}

/// The exact quotient num/den (den ≠ 0) rounded to T when it is normal: a candidate from the
/// leading 64 bits of each operand, then verified exactly (dy_quotient_check_from). Returns false
/// (r unset) for a tie, a result near or outside T's normal range, or when four moves do not
/// settle it; the caller then divides in full.
template <class T, int N>
inline bool dy_quotient_by_check(const dyadic<N>& num, const dyadic<N>& den, T& r) noexcept {
  constexpr int p = std::numeric_limits<T>::digits;
  int sa = 0, sb = 0;
  const std::uint64_t xa = big_top64(num.m, sa), xb = big_top64(den.m, sb);
  const long E = long(sa) + num.e - long(sb) - den.e;
  int qe = 0;
  const long double q = std::frexp(static_cast<long double>(xa) / static_cast<long double>(xb), &qe);
  const long ex = E + qe;  // |num/den| ≈ q·2^ex, 0.5 ≤ q < 1
  if (ex <= std::numeric_limits<T>::min_exponent + 1 || ex >= std::numeric_limits<T>::max_exponent - 1) {
    return false;  // near the subnormal or the overflow range: the long division handles both
  }
  const std::uint64_t m = static_cast<std::uint64_t>(std::ldexp(q, p) + 0.5L);
  return dy_quotient_check_from(num, den, m, static_cast<int>(ex) - p, 4, r);
}

/// The exact quotient num/den (den ≠ 0) rounded to T, to nearest with ties to even, with
/// gradual underflow and overflow to ±inf. Normal results: dy_quotient_by_check. Otherwise the
/// long division produces p + 2 or p + 3 quotient bits and a sticky bit, then one rounding at
/// the position the result's exponent dictates.
template <class T, int N>
inline T dy_round_quotient(const dyadic<N>& num, const dyadic<N>& den) noexcept {
  if (num.m.s == 0) return T(0);
  {
    T r;
    if (dy_quotient_by_check(num, den, r)) return r;
  }
  constexpr int p = std::numeric_limits<T>::digits;
  constexpr int emin = std::numeric_limits<T>::min_exponent - 1;  // exponent of min normal
  bigint<N> A, B;
  big_copy(A, num.m);
  big_copy(B, den.m);
  A.s = 1;
  B.s = 1;
  const int sh = p + 2 - big_bitlen(A) + big_bitlen(B);  // A·2^sh / B has p+2 or p+3 bits
  if (sh >= 0) {
    big_shl(A, A, sh);
  } else {
    big_shl(B, B, -sh);
  }
  // Schoolbook binary long division: q = floor(A / B) < 2^(p+3).
  std::uint64_t q = 0;
  bigint<N> Bk, R;
  for (int i = p + 2; i >= 0; --i) {
    big_shl(Bk, B, i);
    if (big_cmp_mag(A, Bk) >= 0) {
      big_sub_mag(R, A, Bk);
      big_copy(A, R);
      q |= std::uint64_t(1) << i;
    }
  }
  const bool sticky = A.n != 0;
  const int E = num.e - den.e - sh;  // value = (q + frac) · 2^E
  const int L = bit_length(q);
  const int x = L - 1 + E;  // exponent of the leading bit
  const int d = (x >= emin ? x : emin) - (p - 1) - E;  // quotient bits to drop, ≥ 2
  const T sign = (num.m.s * den.m.s) < 0 ? T(-1) : T(1);
  if (d > L) return sign * T(0);  // below half the smallest subnormal
  std::uint64_t kept = q >> d;
  const bool half = (q >> (d - 1)) & 1u;
  const bool rest = sticky || (q & ((std::uint64_t(1) << (d - 1)) - 1)) != 0;
  if (half && (rest || (kept & 1u))) ++kept;
  return sign * std::ldexp(static_cast<T>(kept), E + d);
}

/// Limbs for exact evaluation of polynomials of degree ≤ 4 in T's finite values (the alignment
/// span of a degree-k product is < k·(emax − emin_subnormal + 2) bits; proofs/06-exact.md).
template <class T>
inline constexpr int exact_limbs =
    (4 * (std::numeric_limits<T>::max_exponent - std::numeric_limits<T>::min_exponent +
          std::numeric_limits<T>::digits + 2) + 64) / 32 + 4;

/// The tie-break of edges::unique: the sign of an edge function E(a, b) = D·((a−S)×(b−S)) that
/// is exactly 0 becomes the sign it takes when S moves by (ε, ε², ε³), i.e. the first non-zero
/// component of (a − b) × D. Antisymmetric in (a, b), so the two triangles that share an edge
/// see opposite signs; never 0 when det ≠ 0 (proofs/06-exact.md § unique).
template <int N>
inline int dy_tie_sign(const dvec<N>& a, const dvec<N>& b, const dvec<N>& D) noexcept {
  dvec<N> ab, c;
  dv_sub(ab, a, b);
  dv_cross(c, ab, D);
  if (dy_sign(c.x)) return dy_sign(c.x);
  if (dy_sign(c.y)) return dy_sign(c.y);
  return dy_sign(c.z);
}

/// Whether x is finite, read from its exponent bits: no floating-point operation, so not even
/// -ffinite-math-only (under RTRI_ALLOW_FAST_MATH) can fold it away. The exact path relies on it
/// before converting values to integers.
template <class T>
inline bool finite_bits(T x) noexcept {
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  constexpr int p = std::numeric_limits<T>::digits;  // 24 or 53
  constexpr U exp_mask = ((U(1) << (sizeof(T) * 8 - p)) - 1) << (p - 1);
  U b;
  std::memcpy(&b, &x, sizeof b);
  return (b & exp_mask) != exp_mask;
}
template <class T>
inline bool all_finite(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1,
                       const vec3<T>& v2) noexcept {
  bool ok = true;
  for (const vec3<T>* v : {&r.origin, &r.dir, &v0, &v1, &v2}) {
    ok = ok && finite_bits(v->x) && finite_bits(v->y) && finite_bits(v->z);
  }
  return ok;
}

/// The exact decision and correctly rounded outputs, entirely in dyadic arithmetic. Returns
/// a miss for non-finite input, NaN bounds, an empty interval, and a t that rounds to ±inf.
template <class O, class T>
RTRI_COLD hit<T> exact_slow(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1,
                  const vec3<T>& v2) noexcept {
  constexpr T inf = std::numeric_limits<T>::infinity();
  const hit<T> miss{false, T(0), T(0), T(0)};
#ifdef RTRI_FALLBACK_COUNTER
  ++RTRI_FALLBACK_COUNTER;  // instrumentation for tests and benchmarks: an lvalue they define
#endif
  if (!all_finite(r, v0, v1, v2)) return miss;
  const bool nan_bound = !finite_bits(r.tmin) && r.tmin != -inf;  // NaN (bits, as above)
  if (nan_bound || (!finite_bits(r.tmax) && r.tmax != inf)) return miss;
  if (!(r.tmin <= r.tmax) || r.tmin == inf || r.tmax == -inf) return miss;  // empty
  constexpr int N = exact_limbs<T>;
  dvec<N> S, D, a, b, c, e0, e1, bb, P, Q;
  dv_set(S, r.origin);
  dv_set(D, r.dir);
  dv_set(a, v0);
  dv_set(b, v1);
  dv_set(c, v2);
  dv_sub(e0, b, a);
  dv_sub(e1, c, a);
  dv_sub(bb, S, a);
  dv_cross(P, D, e1);
  dyadic<N> det, nu, nv, nt, tmp, nw;
  dv_dot(det, e0, P);
  const int sd = dy_sign(det);
  if (sd == 0) return miss;  // parallel, in the plane, zero area, or D = 0
  if constexpr (O::cull == cull::back) {
    if (sd < 0) return miss;
  } else if constexpr (O::cull == cull::front) {
    if (sd > 0) return miss;
  }
  dv_dot(nu, bb, P);
  dv_cross(Q, bb, e0);
  dv_dot(nv, D, Q);
  dy_add(tmp, det, nu, -1);
  dy_add(nw, tmp, nv, -1);
  // Edge tests, relative to the sign of det: nu = E(v0, v2), nv = E(v1, v0), nw = E(v2, v1).
  int su = dy_sign(nu) * sd, sv = dy_sign(nv) * sd, sw = dy_sign(nw) * sd;
  if constexpr (O::edges == edges::unique) {
    if (su == 0) su = dy_tie_sign(a, c, D) * sd;
    if (sv == 0) sv = dy_tie_sign(b, a, D) * sd;
    if (sw == 0) sw = dy_tie_sign(c, b, D) * sd;
    if (su <= 0 || sv <= 0 || sw <= 0) return miss;
  } else {
    if (su < 0 || sv < 0 || sw < 0) return miss;
  }
  // The closed interval: (nt − tmin·det)·sign(det) ≥ 0 and (tmax·det − nt)·sign(det) ≥ 0.
  dv_dot(nt, e1, Q);
  dyadic<N> bound, g;
  if (r.tmin != -inf) {
    dy_set(bound, r.tmin);
    dy_mul(tmp, bound, det);
    dy_add(g, nt, tmp, -1);
    if (dy_sign(g) * sd < 0) return miss;
  }
  if (r.tmax != inf) {
    dy_set(bound, r.tmax);
    dy_mul(tmp, bound, det);
    dy_add(g, tmp, nt, -1);
    if (dy_sign(g) * sd < 0) return miss;
  }
  const T t = dy_round_quotient<T>(nt, det);
  if (!(std::fabs(t) <= std::numeric_limits<T>::max())) return miss;  // t beyond T's range
  hit<T> h{true, t, T(0), T(0)};
  if constexpr (O::barycentrics) {
    h.u = dy_round_quotient<T>(nu, det);
    h.v = dy_round_quotient<T>(nv, det);
  }
  return h;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

template <class T>
inline double maxabs(const vec3<T>& a) noexcept {
  const double x = std::fabs(double(a.x)), y = std::fabs(double(a.y)), z = std::fabs(double(a.z));
  const double m = x > y ? x : y;
  return m > z ? m : z;
}

/// Mixed signs certified, for B ≥ 0: true when fl(min(a, b, c) + B) < 0 and fl(B − max(a, b, c))
/// < 0, that is (a rounded sum has the sign of the exact one) when one of a, b, c is below −B and
/// one above B. One comparison of the larger of the two with 0, so one branch where the caller
/// branches on it (GCC 12 makes one per comparison of a chain of them). The minima and maxima are
/// selections, each one of its operands: true only for an operand below −B and one above B, so a
/// NaN among a, b, c can hide mixed signs but never invent them. Exact float's early miss
/// (proofs/06 § 6.2, Lemma M) and watertight's mixed-sign test (B = 0, proofs/05 § 5.0, step 5).
RTRI_INLINE bool mixed_signs(double a, double b, double c, double B) noexcept {
  const double mn_ab = a < b ? a : b, mx_ab = a > b ? a : b;
  const double mn = mn_ab < c ? mn_ab : c, mx = mx_ab > c ? mx_ab : c;
  const double lo = mn + B, hi = B - mx;
  return (lo > hi ? lo : hi) < 0.0;
}

/// The double-word stage, then the exact path (defined below, after the double-word helpers).
template <class O, class T>
hit<T> exact_undecided(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1, const vec3<T>& v2) noexcept;

/// Float input widened to double (exact), and the edges e0 = v1 − v0, e1 = v2 − v0 rounded in
/// double, as exact float's filters use them.
struct widened {
  vec3<double> a, e0, e1, D, S;
};
RTRI_INLINE widened widen(const ray<float>& r, const vec3<float>& v0, const vec3<float>& v1,
                          const vec3<float>& v2) noexcept {
  using W = double;
  const vec3<W> a{W(v0.x), W(v0.y), W(v0.z)};
  return {a,
          {W(v1.x) - a.x, W(v1.y) - a.y, W(v1.z) - a.z},
          {W(v2.x) - a.x, W(v2.y) - a.y, W(v2.z) - a.z},
          {W(r.dir.x), W(r.dir.y), W(r.dir.z)},
          {W(r.origin.x), W(r.origin.y), W(r.origin.z)}};
}

template <class O>
RTRI_NOINLINE hit<float> exact_float_retry(const ray<float>& r, const vec3<float>& v0,
                                           const vec3<float>& v1, const vec3<float>& v2) noexcept;

/// What exact float's filter cannot decide goes on: from the first filter to exact_float_retry,
/// from the second to the double-word stage and the exact path.
template <class O, bool Precise>
RTRI_INLINE hit<float> exact_float_next(const ray<float>& r, const vec3<float>& v0,
                                        const vec3<float>& v1, const vec3<float>& v2) noexcept {
  if constexpr (Precise) {
    return exact_undecided<O>(r, v0, v1, v2);
  } else {
    return exact_float_retry<O>(r, v0, v1, v2);
  }
}

/// Exact mode, float input. The filter evaluates the worked example's solve in double, where
/// every rounding obeys the standard model (no underflow, no overflow: proofs/06-exact.md
/// § 6.1.1), so |fl(x) − x| ≤ bound certifies sign(fl(x)) = sign(x) whenever |fl(x)| > bound.
/// The interval test uses the certified enclosure of t itself (Theorem R, § 6.3): the same
/// interval that certifies t's rounding decides t ≥ tmin and t ≤ tmax.
///
/// Two tiers, one body. The first (Precise = false, inline in the caller's loop) takes its
/// bounds from one sum of squares (§ 6.1.9); the second (Precise = true, in exact_float_retry)
/// from the max-norms of the four vectors (§§ 6.1.3–6.1.5), which are tighter when the vectors
/// differ much in length. What the second cannot decide goes to the double-word stage.
template <class O, bool Precise>
RTRI_INLINE hit<float> exact_filter_float(const ray<float>& r, const vec3<float>& v0,
                                          const vec3<float>& v1, const vec3<float>& v2) noexcept {
  using W = double;
  const widened w = widen(r, v0, v1, v2);
  const vec3<W>&a = w.a, &e0 = w.e0, &e1 = w.e1, &D = w.D, &S = w.S;
  const vec3<W> b = sub(S, a);  // solve() forms the same difference again
  W Bd, Bu, Bv, Bw, m1p2 = 0, s = 0;
  if constexpr (Precise) {
    // The max-norm bounds (§§ 6.1.3–6.1.5): Md = m0·mD·m1, Mu = mb·mD·m1, Mv = mD·mb·m0, and
    // Mt = m1·mb·m0 for t·det.
    const W m0 = maxabs(e0), m1 = maxabs(e1), mD = maxabs(D), mb = maxabs(b);
    const W p1 = mD * m1, p2 = mb * m0;
    const W Md = m0 * p1, Mu = mb * p1, Mv = mD * p2;
    Bd = bounds::exact_filter * Md;
    Bu = bounds::exact_filter * Mu;
    Bv = bounds::exact_filter * Mv;
    Bw = bounds::exact_filter_sum * ((Md + Mu) + Mv);
    m1p2 = m1 * p2;
  } else {
    // Error bounds from one sum of squares, s = ‖e0‖² + ‖e1‖² + ‖b‖², and the max-norm of D
    // (§ 6.1.9, Lemma Q): every monomial sum of det, u·det, v·det is at most ‖D‖∞·s, of w·det at
    // most twice that, of t·det at most ‖b‖∞·s. Squares instead of the twelve absolute values,
    // eight maxima and eleven products of the max-norm bounds, and one bound for det, u·det and
    // v·det, so fewer values live at once. No square root: the earlier ‖D‖₂ and √s (Lemma Q
    // gives both max-norm forms, which are also tighter) cost two roots per test, and the root
    // unit, which accepts one every several cycles, limited exact float's throughput (docs/
    // robustness.md § 1.2). The price is a looser bound when the vectors differ much in length
    // (a sliver, a triangle far from the ray's origin); what it leaves undecided there, mostly
    // the rounding of a hit's outputs, the second tier decides. The sum is a balanced tree and
    // each constant is folded into the factor of D, which is ready first, so that the chain to
    // the first branch is short.
    s = ((e0.x * e0.x + e0.y * e0.y) + (e0.z * e0.z + e1.x * e1.x)) +
        (((e1.y * e1.y + e1.z * e1.z) + (b.x * b.x + b.y * b.y)) + b.z * b.z);
    const W mD = maxabs(D);
    Bd = s * (mD * bounds::exact_sq);
    Bu = Bd;
    Bv = Bd;
    Bw = s * (mD * bounds::exact_sq_sum);
  }

  const terms<W> k = solve(S, D, a, e0, e1);
  const W nw = (k.det - k.nu) - k.nv;

  // The interval needs no test of its own: a NaN end fails every comparison with it (the exact
  // path then decides: a miss), and an empty one cannot hold t's enclosure (t_in below).
  const W tmin = W(r.tmin), tmax = W(r.tmax);

  // Signs relative to det (an exact negation): x is certified positive when xs > B, negative
  // when xs < −B; det is certified when |det| > Bd.
  // sgn = ±1 from det's sign bit (copysign, no compare-and-select that a compiler could turn
  // into an unpredictable branch); multiplying by it is exact. det = −0 gives −1: harmless, a
  // zero det is never certified (adet > Bd fails).
  const W sgn = std::copysign(W(1), k.det);
  const bool neg = sgn < W(0);
  const W adet = k.det * sgn, su = k.nu * sgn, sv = k.nv * sgn, sw = nw * sgn;
  bool side = true;  // the culling side, meaningful when det is certified
  if constexpr (O::cull == cull::back) side = !neg;
  if constexpr (O::cull == cull::front) side = neg;
  const bool cd = adet > Bd;
  const bool edges_in = (su > Bu) & (sv > Bv) & (sw > Bw);
  // Mixed signs certified: one of u·det, v·det, w·det certainly negative and one certainly
  // positive. Then whatever det's sign, some edge value has the opposite sign (and det = 0 is
  // a miss too): a miss without det's sign (§ 6.2, Lemma M), so off the chain through sgn.
  // Bw ≥ Bu, Bv in both tiers (§ 6.2), so a value below −Bw is certainly negative and one above
  // Bw certainly positive (mixed_signs).
  const bool edges_out = mixed_signs(k.nu, k.nv, nw, Bw);
  const hit<float> miss{false, 0.0f, 0.0f, 0.0f};
  // Most misses are decided here, before the division and the output enclosures: certified
  // mixed edge signs, or a certified det on the wrong side (§ 6.2). Returning early skips the
  // rest of the work for them; it is a data-dependent branch, but measured on the typical
  // family it costs less than the work it skips (docs/robustness.md § 1.2).
  if (edges_out | (cd & !side)) return miss;

  // Quotients q = n/det with the enclosure [fl(q − E), fl(q + E)] of the exact value, valid
  // when det's relative error is at most 2^-10 (det_well; proofs/06-exact.md § 6.3, Theorem R;
  // proofs/gappa/exact_output_div.g assumes this value). det is replaced by 1 when not
  // certified, so nothing divides by 0; the results are then unused.
  const W inv = W(1) / (cd ? k.det : W(1));
  const W ainv = std::fabs(inv);
  const bool det_well = cd & (Bd * ainv <= 0x1p-10);
  const W slack = bounds::exact_output_slack * ainv;
  struct enclosure {
    W lo, hi;
  };
  auto enclose = [&](W n, W Bn) -> enclosure {
    const W q = n * inv;
    const W E = (Bn + std::fabs(q) * Bd) * slack + bounds::exact_output_rel * std::fabs(q);
    return {q - E, q + E};
  };
  // Both ends round to the same float, bit for bit (so also the same sign of zero: -0 == +0
  // would let a tiny positive u become -0): that float is the correctly rounded exact value.
  auto rounded = [](enclosure e, float& out) -> bool {
    const float lo = static_cast<float>(e.lo), hi = static_cast<float>(e.hi);
    std::uint32_t blo, bhi;
    std::memcpy(&blo, &lo, sizeof lo);
    std::memcpy(&bhi, &hi, sizeof hi);
    out = lo;
    return blo == bhi;
  };
  // t·det's bound, needed only from here on: exact_filter·Mt, or s·(‖b‖∞·exact_sq_t).
  W Bt;
  if constexpr (Precise) {
    Bt = bounds::exact_filter * m1p2;
  } else {
    Bt = s * (maxabs(b) * bounds::exact_sq_t);
  }
  const enclosure te = enclose(k.nt, Bt);
  // tmin ≤ t ≤ tmax is certain when the enclosure lies inside; certainly false when it lies
  // outside (±inf ends compare as they should; a NaN end makes both false).
  const bool t_in = (te.lo >= tmin) & (te.hi <= tmax);
  const bool t_out = (te.hi < tmin) | (te.lo > tmax);

  // The certain miss of § 6.2 is edges_out | (cd & (!side | (det_well & t_out))); the first
  // two returned above, so what is left is a certified t outside the interval (det_well implies
  // cd). A hit is certain when every member is certified true. Neither: the next tier decides
  // (rare on typical input, so that branch is predictable).
  const bool certain_hit = det_well & side & edges_in & t_in;
  if (det_well & t_out) return miss;
  if (!certain_hit) return exact_float_next<O, Precise>(r, v0, v1, v2);

  float t = 0, u = 0, v = 0;
  bool ok = rounded(te, t);
  if constexpr (O::barycentrics) {
    ok = ok & rounded(enclose(k.nu, Bu), u);
    ok = ok & rounded(enclose(k.nv, Bv), v);
  }
  if (!ok) return exact_float_next<O, Precise>(r, v0, v1, v2);  // a rounding not certified
  // An exact t beyond float's range rounds to ±inf: a miss (only with tmax = +inf or tmin = −inf).
  const bool h = std::fabs(t) <= std::numeric_limits<float>::max();
  return hit<float>{h, h ? t : 0.0f, h ? u : 0.0f, h ? v : 0.0f};
}

/// Exact float's second tier. The first filter's bounds exceed the max-norm bounds by about the
/// ratio of the squared lengths of e0, e1 and b (proofs/06-exact.md § 6.1.9). When the largest
/// is more than 2^8 times the smallest (a triangle far from the ray's origin, a sliver), the
/// max-norm filter may decide what the first could not, and runs; otherwise (similar lengths,
/// or a zero vector: a degenerate triangle, an origin on v0) it would rarely decide more, and
/// the double-word stage follows at once. Out of line, but not `cold`: far triangles call it for
/// most hits.
template <class O>
RTRI_NOINLINE hit<float> exact_float_retry(const ray<float>& r, const vec3<float>& v0,
                                           const vec3<float>& v1, const vec3<float>& v2) noexcept {
  using W = double;
  const widened w = widen(r, v0, v1, v2);
  const vec3<W> b = sub(w.S, w.a);
  const W s0 = dot(w.e0, w.e0), s1 = dot(w.e1, w.e1), sb = dot(b, b);
  const W hi = std::max(std::max(s0, s1), sb), lo = std::min(std::min(s0, s1), sb);
  // A choice of tier only: any outcome of these comparisons (NaN included) leaves the decision
  // to a sound filter or the stage.
  if ((lo > 0) & (hi > 0x1p8 * lo)) return exact_filter_float<O, true>(r, v0, v1, v2);
  return exact_undecided<O>(r, v0, v1, v2);
}

/// Exact mode, float input: the sum-of-squares filter, then (exact_float_retry) the max-norm
/// filter, then the double-word stage and the exact path, each when the one before cannot decide.
template <class O>
RTRI_INLINE hit<float> exact_kernel_float(const ray<float>& r, const vec3<float>& v0,
                                          const vec3<float>& v1, const vec3<float>& v2) noexcept {
  return exact_filter_float<O, false>(r, v0, v1, v2);
}

// ---- Double-word outputs for double input (proofs/06-exact.md § 6.3b, § outputs-dw) ----------
//
//  After the filter has certified a hit, det, u·det, v·det and t·det are evaluated again as
//  unevaluated sums hi + lo of two doubles ("double-word"), from error-free transformations:
//    two_sum(a, b) = (s, e) with s = fl(a + b), s + e = a + b exactly (Knuth; no overflow),
//    two_prod(a, b) = (p, e) with p = fl(a·b), p + e = a·b exactly unless e underflows (then
//                     |p + e − a·b| ≤ 2^-1075); e = fma(a, b, −p).
//  Each monomial's leading part is exact; only the small parts (of order u·M) are rounded, so
//  |hi + lo − x| ≤ exact_dw · M for the filter's M (M_d, M_u, M_v, M_t), about 2^-94 of M against
//  the filter's 2^-47. The quotient x/det then has an enclosure of relative width ~2^-94 around a
//  double-word q0 + q1, and when both ends round to the same double, that double is the
//  correctly rounded value (the argument of Theorem R, § 6.3). Anything else, or input outside
//  the range where the bound is proven (dw_in_range), goes to exact_slow as before.
//
//  Contraction: every rounding that must be exact is explicit. two_prod forms p as
//  fma(a, b, 0), not as a·b: a plain product that also feeds the next two_sum may be fused into
//  that addition (GCC 12 -O3 -march=x86-64-v3 -ffp-contract=fast did so after SLP
//  vectorisation, and 830 of 3413 hits on the typical double family came out a few ulps off;
//  with the fma, none of 60 263 over every family). two_sum adds no product. The small parts
//  are plain sums of products; fusing any of them removes a rounding, which the bound allows
//  (lemma C, § 6.1.8). Under the flags that reassociate or drop signed zeros, where GCC or Clang
//  say so, the stage is compiled out and the exact path gives the outputs.
struct dw {
  double hi, lo;  ///< the value hi + lo
};
RTRI_INLINE dw two_sum(double a, double b) noexcept {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
RTRI_INLINE dw two_prod(double a, double b) noexcept {
  const double p = std::fma(a, b, 0.0);  // fl(a·b) (a zero product becomes +0: harmless)
  return {p, std::fma(a, b, -p)};
}
/// One component of Y × Z, Y = Yh + Yl and Z = Zh + Zl exactly (Yl = 0 when YL is false):
/// Y_j·Z_k − Y_k·Z_j as hi + lo. Y_l·Z_l products (below u²·|Y||Z|) are left out (§ 6.3b).
template <bool YL>
RTRI_INLINE dw dw_cross1(double yj, double yk, double zj, double zk, double ylj, double ylk, double zlj,
                    double zlk) noexcept {
  const dw a = two_prod(yj, zk), c = two_prod(yk, zj);
  const dw s = two_sum(a.hi, -c.hi);
  double small = yj * zlk - yk * zlj;
  if constexpr (YL) small = (yj * zlk + ylj * zk) - (yk * zlj + ylk * zj);
  return {s.hi, (s.lo + (a.lo - c.lo)) + small};
}
struct dw3 {
  vec3<double> h, l;  ///< the vector h + l
};
template <bool YL>
RTRI_INLINE dw3 dw_cross(const vec3<double>& Yh, const vec3<double>& Yl, const vec3<double>& Zh,
                    const vec3<double>& Zl) noexcept {
  const dw x = dw_cross1<YL>(Yh.y, Yh.z, Zh.y, Zh.z, Yl.y, Yl.z, Zl.y, Zl.z);
  const dw y = dw_cross1<YL>(Yh.z, Yh.x, Zh.z, Zh.x, Yl.z, Yl.x, Zl.z, Zl.x);
  const dw z = dw_cross1<YL>(Yh.x, Yh.y, Zh.x, Zh.y, Yl.x, Yl.y, Zl.x, Zl.y);
  return {{x.hi, y.hi, z.hi}, {x.lo, y.lo, z.lo}};
}
/// W · X for W = Wh + Wl exactly (Wl = 0 when WL is false) and X = X.h + X.l from dw_cross, as
/// hi + lo. W_l·X_l products (below ~8u²·|W||X.h|) are left out (§ 6.3b).
template <bool WL>
RTRI_INLINE dw dw_dot(const vec3<double>& Wh, const vec3<double>& Wl, const dw3& X) noexcept {
  const dw mx = two_prod(Wh.x, X.h.x), my = two_prod(Wh.y, X.h.y), mz = two_prod(Wh.z, X.h.z);
  const dw w1 = two_sum(mx.hi, my.hi);
  const dw w2 = two_sum(w1.hi, mz.hi);
  double sx = Wh.x * X.l.x, sy = Wh.y * X.l.y, sz = Wh.z * X.l.z;
  if constexpr (WL) {
    sx = sx + Wl.x * X.h.x;
    sy = sy + Wl.y * X.h.y;
    sz = sz + Wl.z * X.h.z;
  }
  return {w2.hi, ((w1.lo + w2.lo) + ((mx.lo + my.lo) + mz.lo)) + ((sx + sy) + sz)};
}
/// The exact value x/det (|n − x| ≤ Bn, |d − det| ≤ Bd, n and d double-words) correctly
/// rounded to double, into out. Returns false, leaving out unspecified, when it cannot certify
/// the rounding: det's relative error above 2^-10, |q0| outside [2^-900, 2^900], or the
/// enclosure straddling a rounding boundary (§ 6.3b, Theorem R2).
/// The parts of that quotient: q0 and ylo = fl(q1 − E), yhi = fl(q1 + E), with the exact sums
/// q0 + ylo ≤ x/det ≤ q0 + yhi whenever ok, which holds when det's relative error is at most
/// 2^-10 and |q0| is in [2^-900, 2^900] (Theorem R2, step 5, which needs no more).
struct dw_quot {
  double q0, ylo, yhi;
  bool ok;
};
RTRI_INLINE dw_quot dw_quotient(dw n, double Bn, dw d, double Bd) noexcept {
  const dw N = two_sum(n.hi, n.lo), Dd = two_sum(d.hi, d.lo);  // renormalised, same values
  const double q0 = N.hi / Dd.hi;
  const double aq = std::fabs(q0), ad = std::fabs(Dd.hi);
  // The residual n − q0·d, to first order; then q1 = residual / d.
  const dw p = two_prod(q0, Dd.hi);
  const double R = ((N.hi - p.hi) - p.lo) + (N.lo - q0 * Dd.lo);
  const double q1 = R / Dd.hi;
  const double E = (Bn + aq * Bd) * (bounds::exact_output_slack / ad) + bounds::exact_dw_rel * aq;
  const bool ok = (Bd <= 0x1p-10 * ad) & (aq >= 0x1p-900) & (aq <= 0x1p900);
  return {q0, q1 - E, q1 + E, ok};
}
/// q's exact quotient correctly rounded to double, into out: true when q is ok and both ends of
/// the enclosure round to the same double, bit for bit (Theorem R2, (A3)).
RTRI_INLINE bool dw_round(const dw_quot& q, double& out) noexcept {
  const double lo = q.q0 + q.ylo, hi = q.q0 + q.yhi;
  std::uint64_t blo, bhi;
  std::memcpy(&blo, &lo, sizeof lo);
  std::memcpy(&bhi, &hi, sizeof hi);
  out = lo;
  return q.ok & (blo == bhi);
}
RTRI_INLINE bool dw_round_quotient(dw n, double Bn, dw d, double Bd, double& out) noexcept {
  return dw_round(dw_quotient(n, Bn, d, Bd), out);
}

/// A positive normal float, given by its bits, as a double, by integer operations only: no
/// conversion a compiler could fold into its neighbours (GCC 12's SLP round-trip defect).
inline double float_bits_to_double(std::uint32_t fb) noexcept {
  const std::uint64_t e = (fb >> 23) & 0xffu, m = fb & 0x7fffffu;
  const std::uint64_t bits = ((e - 127 + 1023) << 52) | (m << 29);
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}
/// q's exact quotient correctly rounded to float, into out (§ 6.3d, Lemma F):
/// true when the enclosure [q0 + ylo, q0 + yhi] lies strictly between the two midpoints around
/// f = float(q0), so that every value in it rounds to f. False, out unspecified, when q is not
/// ok, |q0| is outside [2^-120, 2^126], or the enclosure reaches a midpoint.
inline bool dw_round(const dw_quot& q, float& out) noexcept {
  const bool neg = q.q0 < 0;  // work on |x/det|: the enclosure of −x/det is [−q0 − yhi, −q0 − ylo]
  const double a = neg ? -q.q0 : q.q0, ylo = neg ? -q.yhi : q.ylo, yhi = neg ? -q.ylo : q.yhi;
  if (!(q.ok & (a >= 0x1p-120) & (a <= 0x1p126))) return false;
  const float f = static_cast<float>(a);
  std::uint32_t fb;
  std::memcpy(&fb, &f, sizeof f);
  const double fd = float_bits_to_double(fb);
  // The midpoints to the neighbouring floats (exact: a sum of two adjacent floats has at most 26
  // significant bits), and the distances to them, exact by Sterbenz's lemma once mlo ≤ a ≤ mhi
  // (mhi < 2·mlo). a + ylo > mlo ⇔ (a − mlo) > −ylo, a comparison of doubles; likewise at mhi.
  const double mlo = (fd + float_bits_to_double(fb - 1)) * 0.5;
  const double mhi = (fd + float_bits_to_double(fb + 1)) * 0.5;
  out = neg ? -f : f;
  // mlo ≤ a ≤ mhi (so the two differences are exact by Sterbenz, however f was obtained).
  return (a >= mlo) & (a <= mhi) & (a - mlo > -ylo) & (mhi - a > yhi);
}

/// 2^k as a double, for −1022 ≤ k ≤ 1023 (from the encoding: no libm, no errno).
inline double pow2(int k) noexcept {
  const std::uint64_t bits = static_cast<std::uint64_t>(1023 + k) << 52;
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

/// The double-word decision stage (proofs/06-exact.md § 6.3d), for input the filter left
/// undecided: the signs of det, u·det, v·det and w·det from double-words within 2·exact_dw·M of
/// the exact values (Lemma DW, now also for w·det = D·((v2 − S) × (v1 − S))); a value whose
/// double-word and bound lie below 2^(3k), every coordinate being a multiple of 2^k, is exactly
/// 0 (Lemma Z); t's position against [tmin, tmax] from its double-word quotient (Theorem R2).
/// Returns true with the exact result in h when the decision and, on a hit, every output's
/// rounding to T are certified; false leaves the input to exact_slow (non-finite input, NaN or
/// empty interval, norms or magnitude products outside [2^-500, 2^150], a value it can neither
/// sign nor prove zero, a zero edge under edges::unique, t on an interval end).
template <class O, class T>
RTRI_COLD bool dw_stage(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1, const vec3<T>& v2,
                        hit<T>& h) noexcept {
  using W = double;
  const hit<T> miss{false, T(0), T(0), T(0)};
  if (!all_finite(r, v0, v1, v2)) return false;
  const W tmin = r.tmin, tmax = r.tmax;
  if (!(tmin <= tmax)) return false;
  auto wide = [](const vec3<T>& p) { return vec3<W>{W(p.x), W(p.y), W(p.z)}; };
  const vec3<W> S = wide(r.origin), D = wide(r.dir), A = wide(v0), B1 = wide(v1), C1 = wide(v2);
  // Each difference exactly, as hi + lo (Lemma TS; nothing overflows once |hi| ≤ 2^150).
  auto diff = [](const vec3<W>& x, const vec3<W>& y) -> dw3 {
    const dw px = two_sum(x.x, -y.x), py = two_sum(x.y, -y.y), pz = two_sum(x.z, -y.z);
    return {{px.hi, py.hi, pz.hi}, {px.lo, py.lo, pz.lo}};
  };
  const dw3 e0 = diff(B1, A), e1 = diff(C1, A), b = diff(S, A), bs = diff(B1, S), cs = diff(C1, S);
  const W mD = maxabs(D), m0 = maxabs(e0.h), m1 = maxabs(e1.h), mb = maxabs(b.h);
  const W mB = maxabs(bs.h), mC = maxabs(cs.h);
  // v1 = v0, v2 = v0 or D = 0 (a hi part fl(x − y) is 0 only for x = y), or v2 = v1 (then
  // e1 = e0 and det = e0·(D × e0)): det = 0, a miss.
  const bool v1_is_v2 = (B1.x == C1.x) & (B1.y == C1.y) & (B1.z == C1.z);
  if ((m0 == W(0)) | (m1 == W(0)) | (mD == W(0)) | v1_is_v2) {
    h = miss;
    return true;
  }
  // M_x = m_W·(m_Y·m_Z) for x = W·(Y × Z), as in the filter; M_w for w·det = D·((v2−S) × (v1−S)).
  const W p1 = mD * m1, p2 = mb * m0, p3 = mC * mB;
  const W Md = m0 * p1, Mu = mb * p1, Mv = mD * p2, Mt = m1 * p2, Mw = mD * p3;
  constexpr W big = 0x1p150, small = 0x1p-500;
  const bool norms_ok = (mD <= big) & (m0 <= big) & (m1 <= big) & (mb <= big) & (mB <= big) & (mC <= big);
  const bool products_ok = (Md >= small) & (Mu >= small) & (Mv >= small) & (Mt >= small) & (Mw >= small);
  if (!(norms_ok & products_ok)) return false;
  // Lemma Z: every coordinate is a multiple of 2^k, so det, u·det, v·det, w·det and t·det are
  // multiples of 2^3k. k3 = 3k, computed only when a value cannot be signed (most calls sign
  // every value); lattice(x) = 2^min(3k + x, 1000), or 0 (nothing is proven) when 3k + x < −1000.
  int k3 = std::numeric_limits<int>::min();  // not yet computed
  auto lattice = [&](int extra) -> W {
    if (k3 == std::numeric_limits<int>::min()) {
      int k = std::numeric_limits<int>::max();
      for (const vec3<T>* v : {&r.origin, &r.dir, &v0, &v1, &v2}) {
        for (const T x : {v->x, v->y, v->z}) {
          const fp_fields f = fp_decode(x);
          if (f.m != 0) k = f.e < k ? f.e : k;
        }
      }
      k3 = 3 * k;  // k is in [−1074, 971] here (D ≠ 0): no overflow
    }
    const int z = k3 + extra;  // extra is in [−1074, 0]
    return z < -1000 ? W(0) : pow2(z < 1000 ? z : 1000);
  };
  // +1 or −1: the certified sign (Lemma DS); 0: exactly zero (Lemma Z); 2: neither.
  auto classify = [&](dw x, W M) -> int {
    const dw n = two_sum(x.hi, x.lo);
    const W B2 = (2 * bounds::exact_dw) * M;
    if (n.hi > B2) return 1;
    if (n.hi < -B2) return -1;
    return std::fabs(n.hi) + 2 * B2 < lattice(0) ? 0 : 2;
  };
  const vec3<W> zero{W(0), W(0), W(0)};
  const dw3 P = dw_cross<false>(D, zero, e1.h, e1.l);  // D × e1
  const dw det = dw_dot<true>(e0.h, e0.l, P);
  const int cd = classify(det, Md);
  if (cd == 0) {  // det = 0: parallel, in the plane, or zero area
    h = miss;
    return true;
  }
  if (cd == 2) return false;
  bool side = true;
  if constexpr (O::cull == cull::back) side = cd > 0;
  if constexpr (O::cull == cull::front) side = cd < 0;
  const dw3 Q = dw_cross<true>(b.h, b.l, e0.h, e0.l);    // b × e0
  const dw3 X = dw_cross<true>(cs.h, cs.l, bs.h, bs.l);  // (v2 − S) × (v1 − S)
  const dw nu = dw_dot<true>(b.h, b.l, P);
  const dw nv = dw_dot<false>(D, zero, Q);
  const dw nw = dw_dot<false>(D, zero, X);
  // Edge classes relative to det's sign: a certified sign times cd; 0 and 2 stay.
  auto rel = [cd](int c) { return ((c == 1) | (c == -1)) ? c * cd : c; };
  const int su = rel(classify(nu, Mu)), sv = rel(classify(nv, Mv)), sw = rel(classify(nw, Mw));
  if ((!side) | (su == -1) | (sv == -1) | (sw == -1)) {
    h = miss;
    return true;
  }
  if ((su == 2) | (sv == 2) | (sw == 2)) return false;
  if constexpr (O::edges == edges::unique) {
    if ((su == 0) | (sv == 0) | (sw == 0)) return false;  // the tie-break: exact_slow
  }
  // Every edge is ≥ 0 (closed) or > 0 (unique); t's position decides. A hit's t is from an
  // interval end when t is proven equal to it, otherwise rounded from its enclosure below.
  const W Bd = bounds::exact_dw * Md;
  const dw nt = dw_dot<true>(e1.h, e1.l, Q);
  T t = 0, u = 0, v = 0;
  bool ok = true;
  // t = n_t/det lies between the exact sums q0 + ylo and q0 + yhi (Theorem R2, steps 0–5), when
  // the quotient is ok; t = 0 (the origin in the triangle's plane) is not (its (A2) fails).
  const dw_quot qt = dw_quotient(nt, bounds::exact_dw * Mt, det, Bd);
  if (!qt.ok) {
    // t = 0 exactly when t·det is a proven zero (Lemma Z): placed against the ends exactly and
    // reported as +0. Otherwise (a t too small for (A2)) the exact path.
    if (classify(nt, Mt) != 0) return false;
    if (!((W(0) >= tmin) & (W(0) <= tmax))) {
      h = miss;
      return true;
    }
  } else {
    // q0 − e exactly, when Sterbenz's lemma makes it a double (q0 and e of one sign, within a
    // factor 2; the products by 0.5 and 2 are exact there) or e = 0.
    struct difference {
      W d;
      bool exact;
    };
    auto exact_diff = [](W q0, W e) -> difference {
      const W aq = std::fabs(q0), ae = std::fabs(e);
      const bool sterbenz = ((q0 > W(0)) == (e > W(0))) & (ae * W(0.5) <= aq) & (aq <= ae * W(2));
      return {q0 - e, sterbenz || e == W(0)};
    };
    // sign((q0 + y) − e) for the exact sum q0 + y and a double e (±inf allowed), 0 when unknown:
    // from the exact difference q0 − e when there is one, otherwise from the rounded sum, which
    // keeps its order against e (monotonicity). The first resolves t next to an end, where
    // fl(q0 + y) = e. x is exact_diff(q0, e), which place() computes once for both sides.
    auto side_of = [&](W y, W e, difference x) -> int {
      const W d = x.exact ? x.d : qt.q0 + y, c = x.exact ? -y : e;
      return d > c ? 1 : (d < c ? -1 : 0);
    };
    // t = e proven (Lemma TE): g = t·det − e·det is a multiple of 2^(3k + min(j, 0)), 2^j the
    // lowest set bit of e (e·det is a multiple of 2^(j + 3k)), and |g| = |det|·|t − e| ≤
    // (|q0 − e| + max|y|)·(|det_hi| + |det_lo| + Bd), which U bounds from above (exact_end_slack
    // covers the five roundings, lattice()'s z ≥ −1000 the two possible underflows).
    auto on_end = [&](W e, difference x) -> bool {
      if (!x.exact || !(std::fabs(e) <= std::numeric_limits<W>::max())) return false;
      const W A = std::fabs(x.d) + std::max(std::fabs(qt.ylo), std::fabs(qt.yhi));
      const W U = (A * ((std::fabs(det.hi) + std::fabs(det.lo)) + Bd)) * bounds::exact_end_slack;
      const fp_fields f = fp_decode(static_cast<T>(e));
      const int j = ((f.m == 0) | (f.e > 0)) ? 0 : f.e;
      return U < lattice(j);
    };
    // +1: t > e, −1: t < e, 0: t = e, 2: unknown.
    auto place = [&](W e) -> int {
      const difference x = exact_diff(qt.q0, e);
      if (side_of(qt.ylo, e, x) > 0) return 1;   // t ≥ q0 + ylo > e
      if (side_of(qt.yhi, e, x) < 0) return -1;  // t ≤ q0 + yhi < e
      return on_end(e, x) ? 0 : 2;
    };
    const int pmin = place(tmin), pmax = place(tmax);
    if ((pmin == -1) | (pmax == 1)) {
      h = miss;  // t < tmin or t > tmax
      return true;
    }
    if ((pmin == 2) | (pmax == 2)) return false;
    // A certain hit: its outputs, when their rounding to T is certified. A zero weight is +0.
    // An end equal to t is t itself, a T (an end 0 is reported +0, as every zero output).
    if ((pmin == 0) | (pmax == 0)) {
      const W e = pmin == 0 ? tmin : tmax;
      t = e == W(0) ? T(0) : static_cast<T>(e);
    } else {
      ok = dw_round(qt, t);
    }
  }
  if constexpr (O::barycentrics) {
    if (su != 0) ok = ok & dw_round(dw_quotient(nu, bounds::exact_dw * Mu, det, Bd), u);
    if (sv != 0) ok = ok & dw_round(dw_quotient(nv, bounds::exact_dw * Mv, det, Bd), v);
  }
  if (!ok) return false;
  h = hit<T>{true, t, u, v};
  return true;
}

/// What exact mode runs when its filter cannot certify: the double-word stage, then, if that
/// cannot either, the exact path. Out of line: the kernel's loop keeps only the call.
template <class O, class T>
RTRI_COLD hit<T> exact_undecided(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1,
                                 const vec3<T>& v2) noexcept {
#if !defined(__FAST_MATH__) && !defined(__ASSOCIATIVE_MATH__) && !defined(__NO_SIGNED_ZEROS__)
  hit<T> h{false, T(0), T(0), T(0)};
  if (dw_stage<O>(r, v0, v1, v2, h)) return h;
#endif
  return exact_slow<O>(r, v0, v1, v2);
}

/// Exact mode, double input: the same filter with underflow and overflow accounted for
/// (proofs/06-exact.md § 6.1.6, § 6.1.7); a certified hit takes its outputs from the double-word
/// stage when their rounding is certified (§ 6.3b), from the exact path otherwise.
template <class O>
hit<double> exact_rescaled(const ray<double>& r, const vec3<double>& v0, const vec3<double>& v1,
                           const vec3<double>& v2) noexcept;

template <class O, bool Rescaled = false>
RTRI_INLINE hit<double> exact_kernel_double(const ray<double>& r, const vec3<double>& v0,
                                            const vec3<double>& v1, const vec3<double>& v2) noexcept {
  using W = double;
  using T = double;
  constexpr W inf = std::numeric_limits<W>::infinity();
  const vec3<W>& S = r.origin;
  const vec3<W>& D = r.dir;
  const vec3<W>& a = v0;
  const vec3<W> e0 = sub(v1, a), e1 = sub(v2, a);
  const terms<W> k = solve(S, D, a, e0, e1);
  const W nw = (k.det - k.nu) - k.nv;

  // Interval: NaN or empty is a miss; ±inf ends are no constraint.
  const W tmin = r.tmin, tmax = r.tmax;
  const bool interval_ok = (tmin <= tmax) & (tmin < inf) & (tmax > -inf);
  const bool lower = tmin > -inf, upper = tmax < inf;
  const W lo_t = lower ? tmin : W(0), hi_t = upper ? tmax : W(0);
  const W gmin = k.nt - lo_t * k.det;
  const W gmax = hi_t * k.det - k.nt;

  // Error bounds from the max-norms of the four vectors (proofs/06-exact.md § filter), with
  // the underflow term: a product that underflows adds at most 2^-1075 (§ 6.1.7).
  const W mD = maxabs(D), m0 = maxabs(e0), m1 = maxabs(e1), mb = maxabs(k.b);
  const W p1 = mD * m1, p2 = mb * m0;
  const W Md = m0 * p1, Mu = mb * p1, Mv = mD * p2, Mt = m1 * p2;
  // tiny = 2^-1067·Σ, Σ = m_D + m_0 + m_1 + m_b + 1: the underflow term. Where every M·exact_filter
  // is at least 2^-900 and Σ < 2^100, the constants' relative slack alone covers every underflow
  // error (at most 2^-972 against at least 2^-904; proofs/06-exact.md § 6.1.7, "Evaluation"),
  // and the term is left out: its factor is selected, 0 or 2^-1067, because 2^-1067 is subnormal
  // and an operation with a subnormal operand costs about a hundred cycles (a select of the
  // result would let a compiler form the product anyway, as Clang did in fast mode).
  const W sigma = ((mD + m0) + (m1 + mb)) + W(1);
  // (A NaN M may drop out of this minimum; its own bound is then NaN and certifies nothing.)
  auto lesser = [](W x, W y) { return x < y ? x : y; };
  const W Mlo = lesser(lesser(Md, Mu), lesser(Mv, Mt));
  const bool no_tiny = (bounds::exact_filter * Mlo >= 0x1p-900) & (sigma < 0x1p100);
  const W tiny = (no_tiny ? W(0) : W(0x1p-1067)) * sigma;
  const W Bd = bounds::exact_filter * Md + tiny;
  const W Bu = bounds::exact_filter * Mu + tiny;
  const W Bv = bounds::exact_filter * Mv + tiny;
  const W Bw = bounds::exact_filter_sum * ((Md + Mu) + Mv) + tiny;
  // det's underflow error is multiplied by |tmin| or |tmax| in these two (§ 6.1.7).
  const W Bgmin = bounds::exact_filter_sum * (Mt + std::fabs(lo_t) * Md) + tiny * (W(1) + std::fabs(lo_t));
  const W Bgmax = bounds::exact_filter_sum * (Mt + std::fabs(hi_t) * Md) + tiny * (W(1) + std::fabs(hi_t));

  // Signs relative to det, by an exact negation, as in exact_kernel_float. An inactive interval
  // end is +inf: certified positive. An overflowed value (±inf, NaN) must certify nothing: NaN
  // fails every comparison, and the probe catches ±inf.
  const W sgn = std::copysign(W(1), k.det);  // as in exact_kernel_float
  const bool neg = sgn < W(0);
  const W adet = k.det * sgn;
  const W su = k.nu * sgn, sv = k.nv * sgn, sw = nw * sgn;
  const W smin = lower ? gmin * sgn : inf, smax = upper ? gmax * sgn : inf;
  const W probe = ((k.det - k.det) + (k.nu - k.nu)) + ((k.nv - k.nv) + (nw - nw)) +
                  ((gmin - gmin) + (gmax - gmax));
  const bool finite = probe == W(0);
  bool side = true;
  if constexpr (O::cull == cull::back) side = !neg;
  if constexpr (O::cull == cull::front) side = neg;
  const bool cd = adet > Bd;
  const bool any_negative = (su < -Bu) | (sv < -Bv) | (sw < -Bw) | (smin < -Bgmin) | (smax < -Bgmax);
  if ((!interval_ok) | (cd & finite & ((!side) | any_negative))) {
    return hit<T>{false, T(0), T(0), T(0)};
  }
// Reassociation (-ffast-math, -fassociative-math) would cancel two_sum's error terms, and
// -fno-signed-zeros lets a compiler turn two_prod's fma(a, b, 0) back into a fusible product.
// GCC names those flags; Clang names only -ffast-math, the rest is hypothesis (H0), § 6.0.
#if !defined(__FAST_MATH__) && !defined(__ASSOCIATIVE_MATH__) && !defined(__NO_SIGNED_ZEROS__)
  // A certified hit (every member of § 6.2 certified true): the outputs from the double-word
  // evaluation when its rounding is certified (§ 6.3b), otherwise from the exact path.
  // (interval_ok holds here: its failure returned above.)
  const bool certain_hit = cd & finite & side & (su > Bu) & (sv > Bv) & (sw > Bw) & (smin > Bgmin) &
                           (smax > Bgmax);
  // The range where the stage's bound is proven (§ 6.3b.1).
  const bool dw_in_range = (Mlo >= 0x1p-500) & (sigma <= 0x1p150);
  if (certain_hit & dw_in_range) {
    // The exact differences as hi + lo: the hi parts are the filter's e0, e1, b.
    auto lo_of = [](const vec3<W>& x, const vec3<W>& y) -> vec3<W> {
      return {two_sum(x.x, -y.x).lo, two_sum(x.y, -y.y).lo, two_sum(x.z, -y.z).lo};
    };
    const vec3<W> e0l = lo_of(v1, a), e1l = lo_of(v2, a), bl = lo_of(S, a);
    const vec3<W> zero{W(0), W(0), W(0)};
    const dw3 P = dw_cross<false>(D, zero, e1, e1l);  // D × e1
    const dw3 Q = dw_cross<true>(k.b, bl, e0, e0l);   // b × e0
    const dw det = dw_dot<true>(e0, e0l, P);
    const dw nt = dw_dot<true>(e1, e1l, Q);
    const W Cd = bounds::exact_dw * Md;
    T t = 0, u = 0, v = 0;
    bool ok = dw_round_quotient(nt, bounds::exact_dw * Mt, det, Cd, t);
    if constexpr (O::barycentrics) {
      const dw nu = dw_dot<true>(k.b, bl, P);
      const dw nv = dw_dot<false>(D, zero, Q);
      ok = ok & dw_round_quotient(nu, bounds::exact_dw * Mu, det, Cd, u);
      ok = ok & dw_round_quotient(nv, bounds::exact_dw * Mv, det, Cd, v);
    }
    if (ok) return hit<T>{true, t, u, v};
  }
  // Undecided by the filter, or a certified hit whose outputs the double-word evaluation could
  // not round (t = 0, a zero weight): the double-word decision stage (§ 6.3d), when the input is
  // in its range (input at extreme scales is rescaled first, and meets the stage there).
  if (dw_in_range) {
    hit<T> h{false, T(0), T(0), T(0)};
    if (dw_stage<O>(r, v0, v1, v2, h)) return h;
  } else if ((m0 == W(0)) | (m1 == W(0)) | (mD == W(0))) {
    // v1 = v0, v2 = v0 or D = 0 (fl(x − y) is 0 only for x = y): det = 0, a miss under every
    // option, which dw_in_range (a magnitude product 0) would leave to the exact path.
    return hit<T>{false, T(0), T(0), T(0)};
  }
  // Input at extreme scales is first rescaled by a power of two (exact_rescaled, § 6.3c).
  if constexpr (!Rescaled) return exact_rescaled<O>(r, v0, v1, v2);
#endif
  return exact_slow<O>(r, v0, v1, v2);
}


/// Exact mode, double input that the filter and the double-word stage did not decide: when the
/// largest |coordinate| g is outside [2^-64, 2^65) (so that a max-norm may exceed 2^150 or a
/// magnitude product fall below 2^-500, the stage's range; proofs/06-exact.md § 6.3c), the same
/// test on S, D, v0, v1, v2 scaled by c = 2^k, k chosen so that g lands in [1, 2). det, u·det,
/// v·det, t·det and the interval terms all scale by c^3 > 0, and the perturbation of
/// edges::unique by a positive factor, so the exact decision and t, u, v are those of the input
/// as given. Used only when every scaled coordinate is exact (scaling back gives the input);
/// otherwise the exact path decides on the input as given.
template <class O>
RTRI_COLD hit<double> exact_rescaled(const ray<double>& r, const vec3<double>& v0, const vec3<double>& v1,
                                     const vec3<double>& v2) noexcept {
  if (!all_finite(r, v0, v1, v2)) return exact_slow<O>(r, v0, v1, v2);  // a miss there
  const double x[15] = {r.origin.x, r.origin.y, r.origin.z, r.dir.x, r.dir.y, r.dir.z, v0.x, v0.y,
                        v0.z, v1.x, v1.y, v1.z, v2.x, v2.y, v2.z};
  double g = 0;  // the largest |coordinate|
  for (const double xi : x) g = std::fabs(xi) > g ? std::fabs(xi) : g;
  if (!(g > 0)) return exact_slow<O>(r, v0, v1, v2);
  std::uint64_t gb;
  std::memcpy(&gb, &g, sizeof g);
  const int e = static_cast<int>(gb >> 52) - 1023;  // g in [2^e, 2^(e+1)); −1023 when subnormal
  // Within [2^-64, 2^65) the max-norms are in range and most failures are of disparate
  // magnitudes, which scaling does not change; the window is a choice for speed (a scene below 1
  // whose magnitude products fall short of 2^-500 only by its scale is left to the exact path,
  // correct but slower; proofs/06-exact.md § 6.3c).
  if ((e >= -64) & (e <= 64)) return exact_slow<O>(r, v0, v1, v2);
  const int k = e > 1000 ? -1000 : (e < -1000 ? 1000 : -e);
  const double c = pow2(k), back = pow2(-k);
  bool exact = true;
  auto scale = [&](const vec3<double>& p) -> vec3<double> {
    const vec3<double> q{p.x * c, p.y * c, p.z * c};
    exact = exact & (q.x * back == p.x) & (q.y * back == p.y) & (q.z * back == p.z);
    return q;
  };
  const ray<double> rs{scale(r.origin), scale(r.dir), r.tmin, r.tmax};
  const vec3<double> a = scale(v0), b = scale(v1), d = scale(v2);
  if (!exact) return exact_slow<O>(r, v0, v1, v2);
  return exact_kernel_double<O, true>(rs, a, b, d);
}

/// The options exact mode reads: cull, edges and barycentrics (epsilon, absolute_epsilon and
/// reject_nonfinite change nothing there: OPTIONS, mode, above). intersect() instantiates exact
/// mode's stages for exact_options_of<Options> (below) rather than for the caller's
/// type, so option sets that differ only in the options exact mode ignores share one copy of
/// the out-of-line stages (exact_float_retry, the double-word stage, exact_slow): fewer copies
/// in a renderer that uses several option sets, and in the test suite, which sweeps 36 of them.
template <rtri::cull C, rtri::edges E, bool B>
struct exact_options : defaults {
  static constexpr rtri::mode mode = rtri::mode::exact;
  static constexpr rtri::cull cull = C;
  static constexpr rtri::edges edges = E;
  static constexpr bool barycentrics = B;
};
/// exact_options of O's cull, edges and barycentrics: the type exact mode is instantiated for.
template <class O>
using exact_options_of = exact_options<O::cull, O::edges, O::barycentrics>;

/// Exact mode: the filter for T's input, then the double-word stage and the exact path when it
/// cannot certify.
template <class O, class T>
RTRI_INLINE hit<T> exact_kernel(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1,
                                const vec3<T>& v2) noexcept {
  if constexpr (std::is_same_v<T, float>) {
    return exact_kernel_float<O>(r, v0, v1, v2);
  } else {
    return exact_kernel_double<O>(r, v0, v1, v2);
  }
}

}  // namespace detail

// ---- mode::watertight (proofs/05-watertight.md) ---------------------------------------------
namespace bounds {

/// watertight_t: in mode::watertight, |t^ − t_K| ≤ watertight_t<T> · max|Z_i| / |D[kz]| as the
/// kernel evaluates that bound (its own rounding included), where t^ is the computed t (in
/// double), t_K the exact t of the sheared triangle (the kernel's rounded sheared vertices in
/// exact arithmetic) and Z_i the translated vertex coordinates along kz. Type double for both T:
/// the t test runs in double. float input: 10u + O(u^2); double input: 12u + O(u^2), u = 2^-53.
/// proofs/05-watertight.md § 5.5 (Theorem T); proofs/gappa/watertight_t_float.g, _double.g.
template <class T>
using watertight_eval_t = double;  // the bound's type: double for both T
template <class T>
inline constexpr watertight_eval_t<T> watertight_t = 0.0;
template <>
inline constexpr double watertight_t<float> = 0x1.41p-50;
template <>
inline constexpr double watertight_t<double> = 0x1.81p-50;

}  // namespace bounds

namespace detail {

/// The 2D edge function ax·by − ay·bx with its exact sign: 0 exactly when the exact value is 0
/// (proofs/05-watertight.md § 5.2, Lemmas F and K).
/// float: both products are exact in double; the result is the exact value rounded once: the
/// same bits under any contraction, and bitwise antisymmetric (swapping a and b negates it).
inline double wt_edge(float ax, float ay, float bx, float by) noexcept {
  return static_cast<double>(ax) * static_cast<double>(by) -
         static_cast<double>(ay) * static_cast<double>(bx);
}
/// double: Kahan's algorithm, w = ay·bx, e = w − ay·bx (exact, fma), f = fl(ax·by − w) (fma),
/// result f + e. Relative error ≤ 2u without underflow/overflow (Jeannerod, Louvet, Muller,
/// Math. Comp. 82, 2013), hence the exact sign. Every rounding is explicit: the product w feeds
/// only fma, and f + e adds no product, so contraction has nothing to fuse.
inline double wt_edge(double ax, double ay, double bx, double by) noexcept {
  const double w = ay * bx;
  const double e = std::fma(-ay, bx, w);
  const double f = std::fma(ax, by, -w);
  return f + e;
}

/// The options watertight mode reads: cull and barycentrics, as exact_options above (edges is
/// closed there; epsilon, absolute_epsilon and reject_nonfinite change nothing: MODE WATERTIGHT).
template <rtri::cull C, bool B>
struct watertight_options : defaults {
  static constexpr rtri::mode mode = rtri::mode::watertight;
  static constexpr rtri::cull cull = C;
  static constexpr bool barycentrics = B;
};
/// watertight_options of O's cull and barycentrics: the type watertight mode is instantiated for.
template <class O>
using watertight_options_of = watertight_options<O::cull, O::barycentrics>;

/// Watertight mode: returns the hit under Options O; see MODE WATERTIGHT in the header comment.
/// One data-dependent early exit (mixed edge signs, most misses); the rest combines with `&`.
template <class O, class T>
RTRI_INLINE hit<T> watertight_kernel(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1,
                         const vec3<T>& v2) noexcept {
  using W = double;  // the evaluation type of the edge functions, det and t
  const hit<T> miss{false, T(0), T(0), T(0)};
  const vec3<T>& D = r.dir;
  // Translate to the ray origin: one rounding each, so a shared vertex gives the same bits.
  const vec3<T> a = sub(v0, r.origin), b = sub(v1, r.origin), c = sub(v2, r.origin);

  // kz: the axis of the largest |D| component (ties and NaN: the later axis); kx, ky its cyclic
  // successors, swapped when D[kz] < 0 so that (kx, ky, direction of travel) stays right-handed.
  const T adx = std::fabs(D.x), ady = std::fabs(D.y), adz = std::fabs(D.z);
  const bool zx = (adx > ady) & (adx > adz);   // kz = 0: (kx, ky) = (y, z)
  const bool zy = !(adx > ady) & (ady > adz);  // kz = 1: (z, x); otherwise kz = 2: (x, y)
  // (p, q, z): the cyclic order (kx, ky, kz) before the swap. The swap itself is applied to the
  // edge functions, as their sign (below), so that nothing waits for the sign of D[kz].
  auto pick = [&](const vec3<T>& v, T& p, T& q, T& z) {
    p = zx ? v.y : (zy ? v.z : v.x);
    q = zx ? v.z : (zy ? v.x : v.y);
    z = zx ? v.x : (zy ? v.y : v.z);
  };
  T Dp, Dq, Dz, ap, aq, az, bp, bq, bz, cp, cq, cz;
  pick(D, Dp, Dq, Dz);
  pick(a, ap, aq, az);
  pick(b, bp, bq, bz);
  pick(c, cp, cq, cz);
  // Shear. D[kz] = 0 only for D = 0, a miss (den = 0 below); 1 replaces it, so nothing divides
  // by 0.
  const T dzs = Dz != T(0) ? Dz : T(1);
  const T Sp = Dp / dzs, Sq = Dq / dzs;  // |Sp|, |Sq| <= 1
  // Each sheared coordinate p − S·z is one explicit fma: a single rounding on every build,
  // so a shared vertex gets the same sheared bits in every triangle.
  const T Ap = std::fma(-Sp, az, ap), Aq = std::fma(-Sq, az, aq);
  const T Bp = std::fma(-Sp, bz, bp), Bq = std::fma(-Sq, bz, bq);
  const T Cp = std::fma(-Sp, cz, cp), Cq = std::fma(-Sq, cz, cq);

  // Edge functions with exact signs: U (edge v1 v2) is the weight of v0, V of v1, Wt of v2, in
  // the swapped frame (x, y) = (q, p) when D[kz] < 0, else (p, q). Exchanging the two
  // coordinates of every point negates each 2D cross product, so the swapped values are the
  // unswapped ones times the sign sz of D[kz] (proofs/05-watertight.md § 5.0, step 4): for float
  // input bitwise up to the sign of a zero (wt_edge rounds the exact value once, and rounding is
  // odd), for double input with the same exact sign and error bound. A product by ±1 is exact;
  // six selections on the sign would be one more data-dependent branch (GCC 12 compiles them so),
  // mispredicted on half of all directions. (sz for D[kz] = ±0 or NaN is immaterial: a miss.)
  const W sz = std::copysign(W(1), static_cast<W>(Dz));
  const W U = sz * wt_edge(Cp, Cq, Bp, Bq);   // Cx·By − Cy·Bx
  const W V = sz * wt_edge(Ap, Aq, Cp, Cq);   // Ax·Cy − Ay·Cx
  const W Wt = sz * wt_edge(Bp, Bq, Ap, Aq);  // Bx·Ay − By·Ax

  // Closed triangle: mixed signs are a miss (a 0 goes with either sign), tested with one branch
  // (mixed_signs with B = 0; GCC 12 made two of `neg & pos`, each mispredicted on random input).
  // A NaN among U, V, Wt may hide a mixed sign there, and then fails the det test below, whose
  // comparisons are all false on NaN: a miss either way.
  if (mixed_signs(U, V, Wt, W(0))) return miss;
  // With equal signs the sum has the exact det's sign, and is 0 only when all three are.
  const W det = (U + V) + Wt;
  bool ok;
  if constexpr (O::cull == cull::back) {
    ok = det > W(0);  // front-facing only: det has the sign of fast mode's det
  } else if constexpr (O::cull == cull::front) {
    ok = det < W(0);
  } else {
    ok = (det > W(0)) | (det < W(0));
  }
  // den = 0 for D = 0; den ≥ 2^-447 for float input when det ≠ 0 and D ≠ 0; a subnormal den
  // or det (double input, outside the hypothesis) is a miss, and so is an infinite one (an
  // infinite D component). A normal det keeps 1/det finite, hence u and v (a subnormal det with
  // a large D[kz] gave a normal den but an infinite 1/det: found by fuzz/robustness). A
  // rejected den is replaced by 1: nothing divides by zero.
  const W den = det * static_cast<W>(Dz);
  constexpr W wmax = std::numeric_limits<W>::max(), wmin = std::numeric_limits<W>::min();
  const W adet = std::fabs(det), aden = std::fabs(den);
  ok = ok & (adet >= wmin) & (adet <= wmax) & (aden >= wmin) & (aden <= wmax);
  const W q = W(1) / (ok ? den : W(1));

  // t = Tn / (det·Dz), Tn = U·Az + V·Bz + Wt·Cz: det times the hit point's kz coordinate.
  // Explicit fma, like every sum of products here: the same t on every build and option set.
  const W Az = az, Bz = bz, Cz = cz;
  const W Tn = std::fma(Wt, Cz, std::fma(V, Bz, U * Az));
  const W t = Tn * q;
  // Conservative interval test: keep the hit when the exact t_K may lie in [tmin, tmax].
  // E ≥ |t − t_K| (proofs/05-watertight.md § 5.5, Theorem T); t + E ≥ tmin is rounded
  // monotonically, so no hit with t_K ≥ tmin is lost (likewise at tmax).
  const W fa = std::fabs(Az), fb = std::fabs(Bz), fc = std::fabs(Cz);
  const W fab = fa < fb ? fb : fa;
  const W maxz = fab < fc ? fc : fab;
  // E = cm·qd ≈ watertight_t · max|Z| / |Dz|, added to t by one fma (its product unrounded).
  const W cm = bounds::watertight_t<T> * maxz, qd = std::fabs(q * det);
  const W tmin = r.tmin, tmax = r.tmax;
  const W t_hi = std::fma(cm, qd, t), t_lo = std::fma(-cm, qd, t);
  ok = ok & (t_hi >= tmin) & (t_lo <= tmax) & (tmin <= tmax);
  // The reported t: clamped to [tmin, tmax] (rounding to T keeps it there), and finite.
  const T tr = static_cast<T>(t < tmin ? tmin : (t > tmax ? tmax : t));
  constexpr T tmaxfinite = std::numeric_limits<T>::max();
  const T atr = std::fabs(tr);
  ok = ok & (atr <= tmaxfinite);

  // No reject_nonfinite probe is needed: a NaN or ±Inf input coordinate always makes det or den
  // NaN or infinite, which the tests above reject (proofs/05-watertight.md § 5.7), so
  // NaN/Inf input is a miss whether reject_nonfinite is true or false.
  if (!ok) return miss;
  // A zero output is +0 (x + 0 turns −0 into +0 and leaves every other x as it is): the sign of
  // a zero edge function follows the evaluation order, not the geometry.
  hit<T> h{true, tr + T(0), T(0), T(0)};
  if constexpr (O::barycentrics) {
    const W rdet = q * static_cast<W>(Dz);  // 1 / det
    h.u = static_cast<T>(V * rdet) + T(0);
    h.v = static_cast<T>(Wt * rdet) + T(0);
  }
  return h;
}

}  // namespace detail

/// Returns the edges form {v0, v1 − v0, v2 − v0} of a triangle, for static geometry: the
/// precomputed overload of intersect() then runs the same operations (bitwise the same results unless FMA contraction differs between call sites), with three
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
/// the ray parameter t and the weights u (of v1) and v (of v2). Fast mode only: the robust
/// modes decide on the vertices themselves, which the rounded edges no longer determine.
template <class Options = defaults, class T>
RTRI_INLINE hit<T> intersect(const ray<T>& r, const triangle<T>& tri) noexcept {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                "rtri: T is float or double (the error bounds are proven for those two)");
  detail::check_options<Options>();
  static_assert(Options::mode == mode::fast,
                "rtri: the precomputed triangle form is for mode::fast; pass the vertices");
  return detail::fast_kernel<Options>(r, tri.v0, tri.e0, tri.e1);
}

/// Returns whether the ray r meets the triangle (v0, v1, v2), under Options, and on a hit the
/// ray parameter t and the weights u (of v1) and v (of v2). In fast mode bitwise the same as
/// intersect(r, precompute(v0, v1, v2)) (the same operations; with -ffp-contract=fast a compiler
/// may fuse them into FMAs differently at two call sites, within the same error bounds).
template <class Options = defaults, class T>
RTRI_INLINE hit<T> intersect(const ray<T>& r, const vec3<T>& v0, const vec3<T>& v1, const vec3<T>& v2) noexcept {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                "rtri: T is float or double (the error bounds are proven for those two)");
  detail::check_options<Options>();
  if constexpr (Options::mode == mode::exact) {
    return detail::exact_kernel<detail::exact_options_of<Options>>(r, v0, v1, v2);
  } else if constexpr (Options::mode == mode::watertight) {
    // epsilon, absolute_epsilon and reject_nonfinite change nothing in watertight mode (MODE
    // WATERTIGHT); reading them keeps -Wunused-const-variable quiet for the caller's options.
    static_cast<void>(Options::epsilon);
    static_cast<void>(Options::absolute_epsilon);
    static_cast<void>(Options::reject_nonfinite);
    return detail::watertight_kernel<detail::watertight_options_of<Options>>(r, v0, v1, v2);
  } else {
    return detail::fast_kernel<Options>(r, v0, detail::sub(v1, v0), detail::sub(v2, v0));
  }
}

}  // namespace rtri

#endif  // RTRI_HPP
