// Throughput of the oracle: solve() and solve_gauss() calls per second on random inputs.
// Usage: oracle_bench [seconds per measurement, default 1]
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "rtri_oracle.hpp"

namespace {

template <class T>
struct input {
  rtri::ray<T> r;
  rtri::vec3<T> v0, v1, v2;
};

enum class family { unit, wide, bits };

template <class T>
std::vector<input<T>> make(family f, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> un(-1, 1);
  // |un| < 1, so ldexp(un, k) is finite for k <= max_exponent.
  std::uniform_int_distribution<int> ex(sizeof(T) == 4 ? -160 : -1090, std::numeric_limits<T>::max_exponent);
  const auto value = [&]() -> T {
    switch (f) {
      case family::unit: return T(un(rng));
      case family::wide: return std::ldexp(T(un(rng)), ex(rng));
      case family::bits:
      default:
        for (;;) {
          using B = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
          const B b = static_cast<B>(rng());
          T x;
          std::memcpy(&x, &b, sizeof x);
          if (std::isfinite(x)) return x;
        }
    }
  };
  const auto vec = [&]() {
    const T x = value(), y = value(), z = value();
    return rtri::vec3<T>{x, y, z};
  };
  std::vector<input<T>> v(n);
  for (auto& c : v) {
    c.r.origin = vec();
    c.r.dir = vec();
    c.v0 = vec();
    c.v1 = vec();
    c.v2 = vec();
  }
  return v;
}

template <class T, class F>
double rate(const std::vector<input<T>>& in, double seconds, F call) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::size_t calls = 0;
  unsigned sink = 0;
  double elapsed = 0;
  do {
    for (std::size_t i = 0; i < 256; ++i, ++calls) sink += call(in[calls % in.size()]);
    elapsed = std::chrono::duration<double>(clock::now() - start).count();
  } while (elapsed < seconds);
  if (sink == 0xffffffffu) std::puts("");
  return double(calls) / elapsed;
}

template <class T>
void run(const char* tname, double seconds) {
  const char* names[] = {"unit reals", "wide exponents", "bit patterns"};
  for (family f : {family::unit, family::wide, family::bits}) {
    const auto in = make<T>(f, 4096, 42);
    const double s = rate(in, seconds, [](const input<T>& c) {
      return unsigned(rtri_oracle::solve(c.r, c.v0, c.v1, c.v2).v);
    });
    const double d = rate(in, seconds, [](const input<T>& c) {
      return unsigned(rtri_oracle::decide(c.r, c.v0, c.v1, c.v2).v);
    });
    const double g = rate(in, seconds, [](const input<T>& c) {
      return unsigned(rtri_oracle::solve_gauss(c.r, c.v0, c.v1, c.v2).singular);
    });
    std::printf("%-6s %-15s solve %9.0f/s   decide %9.0f/s   solve_gauss %9.0f/s\n", tname,
                names[int(f)], s, d, g);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 1.0;
  run<float>("float", seconds);
  run<double>("double", seconds);
}
