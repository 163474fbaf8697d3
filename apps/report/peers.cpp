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
  if (peer == "embree3" || peer == "embree3-quads") return staircast_peers::Embree_tracer::available();
  return peer == "grid-dda" || peer == "boost-rtree";
}

namespace {

// Embree allocates its BVH partly outside malloc; its memory monitor counts it: the larger figure is kept.
std::size_t own_bytes(const staircast_peers::Embree_tracer& e) { return e.bytes(); }
template <class Peer>
std::size_t own_bytes(const Peer&) { return 0; }

template <class Peer>
class Prepared_peer final : public Prepared_method {
 public:
  template <class Make>
  Prepared_peer(const std::string& name, const char* arithmetic, Make make)
  {
    result.kernel = arithmetic;
    result.method = name;
    const std::size_t before = heap_in_use();
    result.build_seconds = time_once([&] { peer_ = make(); });
    result.bytes = std::max(heap_growth(before), own_bytes(*peer_));
  }
  double trace(const std::vector<staircast::Query_ray_2<double>>& rays, bool record) override
  {
    hits_.resize(rays.size());
    const double seconds = time_once([&] {
      for (std::size_t i = 0; i < rays.size(); ++i) hits_[i] = peer_->first_hit(rays[i]);
    });
    if (record) {
      result.rays = rays.size();
      result.answers.clear();
      result.t.clear();
      for (const auto& h : hits_) {
        result.answers.push_back(Answer{h.is_hit() ? staircast::Hit_kind::hit : staircast::Hit_kind::exit, staircast::Hit_feature::miss,
                                        h.is_hit() ? h.rect : staircast::Ray_hit_2<double>::no_rectangle});
        result.t.push_back(h.t);
      }
    }
    return seconds * 1e9 / static_cast<double>(std::max<std::size_t>(1, rays.size()));
  }

 private:
  std::unique_ptr<Peer> peer_;
  std::vector<staircast_peers::Peer_hit> hits_;
};

}  // namespace

std::unique_ptr<Prepared_method> prepare_peer(const std::string& name, const staircast::Scene_2<double>& scene)
{
  using namespace staircast_peers;
  if (name == "grid-dda") return std::make_unique<Prepared_peer<Grid_dda_tracer>>(name, "double", [&] { return std::make_unique<Grid_dda_tracer>(scene); });
  if (name == "boost-rtree") return std::make_unique<Prepared_peer<Rtree_tracer>>(name, "double", [&] { return std::make_unique<Rtree_tracer>(scene); });
  if (name == "embree3") return std::make_unique<Prepared_peer<Embree_tracer>>(name, "float", [&] { return std::make_unique<Embree_tracer>(scene); });
  if (name == "embree3-quads")
    return std::make_unique<Prepared_peer<Embree_tracer>>(name, "float", [&] {
      return std::make_unique<Embree_tracer>(scene, Embree_tracer::Geometry::quads);
    });
  throw std::invalid_argument("unknown peer '" + name + "'");
}

}  // namespace staircast_app
