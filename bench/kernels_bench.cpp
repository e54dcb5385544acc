// Speed of rtri's modes on the property suite's input families, side by side in one run.
//
// Each benchmark runs one kernel over the same N pre-generated cases of a family (the
// generators of tests/property/generators.hpp, fixed seed). The table printed at the end gives
// ns per test and the ratio to fast float with default options on the same family in the same
// order, all from this run; and, for exact mode, how often the exact fallback ran. Beside rtri's
// modes runs mt_branchfree (bench/mt_branchfree.hpp), Möller–Trumbore arithmetic with no branch
// at all, as a reference that no branch predictor helps or hinders.
//   bench/kernels_bench [--cases N] [--order varied|fixed|coherent|all] [google-benchmark flags]
// N (default 4096) must be a power of two. --order: see `enum class order` below (default varied).
// The typical family also runs split into its misses and its hits (typical_misses, typical_hits:
// bench/subsets.hpp); the exit status is 1 when exact mode does not hit every case of the one and
// none of the other.
static long g_fallbacks = 0;
#define RTRI_FALLBACK_COUNTER g_fallbacks
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "generators.hpp"
#include "mt_branchfree.hpp"
#include "rtri.hpp"
#include "subsets.hpp"

namespace {

using rtri_bench::exact;  // the kernel that chooses the subsets
struct exact_unique : exact {
  static constexpr rtri::edges edges = rtri::edges::unique;
};
struct watertight : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::watertight;
};
// Shadow and any-hit rays: the decision only.
struct fast_shadow : rtri::defaults {
  static constexpr bool barycentrics = false;
};
struct exact_shadow : exact {
  static constexpr bool barycentrics = false;
};

std::size_t g_cases = 4096;

using rtri_bench::subset;
using rtri_bench::subset_suffix;

// The cases of a family or of its subset (bench/subsets.hpp), drawn once per run.
template <class T>
const std::vector<rtri_test::tri_case<T>>& cases(const rtri_test::family<T>& f, subset s) {
  static std::map<std::string, std::vector<rtri_test::tri_case<T>>> cache;
  auto& v = cache[std::string(f.name) + subset_suffix(s)];
  if (v.empty()) v = rtri_bench::subset_cases(f, s, g_cases);
  return v;
}

struct row {
  double ns = 0;
  double fallback_rate = -1;
  double hit_rate = -1;
};
std::map<std::string, row> g_rows;  // key: family/precision/kernel/order

// The order of the tests within a pass. A pass is one sweep over the N cases; in varied and
// fixed order it takes them in the order i_j = (c + a·j) mod N (N a power of two, a odd: a
// permutation).
//   varied (default): (a, c) change from pass to pass, through 64 pairs. The case set is the same
//     and stays in the L2 cache, but the sequence of outcomes does not repeat for 64 passes, so the
//     branch predictor cannot learn it: as on a renderer's stream of rays, where no sequence of
//     thousands of tests comes back in the same order.
//   fixed: a = 1, c = 0 on every pass, the same sequence each time. A predictor with a long
//     history learns much of a sequence of 4096 outcomes (docs/robustness.md § 1.2 measures how
//     much), which favours kernels with many data-dependent branches; kept to show that regime.
//   coherent: the cases in groups of G = min(32, N) consecutive ones; a pass takes the groups in
//     an order that changes from pass to pass (as varied does with the cases), and runs each
//     group k_coherent_repeats = 8 times in a row before the next. A short sequence that comes
//     back at once is what neighbouring coherent rays give (each meets the same few triangles in
//     the same way as the ray before), which a predictor can learn from the repeats without a
//     memory of thousands of outcomes. Repeating the same cases, rather than moving each ray a
//     little, keeps every family's cases as they are (a moved boundary ray is no longer on the
//     boundary). A pass is 8N tests. With N ≤ 32 there is one group: fixed order, 8 times.
//   all: every benchmark in each of the three orders, in one run (with
//     --benchmark_enable_random_interleaving=true the repetitions of all of them are interleaved,
//     so that the three orders see the same changes of a shared machine's speed).
enum class order { varied, fixed, coherent };
constexpr const char* order_name(order o) {
  return o == order::varied ? "varied" : o == order::fixed ? "fixed" : "coherent";
}
std::vector<order> g_orders{order::varied};
constexpr std::size_t k_coherent_repeats = 8;

std::size_t tests_per_pass(order o) {
  return o == order::coherent ? k_coherent_repeats * g_cases : g_cases;
}

struct rtri_kernel {
  template <class O, class T>
  static rtri::hit<T> run(const rtri_test::tri_case<T>& c) noexcept {
    return rtri::intersect<O>(c.r, c.v0, c.v1, c.v2);
  }
};
struct mt_kernel {
  template <class O, class T>
  static rtri::hit<T> run(const rtri_test::tri_case<T>& c) noexcept {
    return rtri_bench::mt_branchfree(c.r, c.v0, c.v1, c.v2);
  }
};

template <class K, class O, class T>
void run_kernel(benchmark::State& state, const rtri_test::family<T>* f, subset s, order o) {
  const auto& cs = cases(*f, s);
  const std::size_t n = cs.size(), mask = n - 1;
  long hits = 0;
  const long before = g_fallbacks;
  std::size_t pass = 0;
  auto test = [&](std::size_t i) {
    const rtri::hit<T> h = K::template run<O, T>(cs[i]);
    hits += h.hit;
    benchmark::DoNotOptimize(h);
  };
  for (auto _ : state) {
    const std::size_t k = pass++ % 64;
    if (o == order::coherent) {
      const std::size_t g = n < 32 ? n : 32, groups = n / g, gmask = groups - 1;
      const std::size_t a = 2 * ((k * 2654435761u) % (groups > 1 ? groups / 2 : 1)) + 1;
      std::size_t j = k * 977;
      for (std::size_t q = 0; q < groups; ++q, j += a) {
        const std::size_t first = (j & gmask) * g;
        for (std::size_t rep = 0; rep < k_coherent_repeats; ++rep) {
          for (std::size_t i = first; i < first + g; ++i) test(i);
        }
      }
    } else {
      const bool fixed = o == order::fixed;
      const std::size_t a = fixed ? 1 : 2 * ((k * 2654435761u) % (n / 2)) + 1;
      std::size_t i = fixed ? 0 : k * 977;
      for (std::size_t j = 0; j < n; ++j, i += a) test(i & mask);
    }
  }
  benchmark::DoNotOptimize(hits);
  const double per_pass = double(tests_per_pass(o));
  const double tests = double(state.iterations()) * per_pass;
  state.counters["fallback_rate"] = double(g_fallbacks - before) / tests;
  state.counters["hit_rate"] = double(hits) / tests;
  state.counters["tests_per_pass"] = per_pass;
}

// Benchmark names: family/precision/kernel/order; the typical family also as typical_hits and
// typical_misses (bench/subsets.hpp).
template <class T>
void register_all() {
  for (const auto& f : rtri_test::families<T>()) {
    const rtri_test::family<T>* fp = &f;
    std::vector<subset> subsets{subset::all};
    if (std::strcmp(f.name, "typical") == 0) subsets = {subset::all, subset::hits, subset::misses};
    for (const subset s : subsets) {
      const std::string base = std::string(f.name) + subset_suffix(s) + "/" +
                               rtri_test::precision_name<T>() + "/";
      for (const order o : g_orders) {
        auto add = [&](const char* kernel,
                       void (*fn)(benchmark::State&, const rtri_test::family<T>*, subset, order)) {
          benchmark::RegisterBenchmark((base + kernel + "/" + order_name(o)).c_str(),
                                       [fn, fp, s, o](benchmark::State& st) { fn(st, fp, s, o); });
        };
        add("fast", run_kernel<rtri_kernel, rtri::defaults, T>);
        add("exact", run_kernel<rtri_kernel, exact, T>);
        add("exact_unique", run_kernel<rtri_kernel, exact_unique, T>);
        add("watertight", run_kernel<rtri_kernel, watertight, T>);
        add("fast_shadow", run_kernel<rtri_kernel, fast_shadow, T>);
        add("exact_shadow", run_kernel<rtri_kernel, exact_shadow, T>);
        add("mt_branchfree", run_kernel<mt_kernel, rtri::defaults, T>);
      }
    }
  }
}

class table_reporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Aggregate || r.aggregate_name != "median") {
        if (r.run_type == Run::RT_Aggregate) continue;
      }
      // A run without the counter (one that was skipped with an error) gets no row.
      const auto per_pass = r.counters.find("tests_per_pass");
      if (per_pass == r.counters.end() || per_pass->second.value <= 0) continue;
      // With repetitions the median aggregate overwrites the individual runs.
      row& w = g_rows[r.run_name.function_name];
      w.ns = r.GetAdjustedRealTime() / per_pass->second.value;
      auto it = r.counters.find("fallback_rate");
      if (it != r.counters.end()) w.fallback_rate = it->second.value;
      it = r.counters.find("hit_rate");
      if (it != r.counters.end()) w.hit_rate = it->second.value;
    }
  }
};

struct name_parts {
  std::string fam, prec, kern, ord;
};
name_parts split(const std::string& name) {
  name_parts p;
  std::size_t a = name.find('/'), b = name.find('/', a + 1), c = name.rfind('/');
  p.fam = name.substr(0, a);
  p.prec = name.substr(a + 1, b - a - 1);
  p.kern = name.substr(b + 1, c - b - 1);
  p.ord = name.substr(c + 1);
  return p;
}

void print_table() {
  std::printf("\n| family | precision | kernel | order | ns/test | ratio to fast float | exact fallbacks per test |\n");
  std::printf("|---|---|---|---|---:|---:|---:|\n");
  for (const auto& [name, w] : g_rows) {
    const name_parts p = split(name);
    const auto ref = g_rows.find(p.fam + "/float/fast/" + p.ord);
    const double ratio = ref != g_rows.end() && ref->second.ns > 0 ? w.ns / ref->second.ns : 0;
    char fb[32] = "-";
    if (p.kern.compare(0, 5, "exact") == 0) std::snprintf(fb, sizeof fb, "%.2e", w.fallback_rate);
    std::printf("| %s | %s | %s | %s | %.2f | %.2f | %s |\n", p.fam.c_str(), p.prec.c_str(),
                p.kern.c_str(), p.ord.c_str(), w.ns, ratio, fb);
  }
  // The worst family of each robust kernel, against fast float on that family, in each order.
  std::map<std::string, std::pair<double, std::string>> worst;
  for (const auto& [name, w] : g_rows) {
    const name_parts p = split(name);
    const auto ref = g_rows.find(p.fam + "/float/fast/" + p.ord);
    // A family's hits or misses (typical_hits, typical_misses) are parts of it, not families.
    if (ref == g_rows.end() || ref->second.ns <= 0 || p.kern.find("fast") != std::string::npos ||
        p.kern == "mt_branchfree" || rtri_bench::subset_of(p.fam) != subset::all)
      continue;
    const double ratio = w.ns / ref->second.ns;
    auto& slot = worst[p.prec + "/" + p.kern + "/" + p.ord];
    if (ratio > slot.first) slot = {ratio, p.fam};
  }
  std::printf("\n| kernel | order | worst family | ratio to fast float there |\n|---|---|---|---:|\n");
  for (const auto& [k, v] : worst) {
    const std::size_t c = k.rfind('/');
    std::printf("| %s | %s | %s | %.2f |\n", k.substr(0, c).c_str(), k.substr(c + 1).c_str(),
                v.second.c_str(), v.first);
  }
}

// The subsets hold what they claim: exact mode (the kernel that chose them) hits every case of
// typical_hits and none of typical_misses, in every order and precision. Returns the number of
// rows that do not.
int check_subsets() {
  int bad = 0;
  for (const auto& [name, w] : g_rows) {
    const name_parts p = split(name);
    const subset s = rtri_bench::subset_of(p.fam);
    if (s == subset::all || (p.kern != "exact" && p.kern != "exact_shadow")) continue;
    if (w.hit_rate != (s == subset::hits ? 1.0 : 0.0)) {
      std::fprintf(stderr, "kernels_bench: %s has hit_rate %g\n", name.c_str(), w.hit_rate);
      ++bad;
    }
  }
  return bad;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--cases") == 0 && i + 1 < argc) {
      g_cases = std::strtoul(argv[++i], nullptr, 10);
      if (g_cases < 2 || (g_cases & (g_cases - 1)) != 0) {
        std::fprintf(stderr, "kernels_bench: --cases must be a power of two, at least 2\n");
        return 2;
      }
    } else if (std::strcmp(argv[i], "--order") == 0 && i + 1 < argc) {
      const char* o = argv[++i];
      if (std::strcmp(o, "varied") == 0) {
        g_orders = {order::varied};
      } else if (std::strcmp(o, "fixed") == 0) {
        g_orders = {order::fixed};
      } else if (std::strcmp(o, "coherent") == 0) {
        g_orders = {order::coherent};
      } else if (std::strcmp(o, "all") == 0) {
        g_orders = {order::varied, order::fixed, order::coherent};
      } else {
        std::fprintf(stderr, "kernels_bench: --order takes varied, fixed, coherent or all\n");
        return 2;
      }
    } else {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  register_all<float>();
  register_all<double>();
  benchmark::Initialize(&n, args.data());
  table_reporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  print_table();
  benchmark::Shutdown();
  return check_subsets() == 0 ? 0 : 1;
}
