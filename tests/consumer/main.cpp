// Exits 0 when the worked example hits with det = 62 through the installed or embedded header.
#include <rtri.hpp>
int main() {
  const rtri::ray<float> r{{2, 1, 1}, {2, 1, 0}};
  const rtri::hit<float> h = rtri::intersect(r, {5, -2, 3}, {4, 4, 2}, {6, 0, -2});
  return h.hit && rtri::terms_of(r, {5, -2, 3}, {4, 4, 2}, {6, 0, -2}).det == 62.0f ? 0 : 1;
}
