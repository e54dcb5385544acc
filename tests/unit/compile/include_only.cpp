// Compiled by ctest with -ffast-math: the header must refuse it (see tests/unit/CMakeLists.txt).
#include "rtri.hpp"
int main() {
  rtri::ray<float> r{{0, 0, 1}, {0, 0, -1}};
  return rtri::intersect(r, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}).hit ? 0 : 1;
}
