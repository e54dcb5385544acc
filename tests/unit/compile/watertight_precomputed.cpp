// Compiled by ctest: watertight mode decides on the shared vertices themselves, so the
// precomputed-triangle overload (rounded edges v1 - v0, v2 - v0) must refuse it.
#include "rtri.hpp"
struct watertight : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::watertight;
};
int main() {
  rtri::ray<float> r{{0, 0, 1}, {0, 0, -1}};
  const auto tri = rtri::precompute<float>({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  return rtri::intersect<watertight>(r, tri).hit ? 0 : 1;
}
