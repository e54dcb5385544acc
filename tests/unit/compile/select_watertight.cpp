// Compiled by ctest: selecting a mode that does not exist yet must fail with a clear message.
#include "rtri.hpp"
struct exact : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::watertight;
};
int main() {
  rtri::ray<float> r{{0, 0, 1}, {0, 0, -1}};
  return rtri::intersect<exact>(r, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}).hit ? 0 : 1;
}
