// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The cross-check of a Staircase_partition_2 with CGAL's Arrangement_2 (docs/partition.md, section 4). The
// only place in staircast that includes Arrangement_2, so that users of the tracer do not pay for it.
#ifndef STAIRCAST_VALIDATE_ARRANGEMENT_CHECK_2_H
#define STAIRCAST_VALIDATE_ARRANGEMENT_CHECK_2_H

#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/validate/Arrangement_check_report.h>

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <stdexcept>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace staircast {

// Inserts the partition's edges, in rank coordinates, into an Arrangement_2 and compares. O((m_e) log m_e).
template <class FT>
Arrangement_check_report check_with_arrangement(const Staircase_partition_2<FT>& part)
{
  using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
  using Traits = CGAL::Arr_segment_traits_2<Kernel>;
  using Arrangement = CGAL::Arrangement_2<Traits>;
  using Point = typename Traits::Point_2;
  using Segment = typename Traits::X_monotone_curve_2;
  using Index = typename Staircase_partition_2<FT>::Index;
  constexpr Index none = Staircase_partition_2<FT>::none;

  if (!part.has_graph()) throw std::invalid_argument("check_with_arrangement: build the partition with keep_graph");
  Arrangement_check_report report;
  const auto problem = [&](const std::string& p) {
    if (report.problems.size() < 8) report.problems.push_back(p);
  };
  const auto point_of = [&](Index v) { return Point(part.vertex_x(v), part.vertex_y(v)); };
  const auto key = [](std::int64_t x, std::int64_t y) { return (x << 32) ^ (y & 0xffffffff); };

  std::unordered_map<std::int64_t, Index> vertex_at;
  std::vector<Segment> segments;
  for (Index v = 0; v < static_cast<Index>(part.vertex_count()); ++v) {
    vertex_at[key(part.vertex_x(v), part.vertex_y(v))] = v;
    for (Direction d : {Direction::east, Direction::north}) {
      const Index w = part.neighbor(v, d);
      if (w != none) segments.emplace_back(point_of(v), point_of(w));
    }
  }
  Arrangement arr;
  CGAL::insert(arr, segments.begin(), segments.end());

  const Partition_counters& c = part.counters();
  report.arr_vertices = arr.number_of_vertices();
  report.arr_edges = arr.number_of_edges();
  report.arr_faces = arr.number_of_faces() - arr.number_of_unbounded_faces();
  report.counts_match = c.m_p == c.formula_m_p() && c.m_e == c.formula_m_e() && c.m_b == c.formula_m_b() &&
                        report.arr_vertices == c.m_p && report.arr_edges == c.m_e && report.arr_faces == c.m_b;
  if (!report.counts_match)
    problem("counts: formula/partition/arrangement m_p " + std::to_string(c.formula_m_p()) + "/" + std::to_string(c.m_p) +
            "/" + std::to_string(report.arr_vertices) + ", m_e " + std::to_string(c.formula_m_e()) + "/" +
            std::to_string(c.m_e) + "/" + std::to_string(report.arr_edges) + ", m_b " + std::to_string(c.formula_m_b()) +
            "/" + std::to_string(c.m_b) + "/" + std::to_string(report.arr_faces));

  const auto id_of = [&](const Point& p) -> Index {
    const auto it = vertex_at.find(key(static_cast<std::int64_t>(CGAL::to_double(p.x())),
                                       static_cast<std::int64_t>(CGAL::to_double(p.y()))));
    return it == vertex_at.end() ? none : it->second;
  };

  // Region k by its start vertex (the lexicographically smallest vertex of its boundary).
  std::unordered_map<Index, Index> region_of_start;
  for (Index k = 0; k < static_cast<Index>(part.region_count()); ++k) region_of_start[*part.upper_begin(k)] = k;
  const auto lex_less = [&](Index a, Index b) {
    return part.vertex_x(a) < part.vertex_x(b) || (part.vertex_x(a) == part.vertex_x(b) && part.vertex_y(a) < part.vertex_y(b));
  };

  report.faces_match = true;
  report.sides_match = true;
  std::vector<char> matched(part.region_count(), 0);
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->is_unbounded()) {
      // Outside the box: the box sides must have no region on their outer side.
      for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) {
        auto cc = *h;
        do {
          const Index a = id_of(cc->source()->point()), b = id_of(cc->target()->point());
          const bool forward = lex_less(a, b);
          const Index e = forward ? part.edge_between(a, b) : part.edge_between(b, a);
          // f lies left of a -> b: above for a forward edge, below for a backward one.
          const Index side = forward ? part.region_above(e) : part.region_below(e);
          if (side != none) {
            report.sides_match = false;
            problem("outer face: box edge has region " + std::to_string(side) + " outside");
          }
        } while (++cc != *h);
      }
      continue;
    }
    if (f->number_of_holes() != 0) {
      report.faces_match = false;
      problem("a bounded face has holes");
    }
    std::vector<Index> cycle;  // counterclockwise
    auto cc = f->outer_ccb();
    do cycle.push_back(id_of(cc->source()->point()));
    while (++cc != f->outer_ccb());
    if (std::find(cycle.begin(), cycle.end(), none) != cycle.end()) {
      report.faces_match = false;
      problem("an arrangement vertex is not a partition vertex");
      continue;
    }
    const auto start = std::min_element(cycle.begin(), cycle.end(), lex_less);
    std::rotate(cycle.begin(), start, cycle.end());
    const auto found = region_of_start.find(cycle.front());
    if (found == region_of_start.end()) {
      report.faces_match = false;
      problem("a face's lowest-left vertex starts no region");
      continue;
    }
    const Index k = found->second;
    // The region's boundary clockwise: Eu from start to end, then El back; reversed, counterclockwise.
    std::vector<Index> expected(part.upper_begin(k), part.upper_end(k));
    expected.insert(expected.end(), std::next(std::make_reverse_iterator(part.lower_end(k))),
                    std::prev(std::make_reverse_iterator(part.lower_begin(k))));
    std::reverse(expected.begin() + 1, expected.end());
    if (expected != cycle || matched[static_cast<std::size_t>(k)]) {
      report.faces_match = false;
      problem("region " + std::to_string(k) + " does not match its face");
      continue;
    }
    matched[static_cast<std::size_t>(k)] = 1;
    for (std::size_t j = 0; j < cycle.size(); ++j) {
      const Index a = cycle[j], b = cycle[(j + 1) % cycle.size()];
      const bool forward = lex_less(a, b);
      const Index e = forward ? part.edge_between(a, b) : part.edge_between(b, a);
      const Index side = forward ? part.region_above(e) : part.region_below(e);
      if (side != k) {
        report.sides_match = false;
        problem("edge " + std::to_string(e) + ": region " + std::to_string(side) + " recorded, face of region " +
                std::to_string(k) + " found");
      }
    }
  }
  if (std::find(matched.begin(), matched.end(), 0) != matched.end()) {
    report.faces_match = false;
    problem("some region has no face");
  }
  return report;
}

}  // namespace staircast

#endif
