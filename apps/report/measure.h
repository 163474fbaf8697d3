// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Measurements for `staircast report`: one method (tr1, tr2, tr3 under a kernel, or a peer) on one scene
// and one set of rays. Build time, ns per ray (median of timed passes after a warm-up pass), structure
// memory (heap in use after the build minus before), and the answers, to be judged against the oracle.
#ifndef STAIRCAST_APPS_REPORT_MEASURE_H
#define STAIRCAST_APPS_REPORT_MEASURE_H

#include "../commands.h"

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace staircast_app {

struct Measure_options {
  int reps = 3;                         // timed passes after the warm-up pass
  double pass_budget_seconds = 0.5;     // when the warm-up pass takes longer, it is the only measurement
  std::size_t max_rays = std::numeric_limits<std::size_t>::max();  // trace a prefix only (slow methods)
  bool tr1_details = false;             // TR1: time point location alone, count regions
  bool paper_narrowing = false;         // TR1: the paper's steps 5-6 (Narrowing::mf_pieces) instead of the edge span
};

struct Method_result {
  std::string kernel, method;
  std::string chosen;                   // grid, bvh, auto: the method that traced ("grid", "bvh", "tr1", "tr3")
  std::size_t rays = 0;                 // rays traced: a prefix when max_rays cuts
  double build_seconds = 0;             // everything the rays need, built before the timed passes
  double keys_seconds = 0, partition_seconds = 0, location_seconds = 0, stabbing_seconds = 0;  // TR1 only
  double ns_per_ray = 0;
  double locate_ns_per_ray = 0;         // TR1 with tr1_details
  double regions_per_ray = 0, location_regions_per_ray = 0, candidate_range = 0;  // TR1 with tr1_details
  double chain_length = 0;              // TR1 with tr1_details: mean lower-chain length of the regions crossed
  double examined_per_ray = 0;          // TR3 with tr1_details: rectangles examined per ray
  std::size_t m_p = 0, m_e = 0;         // TR1: the vertices and edges of the first quadrant built
  std::size_t page_faults = 0;          // TR1: minor page faults during the build (memory first touched)
  std::size_t bytes = 0;                // heap growth across the build
  std::size_t crossings = 0;            // TR1: n1 of the first quadrant built (the partition has Theta(n + n1) size)
  int passes = 0;
  std::vector<Answer> answers;          // per traced ray
  std::vector<double> t;                // per traced ray: the hit's t (rounded), infinity for none
};

template <class K>
Method_result measure_method(const std::string& method, const staircast::Scene_2<double>& scene,
                             const std::vector<staircast::Query_ray_2<double>>& rays, const Measure_options& options);

// TR1's batch tracing (trace_batch) of `rays` on one and on two threads: ns per ray, median of passes.
template <class K>
std::pair<double, double> batch_throughput(const staircast::Scene_2<double>& scene, const std::vector<staircast::Query_ray_2<double>>& rays,
                                           int reps);

// TR1 (first_hit) and its point location alone on several workloads (a scene and its rays) at once: every
// tracer is built first (the quadrants its rays need), then `reps` rounds trace each workload once in turn;
// per workload the medians, ns per ray, of {first_hit, locate_origin}. The machine's speed drifts by 1.5x
// within minutes, so a growth from one n to the next means something only when their passes interleave.
struct Tr1_workload {
  const staircast::Scene_2<double>* scene;
  const std::vector<staircast::Query_ray_2<double>>* rays;
};
template <class K>
std::vector<std::pair<double, double>> interleaved_tr1(const std::vector<Tr1_workload>& workloads, int reps);

// The same rays traced with TR1's first_hit and simulated (Simulator_2) in an all-absorber scene: ns per ray
// of each, structures built beforehand, median of passes. The simulator should add nothing but its loop.
template <class K>
std::pair<double, double> absorber_overhead(const staircast::Scene_2<double>& scene, const std::vector<staircast::Query_ray_2<double>>& rays,
                                            int reps);

// The peers (apps/peers): grid-dda, boost-rtree, embree3 (user-geometry boxes), embree3-quads. Their answers
// carry kind hit or exit only, with Hit_feature::miss as the feature (they do not say which feature they hit).
bool peer_available(const std::string& peer);

// A method built once, then traced again and again (the peers' table: a fresh ray set every pass, the
// methods interleaved pass by pass). `result` carries what the build measured (kernel, method, build time,
// bytes, the method auto chose) and, after trace(rays, true), the answers to those rays.
class Prepared_method {
 public:
  virtual ~Prepared_method() = default;
  // One pass over the rays, timed: ns per ray. With `record`, the answers are kept in result.
  virtual double trace(const std::vector<staircast::Query_ray_2<double>>& rays, bool record) = 0;
  Method_result result;
};
// tr1 (trace_batch on one thread, every structure built), grid or auto under kernel K.
template <class K>
std::unique_ptr<Prepared_method> prepare_method(const std::string& method, const staircast::Scene_2<double>& scene);
// A peer by name (peer_available).
std::unique_ptr<Prepared_method> prepare_peer(const std::string& peer, const staircast::Scene_2<double>& scene);

// Minor page faults of this process so far (getrusage).
std::size_t minor_page_faults();

// Heap bytes in use (glibc mallinfo2: arena plus mmapped blocks).
std::size_t heap_in_use();
inline std::size_t heap_growth(std::size_t before)
{
  const std::size_t now = heap_in_use();
  return now > before ? now - before : 0;
}

}  // namespace staircast_app

#endif
