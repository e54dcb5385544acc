// Part of a family's cases, for bench/kernels_bench.cpp and bench/instructions.cpp: the hits or
// the misses of a family, by exact mode's decision (the exact one: tests/property checks it
// against the rational oracle). A run over one of them shows what a kernel costs on a miss or on
// a hit: the outcome is the same for every case (the branches inside a kernel still vary: a miss
// can leave at different tests), so it is a part of the family's cost, not a workload of its own.
// Benchmark and table names append subset_suffix() to the family's name: kernels_bench runs
// typical_hits and typical_misses; bench/instructions.cpp takes any family's.
#pragma once

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "generators.hpp"
#include "rtri.hpp"

namespace rtri_bench {

enum class subset { all, hits, misses };

/// Exact mode with default options: the kernel that chooses the subsets, and the one
/// kernels_bench.cpp and instructions.cpp time as "exact".
struct exact : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::exact;
};

inline const char* subset_suffix(subset s) {
  return s == subset::hits ? "_hits" : s == subset::misses ? "_misses" : "";
}

/// The n cases of family f that the subset holds: with subset::all the family's sample of n (seed
/// 20261213); otherwise the first n hits or misses from samples of n with the seeds 20261213,
/// 20261214, ... Exits with a message when 256 samples do not hold n of them (a family with few
/// hits, such as degenerate, may take all 256 first).
template <class T>
std::vector<rtri_test::tri_case<T>> subset_cases(const rtri_test::family<T>& f, subset s,
                                                 std::size_t n) {
  constexpr unsigned seed = 20261213;
  if (s == subset::all) return rtri_test::sample(f, n, seed);
  std::vector<rtri_test::tri_case<T>> v;
  for (unsigned round = 0; round < 256 && v.size() < n; ++round) {
    for (const auto& c : rtri_test::sample(f, n, seed + round)) {
      const bool h = rtri::intersect<exact>(c.r, c.v0, c.v1, c.v2).hit;
      if (h == (s == subset::hits)) v.push_back(c);
      if (v.size() == n) break;
    }
  }
  if (v.size() < n) {
    std::fprintf(stderr, "fewer than %zu %s among the cases of %s\n", n,
                 s == subset::hits ? "hits" : "misses", f.name);
    std::exit(1);
  }
  return v;
}

/// The family and subset a name such as "typical_hits" denotes; false when no family has it.
template <class T>
bool find_subset(const std::string& name, const rtri_test::family<T>*& f, subset& s) {
  for (const auto& g : rtri_test::families<T>()) {
    for (const subset t : {subset::all, subset::hits, subset::misses}) {
      if (name == std::string(g.name) + subset_suffix(t)) {
        f = &g;
        s = t;
        return true;
      }
    }
  }
  return false;
}

/// The subset a family name denotes ("typical_hits": subset::hits); subset::all for a whole
/// family's name and for a name no family has.
inline subset subset_of(const std::string& name) {
  const rtri_test::family<float>* f = nullptr;
  subset s = subset::all;
  return find_subset(name, f, s) ? s : subset::all;
}

}  // namespace rtri_bench
