// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The peers measured like staircast's own methods (apps/report/measure.h). Its own translation unit: the
// Boost R-tree is slow to compile, and nothing else needs it.
#include "measure.h"
#include "timing.h"

#include "../peers/Embree_tracer.h"
#include "../peers/Grid_dda_tracer.h"
#include "../peers/Rtree_tracer.h"

#include <malloc.h>
#include <sys/resource.h>

#include <memory>
#include <stdexcept>

namespace staircast_app {

std::size_t heap_in_use()
{
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

std::size_t minor_page_faults()
{
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::size_t>(u.ru_minflt);
}

bool peer_available(const std::string& peer)
{
  if (peer == "embree3") return staircast_peers::Embree_tracer::available();
  return peer == "grid-dda" || peer == "boost-rtree";
}

namespace {

template <class Peer>
void trace_peer(Method_result& m, const Peer& peer, const std::vector<staircast::Query_ray_2<double>>& rays,
                const Measure_options& o)
{
  std::vector<staircast_peers::Peer_hit> hits(rays.size());
  const auto pass = [&] {
    for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = peer.first_hit(rays[i]);
  };
  const Pass_timing timing = time_passes(o.reps, o.pass_budget_seconds, pass, pass);
  m.ns_per_ray = timing.median_seconds * 1e9 / static_cast<double>(std::max<std::size_t>(1, rays.size()));
  m.passes = timing.passes;
  for (const auto& h : hits) {
    m.answers.push_back(Answer{h.is_hit() ? staircast::Hit_kind::hit : staircast::Hit_kind::exit, staircast::Hit_feature::miss,
                               h.is_hit() ? h.rect : staircast::Ray_hit_2<double>::no_rectangle});
    m.t.push_back(h.t);
  }
}

// Embree allocates its BVH partly outside malloc; its memory monitor counts it: the larger figure is kept.
std::size_t own_bytes(const staircast_peers::Embree_tracer& e) { return e.bytes(); }
template <class Peer>
std::size_t own_bytes(const Peer&) { return 0; }

template <class Peer, class Make>
Method_result measure(const std::string& name, const char* arithmetic, const std::vector<staircast::Query_ray_2<double>>& rays,
                      const Measure_options& o, Make make)
{
  Method_result m;
  m.kernel = arithmetic;
  m.method = name;
  m.rays = rays.size();
  const std::size_t before = heap_in_use();
  std::unique_ptr<Peer> peer;
  m.build_seconds = time_once([&] { peer = make(); });
  m.bytes = std::max(heap_growth(before), own_bytes(*peer));
  trace_peer(m, *peer, rays, o);
  return m;
}

}  // namespace

Method_result measure_peer(const std::string& name, const staircast::Scene_2<double>& scene,
                           const std::vector<staircast::Query_ray_2<double>>& all_rays, const Measure_options& o)
{
  const std::vector<staircast::Query_ray_2<double>> rays(all_rays.begin(), all_rays.begin() + std::min(all_rays.size(), o.max_rays));
  using namespace staircast_peers;
  if (name == "grid-dda") return measure<Grid_dda_tracer>(name, "double", rays, o, [&] { return std::make_unique<Grid_dda_tracer>(scene); });
  if (name == "boost-rtree") return measure<Rtree_tracer>(name, "double", rays, o, [&] { return std::make_unique<Rtree_tracer>(scene); });
  if (name == "embree3") return measure<Embree_tracer>(name, "float", rays, o, [&] { return std::make_unique<Embree_tracer>(scene); });
  throw std::invalid_argument("unknown peer '" + name + "'");
}

}  // namespace staircast_app
