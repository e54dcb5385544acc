// Compiled by ctest: an Options type that does not derive from rtri::defaults must be refused.
#include "rtri.hpp"
struct mine {
  static constexpr rtri::mode mode = rtri::mode::fast;
  static constexpr rtri::cull cull = rtri::cull::none;
  static constexpr rtri::edges edges = rtri::edges::closed;
  static constexpr rtri::epsilon epsilon = rtri::epsilon::none;
  static constexpr double absolute_epsilon = 0;
  static constexpr bool barycentrics = true;
  static constexpr bool reject_nonfinite = true;
};
int main() {
  rtri::ray<float> r{{0, 0, 1}, {0, 0, -1}};
  return rtri::intersect<mine>(r, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}).hit ? 0 : 1;
}
