// Speed of rtri's modes on the property suite's input families, side by side in one run.
//
// Each benchmark runs one kernel over the same N pre-generated cases of a family (the
// generators of tests/property/generators.hpp, fixed seed). The table printed at the end gives
// ns per test and the ratio to fast float with default options on the same family, all from this
// run; and, for exact mode, how often the exact fallback ran.
//   bench/kernels_bench [--cases N] [--order varied|fixed] [google-benchmark flags]
// N (default 4096) must be a power of two. --order: see g_fixed_order below (default varied).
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
#include "rtri.hpp"

namespace {

struct exact : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::exact;
};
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

template <class T>
const std::vector<rtri_test::tri_case<T>>& cases(const rtri_test::family<T>& f) {
  static std::map<std::string, std::vector<rtri_test::tri_case<T>>> cache;
  auto& v = cache[f.name];
  if (v.empty()) v = rtri_test::sample(f, g_cases, 20261213);
  return v;
}

struct row {
  double ns = 0;
  double fallback_rate = -1;
};
std::map<std::string, row> g_rows;  // key: family/precision/kernel

// The order of the tests within a pass. A pass is one sweep over the N cases; every pass takes
// them in the order i_j = (c + a·j) mod N (N a power of two, a odd: a permutation).
//   varied (default): (a, c) change from pass to pass, through 64 pairs. The case set is the same
//     and stays in the L2 cache, but the sequence of outcomes does not repeat for 64 passes, so the
//     branch predictor cannot learn it: as on a renderer's stream of rays, where no sequence of
//     thousands of tests comes back in the same order.
//   fixed: a = 1, c = 0 on every pass, the same sequence each time. A predictor with a long
//     history learns much of a sequence of 4096 outcomes (docs/robustness.md § 1.2 measures how
//     much), which favours kernels with many data-dependent branches; kept to show that regime.
bool g_fixed_order = false;

template <class O, class T>
void run_kernel(benchmark::State& state, const rtri_test::family<T>* f, const char* kernel) {
  const auto& cs = cases(*f);
  const std::size_t n = cs.size(), mask = n - 1;
  long hits = 0;
  const long before = g_fallbacks;
  std::size_t pass = 0;
  for (auto _ : state) {
    const std::size_t k = pass++ % 64;
    const std::size_t a = g_fixed_order ? 1 : 2 * ((k * 2654435761u) % (n / 2)) + 1;
    std::size_t i = g_fixed_order ? 0 : k * 977;
    for (std::size_t j = 0; j < n; ++j, i += a) {
      const auto& c = cs[i & mask];
      const rtri::hit<T> h = rtri::intersect<O>(c.r, c.v0, c.v1, c.v2);
      hits += h.hit;
      benchmark::DoNotOptimize(h);
    }
  }
  benchmark::DoNotOptimize(hits);
  const double tests = double(state.iterations()) * double(cs.size());
  state.counters["fallback_rate"] = double(g_fallbacks - before) / tests;
  state.counters["hit_rate"] = double(hits) / tests;
  (void)kernel;
}

template <class T>
void register_all() {
  for (const auto& f : rtri_test::families<T>()) {
    const std::string base = std::string(f.name) + "/" + rtri_test::precision_name<T>() + "/";
    benchmark::RegisterBenchmark((base + "fast").c_str(), run_kernel<rtri::defaults, T>, &f, "fast");
    benchmark::RegisterBenchmark((base + "exact").c_str(), run_kernel<exact, T>, &f, "exact");
    benchmark::RegisterBenchmark((base + "exact_unique").c_str(), run_kernel<exact_unique, T>, &f,
                                 "exact_unique");
    benchmark::RegisterBenchmark((base + "watertight").c_str(), run_kernel<watertight, T>, &f,
                                 "watertight");
    benchmark::RegisterBenchmark((base + "fast_shadow").c_str(), run_kernel<fast_shadow, T>, &f,
                                 "fast_shadow");
    benchmark::RegisterBenchmark((base + "exact_shadow").c_str(), run_kernel<exact_shadow, T>, &f,
                                 "exact_shadow");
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
      row& w = g_rows[r.run_name.function_name];
      // With repetitions the median aggregate overwrites the individual runs.
      w.ns = r.GetAdjustedRealTime() / double(g_cases);
      auto it = r.counters.find("fallback_rate");
      if (it != r.counters.end()) w.fallback_rate = it->second.value;
    }
  }
};

void print_table() {
  std::printf("\n| family | precision | kernel | ns/test | ratio to fast float | exact fallbacks per test |\n");
  std::printf("|---|---|---|---:|---:|---:|\n");
  for (const auto& [name, w] : g_rows) {
    const std::string fam = name.substr(0, name.find('/'));
    const std::string rest = name.substr(name.find('/') + 1);
    const std::string prec = rest.substr(0, rest.find('/'));
    const std::string kern = rest.substr(rest.find('/') + 1);
    const auto ref = g_rows.find(fam + "/float/fast");
    const double ratio = ref != g_rows.end() && ref->second.ns > 0 ? w.ns / ref->second.ns : 0;
    char fb[32] = "-";
    if (kern.compare(0, 5, "exact") == 0) std::snprintf(fb, sizeof fb, "%.2e", w.fallback_rate);
    std::printf("| %s | %s | %s | %.2f | %.2f | %s |\n", fam.c_str(), prec.c_str(), kern.c_str(),
                w.ns, ratio, fb);
  }
  // The worst family of each robust kernel, against fast float on that family.
  std::map<std::string, std::pair<double, std::string>> worst;
  for (const auto& [name, w] : g_rows) {
    const std::string fam = name.substr(0, name.find('/'));
    const std::string rest = name.substr(name.find('/') + 1);
    const auto ref = g_rows.find(fam + "/float/fast");
    if (ref == g_rows.end() || ref->second.ns <= 0 || rest.find("fast") != std::string::npos) continue;
    const double ratio = w.ns / ref->second.ns;
    auto& slot = worst[rest];
    if (ratio > slot.first) slot = {ratio, fam};
  }
  std::printf("\n| kernel | worst family | ratio to fast float there |\n|---|---|---:|\n");
  for (const auto& [k, v] : worst) std::printf("| %s | %s | %.2f |\n", k.c_str(), v.second.c_str(), v.first);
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
      if (std::strcmp(o, "fixed") != 0 && std::strcmp(o, "varied") != 0) {
        std::fprintf(stderr, "kernels_bench: --order takes fixed or varied\n");
        return 2;
      }
      g_fixed_order = std::strcmp(o, "fixed") == 0;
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
  return 0;
}
