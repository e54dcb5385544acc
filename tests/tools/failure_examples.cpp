// failure_examples — how plain Möller–Trumbore gets the hit/miss decision wrong, measured against
// the exact oracle, with one concrete input per failure class, and what rtri's modes answer on it.
//
//   failure_examples [--cases N] [--search M] [--seed S] [--out FILE]
//
// For each failure class (a family of tests/property/generators.hpp: sliver, near_parallel, far,
// huge, tiny; typical as the control), and for float and double, it draws N cases (default
// 20000) with a fixed seed and counts the wrong decisions of
//   MT1997      the 1997 paper's test (tests/tools/mt1997.hpp): absolute EPSILON = 1e-6 on det,
//               the caller accepting t > EPSILON within [tmin, tmax];
//   fast/none   rtri fast mode with epsilon::none: the same algorithm in rtri's operation order;
//   fast        rtri fast mode with rtri::defaults (relative epsilon);
//   exact       rtri exact mode;
// against rtri_oracle::decide (cull::none, the ray's closed interval; for MT1997 the interval
// starts after EPSILON, as its caller's test does). The first wrong decision of MT1997 and of
// fast/none is printed with every exact term (searching on, past N and up to M cases in total,
// when there is none among the first N). fast's and exact's disagreements are classified with
// bands.hpp: inside a documented decision band, outside the no-overflow/underflow hypothesis,
// or unexplained (a bug; printed in full).
// Two more classes need other compiler flags, so their kernels live in other translation units:
//   FMA contraction  mt_contract_on.cpp (-ffp-contract=fast -mfma) against mt_contract_off.cpp
//                    (-ffp-contract=off), the same source, on N cases of every family;
//   -ffast-math      fast_math_tu.cpp (-ffast-math -DRTRI_ALLOW_FAST_MATH) on NaN and Inf input.
// Writes Markdown to FILE (default: standard output). Deterministic for given N, M and S.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/compiler_name.hpp"
#include "bands.hpp"
#include "generators.hpp"
#include "rtri.hpp"
#include "rtri_oracle.hpp"
#include "variants.hpp"

namespace rtri_tools {
#include "mt1997.hpp"
}  // namespace rtri_tools

#ifndef RTRI_BUILD_TYPE
#define RTRI_BUILD_TYPE "unknown"
#endif
#ifndef RTRI_CXX_FLAGS
#define RTRI_CXX_FLAGS "unknown"
#endif

namespace {

using rtri_oracle::integer;
using rtri_oracle::rational;
using rtri_oracle::verdict;
using rtri_test::tri_case;
namespace mp = boost::multiprecision;

struct eps_none : rtri::defaults {
  static constexpr rtri::epsilon epsilon = rtri::epsilon::none;
};
struct exact_mode : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::exact;
};

// ---- Printing ----------------------------------------------------------------------------------

/// x as "decimal (`hex`)": 9 significant digits for float, 17 for double.
template <class T>
std::string val(T x) {
  char b[128];
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x < 0 ? "-inf" : "+inf";
  std::snprintf(b, sizeof b, "%.*g (`%a`)", std::is_same_v<T, float> ? 9 : 17, static_cast<double>(x),
                static_cast<double>(x));
  return b;
}

/// A rational in decimal scientific notation with `digits` significant digits (rounded; "0" for 0).
std::string dec(const rational& q, int digits = 17) {
  if (q == 0) return "0";
  const bool neg = mp::numerator(q) < 0;
  const integer n = mp::abs(mp::numerator(q)), d = mp::denominator(q);
  const long e2 = static_cast<long>(mp::msb(n)) - static_cast<long>(mp::msb(d));
  long e10 = static_cast<long>(std::floor(static_cast<double>(e2) * 0.30102999566398120));
  integer lo = 1;
  for (int i = 1; i < digits; ++i) lo *= 10;
  const integer hi = lo * 10;
  integer m;
  for (int iter = 0; iter < 8; ++iter) {
    const long k = digits - 1 - e10;  // m = round(q · 10^k)
    integer num = n, den = d;
    integer p = 1;
    for (long i = 0; i < (k < 0 ? -k : k); ++i) p *= 10;
    if (k >= 0)
      num *= p;
    else
      den *= p;
    m = (2 * num + den) / (2 * den);
    if (m >= hi) {
      ++e10;
    } else if (m < lo) {
      --e10;
    } else {
      break;
    }
  }
  std::string s = m.str();
  std::string out = neg ? "-" : "";
  out += s.substr(0, 1);
  if (s.size() > 1) out += "." + s.substr(1);
  out += "e" + std::to_string(e10);
  return out;
}

std::string percent(long k, long n) {
  if (n == 0) return "—";
  char b[32];
  const double p = 100.0 * static_cast<double>(k) / static_cast<double>(n);
  if (k == 0)
    std::snprintf(b, sizeof b, "0");
  else if (p < 0.01)
    std::snprintf(b, sizeof b, "%.4f%%", p);
  else
    std::snprintf(b, sizeof b, "%.2f%%", p);
  return b;
}

template <class T>
std::string block(const tri_case<T>& c) {
  std::ostringstream os;
  rtri_test::showValue(c, os);
  return "```cpp\n" + os.str() + "```\n";
}

template <class T>
std::string answer_row(const char* name, bool hit, const std::string& note, T t, T u, T v) {
  std::string s = std::string("| ") + name + " | " + (hit ? "**hit**" : "miss") + (note.empty() ? "" : " (" + note + ")");
  if (hit)
    s += " | " + val(t) + " | " + val(u) + " | " + val(v) + " |\n";
  else
    s += " | | | |\n";
  return s;
}

// ---- The reference -----------------------------------------------------------------------------

template <class T>
T mt_epsilon() {
  return T(0.000001);
}

/// The oracle's decision for the case, and the one MT1997's interval test is judged by.
template <class T>
struct reference {
  bool hit = false;        ///< exact hit in [tmin, tmax] (cull::none)
  bool hit_mt = false;     ///< exact hit in [max(tmin, next_up(EPSILON)), tmax]: MT1997's t > EPSILON
  bool exact_mode = false; ///< what exact mode documents: a hit whose t rounds to a finite value
  verdict v = verdict::invalid;
  T t = 0;
};

template <class T>
rtri::ray<T> mt_ray(const rtri::ray<T>& r) {
  rtri::ray<T> q = r;
  const T lo = rtri_test::next_up(mt_epsilon<T>());
  if (!(q.tmin >= lo)) q.tmin = lo;  // also replaces a NaN tmin; MT1997 rejects NaN tmin too
  if (std::isnan(r.tmin)) q.tmin = r.tmin;
  return q;
}

template <class T>
reference<T> reference_of(const tri_case<T>& c) {
  reference<T> ref;
  const auto d = rtri_oracle::decide(c.r, c.v0, c.v1, c.v2);
  ref.v = d.v;
  ref.hit = d.v == verdict::hit;
  ref.t = d.t_rounded;
  ref.hit_mt = ref.hit;
  // t ≥ 2^-10 (rounded) implies the exact t > EPSILON; otherwise decide again on MT1997's interval.
  if (ref.hit && !(d.t_rounded >= T(0x1p-10)))
    ref.hit_mt = rtri_oracle::decide(mt_ray(c.r), c.v0, c.v1, c.v2).v == verdict::hit;
  ref.exact_mode = ref.hit && std::isfinite(d.t_rounded);
  return ref;
}

// ---- Classifying rtri's disagreements with the documented bands ---------------------------------

enum class why { in_band, outside_hypothesis, unexplained };

template <class T>
why classify_fast(const tri_case<T>& c, rtri::epsilon e) {
  const auto s = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
  const auto a = rtri_test::analyse_fast(c, s);
  if (!a.hypothesis()) return why::outside_hypothesis;
  if (a.band.any(e)) return why::in_band;
  return why::unexplained;
}

// ---- Tallies -----------------------------------------------------------------------------------

struct tally {
  long wrong = 0, false_hits = 0, false_misses = 0;
  long in_band = 0, outside = 0, unexplained = 0;
  void count(bool got, bool want) {
    if (got == want) return;
    ++wrong;
    (got ? false_hits : false_misses) += 1;
  }
  std::string cell(long n) const {
    if (wrong == 0) return "0";
    return percent(wrong, n) + " (" + std::to_string(false_hits) + " / " + std::to_string(false_misses) + ")";
  }
  std::string bands() const {
    if (wrong == 0) return "—";
    return std::to_string(in_band) + " / " + std::to_string(outside) + " / " +
           (unexplained ? "**" + std::to_string(unexplained) + "**" : std::string("0"));
  }
};

template <class T>
struct found {
  bool any = false;
  std::size_t index = 0;
  tri_case<T> c{};
};

template <class T>
struct class_row {
  std::string family;
  long cases = 0, hits = 0;
  tally mt, none, fast, exact;
  found<T> first_mt, first_none, false_hit_mt, false_hit_fast, bug_fast, bug_none, bug_exact;
  std::size_t searched = 0;
};

// ---- The failure classes of the plain algorithm ------------------------------------------------

template <class T>
class_row<T> measure_class(const rtri_test::family<T>& f, std::uint64_t seed, std::size_t n,
                           std::size_t search) {
  class_row<T> row;
  row.family = f.name;
  const std::vector<tri_case<T>> cases = rtri_test::sample(f, n, seed);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const tri_case<T>& c = cases[i];
    const reference<T> ref = reference_of(c);
    const auto mt = rtri_tools::mt1997(c.r, c.v0, c.v1, c.v2);
    const auto none = rtri::intersect<eps_none>(c.r, c.v0, c.v1, c.v2);
    const auto fast = rtri::intersect(c.r, c.v0, c.v1, c.v2);
    const auto exact = rtri::intersect<exact_mode>(c.r, c.v0, c.v1, c.v2);
    ++row.cases;
    row.hits += ref.hit;
    row.mt.count(mt.hit, ref.hit_mt);
    row.none.count(none.hit, ref.hit);
    row.fast.count(fast.hit, ref.hit);
    row.exact.count(exact.hit, ref.exact_mode);
    if (mt.hit != ref.hit_mt && !row.first_mt.any) row.first_mt = {true, i, c};
    if (none.hit != ref.hit && !row.first_none.any) row.first_none = {true, i, c};
    if (mt.hit && !ref.hit_mt && !row.false_hit_mt.any) row.false_hit_mt = {true, i, c};
    if (fast.hit && !ref.hit && !row.false_hit_fast.any) row.false_hit_fast = {true, i, c};
    const auto sort = [&c, i](tally& t, found<T>& bug, rtri::epsilon e) {
      switch (classify_fast(c, e)) {
        case why::in_band: ++t.in_band; break;
        case why::outside_hypothesis: ++t.outside; break;
        case why::unexplained:
          ++t.unexplained;
          if (!bug.any) bug = {true, i, c};
          break;
      }
    };
    if (none.hit != ref.hit) sort(row.none, row.bug_none, rtri::epsilon::none);
    if (fast.hit != ref.hit) sort(row.fast, row.bug_fast, rtri::epsilon::relative);
    if (exact.hit != ref.exact_mode) {
      ++row.exact.unexplained;
      if (!row.bug_exact.any) row.bug_exact = {true, i, c};
    }
  }
  row.searched = n;
  // No failure among the first n: go on drawing from the same stream (sample() of a longer run
  // has the same prefix), for the example only.
  if ((!row.first_mt.any || !row.first_none.any) && search > n) {
    const std::vector<tri_case<T>> more = rtri_test::sample(f, search, seed);
    for (std::size_t i = n; i < more.size() && (!row.first_mt.any || !row.first_none.any); ++i) {
      const tri_case<T>& c = more[i];
      const reference<T> ref = reference_of(c);
      if (!row.first_mt.any && rtri_tools::mt1997(c.r, c.v0, c.v1, c.v2).hit != ref.hit_mt)
        row.first_mt = {true, i, c};
      if (!row.first_none.any && rtri::intersect<eps_none>(c.r, c.v0, c.v1, c.v2).hit != ref.hit)
        row.first_none = {true, i, c};
      row.searched = i + 1;
    }
  }
  return row;
}

// ---- The explanation of one wrong decision -------------------------------------------------------

/// One test of a kernel against the same test in exact arithmetic.
struct test_line {
  std::string name;
  bool reached;  ///< the kernel evaluated it (MT1997 stops at the first rejection)
  bool kernel_pass;
  bool exact_pass;
  std::string computed, exact, bound;
};

std::string test_table(const std::vector<test_line>& lines, const char* kernel) {
  std::string s = std::string("| test | computed by ") + kernel +
                  " | passes? | exact value | passes? | rounding error bound of the computed value (without underflow or overflow) |\n"
                  "|---|---|---|---|---|---|\n";
  for (const test_line& l : lines) {
    const bool differ = l.reached && l.kernel_pass != l.exact_pass;
    s += "| " + (differ ? "**" + l.name + "**" : l.name) + " | " + (l.reached ? l.computed : "not reached") +
         " | " + (l.reached ? (l.kernel_pass ? "yes" : "no") : "") + " | " + l.exact + " | " +
         (l.exact_pass ? "yes" : "no") + " | " + l.bound + " |\n";
  }
  return s;
}

std::string first_difference(const std::vector<test_line>& lines, const char* kernel, bool correct) {
  if (correct) return std::string(kernel) + " decides this input correctly.";
  for (const test_line& l : lines) {
    if (l.reached && l.kernel_pass != l.exact_pass) {
      return std::string("The first test that goes wrong is **") + l.name + "**: " + kernel + " computes " +
             l.computed + " and " + (l.kernel_pass ? "passes" : "fails") + " it; the exact value " + l.exact +
             (l.exact_pass ? " passes" : " fails") + " it" + (l.bound.empty() ? "" : " (" + l.bound + ")") + ".";
    }
  }
  return std::string("Every test that ") + kernel + " reached agrees with the exact one; the difference is "
         "in a test it did not reach.";
}

template <class T>
rational R(T x) {
  return rtri_oracle::to_rational(x);
}

rational abs_r(const rational& x) { return x < 0 ? rational(-x) : x; }

/// sign(x)·sign(y) ≥ 0 for rationals, i.e. x/y ≥ 0 when y ≠ 0.
bool ratio_nonneg(const rational& x, const rational& y) { return y != 0 && (x == 0 || (x > 0) == (y > 0)); }

/// Explains a wrong decision: the exact terms, the computed values, which test went wrong.
template <class T>
std::string explain(const tri_case<T>& c) {
  using rtri_test::gamma;
  std::ostringstream os;
  const auto s = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
  const auto smt = rtri_oracle::solve(mt_ray(c.r), c.v0, c.v1, c.v2);
  const auto mt = rtri_tools::mt1997(c.r, c.v0, c.v1, c.v2);
  const auto none = rtri::intersect<eps_none>(c.r, c.v0, c.v1, c.v2);
  const auto fast = rtri::intersect(c.r, c.v0, c.v1, c.v2);
  const auto exact = rtri::intersect<exact_mode>(c.r, c.v0, c.v1, c.v2);
  const auto k = rtri::terms_of(c.r, c.v0, c.v1, c.v2);
  const auto& x = s.x;
  os << block(c) << "\n";
  os << "| kernel | answer | t | u | v |\n|---|---|---|---|---|\n";
  os << answer_row<T>("exact (oracle)", s.v == verdict::hit, s.v == verdict::hit ? "" : rtri_oracle::to_string(s.v), s.t_rounded,
                      s.u_rounded, s.v_rounded);
  if ((smt.v == verdict::hit) != (s.v == verdict::hit))
    os << answer_row<T>("exact, MT1997's interval (t > EPSILON)", smt.v == verdict::hit,
                        rtri_oracle::to_string(smt.v), smt.t_rounded, smt.u_rounded, smt.v_rounded);
  os << answer_row<T>("MT1997", mt.hit, mt.hit ? "" : rtri_tools::mt1997_stage_name(mt.stage), mt.t, mt.u, mt.v);
  os << answer_row<T>("rtri fast, epsilon::none", none.hit, "", none.t, none.u, none.v);
  os << answer_row<T>("rtri fast, defaults", fast.hit, "", fast.t, fast.u, fast.v);
  os << answer_row<T>("rtri exact", exact.hit, "", exact.t, exact.u, exact.v);
  if (s.v == verdict::invalid) return os.str();

  const rational g7 = gamma<T>(7), g8 = gamma<T>(8);
  const rational w = x.det - x.nu - x.nv;
  os << "\nExact terms (17 significant digits): det = " << dec(x.det) << ", N_u = u·det = " << dec(x.nu)
     << ", N_v = v·det = " << dec(x.nv) << ", det − N_u − N_v = " << dec(w) << ", N_t = t·det = " << dec(x.nt)
     << "; sums of the monomials' magnitudes A_d = " << dec(x.ad, 6) << ", A_u = " << dec(x.au, 6)
     << ", A_v = " << dec(x.av, 6) << ", A_t = " << dec(x.at, 6) << ".";
  if (x.det != 0)
    os << " Exact u = " << dec(x.u) << ", v = " << dec(x.v) << ", 1 − u − v = " << dec(1 - x.u - x.v)
       << ", t = " << dec(x.t) << ".";
  os << "\n\n";
  // Overflow and underflow, which no rounding-error bound covers.
  {
    std::string notes;
    const auto note = [&notes](const char* who, const char* what, T computed, const rational& exact) {
      if (!std::isfinite(computed)) {
        notes += std::string("* ") + who + "'s " + what + " is " + val(computed) + ": an intermediate overflowed (the exact " +
                 what + " is " + dec(exact, 6) + "; T's largest value is " + val(std::numeric_limits<T>::max()) + ").\n";
      } else if (computed == T(0) && exact != 0 && abs_r(exact) < R(std::numeric_limits<T>::min())) {
        notes += std::string("* ") + who + "'s " + what + " is 0 while the exact " + what + " is " + dec(exact, 6) +
                 ": it underflowed.\n";
      } else if (computed != T(0) && std::fabs(computed) < std::numeric_limits<T>::min()) {
        notes += std::string("* ") + who + "'s " + what + " = " + val(computed) + " is subnormal: products of this size "
                 "are rounded to an absolute grid of " + val(std::numeric_limits<T>::denorm_min()) +
                 ", so the relative bounds γ·A below do not apply.\n";
      }
    };
    note("MT1997", "det", mt.det, x.det);
    note("fast mode", "det", k.det, x.det);
    note("fast mode", "N_u", k.nu, x.nu);
    note("fast mode", "N_v", k.nv, x.nv);
    note("fast mode", "N_t", k.nt, x.nt);
    if (!notes.empty()) os << "Outside the floating-point range:\n\n" << notes << "\n";
  }

  // MT1997's tests, in its order, against the same tests in exact arithmetic.
  {
    const bool det_ok = x.det != 0;
    const rational tmin_mt = R(mt_ray(c.r).tmin);
    const bool t_ok = det_ok && x.t >= tmin_mt && (std::isinf(c.r.tmax) || x.t <= R(c.r.tmax));
    const int st = static_cast<int>(mt.stage);
    const auto reached = [st](rtri_tools::mt1997_stage need) { return st == 0 || st >= static_cast<int>(need); };
    const std::string det_bound = "γ7·A_d = " + dec(g7 * x.ad, 3);
    std::vector<test_line> L;
    L.push_back({"det outside (−EPSILON, EPSILON) / exact: det ≠ 0", true,
                 !(mt.det > -mt_epsilon<T>() && mt.det < mt_epsilon<T>()), det_ok, val(mt.det), dec(x.det),
                 det_bound});
    L.push_back({"u ≥ 0", reached(rtri_tools::mt1997_stage::u_outside), !(mt.u < T(0)), det_ok && ratio_nonneg(x.nu, x.det),
                 val(mt.u), det_ok ? dec(x.u) : "—", ""});
    L.push_back({"u ≤ 1", reached(rtri_tools::mt1997_stage::u_outside), !(mt.u > T(1)), det_ok && x.u <= 1, val(mt.u),
                 det_ok ? dec(x.u) : "—", ""});
    L.push_back({"v ≥ 0", reached(rtri_tools::mt1997_stage::v_outside), !(mt.v < T(0)), det_ok && ratio_nonneg(x.nv, x.det),
                 val(mt.v), det_ok ? dec(x.v) : "—", ""});
    L.push_back({"u + v ≤ 1", reached(rtri_tools::mt1997_stage::uv_outside), !(mt.u + mt.v > T(1)),
                 det_ok && ratio_nonneg(w, x.det), val(T(mt.u + mt.v)), det_ok ? dec(x.u + x.v) : "—", ""});
    L.push_back({"t > EPSILON, tmin ≤ t ≤ tmax", reached(rtri_tools::mt1997_stage::t_outside),
                 mt.t > mt_epsilon<T>() && mt.t >= c.r.tmin && mt.t <= c.r.tmax, t_ok, val(mt.t),
                 det_ok ? dec(x.t) : "—", ""});
    os << "MT1997 (" << (mt.hit ? "hit" : rtri_tools::mt1997_stage_name(mt.stage)) << "; exact with its interval: "
       << rtri_oracle::to_string(smt.v) << "):\n\n"
       << test_table(L, "MT1997") << "\n" << first_difference(L, "MT1997", mt.hit == (smt.v == verdict::hit)) << "\n\n";
  }
  // rtri fast mode's tests (epsilon::none), on the numerators, from rtri::terms_of.
  {
    const bool det_ok = x.det != 0;
    const int sd = x.det > 0 ? 1 : -1;
    const bool neg = k.det < T(0);
    const T adet = neg ? -k.det : k.det, au = neg ? -k.nu : k.nu, av = neg ? -k.nv : k.nv;
    const T sum = au + av;
    const T tq = k.det != T(0) ? k.nt / k.det : T(0);
    const bool t_ok = det_ok && x.t >= R(c.r.tmin) && (std::isinf(c.r.tmax) || x.t <= R(c.r.tmax));
    std::vector<test_line> L;
    L.push_back({"\\|det\\| > 0", true, std::fabs(k.det) > T(0), det_ok, val(k.det), dec(x.det), "γ7·A_d = " + dec(g7 * x.ad, 3)});
    L.push_back({"N_u·sign(det) ≥ 0", true, au >= T(0), det_ok && sd * x.nu >= 0, val(k.nu), dec(x.nu),
                 "γ7·A_u = " + dec(g7 * x.au, 3)});
    L.push_back({"N_v·sign(det) ≥ 0", true, av >= T(0), det_ok && sd * x.nv >= 0, val(k.nv), dec(x.nv),
                 "γ7·A_v = " + dec(g7 * x.av, 3)});
    L.push_back({"(N_u + N_v)·sign(det) ≤ \\|det\\|", true, sum <= adet, det_ok && sd * w >= 0,
                 "\\|det\\| − (au + av) = " + val(T(adet - sum)), "(det − N_u − N_v)·sign(det) = " + dec(sd * w),
                 "γ7·A_d + γ8·(A_u + A_v) = " + dec(g7 * x.ad + g8 * (x.au + x.av), 3)});
    L.push_back({"\\|det\\| finite", true, adet <= std::numeric_limits<T>::max(), true, val(adet), "finite", ""});
    L.push_back({"tmin ≤ t ≤ tmax, t finite", true,
                 tq >= c.r.tmin && tq <= c.r.tmax && std::fabs(tq) <= std::numeric_limits<T>::max(), t_ok,
                 "t = N_t/det = " + val(tq), det_ok ? dec(x.t) : "—", "N_t: γ8·A_t = " + dec(g8 * x.at, 3)});
    bool recomputed = true;
    for (const test_line& l : L) recomputed = recomputed && l.kernel_pass;
    os << "rtri fast mode with epsilon::none (" << (none.hit ? "hit" : "miss")
       << "), its tests recomputed from `rtri::terms_of`" << (recomputed == none.hit ? "" : " (**which here decides differently from the kernel itself: the compiler evaluated the two differently**)")
       << ":\n\n"
       << test_table(L, "fast/none") << "\n" << first_difference(L, "fast/none", none.hit == (s.v == verdict::hit)) << "\n\n";
    {
      const rtri::vec3<T> e0 = rtri::detail::sub(c.v1, c.v0), e1 = rtri::detail::sub(c.v2, c.v0);
      const rtri::vec3<T> a0 = rtri::detail::abs(e0);
      const T M = rtri::detail::dot(a0, rtri::detail::cross_abs(rtri::detail::abs(c.r.dir), rtri::detail::abs(e1)));
      const T thr = rtri::bounds::fast_det<T> * M + rtri::bounds::fast_det_tiny<T> * (((a0.x + a0.y) + a0.z) + T(2));
      os << "rtri fast mode with defaults (" << (fast.hit ? "hit" : "miss") << ") makes the same tests with the "
         << "det test |det| > thr, thr = fast_det·M + fast_det_tiny·(‖e0‖₁ + 2) = " << val(thr) << " (recomputed "
         << "here): " << (std::fabs(k.det) > thr ? "passes" : "fails") << " on |det| = " << val(T(std::fabs(k.det)))
         << ".\n\n";
    }
    const auto a = rtri_test::analyse_fast(c, s);
    os << "Fast mode's documented bands (proofs/03-fast-mode.md) on this input: "
       << (a.hypothesis() ? std::string("no-overflow/underflow hypothesis holds; bands holding:") +
                                a.band.names(rtri::epsilon::none) + " (epsilon::none)," +
                                a.band.names(rtri::epsilon::relative) + " (epsilon::relative)"
                          : std::string("**outside the hypothesis**: ") + a.outside)
       << ".\n\n";
  }
  return os.str();
}

// ---- FMA contraction ---------------------------------------------------------------------------

template <class T>
rtri_tools::flat_case<T> flatten(const tri_case<T>& c) {
  return {{c.r.origin.x, c.r.origin.y, c.r.origin.z}, {c.r.dir.x, c.r.dir.y, c.r.dir.z},
          {c.v0.x, c.v0.y, c.v0.z}, {c.v1.x, c.v1.y, c.v1.z}, {c.v2.x, c.v2.y, c.v2.z},
          c.r.tmin, c.r.tmax};
}

template <class T>
rtri_tools::variant_answers<T> run(const rtri_tools::variant& v, const tri_case<T>& c, bool with_exact) {
  if constexpr (std::is_same_v<T, float>)
    return v.run_float(flatten(c), with_exact);
  else
    return v.run_double(flatten(c), with_exact);
}

/// Decisions of one kernel under the two contraction settings, and whom the oracle sides with.
struct contract_tally {
  long differ = 0, oracle_on = 0, oracle_off = 0;
  long wrong_on = 0, wrong_off = 0;
  void count(bool on, bool off, bool want) {
    wrong_on += on != want;
    wrong_off += off != want;
    if (on == off) return;
    ++differ;
    (on == want ? oracle_on : oracle_off) += 1;
  }
  std::string cell(long n) const {
    if (differ == 0) return "0";
    return percent(differ, n) + " (" + std::to_string(oracle_on) + " / " + std::to_string(oracle_off) + ")";
  }
};

template <class T>
struct contract_row {
  std::string family;
  long cases = 0, terms_differ = 0;
  contract_tally mt, none, fast, exact;
  long fast_on_unexplained = 0, fast_off_unexplained = 0, unchecked = 0;
  found<T> first_mt, first_none, first_fast, bug;
};

template <class T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

template <class T>
contract_row<T> measure_contract(const rtri_test::family<T>& f, std::uint64_t seed, std::size_t n) {
  contract_row<T> row;
  row.family = f.name;
  const auto& on = rtri_tools::contract_on_variant();
  const auto& off = rtri_tools::contract_off_variant();
  const std::vector<tri_case<T>> cases = rtri_test::sample(f, n, seed);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const tri_case<T>& c = cases[i];
    const auto a = run(on, c, true), b = run(off, c, true);
    ++row.cases;
    row.terms_differ += !same_bits(a.terms.det, b.terms.det) || !same_bits(a.terms.nu, b.terms.nu) ||
                        !same_bits(a.terms.nv, b.terms.nv) || !same_bits(a.terms.nt, b.terms.nt);
    // The oracle is consulted where the two builds, or fast and exact mode, disagree; elsewhere every
    // kernel agrees with exact mode in both builds, whose decisions the class section checks.
    const bool all_agree = a.mt1997.hit == b.mt1997.hit && a.fast_none.hit == b.fast_none.hit &&
                           a.fast_default.hit == b.fast_default.hit && a.exact.hit == b.exact.hit &&
                           a.fast_default.hit == a.exact.hit;
    if (all_agree) {
      ++row.unchecked;
      continue;
    }
    const reference<T> ref = reference_of(c);
    row.mt.count(a.mt1997.hit, b.mt1997.hit, ref.hit_mt);
    row.none.count(a.fast_none.hit, b.fast_none.hit, ref.hit);
    row.fast.count(a.fast_default.hit, b.fast_default.hit, ref.hit);
    row.exact.count(a.exact.hit, b.exact.hit, ref.exact_mode);
    if (a.mt1997.hit != b.mt1997.hit && !row.first_mt.any) row.first_mt = {true, i, c};
    if (a.fast_none.hit != b.fast_none.hit && !row.first_none.any) row.first_none = {true, i, c};
    if (a.fast_default.hit != b.fast_default.hit && !row.first_fast.any) row.first_fast = {true, i, c};
    for (const auto* x : {&a, &b}) {
      if (x->fast_default.hit != ref.hit && classify_fast(c, rtri::epsilon::relative) == why::unexplained) {
        (x == &a ? row.fast_on_unexplained : row.fast_off_unexplained) += 1;
        if (!row.bug.any) row.bug = {true, i, c};
      }
      if (x->exact.hit != ref.exact_mode && !row.bug.any) row.bug = {true, i, c};
    }
  }
  return row;
}

template <class T>
std::string explain_contract(const tri_case<T>& c) {
  std::ostringstream os;
  const auto& on = rtri_tools::contract_on_variant();
  const auto& off = rtri_tools::contract_off_variant();
  const auto a = run(on, c, true), b = run(off, c, true);
  const auto s = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
  const auto smt = rtri_oracle::solve(mt_ray(c.r), c.v0, c.v1, c.v2);
  os << block(c) << "\n"
     << "| | contraction on | contraction off | exact |\n|---|---|---|---|\n"
     << "| MT1997 | " << (a.mt1997.hit ? "**hit**" : std::string("miss: ") + rtri_tools::mt1997_stage_name(static_cast<rtri_tools::mt1997_stage>(a.mt1997.stage)))
     << " | " << (b.mt1997.hit ? "**hit**" : std::string("miss: ") + rtri_tools::mt1997_stage_name(static_cast<rtri_tools::mt1997_stage>(b.mt1997.stage)))
     << " | " << (smt.v == verdict::hit ? "**hit**" : rtri_oracle::to_string(smt.v)) << " |\n"
     << "| MT1997's det | " << val(a.mt1997.det) << " | " << val(b.mt1997.det) << " | " << dec(s.x.det) << " |\n"
     << "| MT1997's u | " << val(a.mt1997.u) << " | " << val(b.mt1997.u) << " | " << (s.x.det != 0 ? dec(s.x.u) : "—") << " |\n"
     << "| MT1997's v | " << val(a.mt1997.v) << " | " << val(b.mt1997.v) << " | " << (s.x.det != 0 ? dec(s.x.v) : "—") << " |\n"
     << "| MT1997's u + v | " << val(T(a.mt1997.u + a.mt1997.v)) << " | " << val(T(b.mt1997.u + b.mt1997.v)) << " | "
     << (s.x.det != 0 ? dec(s.x.u + s.x.v) : "—") << " |\n"
     << "| MT1997's t | " << val(a.mt1997.t) << " | " << val(b.mt1997.t) << " | " << (s.x.det != 0 ? dec(s.x.t) : "—") << " |\n"
     << "| rtri fast, epsilon::none | " << (a.fast_none.hit ? "**hit**" : "miss") << " | " << (b.fast_none.hit ? "**hit**" : "miss")
     << " | " << (s.v == verdict::hit ? "**hit**" : rtri_oracle::to_string(s.v)) << " |\n"
     << "| rtri fast, defaults | " << (a.fast_default.hit ? "**hit**" : "miss") << " | " << (b.fast_default.hit ? "**hit**" : "miss")
     << " | |\n"
     << "| rtri exact | " << (a.exact.hit ? "**hit**" : "miss") << " | " << (b.exact.hit ? "**hit**" : "miss") << " | |\n"
     << "| terms_of det | " << val(a.terms.det) << " | " << val(b.terms.det) << " | " << dec(s.x.det) << " |\n"
     << "| terms_of N_u | " << val(a.terms.nu) << " | " << val(b.terms.nu) << " | " << dec(s.x.nu) << " |\n"
     << "| terms_of N_v | " << val(a.terms.nv) << " | " << val(b.terms.nv) << " | " << dec(s.x.nv) << " |\n"
     << "| terms_of N_t | " << val(a.terms.nt) << " | " << val(b.terms.nt) << " | " << dec(s.x.nt) << " |\n"
     << "| det − N_u − N_v | " << val(T(a.terms.det - a.terms.nu - a.terms.nv)) << " | "
     << val(T(b.terms.det - b.terms.nu - b.terms.nv)) << " | " << dec(s.x.det - s.x.nu - s.x.nv) << " |\n";
  const auto a_fast = rtri_test::analyse_fast(c, s);
  os << "\nBands on this input (proofs/03-fast-mode.md): "
     << (a_fast.hypothesis() ? std::string("hypothesis holds;") + a_fast.band.names(rtri::epsilon::none) +
                                   " (epsilon::none)," + a_fast.band.names(rtri::epsilon::relative) + " (relative)"
                             : std::string("outside the hypothesis: ") + a_fast.outside)
     << ".\n\n";
  return os.str();
}

// ---- -ffast-math -------------------------------------------------------------------------------

struct nonfinite_tally {
  long inputs = 0;
  // hits on non-finite input: normal build (this file), -ffast-math build
  long mt_normal = 0, mt_fm = 0, mt_paper_normal = 0, mt_paper_fm = 0;
  long fast_normal = 0, fast_fm = 0, probe_off_normal = 0, probe_off_fm = 0, exact_normal = 0, exact_fm = 0;
};

template <class T>
bool any_nonfinite(const tri_case<T>& c) {
  const T xs[17] = {c.r.origin.x, c.r.origin.y, c.r.origin.z, c.r.dir.x, c.r.dir.y, c.r.dir.z, c.v0.x, c.v0.y,
                    c.v0.z,       c.v1.x,       c.v1.y,       c.v1.z,    c.v2.x,    c.v2.y,    c.v2.z, c.r.tmin, c.r.tmax};
  for (T x : xs)
    if (std::isnan(x)) return true;
  for (int i = 0; i < 15; ++i)
    if (std::isinf(xs[i])) return true;
  return false;
}

struct no_probe : rtri::defaults {
  static constexpr bool reject_nonfinite = false;
};

template <class T>
struct fast_math_report {
  nonfinite_tally specials, poisoned;
  /// The first non-finite input each kernel reports as a hit: MT1997, fast, fast without probe, exact.
  found<T> first_hit_normal[4], first_hit_fm[4];
  long finite_cases = 0, finite_differ_fast = 0, finite_differ_mt = 0, finite_fm_wrong_fast = 0,
       finite_normal_wrong_fast = 0, finite_fm_wrong_mt = 0, finite_normal_wrong_mt = 0;
  found<T> first_finite_differ;
};

template <class T>
void count_nonfinite(nonfinite_tally& t, fast_math_report<T>& rep, const tri_case<T>& c, std::size_t i) {
  const auto& fm = rtri_tools::fast_math_variant();
  ++t.inputs;
  const auto m = rtri_tools::mt1997(c.r, c.v0, c.v1, c.v2);
  const bool fast = rtri::intersect(c.r, c.v0, c.v1, c.v2).hit;
  const bool probe_off = rtri::intersect<no_probe>(c.r, c.v0, c.v1, c.v2).hit;
  const bool exact = rtri::intersect<exact_mode>(c.r, c.v0, c.v1, c.v2).hit;
  const auto f = run(fm, c, true);
  // "paper": the paper's function returns 1 once u + v ≤ 1 passed; t is the caller's business.
  const bool paper_normal = m.hit || m.stage == rtri_tools::mt1997_stage::t_outside;
  const bool paper_fm = f.mt1997.hit || f.mt1997.stage == static_cast<int>(rtri_tools::mt1997_stage::t_outside);
  t.mt_normal += m.hit;
  t.mt_fm += f.mt1997.hit;
  t.mt_paper_normal += paper_normal;
  t.mt_paper_fm += paper_fm;
  t.fast_normal += fast;
  t.fast_fm += f.fast_default.hit;
  t.probe_off_normal += probe_off;
  t.probe_off_fm += f.fast_no_probe.hit;
  t.exact_normal += exact;
  t.exact_fm += f.exact.hit;
  const bool normal[4] = {m.hit, fast, probe_off, exact};
  const bool fmhit[4] = {f.mt1997.hit, f.fast_default.hit, f.fast_no_probe.hit, f.exact.hit};
  for (int j = 0; j < 4; ++j) {
    if (normal[j] && !rep.first_hit_normal[j].any) rep.first_hit_normal[j] = {true, i, c};
    if (fmhit[j] && !rep.first_hit_fm[j].any) rep.first_hit_fm[j] = {true, i, c};
  }
}

template <class T>
fast_math_report<T> measure_fast_math(std::uint64_t seed, std::size_t n) {
  fast_math_report<T> rep;
  const auto& fams = rtri_test::families<T>();
  const auto by_name = [&fams](const char* name) -> const rtri_test::family<T>& {
    for (const auto& f : fams)
      if (std::string(f.name) == name) return f;
    return fams.front();
  };
  // 1. The specials family: random slots replaced by NaN, ±Inf, extreme values, random bits.
  {
    const auto cases = rtri_test::sample(by_name("specials"), n, seed);
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (any_nonfinite(cases[i])) count_nonfinite(rep.specials, rep, cases[i], i);
  }
  // 2. Poisoned hits: typical cases the oracle says hit, each with one of the 15 coordinates
  //    replaced by NaN, +Inf or -Inf.
  {
    const auto cases = rtri_test::sample(by_name("typical"), n, seed + 7);
    std::size_t used = 0;
    const std::size_t want = std::max<std::size_t>(1, n / 45);
    for (std::size_t i = 0; i < cases.size() && used < want; ++i) {
      if (!reference_of(cases[i]).hit) continue;
      ++used;
      for (int slot = 0; slot < 15; ++slot) {
        for (T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                      -std::numeric_limits<T>::infinity()}) {
          tri_case<T> c = cases[i];
          T* p[15] = {&c.r.origin.x, &c.r.origin.y, &c.r.origin.z, &c.r.dir.x, &c.r.dir.y,
                      &c.r.dir.z,    &c.v0.x,       &c.v0.y,       &c.v0.z,    &c.v1.x,
                      &c.v1.y,       &c.v1.z,       &c.v2.x,       &c.v2.y,    &c.v2.z};
          *p[slot] = bad;
          count_nonfinite(rep.poisoned, rep, c, i);
        }
      }
    }
  }
  // 3. Finite input: does the -ffast-math build decide differently?
  {
    const auto& fm = rtri_tools::fast_math_variant();
    for (const char* name : {"typical", "sliver", "near_parallel", "far"}) {
      const auto cases = rtri_test::sample(by_name(name), n / 4, seed + 11);
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const tri_case<T>& c = cases[i];
        ++rep.finite_cases;
        const auto f = run(fm, c, false);
        const bool fast = rtri::intersect(c.r, c.v0, c.v1, c.v2).hit;
        const bool mt = rtri_tools::mt1997(c.r, c.v0, c.v1, c.v2).hit;
        if (f.fast_default.hit == fast && f.mt1997.hit == mt) continue;
        const reference<T> ref = reference_of(c);
        if (f.fast_default.hit != fast) {
          ++rep.finite_differ_fast;
          rep.finite_fm_wrong_fast += f.fast_default.hit != ref.hit;
          rep.finite_normal_wrong_fast += fast != ref.hit;
          if (!rep.first_finite_differ.any) rep.first_finite_differ = {true, i, c};
        }
        if (f.mt1997.hit != mt) {
          ++rep.finite_differ_mt;
          rep.finite_fm_wrong_mt += f.mt1997.hit != ref.hit_mt;
          rep.finite_normal_wrong_mt += mt != ref.hit_mt;
        }
      }
    }
  }
  return rep;
}

template <class T>
std::string explain_fast_math_hit(const tri_case<T>& c) {
  const auto& fm = rtri_tools::fast_math_variant();
  const auto f = run(fm, c, true);
  const auto m = rtri_tools::mt1997(c.r, c.v0, c.v1, c.v2);
  const auto fast = rtri::intersect(c.r, c.v0, c.v1, c.v2);
  const auto probe_off = rtri::intersect<no_probe>(c.r, c.v0, c.v1, c.v2);
  const auto exact = rtri::intersect<exact_mode>(c.r, c.v0, c.v1, c.v2);
  std::ostringstream os;
  os << block(c) << "\n| kernel | normal build | -ffast-math build |\n|---|---|---|\n";
  const auto cell = [](bool hit, T t, T u, T v) {
    return hit ? "**hit**, t = " + val(t) + ", u = " + val(u) + ", v = " + val(v) : std::string("miss");
  };
  os << "| MT1997 | " << cell(m.hit, m.t, m.u, m.v) << " | " << cell(f.mt1997.hit, f.mt1997.t, f.mt1997.u, f.mt1997.v) << " |\n"
     << "| rtri fast, defaults | " << cell(fast.hit, fast.t, fast.u, fast.v) << " | "
     << cell(f.fast_default.hit, f.fast_default.t, f.fast_default.u, f.fast_default.v) << " |\n"
     << "| rtri fast, reject_nonfinite = false | " << cell(probe_off.hit, probe_off.t, probe_off.u, probe_off.v) << " | "
     << cell(f.fast_no_probe.hit, f.fast_no_probe.t, f.fast_no_probe.u, f.fast_no_probe.v) << " |\n"
     << "| rtri exact | " << cell(exact.hit, exact.t, exact.u, exact.v) << " | "
     << cell(f.exact.hit, f.exact.t, f.exact.u, f.exact.v) << " |\n";
  return os.str();
}

// ---- The report --------------------------------------------------------------------------------

bool cpu_has_fma() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  return __builtin_cpu_supports("fma");
#else
  return true;  // AArch64 and the rest: FMA is part of the base instruction set
#endif
}

const char* class_title(const std::string& family) {
  if (family == "typical") return "Control: typical unit-scale input";
  if (family == "sliver") return "Slivers (needles and caps, aspect ratio 1e3 to 1e7)";
  if (family == "near_parallel") return "Grazing rays (1e-7 to 1e-3 rad off the plane, and exactly coplanar)";
  if (family == "far") return "Far from the origin (float: 1e4 to 1e7; double: 1e12 to 1e15)";
  if (family == "huge") return "Huge magnitudes (every coordinate scaled by 2^60 .. 2^120 (float), 2^1000 (double))";
  if (family == "tiny") return "Tiny magnitudes (scaled by 2^-60 .. 2^-149 (float), 2^-1074 (double); subnormals)";
  return "?";
}

template <class T>
void class_section(std::ostream& os, std::size_t n, std::size_t search, std::uint64_t seed,
                   std::vector<std::string>& rate_rows, std::vector<std::string>& bugs) {
  const auto& fams = rtri_test::families<T>();
  const char* prec = rtri_test::precision_name<T>();
  std::uint64_t k = 0;
  for (const auto& f : fams) {
    ++k;
    const std::string name = f.name;
    if (name != "typical" && name != "sliver" && name != "near_parallel" && name != "far" && name != "huge" &&
        name != "tiny")
      continue;
    const std::uint64_t fseed = seed + 1000003 * k;
    const class_row<T> row = measure_class(f, fseed, n, search);
    rate_rows.push_back("| " + name + " | " + prec + " | " + std::to_string(row.cases) + " | " +
                        percent(row.hits, row.cases) + " | " + row.mt.cell(row.cases) + " | " +
                        row.none.cell(row.cases) + " | " + row.none.bands() + " | " + row.fast.cell(row.cases) +
                        " | " + row.fast.bands() + " | " + row.exact.cell(row.cases) + " |");
    os << "\n### " << class_title(name) << " — " << prec << "\n\n"
       << "Family `" << name << "`, seed " << fseed << " (`rtri_test::sample(family, n, " << fseed << ")`). Of "
       << row.cases << " cases, " << row.hits << " are exact hits. Wrong decisions: MT1997 "
       << row.mt.cell(row.cases) << ", rtri fast/none " << row.none.cell(row.cases) << ", rtri fast (defaults) "
       << row.fast.cell(row.cases) << ", rtri exact " << row.exact.cell(row.cases)
       << " (percent of cases; false hits / false misses).\n\n";
    // The examples, each input once.
    std::vector<std::size_t> shown;
    const auto example = [&](const found<T>& fd, const std::string& what) {
      if (!fd.any) return;
      for (std::size_t j = 0; j < shown.size(); ++j) {
        if (shown[j] == fd.index) {
          os << "The " << what << " is case " << fd.index << ", shown above.\n\n";
          return;
        }
      }
      shown.push_back(fd.index);
      os << "#### The " << what << ": case " << fd.index << "\n\n" << explain(fd.c);
    };
    example(row.first_mt, "first wrong decision of MT1997");
    if (!row.first_mt.any) os << "MT1997 decided all " << row.searched << " cases searched correctly.\n\n";
    example(row.first_none, "first wrong decision of rtri fast mode with epsilon::none");
    if (!row.first_none.any) os << "rtri fast/none decided all " << row.searched << " cases searched correctly.\n\n";
    example(row.false_hit_mt, "first false hit of MT1997 (among the first " + std::to_string(n) + ")");
    example(row.false_hit_fast, "first false hit of rtri fast mode with defaults (among the first " + std::to_string(n) + ")");
    const auto bug = [&](const found<T>& b, const char* what) {
      if (!b.any) return;
      bugs.push_back(std::string(what) + ", " + prec + " `" + name + "` case " + std::to_string(b.index));
      os << "#### **Unexplained: " << what << " disagrees with the oracle outside its documented bands** (case "
         << b.index << ")\n\n" << explain(b.c);
    };
    bug(row.bug_none, "rtri fast mode, epsilon::none");
    bug(row.bug_fast, "rtri fast mode, defaults");
    bug(row.bug_exact, "rtri exact mode");
    os.flush();
  }
}

template <class T>
void contract_section(std::ostream& os, std::size_t n, std::uint64_t seed, std::vector<std::string>& rows,
                      std::vector<std::string>& examples, std::vector<std::string>& bugs) {
  const auto& fams = rtri_test::families<T>();
  const char* prec = rtri_test::precision_name<T>();
  std::uint64_t k = 0;
  bool shown_mt = false, shown_none = false, shown_fast = false;
  std::vector<std::string> keys;
  for (const auto& f : fams) {
    ++k;
    const std::uint64_t fseed = seed + 1000003 * k;
    const contract_row<T> row = measure_contract(f, fseed, n);
    rows.push_back("| " + row.family + " | " + prec + " | " + std::to_string(row.cases) + " | " +
                   percent(row.terms_differ, row.cases) + " | " + std::to_string(row.cases - row.unchecked) +
                   " | " + row.mt.cell(row.cases) + " | " +
                   row.none.cell(row.cases) + " | " + row.fast.cell(row.cases) + " | " + row.exact.cell(row.cases) +
                   " |");
    const auto show = [&](bool& shown, const found<T>& fd, const char* what) {
      if (shown || !fd.any) return;
      shown = true;
      const std::string key = row.family + "#" + std::to_string(fd.index);
      if (std::find(keys.begin(), keys.end(), key) != keys.end()) {
        examples.push_back(std::string("The first input on which ") + what + " decides differently (" + prec +
                           ") is the one above.\n\n");
        return;
      }
      keys.push_back(key);
      examples.push_back(std::string("#### ") + prec + ": " + what + " decides differently — family `" + row.family +
                         "`, seed " + std::to_string(fseed) + ", case " + std::to_string(fd.index) + "\n\n" +
                         explain_contract(fd.c));
    };
    show(shown_mt, row.first_mt, "MT1997");
    show(shown_none, row.first_none, "rtri fast mode with epsilon::none");
    show(shown_fast, row.first_fast, "rtri fast mode with defaults");
    if (row.bug.any) {
      bugs.push_back(std::string("FMA contraction: rtri fast (defaults) or exact wrong outside the bands, ") + prec +
                     " `" + row.family + "` case " + std::to_string(row.bug.index));
      examples.push_back(std::string("#### **Unexplained** (") + prec + ", `" + row.family + "` case " +
                         std::to_string(row.bug.index) + "): rtri fast (defaults) or exact disagrees with the "
                         "oracle outside its bands in one of the two builds\n\n" + explain_contract(row.bug.c));
    }
  }
  (void)os;
}

int usage(const char* argv0) {
  std::cerr << "usage: " << argv0 << " [--cases N] [--search M] [--seed S] [--out FILE]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 20000, search = 0;
  std::uint64_t seed = 20240613;
  std::string out;
  std::string command = "failure_examples";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage(argv[0]);
    const std::string v = argv[++i];
    command += " " + a + " " + v;
    char* end = nullptr;
    if (a == "--cases") {
      n = std::strtoull(v.c_str(), &end, 10);
      if (*end != '\0' || n == 0) return usage(argv[0]);
    } else if (a == "--search") {
      search = std::strtoull(v.c_str(), &end, 10);
      if (*end != '\0') return usage(argv[0]);
    } else if (a == "--seed") {
      seed = std::strtoull(v.c_str(), &end, 10);
      if (*end != '\0') return usage(argv[0]);
    } else if (a == "--out") {
      out = v;
    } else {
      return usage(argv[0]);
    }
  }
  if (search == 0) search = std::max<std::size_t>(n, 100000);

  std::ofstream file;
  if (!out.empty()) {
    file.open(out);
    if (!file) {
      std::cerr << "failure_examples: cannot write " << out << "\n";
      return 1;
    }
  }
  std::ostream& os = out.empty() ? std::cout : file;
  const auto start = std::chrono::steady_clock::now();

  const bool fma = cpu_has_fma();
  const auto& on = rtri_tools::contract_on_variant();
  const auto& off = rtri_tools::contract_off_variant();
  const auto& fm = rtri_tools::fast_math_variant();

  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  os << "# How plain Möller–Trumbore fails: measured examples\n\n"
     << "Generated by `" << command << "` on " << date << ".  \n"
     << "Compiler: " << rtri_test::compiler_name() << "; build type " << RTRI_BUILD_TYPE << "; this file's flags `" << RTRI_CXX_FLAGS
     << "`" <<
#if defined(__FP_FAST_FMA)
      " (FMA instructions available to it)"
#else
      " (no FMA instructions for it)"
#endif
     << ".  \nVariant units: contraction on `" << on.flags << "` (fused operations "
     << (on.fma_available ? "available" : "**not available**") << "), contraction off `" << off.flags
     << "`, fast-math `" << fm.flags << "` (__FAST_MATH__ " << (fm.fast_math ? "defined" : "**not defined**")
     << "). CPU FMA: " << (fma ? "yes" : "no") << ".  \n"
     << "Cases: " << n << " per family and precision for every rate; examples searched up to " << search
     << " cases; seed " << seed << ".\n\n"
     << "Kernels: **MT1997** is the 1997 paper's test (tests/tools/mt1997.hpp: absolute EPSILON = 1e-6 on det, "
        "u and v scaled by 1/det, the caller accepting t > EPSILON and tmin ≤ t ≤ tmax); **fast/none** is rtri "
        "fast mode with `epsilon::none`; **fast** is rtri fast mode with `rtri::defaults`; **exact** is rtri "
        "exact mode. The reference is the exact rational oracle (tests/oracle), cull::none, on the ray's "
        "closed interval — for MT1997 on [max(tmin, next_up(EPSILON)), tmax], the interval its own test "
        "accepts. The input families are those of tests/property/generators.hpp, drawn with fixed seeds.\n";

  // 1. The classes of one build.
  std::vector<std::string> rate_rows, bugs;
  std::ostringstream detail;
  class_section<float>(detail, n, search, seed, rate_rows, bugs);
  class_section<double>(detail, n, search, seed, rate_rows, bugs);
  const double t1 = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  os << "\n## Wrong decisions per class\n\n"
     << "Each cell: percent of the cases decided wrongly (false hits / false misses). For rtri's fast mode the "
        "next column sorts its wrong decisions: inside a documented decision band of proofs/03-fast-mode.md / "
        "outside the no-overflow/underflow hypothesis / **unexplained** (a bug). Exact mode is judged by what "
        "it documents: the exact decision, with a hit whose t rounds beyond T's range reported as a miss.\n\n"
     << "| class (family) | precision | cases | exact hits | MT1997 | fast/none | fast/none: band / outside / "
        "unexplained | fast (defaults) | fast: band / outside / unexplained | exact |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : rate_rows) os << r << "\n";

  // 2. FMA contraction.
  std::vector<std::string> crows, cexamples;
  if (fma) {
    contract_section<float>(os, n, seed, crows, cexamples, bugs);
    contract_section<double>(os, n, seed, crows, cexamples, bugs);
  }
  const double t2 = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // 3. -ffast-math.
  const fast_math_report<float> fmf = measure_fast_math<float>(seed, n);
  const fast_math_report<double> fmd = measure_fast_math<double>(seed, n);
  const double t3 = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  os << "\n## FMA contraction\n\n";
  if (!fma) {
    os << "Skipped: this CPU has no FMA instructions, so mt_contract_on.cpp cannot run.\n";
  } else {
    os << "The same kernels compiled twice: mt_contract_on.cpp with `" << on.flags << "` and mt_contract_off.cpp "
       << "with `" << off.flags << "` (each unit wraps rtri.hpp and mt1997.hpp in a namespace of its own, so the "
          "linker cannot merge the two builds' template instantiations). Every family, " << n
       << " cases each. *terms differ*: rtri::terms_of's det, N_u, N_v or N_t differ in at least one bit between "
          "the builds (the builds really compute differently). Each kernel's cell: percent of cases where the two "
          "builds decide differently (cases where the oracle sides with contraction on / with contraction off). "
          "The oracle is consulted on every case where the builds, or fast and exact mode, decide differently; "
          "on the others all kernels of both builds agree with exact mode, whose decisions the class section "
          "checks against the oracle.\n\n"
       << "| family | precision | cases | terms differ | oracle consulted | MT1997 | fast/none | fast (defaults) | exact |\n"
       << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : crows) os << r << "\n";
    os << "\n";
    for (const auto& e : cexamples) os << e;
  }

  os << "\n## -ffast-math\n\n"
     << "fast_math_tu.cpp compiles the same kernels with `" << fm.flags << "`; the program is linked without "
        "-ffast-math (no flush-to-zero start-up code). Hits on input with a NaN or ±Inf coordinate (or a NaN "
        "tmin/tmax), which every kernel should report as misses. *paper* counts the inputs for which the 1997 "
        "function itself returns 1 (its tests end with u + v ≤ 1; t is the caller's).\n\n"
     << "| input | precision | inputs | MT1997 normal / fast-math | paper's function returns 1: normal / "
        "fast-math | rtri fast normal / fast-math | rtri fast, no probe: normal / fast-math | rtri exact normal / "
        "fast-math |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  const auto nf_row = [&os](const char* what, const char* prec, const nonfinite_tally& t) {
    os << "| " << what << " | " << prec << " | " << t.inputs << " | " << t.mt_normal << " / " << t.mt_fm << " | "
       << t.mt_paper_normal << " / " << t.mt_paper_fm << " | " << t.fast_normal << " / " << t.fast_fm << " | "
       << t.probe_off_normal << " / " << t.probe_off_fm << " | " << t.exact_normal << " / " << t.exact_fm << " |\n";
  };
  nf_row("`specials` family, non-finite cases", "float", fmf.specials);
  nf_row("typical hits, one coordinate NaN/±Inf", "float", fmf.poisoned);
  nf_row("`specials` family, non-finite cases", "double", fmd.specials);
  nf_row("typical hits, one coordinate NaN/±Inf", "double", fmd.poisoned);
  os << "\nFinite input (typical, sliver, near_parallel, far; " << fmf.finite_cases << " cases per precision): "
     << "the -ffast-math build decides differently from the normal build in " << fmf.finite_differ_fast
     << " (float) and " << fmd.finite_differ_fast << " (double) cases for rtri fast (defaults) — wrong against the "
     << "oracle: fast-math build " << fmf.finite_fm_wrong_fast << " / " << fmd.finite_fm_wrong_fast << ", normal build "
     << fmf.finite_normal_wrong_fast << " / " << fmd.finite_normal_wrong_fast << " — and in " << fmf.finite_differ_mt
     << " / " << fmd.finite_differ_mt << " cases for MT1997 (wrong: fast-math " << fmf.finite_fm_wrong_mt << " / "
     << fmd.finite_fm_wrong_mt << ", normal " << fmf.finite_normal_wrong_mt << " / " << fmd.finite_normal_wrong_mt
     << ").\n\n";
  const auto fm_examples = [&os](const auto& rep, const char* prec) {
    static const char* const who[4] = {"MT1997", "rtri fast (defaults)", "rtri fast (reject_nonfinite = false)",
                                       "rtri exact"};
    std::vector<std::string> shown;
    const auto show = [&](const auto& fd, const std::string& title) {
      if (!fd.any) return;
      std::ostringstream key;
      key << fd.c;
      for (const auto& k : shown)
        if (k == key.str()) {
          os << "The " << title << " is the input above.\n\n";
          return;
        }
      shown.push_back(key.str());
      os << "#### " << prec << ": the " << title << "\n\n" << explain_fast_math_hit(fd.c) << "\n";
    };
    for (int j = 0; j < 4; ++j)
      show(rep.first_hit_normal[j], std::string("first hit of ") + who[j] + " on non-finite input, normal build");
    for (int j = 0; j < 4; ++j)
      show(rep.first_hit_fm[j], std::string("first hit of ") + who[j] + " on non-finite input, -ffast-math build");
    show(rep.first_finite_differ, "first finite input rtri fast (defaults) decides differently in the -ffast-math build");
  };
  fm_examples(fmf, "float");
  fm_examples(fmd, "double");

  os << "\n## Examples per class\n" << detail.str();

  os << "\n## Unexplained disagreements (bugs)\n\n";
  if (bugs.empty()) {
    os << "None: every wrong decision of rtri's fast mode lies in a documented band or outside the hypothesis, "
          "and exact mode agreed with the oracle on every case.\n";
  } else {
    for (const auto& b : bugs) os << "* " << b << "\n";
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char tb[160];
  std::snprintf(tb, sizeof tb, "\nRun time: %.1f s (classes %.1f s, contraction %.1f s, fast-math %.1f s).\n", total,
                t1, t2 - t1, t3 - t2);
  os << tb;
  if (!out.empty()) std::cout << "failure_examples: wrote " << out << tb;
  return bugs.empty() ? 0 : 3;
}
