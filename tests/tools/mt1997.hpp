// mt1997.hpp — the ray/triangle test of Möller & Trumbore, "Fast, Minimum Storage Ray/Triangle
// Intersection", Journal of Graphics Tools 2(1), 1997: the non-culling branch of the paper's
// listing, with its absolute EPSILON = 0.000001 on det. A baseline for tests/tools only, written
// from the paper's description, so the failure report can show what the plain algorithm does.
//
// The paper evaluates (in this order)
//     edge1 = vert1 − vert0, edge2 = vert2 − vert0, pvec = dir × edge2, det = edge1 · pvec,
//     reject if −EPSILON < det < EPSILON; inv_det = 1/det; tvec = orig − vert0;
//     u = (tvec · pvec)·inv_det, reject if u < 0 or u > 1; qvec = tvec × edge1;
//     v = (dir · qvec)·inv_det, reject if v < 0 or u + v > 1; t = (edge2 · qvec)·inv_det,
// with DOT(a, b) = a0·b0 + a1·b1 + a2·b2 left to right and the usual CROSS. The paper returns t
// to the caller without testing it; the caller's test used here is the common one of accepting
// t > EPSILON, and the ray's own interval tmin ≤ t ≤ tmax.
//
// This file opens no namespace and includes nothing: include "rtri.hpp" (for rtri::ray and
// rtri::vec3) first, then this file inside a namespace of your choice. The variant translation
// units (mt_contract_on.cpp, ...) wrap both in a namespace of their own, so that the inline and
// template functions they compile with other floating-point flags keep distinct symbols (a
// template instantiated under two sets of flags is otherwise one symbol, and the linker keeps one
// of the two bodies for the whole program).

/// Which test decided: mt1997_stage::hit, or the first test that rejected.
enum class mt1997_stage { hit, det_near_zero, u_outside, v_outside, uv_outside, t_outside };

inline const char* mt1997_stage_name(mt1997_stage s) {
  switch (s) {
    case mt1997_stage::hit: return "hit";
    case mt1997_stage::det_near_zero: return "rejected: -EPSILON < det < EPSILON";
    case mt1997_stage::u_outside: return "rejected: u < 0 or u > 1";
    case mt1997_stage::v_outside: return "rejected: v < 0";
    case mt1997_stage::uv_outside: return "rejected: u + v > 1";
    case mt1997_stage::t_outside: return "rejected: not (t > EPSILON and tmin <= t <= tmax)";
  }
  return "?";
}

/// The decision and every value it was made on (0 where the test stopped before computing it).
template <class T>
struct mt1997_result {
  bool hit;
  mt1997_stage stage;
  T det, u, v, t;
};

template <class T>
mt1997_result<T> mt1997(const rtri::ray<T>& r, const rtri::vec3<T>& vert0, const rtri::vec3<T>& vert1,
                        const rtri::vec3<T>& vert2) noexcept {
  const T EPSILON = T(0.000001);
  const auto sub = [](const rtri::vec3<T>& a, const rtri::vec3<T>& b) {
    return rtri::vec3<T>{a.x - b.x, a.y - b.y, a.z - b.z};
  };
  const auto dot = [](const rtri::vec3<T>& a, const rtri::vec3<T>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
  };
  const auto cross = [](const rtri::vec3<T>& a, const rtri::vec3<T>& b) {
    return rtri::vec3<T>{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  mt1997_result<T> res{false, mt1997_stage::det_near_zero, T(0), T(0), T(0), T(0)};
  const rtri::vec3<T> edge1 = sub(vert1, vert0);
  const rtri::vec3<T> edge2 = sub(vert2, vert0);
  const rtri::vec3<T> pvec = cross(r.dir, edge2);
  res.det = dot(edge1, pvec);
  if (res.det > -EPSILON && res.det < EPSILON) return res;  // the ray lies in the plane
  const T inv_det = T(1) / res.det;
  const rtri::vec3<T> tvec = sub(r.origin, vert0);
  res.u = dot(tvec, pvec) * inv_det;
  res.stage = mt1997_stage::u_outside;
  if (res.u < T(0) || res.u > T(1)) return res;
  const rtri::vec3<T> qvec = cross(tvec, edge1);
  res.v = dot(r.dir, qvec) * inv_det;
  res.stage = mt1997_stage::v_outside;
  if (res.v < T(0)) return res;
  res.stage = mt1997_stage::uv_outside;
  if (res.u + res.v > T(1)) return res;
  res.t = dot(edge2, qvec) * inv_det;
  res.stage = mt1997_stage::t_outside;
  if (!(res.t > EPSILON && res.t >= r.tmin && res.t <= r.tmax)) return res;
  res.stage = mt1997_stage::hit;
  res.hit = true;
  return res;
}
