// bvh.hpp — the example renderer's bounding volume hierarchy: binary, axis-aligned boxes, split
// at the median centroid of the widest axis, leaves of up to 4 triangles.
//
// A watertight kernel is only watertight behind a conservative traversal: if the box test
// rounds a grazing ray out of a box, the triangles inside are never tested and a crack appears
// at the box boundary, whatever the kernel does. The slab test here computes each slab distance
// as (bound − origin) / dir, at most two roundings each, and widens the interval by the factor
// 1 ± 2·γ(3) (γ(n) = n·u/(1 − n·u), u = 2^-24), so it never rejects a box the exact ray meets.
// Axes with dir = 0 are not divided by (no division by zero): there the origin must lie in the
// slab. Tests: examples.bvh checks closest and any hit against a loop over all triangles.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "meshes.hpp"
#include "rtri.hpp"

namespace rtri_example {

struct box {
  vec lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
         std::numeric_limits<float>::infinity()};
  vec hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
         -std::numeric_limits<float>::infinity()};
  void grow(const vec& p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
};

inline float comp(const vec& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }

/// Whether the ray may meet box b within [tmin, tmax]: never false when the exact ray does.
inline bool may_hit(const box& b, const rtri::ray<float>& r) {
  constexpr float u = 0x1p-24f, g3 = 3 * u / (1 - 3 * u);
  float t0 = r.tmin, t1 = r.tmax;
  for (int a = 0; a < 3; ++a) {
    const float o = comp(r.origin, a), d = comp(r.dir, a), lo = comp(b.lo, a), hi = comp(b.hi, a);
    if (d == 0) {
      if (o < lo || o > hi) return false;
      continue;
    }
    float n = (lo - o) / d, f = (hi - o) / d;
    if (n > f) std::swap(n, f);
    // Widen: n may be up to γ(2)·|n| too large, f too small (two roundings each).
    n = n > 0 ? n * (1 - 2 * g3) : n * (1 + 2 * g3);
    f = f > 0 ? f * (1 + 2 * g3) : f * (1 - 2 * g3);
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
    if (!(t0 <= t1)) return false;
  }
  return true;
}

/// A closest hit: the face index and the kernel's hit (t, u, v).
struct trace_hit {
  int face = -1;
  rtri::hit<float> h{false, 0, 0, 0};
};

class bvh {
 public:
  explicit bvh(const mesh& m) : m_(&m) {
    order_.resize(m.faces.size());
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
    centroid_.resize(m.faces.size());
    for (std::size_t i = 0; i < m.faces.size(); ++i) {
      const auto& f = m.faces[i];
      const vec a = m.vertices[f[0]], b = m.vertices[f[1]], c = m.vertices[f[2]];
      centroid_[i] = {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
    }
    nodes_.reserve(2 * m.faces.size() / leaf + 2);
    if (!m.faces.empty()) {
      nodes_.push_back({});
      build(0, 0, static_cast<int>(order_.size()));
    }
    // The precomputed form for fast mode, in traversal order: static geometry.
    for (int f : order_) {
      const auto& F = m.faces[f];
      pre_.push_back(rtri::precompute(m.vertices[F[0]], m.vertices[F[1]], m.vertices[F[2]]));
    }
  }

  /// The nearest hit within [r.tmin, r.tmax] under Options O, skipping face `skip`.
  template <class O>
  trace_hit closest(rtri::ray<float> r, int skip = -1) const {
    trace_hit best;
    traverse(r, [&](int slot) {
      const int f = order_[slot];
      if (f == skip) return false;
      const rtri::hit<float> h = test<O>(r, slot);
      if (h.hit) {
        best = {f, h};
        r.tmax = h.t;  // only nearer hits from now on
      }
      return false;
    });
    return best;
  }

  /// Whether anything is hit within [r.tmin, r.tmax] (shadow rays): stops at the first hit.
  template <class O>
  bool any(const rtri::ray<float>& r, int skip = -1) const {
    bool found = false;
    traverse(r, [&](int slot) {
      if (order_[slot] == skip) return false;
      found = test<O>(r, slot).hit;
      return found;
    });
    return found;
  }

  /// The number of triangles hit within [r.tmin, r.tmax] (the crack view's count).
  template <class O>
  int count(const rtri::ray<float>& r) const {
    int n = 0;
    traverse(r, [&](int slot) {
      n += test<O>(r, slot).hit;
      return false;
    });
    return n;
  }

  std::size_t node_count() const { return nodes_.size(); }

  /// Calls visit(slot) for every triangle slot in a leaf whose box the ray may meet, in traversal
  /// order, and stops when visit returns true; face_of(slot) is the slot's face. The boxes are
  /// tested against r as it is at each test, so a visitor may shrink the tmax of the r it was
  /// given (closest does). bench/scene_bench.cpp records and times the tests this makes.
  template <class F>
  void visit(const rtri::ray<float>& r, F&& f) const {
    traverse(r, f);
  }
  int face_of(int slot) const { return order_[slot]; }

 private:
  struct node {
    box b;
    int first;  ///< leaf: first slot in order_; inner: index of the left child (right = left + 1)
    int count;  ///< leaf: number of triangles (> 0); inner: 0
  };
  static constexpr int leaf = 4;

  template <class O>
  rtri::hit<float> test(const rtri::ray<float>& r, int slot) const {
    if constexpr (O::mode == rtri::mode::fast) {
      return rtri::intersect<O>(r, pre_[slot]);
    } else {
      const auto& F = m_->faces[order_[slot]];
      return rtri::intersect<O>(r, m_->vertices[F[0]], m_->vertices[F[1]], m_->vertices[F[2]]);
    }
  }

  template <class F>
  void traverse(const rtri::ray<float>& r, F&& visit) const {
    if (nodes_.empty()) return;
    int stack[64];
    int sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
      const node& n = nodes_[stack[--sp]];
      if (!may_hit(n.b, r)) continue;
      if (n.count > 0) {
        for (int s = n.first; s < n.first + n.count; ++s) {
          if (visit(s)) return;
        }
      } else {
        stack[sp++] = n.first + 1;
        stack[sp++] = n.first;
      }
    }
  }

  /// Fills node id with the triangles in slots [begin, end); its children are stored next to
  /// each other (left, left + 1). Depth is about log2(n / 4), far below the stack's 64.
  void build(int id, int begin, int end) {
    box b, cb;
    for (int i = begin; i < end; ++i) {
      for (int k : m_->faces[order_[i]]) b.grow(m_->vertices[k]);
      cb.grow(centroid_[order_[i]]);
    }
    nodes_[id].b = b;
    if (end - begin <= leaf) {
      nodes_[id].first = begin;
      nodes_[id].count = end - begin;
      return;
    }
    const float ex = cb.hi.x - cb.lo.x, ey = cb.hi.y - cb.lo.y, ez = cb.hi.z - cb.lo.z;
    const int axis = ex >= ey && ex >= ez ? 0 : (ey >= ez ? 1 : 2);
    const int mid = (begin + end) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](int p, int q) { return comp(centroid_[p], axis) < comp(centroid_[q], axis); });
    const int left = static_cast<int>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[id].first = left;
    nodes_[id].count = 0;
    build(left, begin, mid);
    build(left + 1, mid, end);
  }

  const mesh* m_;
  std::vector<int> order_;
  std::vector<vec> centroid_;
  std::vector<node> nodes_;
  std::vector<rtri::triangle<float>> pre_;
};

}  // namespace rtri_example
