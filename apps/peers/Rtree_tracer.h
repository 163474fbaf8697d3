// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Boost.Geometry's R-tree (Boost 1.74) as a ray shooter. The rectangles are bulk-loaded (the packing
// constructor, an STR-like sort) into an R*-tree with nodes of at most 8 (of 4 to 16 tried, 4-8 was the fastest on the report's workloads). A ray is queried as the segment from its
// origin to where it leaves the scene box, with the `path(segment, 1)` predicate: the value nearest the
// segment's start along the segment, its distance the relative position along the segment, in double.
// In Boost 1.74 the generator bgi::path() is experimental, declared only under
// BOOST_GEOMETRY_INDEX_DETAIL_EXPERIMENTAL, and that switch also compiles the tree's serialization header,
// which no longer compiles in 1.74. The query machinery for path predicates is not behind the switch, so we
// build the predicate object that bgi::path() would return (detail::predicates::path) ourselves.
// Include this header in one translation unit only (the tree is slow to compile).
#ifndef STAIRCAST_APPS_PEERS_RTREE_TRACER_H
#define STAIRCAST_APPS_PEERS_RTREE_TRACER_H

#include "Peer_hit.h"

#include <boost/iterator/function_output_iterator.hpp>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <vector>

namespace staircast_peers {

class Rtree_tracer {
  using Point = boost::geometry::model::point<double, 2, boost::geometry::cs::cartesian>;
  using Box = boost::geometry::model::box<Point>;
  using Segment = boost::geometry::model::segment<Point>;
  using Value = std::pair<Box, std::uint32_t>;
  using Tree = boost::geometry::index::rtree<Value, boost::geometry::index::rstar<8>>;

 public:
  explicit Rtree_tracer(const staircast::Scene_2<double>& scene) : rects_(scene.rectangles()), box_(scene.box()),
        tree_(values(scene))
  {
  }

  static const char* name() { return "boost-rtree"; }

  Peer_hit first_hit(const staircast::Query_ray_2<double>& ray) const
  {
    const double inv_dx = 1.0 / ray.dx, inv_dy = 1.0 / ray.dy;
    const Slab_interval in_box = slab_interval(box_, ray, inv_dx, inv_dy);
    if (in_box.empty() || in_box.leave < 0) return {};
    const Segment path(Point(ray.ox, ray.oy), Point(ray.ox + in_box.leave * ray.dx, ray.oy + in_box.leave * ray.dy));
    Peer_hit hit;
    const auto keep = [&](const Value& v) { hit = {v.second, slab_entry(rects_[v.second], ray, inv_dx, inv_dy)}; };
    tree_.query(boost::geometry::index::detail::predicates::path<Segment>(path, 1), boost::make_function_output_iterator(keep));
    return hit;
  }

 private:
  static std::vector<Value> values(const staircast::Scene_2<double>& scene)
  {
    std::vector<Value> v;
    v.reserve(scene.size());
    for (std::size_t i = 0; i < scene.size(); ++i) {
      const auto& r = scene.rectangle(i);
      v.emplace_back(Box(Point(r.xmin, r.ymin), Point(r.xmax, r.ymax)), static_cast<std::uint32_t>(i));
    }
    return v;
  }

  std::vector<staircast::Rectangle_2<double>> rects_;
  staircast::Rectangle_2<double> box_;
  Tree tree_;
};

}  // namespace staircast_peers

#endif
