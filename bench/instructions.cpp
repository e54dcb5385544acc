// One kernel over N cases of one family, for valgrind --tool=callgrind (bench/instructions.sh):
// instruction counts are repeatable whatever else the machine does, unlike times.
//   instructions <family> <float|double> <fast|exact|watertight|mt_branchfree> [N]
// <family> may also be a family's hits or misses: its name with _hits or _misses appended
// (typical_hits, typical_misses; bench/subsets.hpp).
// mt_branchfree is the branch-free Möller–Trumbore reference of bench/mt_branchfree.hpp.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>

#include "generators.hpp"
#include "mt_branchfree.hpp"
#include "rtri.hpp"
#include "subsets.hpp"

namespace {
using rtri_bench::exact;  // the kernel that chooses the subsets
struct watertight : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::watertight;
};
struct mt_branchfree : rtri::defaults {};  // a tag: call() runs the reference for it

template <class O, class T>
inline rtri::hit<T> call(const rtri_test::tri_case<T>& c) {
  if constexpr (std::is_same_v<O, mt_branchfree>) {
    return rtri_bench::mt_branchfree(c.r, c.v0, c.v1, c.v2);
  } else {
    return rtri::intersect<O>(c.r, c.v0, c.v1, c.v2);
  }
}

template <class O, class T>
#if defined(__GNUC__)
__attribute__((noinline))
#endif
long run_kernel(const std::vector<rtri_test::tri_case<T>>& cs) {
  long hits = 0;
  for (const auto& c : cs) {
    const rtri::hit<T> h = call<O>(c);
    hits += h.hit;
    volatile T sink = h.t + h.u + h.v;
    (void)sink;
  }
  return hits;
}

template <class T>
int run(const char* family, const char* kernel, std::size_t n) {
  const rtri_test::family<T>* f = nullptr;
  rtri_bench::subset s = rtri_bench::subset::all;
  if (!rtri_bench::find_subset<T>(family, f, s)) {
    std::fprintf(stderr, "unknown family %s\n", family);
    return 2;
  }
  const auto cs = rtri_bench::subset_cases(*f, s, n);
  const long hits = std::strcmp(kernel, "exact") == 0           ? run_kernel<exact>(cs)
                    : std::strcmp(kernel, "watertight") == 0    ? run_kernel<watertight>(cs)
                    : std::strcmp(kernel, "mt_branchfree") == 0 ? run_kernel<mt_branchfree>(cs)
                                                                : run_kernel<rtri::defaults>(cs);
  std::printf("%s %s %s: %zu cases, %ld hits\n", family, rtri_test::precision_name<T>(), kernel, n,
              hits);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: instructions <family> <float|double> <fast|exact|watertight|mt_branchfree> [N]\n");
    return 2;
  }
  const std::size_t n = argc > 4 ? std::strtoul(argv[4], nullptr, 10) : 20000;
  return std::strcmp(argv[2], "double") == 0 ? run<double>(argv[1], argv[3], n)
                                             : run<float>(argv[1], argv[3], n);
}
