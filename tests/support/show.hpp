// Readable printing of floating-point test inputs: every value as a hex float (exact, pasteable
// into a test) and as a decimal.
#pragma once
#include <cstdio>
#include <ostream>
#include <string>

#include "rtri.hpp"

namespace rtri_test {

template <class T>
std::string show(T x) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%a (%.*g)", static_cast<double>(x),
                sizeof(T) == sizeof(float) ? 9 : 17, static_cast<double>(x));
  return buf;
}
template <class T>
std::string show(const rtri::vec3<T>& v) {
  return "{" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + "}";
}
template <class T>
std::string show(const rtri::ray<T>& r) {
  return "ray{origin " + show(r.origin) + ", dir " + show(r.dir) + ", tmin " + show(r.tmin) +
         ", tmax " + show(r.tmax) + "}";
}
template <class T>
std::string show(const rtri::hit<T>& h) {
  return std::string("hit{") + (h.hit ? "true" : "false") + ", t " + show(h.t) + ", u " +
         show(h.u) + ", v " + show(h.v) + "}";
}
template <class T>
std::string show_case(const rtri::ray<T>& r, const rtri::vec3<T>& v0, const rtri::vec3<T>& v1,
                      const rtri::vec3<T>& v2) {
  return show(r) + "\n  v0 " + show(v0) + "\n  v1 " + show(v1) + "\n  v2 " + show(v2);
}

}  // namespace rtri_test
