// rtri_report — error against run time, side by side with the published peers (issue 7).
//
//   rtri_report [--full] [--cases N] [--time-cases N] [--instr-cases N] [--repeats R]
//               [--min-time MS] [--seed S]
//               [--out FILE.md] [--plot PREFIX] [--no-instructions] [--no-plot]
//               [--command TEXT] [--require-correct "name,name"] [--require-output FILE]
//
// What it does, in order (progress goes to standard error, the tables to standard output):
//  1. Draws N cases of every input family of tests/property/generators.hpp, for float and for
//     double, with fixed seeds: the same generators as the property suite and the accuracy report.
//     Every contender reads these identical arrays.
//  2. Asks the exact rational oracle (tests/oracle/rtri_oracle.hpp, decide()) once per case: the
//     exact decision under cull::none, the sign of det (which gives the decisions under the cull
//     options: culling only removes hits), whether an edge function is exactly 0 (a tie), the
//     decision on the interval [0, inf) (CGAL's question), and the correctly rounded t, u, v.
//  3. Times every contender on every family: a pass is one call of the contender's batch loop over
//     the first --time-cases cases (default 3000: the arrays stay in the L2 cache); a measurement
//     is as many passes as fill --min-time; the contenders take turns
//     (round-robin, the starting contender rotating), --repeats times; the time per test is the
//     median of the measurements. The ratio is to rtri fast float on the same family, same run.
//  4. Scores every contender against the oracle: false hits, false misses, ulp errors of t, u, v
//     on the hits both report, hits with a NaN or Inf output, one example failing input.
//  5. Counts instructions per test: runs itself under valgrind --tool=callgrind on --instr-cases
//     cases (the first cases of the same samples), zeroing and dumping the counters around each
//     contender's batch loop, so only the loop is counted.
//  6. Writes the Markdown report (--out), the plots (--plot PREFIX: PREFIX.png, PREFIX_ulp.png,
//     through gnuplot), and prints the summary and the targets.
// --require-correct makes the exit status 1 unless each named contender has no misclassification
// and no non-finite output in any family (the ctest smoke uses it on exact mode);
// --require-output checks that the written report contains the summary table.
static long g_fallbacks = 0;
#define RTRI_FALLBACK_COUNTER g_fallbacks

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../../tests/support/compiler_name.hpp"
#include "contenders.hpp"
#include "generators.hpp"
#include "rtri.hpp"
#include "rtri_oracle.hpp"

#if defined(RTRI_REPORT_HAVE_CALLGRIND)
#include <valgrind/callgrind.h>
#endif

#ifndef RTRI_REPORT_FLAGS
#define RTRI_REPORT_FLAGS "unknown"
#endif
#ifndef RTRI_REPORT_BUILD_TYPE
#define RTRI_REPORT_BUILD_TYPE "unknown"
#endif

namespace {

using namespace rtri_report;
using rtri_oracle::verdict;

// ---- Settings ----------------------------------------------------------------------------------
struct settings {
  std::size_t cases = 3000;       // per family and precision
  std::size_t instr_cases = 300;  // per family and precision, under callgrind
  std::size_t time_cases = 3000;  // timed: the first cases of each sample (cache-resident)
  int repeats = 9;
  double min_time_ms = 2.0;
  std::uint64_t seed = 20261213;
  std::string out, plot, command = "rtri_report", instr_child, require_output;
  std::vector<std::string> require_correct;
  bool instructions = true, do_plot = true, full = false;
};

// ---- What the oracle says about one case -------------------------------------------------------
template <class T>
struct truth {
  bool hit;       ///< exact decision, the case's interval, cull::none
  int det_sign;   ///< sign of the exact det (0: det = 0 or invalid input)
  bool tie;       ///< det ≠ 0 and u·det, v·det or (1−u−v)·det exactly 0: the point is on an edge line
  bool ray_hit;   ///< exact decision on the interval [0, +inf), cull::none (CGAL's question)
  bool coplanar;  ///< det = 0 for a non-degenerate triangle: the ray is parallel to or in the plane
  verdict v;
  T t, u, w;      ///< t, u, v correctly rounded (w is v)
};

template <class T>
truth<T> ask_oracle(const rtri::ray<T>& r, const rtri::vec3<T>* v) {
  const auto d = rtri_oracle::decide(r, v[0], v[1], v[2]);
  truth<T> k{};
  k.v = d.v;
  k.hit = d.v == verdict::hit;
  k.t = d.t_rounded;
  k.u = d.u_rounded;
  k.w = d.v_rounded;
  k.det_sign = d.v == verdict::invalid ? 0 : d.d.det.sign();
  k.coplanar = d.v == verdict::parallel;
  if (k.det_sign != 0) {
    const int s = k.det_sign;
    k.tie = d.d.nu.sign() == 0 || d.d.nv.sign() == 0 || rtri_oracle::integer(d.d.det - d.d.nu - d.d.nv).sign() == 0;
    const bool inside = d.d.nu.sign() * s >= 0 && d.d.nv.sign() * s >= 0 &&
                        rtri_oracle::integer(d.d.det - d.d.nu - d.d.nv).sign() * s >= 0;
    k.ray_hit = inside && d.d.nt.sign() * s >= 0;
  } else if (d.v == verdict::invalid) {
    // The coordinates may be finite with a NaN tmin or tmax, which a Ray_3 does not carry: ask
    // again on [0, inf).
    rtri::ray<T> r0 = r;
    r0.tmin = T(0);
    r0.tmax = std::numeric_limits<T>::infinity();
    k.ray_hit = rtri_oracle::decide(r0, v[0], v[1], v[2]).v == verdict::hit;
  }
  return k;
}

// ---- The data of one family ---------------------------------------------------------------------
template <class T>
struct family_set {
  family_data<T> data;
  std::vector<rtri_test::tri_case<T>> cases;
  std::vector<truth<T>> truths;
};

template <class T>
void fill(family_data<T>& d, const std::vector<rtri_test::tri_case<T>>& cs) {
  d.rays.clear();
  d.verts.clear();
  d.tris.clear();
  d.bw.clear();
  for (const auto& c : cs) {
    d.rays.push_back(c.r);
    d.verts.push_back(c.v0);
    d.verts.push_back(c.v1);
    d.verts.push_back(c.v2);
    d.tris.push_back(rtri::precompute(c.v0, c.v1, c.v2));
    d.bw.push_back(bw_precompute(c.v0, c.v1, c.v2));
  }
}

template <class T>
std::vector<family_set<T>> make_families(std::size_t n, std::uint64_t seed) {
  std::vector<family_set<T>> out;
  std::uint64_t k = 0;
  for (const auto& f : rtri_test::families<T>()) {
    family_set<T> s;
    s.data.name = f.name;
    s.cases = rtri_test::sample(f, n, seed + 1000003 * ++k);
    fill(s.data, s.cases);
    out.push_back(std::move(s));
  }
  return out;
}

// ---- Scores ------------------------------------------------------------------------------------
/// x's position in the ordered sequence of T values (−0 and +0 both 0): the difference of two
/// positions is the number of representable values between them, the ulp distance.
template <class T>
long double ordinal(T x) {
  using B = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  B b;
  std::memcpy(&b, &x, sizeof b);
  const B sign = B(1) << (8 * sizeof(T) - 1);
  return (b & sign) ? -static_cast<long double>(b & ~sign) : static_cast<long double>(b);
}
template <class T>
double ulp_distance(T a, T b) {
  return static_cast<double>(std::fabs(ordinal(a) - ordinal(b)));
}

struct dist {
  std::vector<double> v;
  double max = 0, median = 0;
  void finish() {
    if (v.empty()) return;
    std::sort(v.begin(), v.end());
    max = v.back();
    const std::size_t n = v.size();
    median = n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
    v.clear();
    v.shrink_to_fit();
  }
};

struct score {
  std::string name, family, precision;
  traits tr;
  long n = 0, ref_hits = 0, false_hits = 0, false_misses = 0, ties = 0, coplanar = 0, nonfinite = 0,
       zero_missed = 0, common = 0, filtered = 0;
  double fallbacks = -1;  ///< exact fallback calls per test (rtri exact modes)
  dist t, u, v;
  double ns = 0, ns_lo = 0, ns_hi = 0, ratio = 0, instr = -1;
  std::string example;  ///< the first failing input, printed
  long wrong() const { return false_hits + false_misses; }
  bool correct() const { return wrong() == 0 && nonfinite == 0; }
  double rate() const { return n ? double(wrong()) / double(n) : 0; }
  double max_ulp() const { return std::max(t.max, std::max(u.max, v.max)); }
};

template <class T>
std::string describe_case(const rtri::ray<T>& r, const rtri::vec3<T>* v) {
  using rtri_test::literal;
  std::ostringstream o;
  o << "S    = " << literal(r.origin) << "\n"
    << "D    = " << literal(r.dir) << "\n"
    << "tmin = " << literal(r.tmin) << ", tmax = " << literal(r.tmax) << "\n"
    << "v0   = " << literal(v[0]) << "\n"
    << "v1   = " << literal(v[1]) << "\n"
    << "v2   = " << literal(v[2]) << "\n";
  return o.str();
}

template <class T>
score evaluate(const contender<T>& c, const family_set<T>& fs, const std::vector<result<T>>& res) {
  score s;
  s.name = c.name;
  s.family = fs.data.name;
  s.precision = rtri_test::precision_name<T>();
  s.tr = c.tr;
  s.n = static_cast<long>(fs.data.size());
  const auto fail_example = [&](std::size_t i, const char* what) {
    if (!s.example.empty()) return;
    const truth<T>& k = fs.truths[i];
    const result<T>& h = res[i];
    std::ostringstream o;
    o << describe_case(fs.data.rays[i], &fs.data.verts[3 * i]) << "oracle: " << to_string(k.v);
    if (k.det_sign != 0)
      o << ", t = " << rtri_test::literal(k.t) << ", u = " << rtri_test::literal(k.u)
        << ", v = " << rtri_test::literal(k.w);
    if (c.tr.ray_only) o << "; on [0, inf): " << (k.ray_hit ? "hit" : "miss");
    o << "\n" << c.name << ": " << what;
    if (h.hit && c.tr.values)
      o << ", t = " << rtri_test::literal(h.t) << ", u = " << rtri_test::literal(h.u)
        << ", v = " << rtri_test::literal(h.v);
    s.example = o.str();
  };
  for (std::size_t i = 0; i < fs.data.size(); ++i) {
    const truth<T>& k = fs.truths[i];
    const result<T>& h = res[i];
    bool want;
    if (c.tr.ray_only) {
      want = k.ray_hit;
    } else {
      want = k.hit && (c.tr.cull == rtri::cull::none || (c.tr.cull == rtri::cull::back && k.det_sign > 0) ||
                       (c.tr.cull == rtri::cull::front && k.det_sign < 0));
    }
    const bool got = h.hit != 0;
    s.ref_hits += want;
    if (got && c.tr.values &&
        !(std::isfinite(h.t) && std::isfinite(h.u) && std::isfinite(h.v))) {
      ++s.nonfinite;
      fail_example(i, "hit with a non-finite output");
    }
    if (got != want) {
      if (c.tr.ray_only && got && k.coplanar) {
        ++s.coplanar;  // CGAL: a ray in the plane touching the triangle intersects it
        continue;
      }
      if (c.tr.unique && k.tie) {
        ++s.ties;  // edges::unique breaks the tie: one of the triangles sharing the edge gets it
        continue;
      }
      if (got) {
        ++s.false_hits;
        fail_example(i, "hit (false hit)");
      } else {
        ++s.false_misses;
        fail_example(i, "miss (false miss)");
      }
      continue;
    }
    if (got && want && c.tr.values && std::isfinite(h.t) && std::isfinite(h.u) && std::isfinite(h.v)) {
      ++s.common;
      const auto add = [&s](dist& d, T gotv, T exact) {
        if (exact != T(0))
          d.v.push_back(ulp_distance(gotv, exact));
        else if (gotv != T(0))
          ++s.zero_missed;  // ulp(0) is the smallest subnormal: counted apart, not in ulps
      };
      add(s.t, h.t, k.t);
      add(s.u, h.u, k.u);
      add(s.v, h.v, k.w);
    }
  }
  s.t.finish();
  s.u.finish();
  s.v.finish();
  return s;
}

// ---- Timing ------------------------------------------------------------------------------------
template <class T>
double time_passes(const contender<T>& c, family_data<T>& f, result<T>* out, long passes) {
  const auto t0 = std::chrono::steady_clock::now();
  for (long p = 0; p < passes; ++p) {
    c.run(f, out);
    benchmark::ClobberMemory();
  }
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count();
}

template <class T>
void time_family(std::vector<contender<T>>& cs, family_set<T>& fs, const settings& st,
                 std::vector<score>& scores) {
  // Timing runs on the first time_cases cases, whose arrays stay in the L2 cache, so that the
  // time per test is the kernel's and not the memory system's; the errors are scored on all cases.
  family_data<T> timed;
  const bool subset = fs.data.size() > st.time_cases;
  if (subset) {
    timed.name = fs.data.name;
    fill(timed, std::vector<rtri_test::tri_case<T>>(fs.cases.begin(), fs.cases.begin() + static_cast<long>(st.time_cases)));
  }
  family_data<T>& tf = subset ? timed : fs.data;
  const std::size_t m = cs.size(), n = tf.size();
  std::vector<result<T>> out(fs.data.size());
  std::vector<long> passes(m, 1);
  // Calibration: one warm-up pass, then enough passes to fill min_time.
  for (std::size_t j = 0; j < m; ++j) {
    cs[j].run(tf, out.data());
    const double one = time_passes(cs[j], tf, out.data(), 1);
    passes[j] = std::max<long>(1, static_cast<long>(std::ceil(st.min_time_ms * 1e6 / std::max(one, 1.0))));
  }
  std::vector<std::vector<double>> samples(m);
  for (int rep = 0; rep < st.repeats; ++rep)
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t j = (q + static_cast<std::size_t>(rep)) % m;
      samples[j].push_back(time_passes(cs[j], tf, out.data(), passes[j]) /
                           (double(passes[j]) * double(n)));
    }
  // Scoring: one more run per contender, with the exact fallback counter.
  for (std::size_t j = 0; j < m; ++j) {
    const long before = g_fallbacks;
    cs[j].run(fs.data, out.data());
    const long fallbacks = g_fallbacks - before;
    score s = evaluate(cs[j], fs, out);
    std::vector<double>& v = samples[j];
    std::sort(v.begin(), v.end());
    s.ns = v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
    s.ns_lo = v.front();
    s.ns_hi = v.back();
    if (cs[j].tr.robust && cs[j].tr.rtri) s.fallbacks = double(fallbacks) / double(fs.data.size());
    if (cs[j].tr.ray_only) s.filtered = fs.data.cgal_filtered;
    scores.push_back(std::move(s));
  }
}

// ---- Instructions (callgrind) ------------------------------------------------------------------
std::string instr_key(const std::string& family, const std::string& contender) {
  return family + "|" + contender;
}

template <class T>
void instr_child_run(std::size_t n, std::uint64_t seed, std::vector<std::string>& keys) {
  auto fams = make_families<T>(n, seed);
  auto cs = contenders<T>();
  for (auto& fs : fams) {
    std::vector<result<T>> out(fs.data.size());
    for (auto& c : cs) {
      c.run(fs.data, out.data());  // warm-up: lazy binding, first-touch
#if defined(RTRI_REPORT_HAVE_CALLGRIND)
      const std::string id = "K" + std::to_string(keys.size());
      keys.push_back(instr_key(fs.data.name, c.name));
      CALLGRIND_ZERO_STATS;
      c.run(fs.data, out.data());
      CALLGRIND_DUMP_STATS_AT(id.c_str());
#endif
    }
  }
}

/// Runs this program under callgrind and returns instructions per test, by instr_key.
std::map<std::string, double> count_instructions(const settings& st, const std::string& self) {
  std::map<std::string, double> ipt;
#if !defined(RTRI_REPORT_HAVE_CALLGRIND)
  (void)st;
  (void)self;
  std::cerr << "instructions: built without valgrind/callgrind.h, skipped\n";
  return ipt;
#else
  if (std::system("command -v valgrind >/dev/null 2>&1") != 0) {
    std::cerr << "instructions: valgrind not found, skipped\n";
    return ipt;
  }
  char dir_template[] = "/tmp/rtri_report_cg.XXXXXX";
  const char* dir = mkdtemp(dir_template);
  if (!dir) return ipt;
  const std::string base = std::string(dir) + "/cg";
  const std::string cmd = "valgrind --tool=callgrind --combine-dumps=yes --callgrind-out-file=" + base +
                          ".out '" + self + "' --instructions-child " + base + ".keys --instr-cases " +
                          std::to_string(st.instr_cases) + " --seed " + std::to_string(st.seed) +
                          " >" + base + ".log 2>&1";
  std::cerr << "instructions: valgrind --tool=callgrind on " << st.instr_cases
            << " cases per family and precision ...\n";
  const auto t0 = std::chrono::steady_clock::now();
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "instructions: valgrind failed, see " << base << ".log\n";
    return ipt;
  }
  std::vector<std::string> keys;
  {
    std::ifstream k(base + ".keys");
    std::string line;
    while (std::getline(k, line)) keys.push_back(line);
  }
  // callgrind's combined dump file: each part has "desc: Trigger: Client Request: K<i>" and
  // "totals: <Ir>".
  std::ifstream in(base + ".out");
  std::string line, current;
  while (std::getline(in, line)) {
    const std::string trig = "desc: Trigger: Client Request: ";
    if (line.rfind(trig, 0) == 0) {
      current = line.substr(trig.size());
    } else if ((line.rfind("totals: ", 0) == 0 || line.rfind("summary: ", 0) == 0) && !current.empty() &&
               current[0] == 'K') {
      const std::size_t idx = std::strtoul(current.c_str() + 1, nullptr, 10);
      const double total = std::strtod(line.c_str() + line.find(' ') + 1, nullptr);
      if (idx < keys.size()) ipt[keys[idx]] = total / double(st.instr_cases);
      current.clear();
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "instructions: " << ipt.size() << " counts in " << static_cast<int>(secs) << " s\n";
  std::system(("rm -rf '" + std::string(dir) + "'").c_str());
  return ipt;
#endif
}

// ---- Formatting --------------------------------------------------------------------------------
std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}
std::string num(double x) {
  if (x == 0) return "0";
  if (std::fabs(x) >= 1e5 || std::fabs(x) < 1e-2) return fmt("%.2e", x);
  return fmt("%.3g", x);
}
std::string ulps(const dist& d, bool values, long common) {
  if (!values) return "—";
  if (common == 0) return "no hits";
  return num(d.max) + " / " + num(d.median);
}
std::string pct(long k, long n) {
  if (n == 0) return "—";
  if (k == 0) return "0";
  return fmt("%.3g%%", 100.0 * double(k) / double(n));
}

std::string read_first_line(const char* path, const char* key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      const std::size_t c = line.find(':');
      std::string v = c == std::string::npos ? line : line.substr(c + 1);
      while (!v.empty() && v[0] == ' ') v.erase(0, 1);
      return v;
    }
  return "unknown";
}

struct report_data {
  std::vector<score> scores;
  std::vector<std::string> families;
  std::vector<std::string> names;  // contender names in order, float then double
  const score* find(const std::string& family, const std::string& name) const {
    for (const score& s : scores)
      if (s.family == family && s.name == name) return &s;
    return nullptr;
  }
};

// The summary: one row per contender (cull::none configurations), over all families.
void summary_table(std::ostream& o, const report_data& rd) {
  o << "| contender | ns/test typical | ratio to rtri fast float (typical) | instr/test typical | "
       "misclassified (all families) | families with errors | NaN/Inf hits | max ulp t (all families) |\n"
       "|---|---:|---:|---:|---:|---|---:|---:|\n";
  for (const std::string& name : rd.names) {
    const score* ty = rd.find("typical", name);
    if (!ty || ty->tr.cull != rtri::cull::none || ty->tr.diagnostic) continue;
    long wrong = 0, n = 0, nonfinite = 0;
    double tmax = 0;
    std::string bad;
    for (const std::string& f : rd.families) {
      const score* s = rd.find(f, name);
      if (!s) continue;
      wrong += s->wrong();
      n += s->n;
      nonfinite += s->nonfinite;
      tmax = std::max(tmax, s->t.max);
      if (!s->correct()) bad += (bad.empty() ? "" : ", ") + f;
    }
    o << "| " << name << " | " << fmt("%.2f", ty->ns) << " | " << fmt("%.2f", ty->ratio) << " | "
      << (ty->instr >= 0 ? fmt("%.0f", ty->instr) : "—") << " | " << wrong << " (" << pct(wrong, n)
      << ") | " << (bad.empty() ? "none" : bad) << " | " << nonfinite << " | "
      << (ty->tr.values ? num(tmax) : "—") << " |\n";
  }
}

struct target_line {
  std::string text;
  bool met;
};

std::vector<target_line> targets(const report_data& rd) {
  std::vector<target_line> out;
  const score* fast = rd.find("typical", "rtri fast float");
  const score* exact = rd.find("typical", "rtri exact float");
  const score* cgal = rd.find("typical", "CGAL Epick float");
  // 1. rtri fast float no slower than the fastest non-robust peer (float, typical).
  {
    const score* best = nullptr;
    for (const char* p : {"MT1997 float", "Woop2013 float", "Baldwin-Weber float", "glm float", "glm+interval float"}) {
      const score* s = rd.find("typical", p);
      if (s && (!best || s->ns < best->ns)) best = s;
    }
    if (fast && best) {
      const double r = fast->ns / best->ns;
      int fams = 0, held = 0;
      for (const std::string& f : rd.families) {
        const score* a = rd.find(f, "rtri fast float");
        double b = 1e300;
        for (const char* p : {"MT1997 float", "Woop2013 float", "Baldwin-Weber float", "glm float", "glm+interval float"})
          if (const score* s = rd.find(f, p)) b = std::min(b, s->ns);
        if (a) {
          ++fams;
          held += a->ns <= b;
        }
      }
      std::ostringstream o;
      o << "rtri fast float is no slower than the fastest non-robust peer on typical: " << fmt("%.2f", fast->ns)
        << " ns (repeats " << fmt("%.2f", fast->ns_lo) << "–" << fmt("%.2f", fast->ns_hi) << ") against "
        << best->name << " " << fmt("%.2f", best->ns) << " ns (" << fmt("%.2f", best->ns_lo) << "–"
        << fmt("%.2f", best->ns_hi) << "), ratio " << fmt("%.2f", r) << "; it holds on " << held << " of "
        << fams << " families";
      out.push_back({o.str(), r <= 1.0});
    }
  }
  // 2. rtri exact float ≤ 1.3× rtri fast float on typical, zero misclassifications everywhere.
  if (fast && exact) {
    const double r = exact->ns / fast->ns;
    std::ostringstream o;
    o << "rtri exact float ≤ 1.3× rtri fast float on typical: ratio " << fmt("%.2f", r) << " ("
      << fmt("%.2f", exact->ns) << " ns against " << fmt("%.2f", fast->ns) << " ns)";
    out.push_back({o.str(), r <= 1.3});
    for (const char* prec : {"float", "double"})
      for (const char* mode : {"exact", "exact+unique"}) {
        const std::string label = std::string("rtri ") + mode + " " + prec;
        long wrong = 0, nonfinite = 0, n = 0;
        std::string where;
        for (const score& s : rd.scores) {
          // "rtri exact float", "rtri exact cull=back float", ... but not exact+unique for "exact".
          if (s.precision != prec || s.name.rfind(std::string("rtri ") + mode + " ", 0) != 0) continue;
          wrong += s.wrong();
          nonfinite += s.nonfinite;
          n += s.n;
          if (!s.correct()) where += " " + s.family + " (" + s.name + ")";
        }
        std::ostringstream p;
        p << label << ", every cull option, has zero misclassifications in every family: " << wrong
          << " misclassified, " << nonfinite << " non-finite outputs in " << n << " tests"
          << (where.empty() ? "" : "; errors in:" + where);
        out.push_back({p.str(), wrong == 0 && nonfinite == 0});
      }
  }
  // 3. CGAL Epick at least 20× slower than exact mode on typical; the ratio on every family.
  for (const char* prec : {"float", "double"}) {
    const score* c = rd.find("typical", std::string("CGAL Epick ") + prec);
    const score* e = rd.find("typical", std::string("rtri exact ") + prec);
    if (!c || !e) continue;
    std::ostringstream o;
    const double r = c->ns / e->ns;
    o << "rtri exact " << prec << " is at least 20× faster than CGAL Epick on typical: CGAL/exact = "
      << fmt("%.1f", r) << "; on every family:";
    for (const std::string& f : rd.families) {
      const score* cf = rd.find(f, std::string("CGAL Epick ") + prec);
      const score* ef = rd.find(f, std::string("rtri exact ") + prec);
      if (cf && ef) o << " " << f << " " << fmt("%.1f", cf->ns / ef->ns);
    }
    out.push_back({o.str(), r >= 20});
  }
  (void)cgal;
  return out;
}

/// Numbers from the run that explain a target's result: instruction counts, the cost of fast
/// mode's options (the diagnostic variants), exact mode's fallback rates.
void evidence(std::ostream& o, const report_data& rd) {
  const auto ns = [&](const std::string& f, const std::string& n) {
    const score* s = rd.find(f, n);
    return s ? fmt("%.2f ns", s->ns) + (s->instr >= 0 ? fmt(", %.0f instr", s->instr) : std::string()) : std::string("—");
  };
  o << "- typical, float, time and instructions per test: rtri fast " << ns("typical", "rtri fast float")
    << "; with reject_nonfinite=false " << ns("typical", "rtri fast reject_nonfinite=false float")
    << "; with epsilon=absolute " << ns("typical", "rtri fast epsilon=absolute float") << "; precomputed "
    << ns("typical", "rtri fast precomputed float") << "; MT1997 " << ns("typical", "MT1997 float")
    << "; Baldwin-Weber (precomputed) " << ns("typical", "Baldwin-Weber float") << "; glm+interval "
    << ns("typical", "glm+interval float") << "; Woop2013 " << ns("typical", "Woop2013 float") << ".\n";
  o << "- typical, float: rtri exact " << ns("typical", "rtri exact float") << "; CGAL Epick "
    << ns("typical", "CGAL Epick float") << ". typical, double: rtri exact " << ns("typical", "rtri exact double")
    << "; CGAL Epick " << ns("typical", "CGAL Epick double") << ".\n";
  for (const char* prec : {"float", "double"}) {
    o << "- rtri exact " << prec << ": exact fallback calls per test, by family:";
    for (const std::string& f : rd.families)
      if (const score* s = rd.find(f, std::string("rtri exact ") + prec))
        o << " " << f << " " << num(s->fallbacks);
    o << ".\n";
  }
}

// ---- The plot (gnuplot) ------------------------------------------------------------------------
const char* kind_color(const std::string& name) {
  static const std::pair<const char*, const char*> colors[] = {
      {"rtri fast precomputed", "#1f77b4"}, {"rtri fast", "#0033cc"},   {"rtri watertight", "#17becf"},
      {"rtri exact+unique", "#2ca02c"},     {"rtri exact", "#006400"},  {"MT1997", "#d62728"},
      {"Woop2013", "#ff7f0e"},              {"Baldwin-Weber", "#9467bd"}, {"glm+interval", "#8c564b"},
      {"glm", "#e377c2"},                   {"CGAL Epick", "#000000"}};
  for (const auto& c : colors)
    if (name.rfind(c.first, 0) == 0) return c.second;
  return "#7f7f7f";
}

/// Variants that often sit on their base configuration's point are drawn smaller, inside it.
const char* point_size(const std::string& name) {
  return name.rfind("rtri exact+unique", 0) == 0 || name.rfind("rtri fast precomputed", 0) == 0 ? "0.9" : "1.6";
}

bool write_plot(const report_data& rd, const settings& st, const std::string& prefix) {
  const std::string script = prefix + ".gp";
  std::ofstream g(script);
  if (!g) return false;
  const double floor_rate = 0.3 / double(st.cases), floor_ulp = 0.3;
  const auto panel_setup = [&](bool rate) {
    g << "set logscale xy\nset grid\nset xlabel 'ns per test'\n"
      << (rate ? "set ylabel 'misclassified (fraction)'\n" : "set ylabel 'max ulp error of t, u, v'\n")
      << "set format y '%.0e'\n";
    const double fl = rate ? floor_rate : floor_ulp;
    g << "set ytics add ('0' " << fl << ")\nset yrange [" << fl / 2 << ":*]\n";
  };
  for (int which = 0; which < 2; ++which) {
    const bool rate = which == 0;
    g << "set terminal pngcairo noenhanced size 1800,1350 font 'DejaVu Sans,9'\n"
      << "set output '" << prefix << (rate ? ".png" : "_ulp.png") << "'\n"
      << "set multiplot layout 3,4 title '"
      << (rate ? "misclassification rate against the exact oracle" : "max ulp error of t, u, v on common hits")
      << " vs time per test (filled: float, open: double; 0 drawn at the bottom line) — "
      << st.cases << " cases per family, " << st.command << "'\n";
    for (const std::string& f : rd.families) {
      g << "set title '" << f << "'\nunset key\n";
      panel_setup(rate);
      std::ostringstream plot, data;
      bool first = true;
      for (const std::string& name : rd.names) {
        const score* s = rd.find(f, name);
        if (!s || !s->tr.plot) continue;
        if (!rate && !s->tr.values) continue;
        double y = rate ? s->rate() : s->max_ulp();
        if (!rate && s->common == 0) continue;
        if (y <= 0) y = rate ? floor_rate : floor_ulp;
        plot << (first ? "plot " : ", ") << "'-' using 1:2 with points pt "
             << (s->precision == "float" ? 7 : 6) << " ps " << point_size(name) << " lc rgb '" << kind_color(name) << "' notitle";
        data << s->ns << " " << y << "\ne\n";
        first = false;
      }
      if (first) {
        g << "set label 1 'no hits that the contender and the oracle share' at graph 0.5, 0.5 center\n"
          << "set xrange [1:1000]\nplot 1e300 notitle\nset xrange [*:*]\nunset label 1\n";
      } else {
        g << plot.str() << "\n" << data.str();
      }
      g << "unset logscale\nset ytics autofreq\nset format y '% h'\nset yrange [*:*]\n";
    }
    // The key, in a panel of its own.
    g << "set title ''\nunset border\nunset tics\nunset xlabel\nunset ylabel\nunset grid\n"
      << "set key center center box\nset xrange [0:1]\nset yrange [0:1]\nplot ";
    bool first = true;
    for (const std::string& name : rd.names) {
      const score* s = rd.find("typical", name);
      if (!s || !s->tr.plot || s->precision != "float") continue;
      if (!rate && !s->tr.values) continue;
      g << (first ? "" : ", ") << "2 with points pt 7 ps " << point_size(name) << " lc rgb '" << kind_color(name) << "' title '"
        << name.substr(0, name.rfind(' ')) << "'";
      first = false;
    }
    g << ", 2 with points pt 7 ps 1.6 lc rgb '#7f7f7f' title 'float (filled)', 2 with points pt 6 ps 1.6 lc rgb "
         "'#7f7f7f' title 'double (open)'";
    g << "\nset border\nset tics\nset xrange [*:*]\nset yrange [*:*]\nunset multiplot\n";
  }
  g.close();
  const std::string cmd = "gnuplot '" + script + "'";
  const int rc = std::system(cmd.c_str());
  std::remove(script.c_str());
  return rc == 0;
}

// ---- The Markdown report -----------------------------------------------------------------------
std::string md_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|') o += "\\|";
    else o += c;
  }
  return o;
}

void write_report(std::ostream& o, const report_data& rd, const settings& st, const std::string& date,
                  double seconds, bool have_instr, const std::string& plot_rel) {
  o << "# Error against run time: rtri and its peers\n\n"
    << "Generated by `" << st.command << "` (bench/report/report.cpp); every number below comes from that one run.\n"
    << "Regenerate: `bash scripts/main.sh` (quick size) or `bash scripts/main.sh --full`.\n\n"
    << "| | |\n|---|---|\n"
    << "| date (UTC) | " << date << " |\n"
    << "| compiler | " << rtri_test::compiler_name() << " |\n"
    << "| build | " << RTRI_REPORT_BUILD_TYPE << ", flags `" << RTRI_REPORT_FLAGS
    << "` (CGAL's translation unit: -O2) |\n"
    << "| machine | " << read_first_line("/proc/cpuinfo", "model name") << ", " << sysconf(_SC_NPROCESSORS_ONLN)
    << " online CPUs (nproc); load average at the start: " << read_first_line("/proc/loadavg", "") << " |\n"
    << "| size | " << st.cases << " cases per family and precision" << (st.full ? " (--full)" : (st.cases == settings{}.cases ? " (quick default)" : ""))
    << ", seed " << st.seed << "; timing: on the first " << std::min(st.cases, st.time_cases)
    << " cases of each sample, median of " << st.repeats << " round-robin repeats of ≥ "
    << st.min_time_ms << " ms each; errors: on all cases; instructions: " << (have_instr ? std::to_string(st.instr_cases) + " cases under callgrind" : std::string("not measured"))
    << " |\n"
    << "| run time | " << static_cast<int>(seconds) << " s (generation, oracle, timing, callgrind) |\n\n";

  o << "## Targets\n\n";
  for (const target_line& t : targets(rd)) o << "- **" << (t.met ? "met" : "MISSED") << "**: " << t.text << ".\n";
  o << "\nEvidence from the same run, for reading the targets:\n\n";
  evidence(o, rd);
  o << "\n";

  o << "## Summary (cull::none configurations)\n\n";
  summary_table(o, rd);
  o << "\nThe ratio is the time per test divided by rtri fast float's on the same family in the same run "
       "(for double contenders too: their inputs are the double samples of the same family). "
       "\"Misclassified\" counts false hits and false misses against the exact oracle; for edges::unique, "
       "exact ties are not counted (see the notes); for CGAL, rays in the triangle's plane are not counted.\n\n";

  if (!plot_rel.empty())
    o << "## Plots\n\n![misclassification rate against time](" << plot_rel << ".png)\n\n"
      << "![max ulp error against time](" << plot_rel << "_ulp.png)\n\n";

  o << "## Stability: stiff and extreme families\n\n"
    << "For each family other than typical: the contenders that stay correct (no misclassification and no NaN "
       "or Inf in a reported hit, in every case of the sample), and how far the others fail. One failing input "
       "per failing contender follows each table, as hex floats with decimals. Only the cull::none configurations "
       "are listed here; the full tables below have every cull option.\n\n";
  for (const std::string& f : rd.families) {
    if (f == "typical") continue;
    std::string ok;
    std::vector<const score*> bad;
    for (const std::string& name : rd.names) {
      const score* s = rd.find(f, name);
      if (!s || !s->tr.plot) continue;
      if (s->correct())
        ok += (ok.empty() ? "" : ", ") + name;
      else
        bad.push_back(s);
    }
    o << "### " << f << "\n\nCorrect: " << (ok.empty() ? "none" : ok) << ".\n\n";
    if (bad.empty()) continue;
    o << "| contender | false hits | false misses | misclassified | NaN/Inf hits | max ulp t / u / v |\n"
         "|---|---:|---:|---:|---:|---|\n";
    for (const score* s : bad)
      o << "| " << s->name << " | " << s->false_hits << " | " << s->false_misses << " | " << pct(s->wrong(), s->n)
        << " | " << s->nonfinite << " | "
        << (s->tr.values && s->common ? num(s->t.max) + " / " + num(s->u.max) + " / " + num(s->v.max) : "—")
        << " |\n";
    o << "\n";
    for (const score* s : bad)
      o << "<details><summary>" << s->name << ": an input it gets wrong</summary>\n\n```\n" << s->example
        << "\n```\n</details>\n\n";
  }

  o << "## Every contender on every family\n\n"
    << "ns/test: median (min–max over the repeats). ulp columns: max / median over the hits that the contender "
       "and the oracle both report, against the correctly rounded exact value (number of representable values "
       "between them); an exact value of 0 is not measured in ulps (ulp(0) is the smallest subnormal) but "
       "counted in \"exact 0 missed\". \"fallbacks\": rtri exact mode's slow-path calls per test.\n\n";
  for (const std::string& f : rd.families) {
    o << "### " << f << "\n\n"
      << "| contender | ns/test | ratio | instr/test | exact hits | false hits | false misses | t ulp | u ulp | v ulp | "
         "NaN/Inf hits | exact 0 missed | other |\n"
         "|---|---:|---:|---:|---:|---:|---:|---|---|---|---:|---:|---|\n";
    for (const std::string& name : rd.names) {
      const score* s = rd.find(f, name);
      if (!s) continue;
      std::string other;
      if (s->fallbacks >= 0) other += "fallbacks " + num(s->fallbacks);
      if (s->tr.unique) other += (other.empty() ? "" : "; ") + std::string("ties broken ") + std::to_string(s->ties);
      if (s->tr.ray_only)
        other += "in-plane hits " + std::to_string(s->coplanar) + "; filtered " + std::to_string(s->filtered);
      o << "| " << md_escape(s->name) << " | " << fmt("%.2f", s->ns) << " (" << fmt("%.2f", s->ns_lo) << "–"
        << fmt("%.2f", s->ns_hi) << ") | " << fmt("%.2f", s->ratio) << " | "
        << (s->instr >= 0 ? fmt("%.0f", s->instr) : "—") << " | " << s->ref_hits << " | " << s->false_hits
        << " | " << s->false_misses << " | " << ulps(s->t, s->tr.values, s->common) << " | "
        << ulps(s->u, s->tr.values, s->common) << " | " << ulps(s->v, s->tr.values, s->common) << " | "
        << s->nonfinite << " | " << (s->tr.values ? std::to_string(s->zero_missed) : "—") << " | " << other
        << " |\n";
    }
    o << "\n";
  }

  o << "## How the contenders are called and scored\n\n"
    << "- **Inputs**: the families of tests/property/generators.hpp (the property suite's), drawn once with fixed "
       "seeds; every contender reads the same arrays. Float and double have their own samples.\n"
    << "- **Oracle**: tests/oracle/rtri_oracle.hpp `decide()`, exact rational arithmetic, once per case. The triangle "
       "and the interval [tmin, tmax] are closed; det = 0, degenerate triangles and NaN/Inf input are misses. "
       "Decisions under cull::back/front are the cull::none decision and the sign of the exact det.\n"
    << "- **rtri**: `rtri::intersect<Options>(ray, v0, v1, v2)` for fast (epsilon::relative), watertight, exact and "
       "exact with edges::unique, each with cull none/back/front; `rtri fast precomputed` is "
       "`rtri::intersect(ray, rtri::precompute(v0, v1, v2))` with the triangles precomputed before timing.\n"
    << "- **rtri fast reject_nonfinite=false**, **rtri fast epsilon=absolute**: fast mode with one option "
       "changed, to show what each costs; in the full tables only.\n"
    << "- **MT1997**: tests/tools/mt1997.hpp, Möller–Trumbore 1997 with |det| > 1e-6 and the caller's t > 1e-6, "
       "tmin ≤ t ≤ tmax.\n"
    << "- **Woop2013**: bench/report/peers.hpp, the watertight test of Woop, Benthin, Wald (JCGT 2013) in T with the "
       "paper's double recomputation of the edge functions when one is 0 (float), and pbrt's conservative t > δt; "
       "t ≥ tmin tested on the computed t.\n"
    << "- **Baldwin-Weber**: bench/report/peers.hpp, JCGT 2016, the per-triangle transform precomputed in T before "
       "timing (its cost is not in the time per test, as for rtri fast precomputed).\n"
    << "- **glm**: `glm::intersectRayTriangle` of GLM 0.9.9.8 (Debian 12) as users call it: it tests "
       "|det| > numeric_limits<T>::epsilon() (absolute) and does not test t, so hits behind the origin and beyond "
       "tmax are reported (false hits); baryPosition is (weight of v1, weight of v2), divided by det in this "
       "version. **glm+interval** adds the caller's tmin ≤ t ≤ tmax.\n"
    << "- **CGAL Epick**: `CGAL::do_intersect(Ray_3, Triangle_3)` with the Exact_predicates_inexact_constructions "
       "kernel of CGAL 5.5 (bench/report/cgal_contender.cpp), decision only. Ray_3 has no interval, so it is scored "
       "against the exact decision on [0, +inf). Ray_3(S, D) stores the rounded point S + D (an inexact "
       "construction): decisions that change because of it are counted as CGAL's errors, as a user would see them. "
       "Degenerate triangles, zero directions and non-finite coordinates violate its preconditions; they are "
       "filtered out before the call with CGAL's exact predicates (counted as \"filtered\", reported as misses, "
       "which is the oracle's answer) and the filter is part of the timed call. A ray lying in the triangle's plane "
       "and touching it intersects it for CGAL and not for the oracle (det = 0): counted as \"in-plane hits\", "
       "not as errors. Float input is converted to double exactly.\n"
    << "- **edges::unique** breaks exact ties (the hit point exactly on an edge line) by a symbolic perturbation, so "
       "on such cases it may differ from the closed-triangle oracle by design; those are counted as \"ties broken\", "
       "not as errors. Every other difference is an error.\n"
    << "- **Time per test**: each contender's batch loop over the first " << std::min(st.cases, st.time_cases)
    << " cases of the family (so that the arrays stay in the cache; it stores its result per case); the "
       "median over round-robin repeats. The machine is shared (2 cores), so single ratios carry a few percent of "
       "noise: the min–max columns show the spread. Every pass takes the cases in the same order, so the branch "
       "predictor learns much of the sequence of outcomes: these times are those of well-predicted branches, which "
       "favours contenders with many data-dependent branches. `bench/kernels_bench --order varied` measures rtri's "
       "modes with outcomes it cannot learn as well (docs/robustness.md § 1.2).\n"
    << "- **Instructions per test**: valgrind --tool=callgrind on the same binary (built with -march=x86-64-v3), "
       "counters zeroed and dumped around each contender's loop (client requests), on the first "
       << st.instr_cases << " cases of each sample. (Valgrind runs SSE arithmetic in round-to-nearest "
       "only, which affects CGAL's interval filter under callgrind: its counts are indicative.)\n\n";
}

// ---- main --------------------------------------------------------------------------------------
int usage() {
  std::cerr << "usage: rtri_report [--full] [--cases N] [--time-cases N] [--instr-cases N] [--repeats R] [--min-time MS]\n"
               "                   [--seed S] [--out FILE.md] [--plot PREFIX] [--no-instructions] [--no-plot]\n"
               "                   [--command TEXT] [--require-correct \"name,name\"] [--require-output FILE]\n";
  return 2;
}

std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> v;
  std::string cur;
  for (char ch : s) {
    if (ch == c) {
      if (!cur.empty()) v.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) v.push_back(cur);
  return v;
}

template <class T>
void run_precision(const settings& st, report_data& rd, int& step, int steps) {
  auto fams = make_families<T>(st.cases, st.seed);
  auto cs = contenders<T>();
  for (auto& fs : fams) {
    const auto t0 = std::chrono::steady_clock::now();
    fs.truths.reserve(fs.data.size());
    for (std::size_t i = 0; i < fs.data.size(); ++i)
      fs.truths.push_back(ask_oracle(fs.data.rays[i], &fs.data.verts[3 * i]));
    const auto t1 = std::chrono::steady_clock::now();
    time_family(cs, fs, st, rd.scores);
    const auto t2 = std::chrono::steady_clock::now();
    ++step;
    std::fprintf(stderr, "[%2d/%d] %-6s %-14s oracle %5.1f s, timing and scoring %5.1f s\n", step, steps,
                 rtri_test::precision_name<T>(), fs.data.name.c_str(),
                 std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
    if (std::find(rd.families.begin(), rd.families.end(), fs.data.name) == rd.families.end())
      rd.families.push_back(fs.data.name);
  }
  for (const auto& c : cs) rd.names.push_back(c.name);
}

}  // namespace

int main(int argc, char** argv) {
  settings st;
  bool cases_set = false, instr_set = false, repeats_set = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--full") st.full = true;
    else if (a == "--cases") st.cases = std::strtoull(value().c_str(), nullptr, 10), cases_set = true;
    else if (a == "--instr-cases") st.instr_cases = std::strtoull(value().c_str(), nullptr, 10), instr_set = true;
    else if (a == "--time-cases") st.time_cases = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--repeats") st.repeats = std::atoi(value().c_str()), repeats_set = true;
    else if (a == "--min-time") st.min_time_ms = std::strtod(value().c_str(), nullptr);
    else if (a == "--seed") st.seed = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--out") st.out = value();
    else if (a == "--plot") st.plot = value();
    else if (a == "--no-instructions") st.instructions = false;
    else if (a == "--no-plot") st.do_plot = false;
    else if (a == "--command") st.command = value();
    else if (a == "--require-correct") st.require_correct = split(value(), ',');
    else if (a == "--require-output") st.require_output = value();
    else if (a == "--instructions-child") st.instr_child = value();
    else if (a == "--help" || a == "-h") return usage(), 0;
    else return usage();
  }
  if (st.full) {
    if (!cases_set) st.cases = 100000;
    if (!instr_set) st.instr_cases = 2000;
    if (!repeats_set) st.repeats = 11;
  }
  if (st.cases == 0 || st.repeats < 1 || st.instr_cases == 0 || st.time_cases == 0) return usage();

  if (!st.instr_child.empty()) {  // under callgrind: run the contenders, write the dump keys
    std::vector<std::string> keys;
    instr_child_run<float>(st.instr_cases, st.seed, keys);
    instr_child_run<double>(st.instr_cases, st.seed, keys);
    std::ofstream k(st.instr_child);
    for (const auto& s : keys) k << s << "\n";
    return 0;
  }

  const auto start = std::chrono::steady_clock::now();
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
  std::fprintf(stderr, "rtri_report: %zu cases per family and precision, %d repeats, seed %llu\n", st.cases,
               st.repeats, static_cast<unsigned long long>(st.seed));

  report_data rd;
  int step = 0;
  const int steps = 2 * static_cast<int>(rtri_test::families<float>().size());
  run_precision<float>(st, rd, step, steps);
  run_precision<double>(st, rd, step, steps);

  // Ratios to rtri fast float on the same family.
  for (score& s : rd.scores) {
    const score* ref = rd.find(s.family, "rtri fast float");
    s.ratio = ref && ref->ns > 0 ? s.ns / ref->ns : 0;
  }

  bool have_instr = false;
  if (st.instructions) {
    char self[4096];
    const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
    if (len > 0) {
      self[len] = '\0';
      const auto ipt = count_instructions(st, self);
      for (score& s : rd.scores) {
        const auto it = ipt.find(instr_key(s.family, s.name));
        if (it != ipt.end()) s.instr = it->second, have_instr = true;
      }
    }
  }

  std::string plot_rel;
  if (st.do_plot && !st.plot.empty()) {
    if (write_plot(rd, st, st.plot)) {
      // The Markdown refers to the images relative to the report's folder.
      std::string dir = st.out.substr(0, st.out.find_last_of('/') + 1);
      plot_rel = st.plot.rfind(dir, 0) == 0 ? st.plot.substr(dir.size()) : st.plot;
      std::fprintf(stderr, "plot: %s.png, %s_ulp.png\n", st.plot.c_str(), st.plot.c_str());
    } else {
      std::fprintf(stderr, "plot: gnuplot failed or is missing; no plot\n");
    }
  }

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!st.out.empty()) {
    std::ofstream f(st.out);
    if (!f) {
      std::cerr << "rtri_report: cannot write " << st.out << "\n";
      return 1;
    }
    write_report(f, rd, st, date, seconds, have_instr, plot_rel);
    std::fprintf(stderr, "report: %s\n", st.out.c_str());
  }

  std::cout << "\nSummary (" << st.cases << " cases per family and precision; ns/test on typical):\n\n";
  summary_table(std::cout, rd);
  std::cout << "\nTargets:\n";
  for (const target_line& t : targets(rd)) std::cout << "  [" << (t.met ? "met" : "MISSED") << "] " << t.text << "\n";

  int status = 0;
  for (const std::string& name : st.require_correct) {
    bool found = false;
    for (const score& s : rd.scores) {
      if (s.name != name) continue;
      found = true;
      if (!s.correct()) {
        std::cerr << "require-correct: " << name << " fails on " << s.family << ": " << s.false_hits
                  << " false hits, " << s.false_misses << " false misses, " << s.nonfinite
                  << " non-finite outputs; for example\n"
                  << s.example << "\n";
        status = 1;
      }
    }
    if (!found) {
      std::cerr << "require-correct: no contender named '" << name << "'\n";
      status = 1;
    }
  }
  if (!st.require_output.empty()) {
    std::ifstream in(st.require_output);
    std::stringstream b;
    b << in.rdbuf();
    const std::string text = b.str();
    long rows = 0;
    for (std::size_t p = text.find("\n| rtri "); p != std::string::npos; p = text.find("\n| rtri ", p + 1)) ++rows;
    if (text.find("| contender | ns/test typical |") == std::string::npos || rows < 10) {
      std::cerr << "require-output: " << st.require_output << " lacks the summary table\n";
      status = 1;
    }
  }
  return status;
}
