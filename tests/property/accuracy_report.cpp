// accuracy_report — how often fast mode's decision differs from the exact oracle, and how far its
// t, u, v are from the correctly rounded exact values, per input family and precision.
//
//   accuracy_report [--cases N] [--seed S] [--out FILE]
//
// Runs fast mode with rtri::defaults on N cases (default 10000) of every family of generators.hpp
// (the property suite's own generators, drawn with a fixed seed, so the report is reproducible),
// and writes a Markdown report to FILE (default: standard output). `--out docs/accuracy.md`
// writes the project's docs/accuracy.md; the file records the command, date, compiler and flags.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/compiler_name.hpp"
#include "bands.hpp"
#include "generators.hpp"
#include "kernels.hpp"
#include "rtri.hpp"
#include "rtri_oracle.hpp"

#ifndef RTRI_BUILD_TYPE
#define RTRI_BUILD_TYPE "unknown"
#endif
#ifndef RTRI_CXX_FLAGS
#define RTRI_CXX_FLAGS "unknown"
#endif

namespace {

using rtri_test::rational;

/// ulp(y): the spacing of T at y (the subnormal spacing below the normal range and at 0).
template <class T>
rational ulp(T y) {
  using F = rtri_oracle::format<T>;
  if (y == 0 || std::fabs(y) < std::numeric_limits<T>::min()) return rtri_test::denorm_min<T>();
  int e = 0;
  std::frexp(y, &e);  // |y| in [2^(e-1), 2^e)
  return rtri_test::pow2(e - 1 - (F::p - 1));
}

/// |x − y| in units of ulp(y), y the correctly rounded exact value.
template <class T>
double ulp_error(T x, T y) {
  const rational d = rtri_test::abs(rtri_oracle::to_rational(x) - rtri_oracle::to_rational(y));
  return (d / ulp(y)).template convert_to<double>();
}

struct stats {
  std::vector<double> v;
  double max() const { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }
  double median() {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
  }
};

struct row {
  std::string family;
  long cases = 0, oracle_hits = 0, false_hits = 0, false_misses = 0, common_hits = 0, outside = 0,
       in_band = 0, zero_missed = 0;
  stats t, u, v;
};

template <class T>
row measure(const rtri_test::family<T>& f, std::size_t n, std::uint64_t seed) {
  row r;
  r.family = f.name;
  for (const rtri_test::tri_case<T>& c : rtri_test::sample(f, n, seed)) {
    ++r.cases;
    const auto s = rtri_oracle::solve(c.r, c.v0, c.v1, c.v2);
    const rtri::hit<T> h = rtri_test::fast_kernel::intersect<rtri::defaults>(c);
    const bool want = s.v == rtri_oracle::verdict::hit;
    const auto a = rtri_test::fast_kernel::analyse(c, s);
    if (!a.hypothesis())
      ++r.outside;
    else if (!rtri_test::fast_kernel::decision_certain(a, rtri::defaults::epsilon))
      ++r.in_band;
    r.oracle_hits += want;
    r.false_hits += h.hit && !want;
    r.false_misses += !h.hit && want;
    if (h.hit && want) {
      ++r.common_hits;
      // ulp(0) is the smallest subnormal: an exact 0 is counted apart, not in ulps.
      const auto add = [&r](stats& st, T got, T want) {
        if (want != 0)
          st.v.push_back(ulp_error(got, want));
        else if (got != 0)
          ++r.zero_missed;
      };
      add(r.t, h.t, s.t_rounded);
      add(r.u, h.u, s.u_rounded);
      add(r.v, h.v, s.v_rounded);
    }
  }
  return r;
}

std::string num(double x) {
  char b[32];
  if (x == 0)
    return "0";
  else if (x >= 1e6 || x < 1e-3)
    std::snprintf(b, sizeof b, "%.2e", x);
  else
    std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}
std::string rate(long k, long n) {
  if (n == 0) return "—";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f%%", 100.0 * static_cast<double>(k) / static_cast<double>(n));
  return b;
}

template <class T>
void table(std::ostream& os, std::size_t n, std::uint64_t seed) {
  os << "\n## " << rtri_test::precision_name<T>() << "\n\n"
     << "| family | cases | exact hits | false hits | false misses | differ | in a band | "
        "outside hypothesis | common hits | t ulp max / median | u ulp max / median | "
        "v ulp max / median | exact 0, reported ≠ 0 |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::uint64_t k = 0;
  for (const auto& f : rtri_test::families<T>()) {
    row r = measure(f, n, seed + 1000003 * ++k);
    os << "| " << r.family << " | " << r.cases << " | " << r.oracle_hits << " | " << r.false_hits
       << " (" << rate(r.false_hits, r.cases) << ") | " << r.false_misses << " ("
       << rate(r.false_misses, r.cases) << ") | " << rate(r.false_hits + r.false_misses, r.cases)
       << " | " << r.in_band << " | " << r.outside << " | " << r.common_hits << " | "
       << num(r.t.max()) << " / " << num(r.t.median()) << " | " << num(r.u.max()) << " / "
       << num(r.u.median()) << " | " << num(r.v.max()) << " / " << num(r.v.median()) << " | "
       << r.zero_missed << " |\n";
    os.flush();
  }
}

int usage(const char* argv0) {
  std::cerr << "usage: " << argv0 << " [--cases N] [--seed S] [--out FILE]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 10000;
  std::uint64_t seed = 20240613;
  std::string out;
  std::string command = "accuracy_report";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    command += " " + a;
    if (i + 1 >= argc) return usage(argv[0]);
    const std::string v = argv[++i];
    command += " " + v;
    char* end = nullptr;
    if (a == "--cases") {
      n = std::strtoull(v.c_str(), &end, 10);
      if (*end != '\0' || n == 0) return usage(argv[0]);
    } else if (a == "--seed") {
      seed = std::strtoull(v.c_str(), &end, 10);
      if (*end != '\0') return usage(argv[0]);
    } else if (a == "--out") {
      out = v;
    } else {
      return usage(argv[0]);
    }
  }

  std::ofstream file;
  if (!out.empty()) {
    file.open(out);
    if (!file) {
      std::cerr << "accuracy_report: cannot write " << out << "\n";
      return 1;
    }
  }
  std::ostream& os = out.empty() ? std::cout : file;

  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  os << "# Fast mode accuracy\n\n"
     << "Generated by `" << command << "` on " << date << ".  \n"
     << "Compiler: " << rtri_test::compiler_name() << "; build type " << RTRI_BUILD_TYPE << ", flags `"
     << RTRI_CXX_FLAGS << "`" <<
#if defined(__FP_FAST_FMA)
      " (hardware FMA available to the compiler)"
#else
      " (no hardware FMA for the compiler)"
#endif
     << ".  \nCases: " << n << " per family and precision, seed " << seed << ".\n\n"
     << "Fast mode with `rtri::defaults` (cull::none, epsilon::relative) against the exact "
        "oracle (tests/oracle), on the input families of tests/property/generators.hpp (the "
        "property suite's generators, drawn with a fixed seed).\n\n"
     << "* **false hits**: fast mode hits, the exact answer is a miss; **false misses**: the "
        "reverse; **differ**: both, as a share of all cases.\n"
     << "* **in a band**: cases where fast mode's decision is not certified (a decision band of "
        "proofs/03-fast-mode.md holds); **outside hypothesis**: an intermediate may overflow or "
        "underflow (or an input is NaN/Inf), so no bound applies. Every disagreement lies in one "
        "of these two columns; the property suite fails otherwise.\n"
     << "* **ulp errors** on the hits both agree on: |x̂ − round(x)| in units of ulp(round(x)), "
        "round(x) the exact value correctly rounded (round to nearest even); 0 means correctly "
        "rounded. Fast mode's error bound is absolute (E_u ≈ gamma(7)·(A_u + |u|·A_d)/|det|), so "
        "a small u after cancellation can be off by many of its own ulps. Where the exact value is "
        "0 (a hit on an edge), ulps are meaningless; those outputs are left out of the ulp "
        "columns, and the last column counts the t, u, v reported nonzero there.\n";
  table<float>(os, n, seed);
  table<double>(os, n, seed);
  if (!out.empty()) std::cout << "accuracy_report: wrote " << out << "\n";
  return 0;
}
