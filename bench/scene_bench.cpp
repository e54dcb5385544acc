// rtri's modes in a renderer's loop: the ray/triangle tests that a BVH traversal makes, in the
// order it makes them, side by side in one run.
//
// The scene and camera are the example renderer's built-in ones (examples/render.cpp: a floor,
// icosphere(3), a 48×24 torus and a spindle of slivers, 6 586 triangles, in examples/bvh.hpp's
// BVH; here without the renderer's OBJ round trip of the vertices). One primary ray per pixel of a
// W × 3W/4 image. Two kinds of benchmark:
//   trace/<kernel>/<order>  the recorded tests: every (ray, triangle) pair that a closest-hit
//                           traversal tests, with the ray's tmax as it was at that test (the
//                           traversal shrinks it at each hit; recorded under exact mode, so the
//                           sequence is the exact one), run through the kernel in the renderer's
//                           order (`traversal`) or shuffled (`shuffled`). Per test, against fast
//                           float on the same list: the per-test comparison of kernels_bench,
//                           but with a renderer's sequence of outcomes.
//   render/<kernel>         whole closest-hit traversals, ns per ray: the kernel's share of a
//                           trace together with the box tests around it, the nearest hit's t, u, v
//                           kept. fast_precomputed is fast mode on rtri::precompute'd triangles
//                           through bvh::closest, as the example renderer runs it.
//   shadow_trace/<kernel>/<order>, shadow_render/<kernel>   the same for shadow rays: one from
//                           each primary hit towards the renderer's point light (3, −4, 9), its
//                           own face left out, t in [1e-3, 1] (the light at 1), any hit (the
//                           traversal stops at the first); kernels without barycentrics.
// Kernels: rtri's fast, exact and watertight modes with default options (the vertex form), for
// shadow rays with barycentrics = false, and the branch-free Möller–Trumbore reference
// (bench/mt_branchfree.hpp). A table at the end gives the medians (with
// --benchmark_repetitions) or the single runs, and the ratios to fast mode of the same kind.
//   bench/scene_bench [--size W] [google-benchmark flags]      (W = 64 by default)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "bvh.hpp"
#include "meshes.hpp"
#include "mt_branchfree.hpp"
#include "rtri.hpp"
#include "subsets.hpp"

namespace {

using rtri_example::mesh;
using rtri_example::vec;
using rtri_bench::exact;
struct watertight : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::watertight;
};
struct mt_branchfree : rtri::defaults {};  // a tag: call() runs the reference for it
// Shadow rays need the decision only.
struct fast_shadow : rtri::defaults {
  static constexpr bool barycentrics = false;
};
struct exact_shadow : exact {
  static constexpr bool barycentrics = false;
};
struct watertight_shadow : watertight {
  static constexpr bool barycentrics = false;
};

template <class O>
inline rtri::hit<float> call(const rtri::ray<float>& r, const vec& a, const vec& b, const vec& c) {
  if constexpr (std::is_same_v<O, mt_branchfree>) {
    return rtri_bench::mt_branchfree(r, a, b, c);
  } else {
    return rtri::intersect<O>(r, a, b, c);
  }
}

// ---- the scene (examples/render.cpp's builtin_scene and scene_camera, at the origin) ------------
void append(mesh& all, const mesh& m) {
  const int base = static_cast<int>(all.vertices.size());
  all.vertices.insert(all.vertices.end(), m.vertices.begin(), m.vertices.end());
  for (auto f : m.faces) all.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
}

mesh scene_mesh() {
  using namespace rtri_example;
  mesh s, floor;
  floor.vertices = {{-8, -8, 0}, {8, -8, 0}, {8, 8, 0}, {-8, 8, 0}};
  floor.faces = {{0, 1, 2}, {0, 2, 3}};
  append(s, floor);
  append(s, transformed(icosphere(3), 1, {-1.7, 0.2, 1}));
  append(s, transformed(torus(1, 0.4, 48, 24), 1, {1.6, -0.4, 0.4}));
  append(s, transformed(spindle(1500, 1, 3), 0.45, {0.1, 1.8, 1.35}));
  return s;
}

// The renderer's pinhole camera: eye (0.6, −8.5, 4.2), looking at (0, 0.3, 0.9), 38° wide.
std::vector<rtri::ray<float>> primary_rays(int w) {
  const int h = w * 3 / 4;
  struct d {
    double x, y, z;
  };
  auto sub = [](d a, d b) { return d{a.x - b.x, a.y - b.y, a.z - b.z}; };
  auto unit = [](d a) {
    const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    return d{a.x / n, a.y / n, a.z / n};
  };
  auto cross = [](d a, d b) { return d{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; };
  const d eye{0.6, -8.5, 4.2}, fwd = unit(sub(d{0, 0.3, 0.9}, eye)), right = unit(cross(fwd, {0, 0, 1})),
          up = cross(right, fwd);
  const double tan_half = std::tan(38 * 3.14159265358979323846 / 360);
  std::vector<rtri::ray<float>> rays;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double sx = (2 * (x + 0.5) / w - 1) * tan_half, sy = (1 - 2 * (y + 0.5) / h) * tan_half * h / w;
      const d dir{fwd.x + right.x * sx + up.x * sy, fwd.y + right.y * sx + up.y * sy, fwd.z + right.z * sx + up.z * sy};
      rays.push_back({{float(eye.x), float(eye.y), float(eye.z)}, {float(dir.x), float(dir.y), float(dir.z)}});
    }
  }
  return rays;
}

// One recorded test: which ray, which face, and the ray's tmax then. The kernels read the ray and
// the vertices through these indices, as a renderer reads its mesh (so the data they touch is the
// scene's, 0.2 MB, not a copy per test).
struct test_case {
  int ray, face;
  float tmax;
  bool hit;  ///< exact mode's decision when recorded
};

// The renderer's point light.
constexpr double light[3] = {3, -4, 9};

struct world {
  mesh m;
  rtri_example::bvh tree;
  std::vector<rtri::ray<float>> rays;  ///< the primary rays, then the shadow rays
  std::size_t primaries = 0;
  std::vector<int> shadow_skip;        ///< per shadow ray: the face it leaves
  std::vector<test_case> trace, shuffled, shadow_trace, shadow_shuffled;
  long rays_hit = 0, shadow_blocked = 0;
  explicit world(int w) : m(scene_mesh()), tree(m), rays(primary_rays(w)), primaries(rays.size()) {
    std::vector<rtri::ray<float>> shadows;
    for (std::size_t i = 0; i < primaries; ++i) {
      rtri::ray<float> r = rays[i];
      int best = -1;
      float best_t = 0;
      tree.visit(r, [&](int slot) {
        const int face = tree.face_of(slot);
        const auto& f = m.faces[face];
        const rtri::hit<float> h = rtri::intersect<exact>(r, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]);
        trace.push_back({static_cast<int>(i), face, r.tmax, h.hit});
        if (h.hit) {
          r.tmax = h.t;
          best = face;
          best_t = h.t;
        }
        return false;
      });
      rays_hit += best >= 0;
      if (best < 0) continue;
      // A shadow ray from the hit point towards the light: direction light − p, so the light is
      // at t = 1; it leaves its own face out (the renderer's `any(r, skip)`) and starts at 1e-3.
      const rtri::ray<float>& p = rays[i];
      const double q[3] = {double(p.origin.x) + double(best_t) * double(p.dir.x),
                           double(p.origin.y) + double(best_t) * double(p.dir.y),
                           double(p.origin.z) + double(best_t) * double(p.dir.z)};
      shadows.push_back({{float(q[0]), float(q[1]), float(q[2])},
                         {float(light[0] - q[0]), float(light[1] - q[1]), float(light[2] - q[2])},
                         1e-3f,
                         1.0f});
      shadow_skip.push_back(best);
    }
    // Any-hit traversals of the shadow rays, recorded under exact mode up to the first hit.
    for (std::size_t j = 0; j < shadows.size(); ++j) {
      const int index = static_cast<int>(rays.size());
      rays.push_back(shadows[j]);
      bool blocked = false;
      tree.visit(shadows[j], [&](int slot) {
        const int face = tree.face_of(slot);
        if (face == shadow_skip[j]) return false;
        const auto& f = m.faces[face];
        const bool h = rtri::intersect<exact_shadow>(shadows[j], m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]).hit;
        shadow_trace.push_back({index, face, shadows[j].tmax, h});
        blocked = h;
        return h;
      });
      shadow_blocked += blocked;
    }
    shuffled = trace;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(20261215));
    shadow_shuffled = shadow_trace;
    std::shuffle(shadow_shuffled.begin(), shadow_shuffled.end(), std::mt19937_64(20261216));
  }
};

int g_size = 64;
const world& the_world() {
  static const world w(g_size);
  return w;
}

/// One recorded test run through kernel O: the ray and the vertices read through its indices,
/// the ray's tmax as it was at the test. The timed loops and the exit check both use it.
template <class O>
inline rtri::hit<float> replay(const world& w, const test_case& c) {
  rtri::ray<float> r = w.rays[c.ray];
  r.tmax = c.tmax;
  const auto& f = w.m.faces[c.face];
  return call<O>(r, w.m.vertices[f[0]], w.m.vertices[f[1]], w.m.vertices[f[2]]);
}

template <class O>
void run_trace(benchmark::State& state, bool shadow, bool in_order) {
  const world& w = the_world();
  const std::vector<test_case>& cs =
      shadow ? (in_order ? w.shadow_trace : w.shadow_shuffled) : (in_order ? w.trace : w.shuffled);
  long hits = 0;
  for (auto _ : state) {
    for (const test_case& c : cs) {
      const rtri::hit<float> h = replay<O>(w, c);
      benchmark::DoNotOptimize(h);
      hits += h.hit;
    }
  }
  state.counters["tests_per_pass"] = double(cs.size());
  state.counters["hit_rate"] = double(hits) / (double(cs.size()) * double(state.iterations()));
}

// Whole closest-hit traversals. The nearest hit's face, t, u and v are kept (a renderer shades
// with them), so no kernel can drop the work of its outputs. Pre: fast mode on precomputed
// triangles through bvh::closest, exactly as the example renderer runs it (triangles stored in
// traversal order).
template <class O, bool Pre>
void run_render(benchmark::State& state) {
  const world& w = the_world();
  long hits = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < w.primaries; ++i) {
      rtri::ray<float> r = w.rays[i];
      rtri_example::trace_hit best;
      if constexpr (Pre) {
        best = w.tree.closest<O>(r);
      } else {
        w.tree.visit(r, [&](int slot) {
          const int face = w.tree.face_of(slot);
          const auto& f = w.m.faces[face];
          const rtri::hit<float> h = call<O>(r, w.m.vertices[f[0]], w.m.vertices[f[1]], w.m.vertices[f[2]]);
          if (h.hit) {
            r.tmax = h.t;
            best = {face, h};
          }
          return false;
        });
      }
      benchmark::DoNotOptimize(best);
      hits += best.face >= 0;
    }
  }
  state.counters["tests_per_pass"] = double(w.primaries);  // per ray, for the table
  state.counters["hit_rate"] = double(hits) / (double(w.primaries) * double(state.iterations()));
}

// Whole any-hit traversals of the shadow rays, stopping at the first hit.
template <class O>
void run_render_shadow(benchmark::State& state) {
  const world& w = the_world();
  const std::size_t n = w.rays.size() - w.primaries;
  long blocked = 0;
  for (auto _ : state) {
    for (std::size_t j = 0; j < n; ++j) {
      const rtri::ray<float>& r = w.rays[w.primaries + j];
      bool found = false;
      w.tree.visit(r, [&](int slot) {
        const int face = w.tree.face_of(slot);
        if (face == w.shadow_skip[j]) return false;
        const auto& f = w.m.faces[face];
        found = call<O>(r, w.m.vertices[f[0]], w.m.vertices[f[1]], w.m.vertices[f[2]]).hit;
        return found;
      });
      benchmark::DoNotOptimize(found);
      blocked += found;
    }
  }
  state.counters["tests_per_pass"] = double(n);  // per ray, for the table
  state.counters["hit_rate"] = double(blocked) / (double(n) * double(state.iterations()));
}

struct row {
  double ns = 0, hit_rate = 0;
};
std::map<std::string, row> g_rows;

class table_reporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      const auto per = r.counters.find("tests_per_pass");
      if (per == r.counters.end() || per->second.value <= 0) continue;
      row& w = g_rows[r.run_name.function_name];  // the median overwrites the single runs
      w.ns = r.GetAdjustedRealTime() / per->second.value;
      const auto hr = r.counters.find("hit_rate");
      if (hr != r.counters.end()) w.hit_rate = hr->second.value;
    }
  }
};

long hits_of(const std::vector<test_case>& cs) {
  long n = 0;
  for (const test_case& c : cs) n += c.hit;
  return n;
}

void print_table() {
  const world& w = the_world();
  std::printf("\nscene: %zu triangles, %zu BVH nodes; %zu primary rays, %.1f %% of them hit; %zu tests "
              "(%.1f per ray), %.1f %% of them hits (exact mode)\n",
              w.m.faces.size(), w.tree.node_count(), w.primaries, 100.0 * double(w.rays_hit) / double(w.primaries),
              w.trace.size(), double(w.trace.size()) / double(w.primaries),
              100.0 * double(hits_of(w.trace)) / double(w.trace.size()));
  const std::size_t ns = w.rays.size() - w.primaries;
  std::printf("shadow rays: %zu (one per primary hit), %.1f %% of them blocked; %zu tests (%.1f per ray), "
              "%.1f %% of them hits\n",
              ns, 100.0 * double(w.shadow_blocked) / double(ns), w.shadow_trace.size(),
              double(w.shadow_trace.size()) / double(ns), 100.0 * double(hits_of(w.shadow_trace)) / double(w.shadow_trace.size()));
  std::printf("\n| benchmark | ns per test (trace) or per ray (render) | ratio to fast there | hit rate |\n|---|---:|---:|---:|\n");
  for (const auto& [name, r] : g_rows) {
    const std::size_t a = name.find('/'), b = name.find('/', a + 1);
    const std::string kind = name.substr(0, a), rest = b == std::string::npos ? "" : name.substr(b);
    const auto ref = g_rows.find(kind + "/fast" + rest);
    const double ratio = ref != g_rows.end() && ref->second.ns > 0 ? r.ns / ref->second.ns : 0;
    std::printf("| %s | %.2f | %.2f | %.4f |\n", name.c_str(), r.ns, ratio, r.hit_rate);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
      g_size = std::atoi(argv[++i]);
      if (g_size < 4 || g_size > 4096) {
        std::fprintf(stderr, "scene_bench: --size takes 4 to 4096\n");
        return 2;
      }
    } else {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  for (const bool in_order : {true, false}) {
    const std::string o = in_order ? "/traversal" : "/shuffled";
    auto add = [&](const std::string& name, void (*fn)(benchmark::State&, bool, bool), bool shadow) {
      benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& s) { fn(s, shadow, in_order); });
    };
    add("trace/fast" + o, run_trace<rtri::defaults>, false);
    add("trace/exact" + o, run_trace<exact>, false);
    add("trace/watertight" + o, run_trace<watertight>, false);
    add("trace/mt_branchfree" + o, run_trace<mt_branchfree>, false);
    // Shadow rays: the kernels without barycentrics (fast_shadow, exact_shadow, ...), named as above.
    add("shadow_trace/fast" + o, run_trace<fast_shadow>, true);
    add("shadow_trace/exact" + o, run_trace<exact_shadow>, true);
    add("shadow_trace/watertight" + o, run_trace<watertight_shadow>, true);
    add("shadow_trace/mt_branchfree" + o, run_trace<mt_branchfree>, true);
  }
  benchmark::RegisterBenchmark("shadow_render/fast", run_render_shadow<fast_shadow>);
  benchmark::RegisterBenchmark("shadow_render/exact", run_render_shadow<exact_shadow>);
  benchmark::RegisterBenchmark("shadow_render/watertight", run_render_shadow<watertight_shadow>);
  benchmark::RegisterBenchmark("shadow_render/mt_branchfree", run_render_shadow<mt_branchfree>);
  benchmark::RegisterBenchmark("render/fast", run_render<rtri::defaults, false>);
  benchmark::RegisterBenchmark("render/fast_precomputed", run_render<rtri::defaults, true>);
  benchmark::RegisterBenchmark("render/exact", run_render<exact, false>);
  benchmark::RegisterBenchmark("render/watertight", run_render<watertight, false>);
  benchmark::RegisterBenchmark("render/mt_branchfree", run_render<mt_branchfree, false>);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
  the_world();  // the scene, its BVH and the trace, before any timing
  table_reporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  print_table();
  // The trace holds what it claims: replayed through the indices, exact mode (which recorded it)
  // decides every test as it did during the traversal.
  const world& w = the_world();
  long differ = 0;
  for (const auto* cs : {&w.trace, &w.shadow_trace}) {
    for (const test_case& c : *cs) differ += replay<exact>(w, c).hit != c.hit;
  }
  if (differ != 0) {
    std::fprintf(stderr, "scene_bench: %ld replayed tests differ from the recording\n", differ);
    return 1;
  }
  return 0;
}
