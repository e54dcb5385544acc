// The worked example, step by step: the Möller–Trumbore solve of
//   u·e0 + v·e1 − t·D = S − v0
// for S = (2,1,1), D = (2,1,0), v0 = (5,−2,3), e0 = (−1,6,−1), e1 = (1,2,−5),
// printed from the kernel's own intermediates (rtri::terms_of) and its result (rtri::intersect).
#include <cstdio>

#include "rtri.hpp"

namespace {

template <class T>
void vec(const char* name, const rtri::vec3<T>& v, const char* what) {
  std::printf("  %-4s = (%g, %g, %g)%s\n", name, double(v.x), double(v.y), double(v.z), what);
}

template <class T>
int run(const char* type) {
  const rtri::ray<T> r{{2, 1, 1}, {2, 1, 0}};
  const rtri::vec3<T> v0{5, -2, 3}, v1{4, 4, 2}, v2{6, 0, -2};
  const rtri::terms<T> k = rtri::terms_of(r, v0, v1, v2);
  const rtri::hit<T> h = rtri::intersect(r, v0, v1, v2);

  std::printf("rtri worked example in %s\n", type);
  vec("S", r.origin, "");
  vec("D", r.dir, "");
  vec("v0", v0, "");
  vec("e0", k.e0, "   = v1 - v0");
  vec("e1", k.e1, "   = v2 - v0");
  vec("P", k.P, "   = D x e1");
  std::printf("  det  = %g   = e0 . P   (> 0: front-facing, the ray is neither parallel nor "
              "approaching from the back)\n", double(k.det));
  vec("b", k.b, "   = S - v0");
  std::printf("  u    = b . P / det  = %g/%g = %.9g\n", double(k.nu), double(k.det), double(h.u));
  vec("Q", k.Q, "   = b x e0");
  std::printf("  v    = D . Q / det  = %g/%g = %.9g\n", double(k.nv), double(k.det), double(h.v));
  std::printf("  u+v  = %g/%g = %.9g   (0 <= u, 0 <= v, u + v <= 1: inside)\n",
              double(k.nu + k.nv), double(k.det), double(h.u + h.v));
  std::printf("  t    = e1 . Q / det = %g/%g = %.9g   (in [tmin, tmax] = [0, inf])\n",
              double(k.nt), double(k.det), double(h.t));
  std::printf("  hit  = %s\n\n", h.hit ? "true" : "false");
  const bool same = k.det == 62 && k.nu == 39 && k.nv == 17 && k.nt == 82 && h.hit;
  if (!same) std::printf("UNEXPECTED: the worked example's numbers are det=62, 39, 17, 82\n");
  return same ? 0 : 1;
}

}  // namespace

int main() { return run<float>("float") | run<double>("double"); }
