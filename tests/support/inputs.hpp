// Shared scaffolding of the unit tests: the typed-test names of the two precisions, the special
// values of the bad-input tests, and the 15 coordinate slots of a case.
#pragma once
#include <limits>
#include <string>
#include <vector>

#include "rtri.hpp"

namespace rtri_test {

/// GoogleTest name generator for TYPED_TEST_SUITE over float and double.
struct PrecisionName {
  template <class T>
  static std::string GetName(int) {
    return sizeof(T) == sizeof(float) ? "float" : "double";
  }
};

/// ±NaN and ±Inf.
template <class T>
std::vector<T> specials() {
  return {std::numeric_limits<T>::quiet_NaN(), -std::numeric_limits<T>::quiet_NaN(),
          std::numeric_limits<T>::infinity(), -std::numeric_limits<T>::infinity()};
}

/// Coordinate i (0..14) of origin, dir, v0, v1, v2, in that order.
template <class T>
T& slot(rtri::ray<T>& r, rtri::vec3<T>& v0, rtri::vec3<T>& v1, rtri::vec3<T>& v2, int i) {
  rtri::vec3<T>* vs[] = {&r.origin, &r.dir, &v0, &v1, &v2};
  rtri::vec3<T>& v = *vs[i / 3];
  return i % 3 == 0 ? v.x : (i % 3 == 1 ? v.y : v.z);
}

}  // namespace rtri_test
