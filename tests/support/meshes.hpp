// meshes.hpp — closed, consistently oriented triangle meshes for tests that shoot rays at many
// triangles sharing vertices (watertightness, crossing counts).
//
// A mesh is an indexed triangle list: each vertex is stored once, so neighbouring triangles share
// their vertices bitwise, which is the premise of the watertight claim. Every face is oriented
// counter-clockwise seen from outside: its normal (v1 − v0) × (v2 − v0) points out of the solid.
// Construction runs in long double and rounds each vertex to T once; everything is deterministic
// (own random mapping on std::mt19937_64, no implementation-defined distributions). On x86-64,
// long double arithmetic has no fused multiply-add, so the meshes are bitwise the same under
// -ffp-contract=fast and =off, and tests built both ways shoot the same rays.
//
//   icosphere<T>(level)          unit sphere: the icosahedron subdivided `level` times, the new
//                                vertices pushed onto the sphere. level 3: 642 vertices,
//                                1920 edges, 1280 faces.
//   torus<T>(R, r, nu, nv)       a torus (non-convex, genus 1) around the z axis: nu segments
//                                around z, nv around the tube; 2·nu·nv faces.
//   perturb(m, seed, amount)     every vertex moved by a random offset in [−amount, amount]^3:
//                                shared vertices stay shared, but are no longer nice numbers.
//   transformed(m, scale, off)   every vertex v becomes scale·v + off.
//   edges_of(m)                  each undirected edge once, with its two faces; checks that the
//                                mesh is closed and consistently oriented (throws otherwise).
//   vertex_faces(m)              for each vertex, the faces around it.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rtri.hpp"

namespace rtri_test {

template <class T>
struct mesh {
  std::vector<rtri::vec3<T>> vertices;
  std::vector<std::array<int, 3>> faces;  ///< counter-clockwise seen from outside
};

/// An undirected edge {a, b} (a < b) and its two faces: f0 runs a → b, f1 runs b → a.
struct mesh_edge {
  int a, b;
  int f0, f1;
};

namespace mesh_detail {

using real = long double;
struct d3 {
  real x, y, z;
};
inline d3 add(d3 p, d3 q) {
  return {p.x + q.x, p.y + q.y, p.z + q.z};
}
inline d3 sub(d3 p, d3 q) {
  return {p.x - q.x, p.y - q.y, p.z - q.z};
}
inline d3 scale(d3 p, real s) {
  return {p.x * s, p.y * s, p.z * s};
}
inline real dot(d3 p, d3 q) {
  return p.x * q.x + p.y * q.y + p.z * q.z;
}
inline d3 cross(d3 p, d3 q) {
  return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x};
}
inline d3 normalized(d3 p) {
  return scale(p, 1 / std::sqrt(dot(p, p)));
}

template <class T>
mesh<T> rounded(const std::vector<d3>& vs, const std::vector<std::array<int, 3>>& fs) {
  mesh<T> m;
  m.vertices.reserve(vs.size());
  for (const d3& p : vs) {
    m.vertices.push_back({static_cast<T>(p.x), static_cast<T>(p.y), static_cast<T>(p.z)});
  }
  m.faces = fs;
  return m;
}

/// A number in [-1, 1) from 53 random bits (the same on every standard library).
inline real unit(std::mt19937_64& g) {
  return static_cast<real>(static_cast<std::int64_t>(g() >> 11) - (std::int64_t(1) << 52)) *
         0x1p-52L;
}

}  // namespace mesh_detail

/// The unit icosphere: the icosahedron subdivided `level` times (each triangle into four), every
/// new vertex pushed onto the unit sphere. Faces are counter-clockwise seen from outside.
template <class T>
mesh<T> icosphere(int level) {
  using namespace mesh_detail;
  const real p = (1 + std::sqrt(real(5))) / 2;
  std::vector<d3> vs = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                        {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (d3& v : vs) v = normalized(v);
  std::vector<std::array<int, 3>> fs = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key{a < b ? a : b, a < b ? b : a};
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      vs.push_back(normalized(scale(add(vs[a], vs[b]), real(0.5))));
      const int i = static_cast<int>(vs.size()) - 1;
      mid.emplace(key, i);
      return i;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(fs.size() * 4);
    for (const auto& f : fs) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    fs = std::move(next);
  }
  // Orient every face outwards (the sphere is convex and centred at the origin).
  for (auto& f : fs) {
    const d3 n = cross(sub(vs[f[1]], vs[f[0]]), sub(vs[f[2]], vs[f[0]]));
    if (dot(n, vs[f[0]]) < 0) std::swap(f[1], f[2]);
  }
  return rounded<T>(vs, fs);
}

/// A torus around the z axis: tube centre radius R, tube radius r, nu segments around the z axis
/// and nv around the tube. Non-convex (the inner ring is saddle-shaped), closed, genus 1.
template <class T>
mesh<T> torus(double R, double r, int nu, int nv) {
  using namespace mesh_detail;
  const real two_pi = 6.283185307179586476925286766559L;
  std::vector<d3> vs;
  vs.reserve(static_cast<std::size_t>(nu) * nv);
  for (int i = 0; i < nu; ++i) {
    const real a = two_pi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const real b = two_pi * j / nv;
      const real rho = R + r * std::cos(b);
      vs.push_back({rho * std::cos(a), rho * std::sin(a), r * std::sin(b)});
    }
  }
  auto id = [&](int i, int j) { return ((i % nu) * nv) + (j % nv); };
  std::vector<std::array<int, 3>> fs;
  fs.reserve(static_cast<std::size_t>(2) * nu * nv);
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const int p00 = id(i, j), p10 = id(i + 1, j), p11 = id(i + 1, j + 1), p01 = id(i, j + 1);
      fs.push_back({p00, p10, p11});
      fs.push_back({p00, p11, p01});
    }
  }
  // Orient outwards: away from the tube's centre line.
  for (auto& f : fs) {
    const d3 c = scale(add(add(vs[f[0]], vs[f[1]]), vs[f[2]]), 1 / real(3));
    const real rho = std::sqrt(c.x * c.x + c.y * c.y);
    const d3 centre{R * c.x / rho, R * c.y / rho, 0};
    const d3 n = cross(sub(vs[f[1]], vs[f[0]]), sub(vs[f[2]], vs[f[0]]));
    if (dot(n, sub(c, centre)) < 0) std::swap(f[1], f[2]);
  }
  return rounded<T>(vs, fs);
}

/// The mesh with every vertex moved by an independent random offset in [−amount, amount]^3
/// (computed in long double, rounded to T once). The faces, hence the sharing, are unchanged.
template <class T>
mesh<T> perturb(const mesh<T>& m, std::uint64_t seed, double amount = 1e-2) {
  using mesh_detail::real;
  std::mt19937_64 g(seed);
  mesh<T> out = m;
  for (auto& v : out.vertices) {
    v.x = static_cast<T>(static_cast<real>(v.x) + amount * mesh_detail::unit(g));
    v.y = static_cast<T>(static_cast<real>(v.y) + amount * mesh_detail::unit(g));
    v.z = static_cast<T>(static_cast<real>(v.z) + amount * mesh_detail::unit(g));
  }
  return out;
}

/// The mesh with every vertex v replaced by scale·v + offset (in long double, rounded to T once).
template <class T>
mesh<T> transformed(const mesh<T>& m, double scale, const rtri::vec3<double>& offset) {
  using mesh_detail::real;
  mesh<T> out = m;
  for (auto& v : out.vertices) {
    v.x = static_cast<T>(scale * static_cast<real>(v.x) + offset.x);
    v.y = static_cast<T>(scale * static_cast<real>(v.y) + offset.y);
    v.z = static_cast<T>(scale * static_cast<real>(v.z) + offset.z);
  }
  return out;
}

/// Each undirected edge once, with its two faces. Throws std::runtime_error unless every edge
/// has exactly two faces that traverse it in opposite directions (closed, consistently oriented).
template <class T>
std::vector<mesh_edge> edges_of(const mesh<T>& m) {
  std::map<std::pair<int, int>, int> directed;  // (from, to) -> face
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = m.faces[f][k], b = m.faces[f][(k + 1) % 3];
      if (!directed.emplace(std::pair<int, int>{a, b}, f).second) {
        throw std::runtime_error("meshes: a directed edge occurs twice (inconsistent orientation)");
      }
    }
  }
  std::vector<mesh_edge> out;
  for (const auto& [ab, f] : directed) {
    if (ab.first > ab.second) continue;
    auto back = directed.find({ab.second, ab.first});
    if (back == directed.end()) throw std::runtime_error("meshes: an edge has only one face");
    out.push_back({ab.first, ab.second, f, back->second});
  }
  if (out.size() * 2 != directed.size()) throw std::runtime_error("meshes: mesh is not closed");
  return out;
}

/// For each vertex, the faces that contain it.
template <class T>
std::vector<std::vector<int>> vertex_faces(const mesh<T>& m) {
  std::vector<std::vector<int>> out(m.vertices.size());
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
    for (int k = 0; k < 3; ++k) out[m.faces[f][k]].push_back(f);
  }
  return out;
}

}  // namespace rtri_test
