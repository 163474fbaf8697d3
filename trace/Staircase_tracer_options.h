// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What a user of Staircase_tracer_2 decides (Tracer_options) and what it reports (Trace_statistics,
// Build_statistics).
#ifndef STAIRCAST_TRACE_STAIRCASE_TRACER_OPTIONS_H
#define STAIRCAST_TRACE_STAIRCASE_TRACER_OPTIONS_H

#include <cstddef>
#include <cstdint>

namespace staircast {

// How a step finds the candidate edges of the next region (docs/tr1.md, "Narrowing"). The ray's line
// crosses a lower chain once, so any run of the chain holding the crossing will do for the binary search;
// the two read different memory and give the same answers.
enum class Narrowing : std::uint8_t {
  edge_span,  // default: the span of the edge crossed (all its Mf pieces' ranges together), read from the
              // edge's own record
  mf_pieces   // the paper's step 5: a binary search of the edge's Mf pieces for the one holding the
              // crossing, then its range [Ms, Mt]; the pieces are kept (one more dependent read per region)
};

struct Tracer_options {
  Narrowing narrowing = Narrowing::edge_span;
};

// What the plain walk of one ray does (Staircase_tracer_2::statistics), for benchmarks and reports.
struct Trace_statistics {
  std::size_t location_regions = 0;   // regions walked before the origin (point location)
  std::size_t traversal_regions = 0;  // regions from the origin to the answer
  std::size_t candidate_edges = 0;    // sum of the candidate ranges searched after the origin
  std::size_t chain_edges = 0;        // sum of the lower chains' lengths of those regions (what a search of
                                      // the whole chain would take, without narrowing)

  Trace_statistics& operator+=(const Trace_statistics& o)
  {
    location_regions += o.location_regions;
    traversal_regions += o.traversal_regions;
    candidate_edges += o.candidate_edges;
    chain_edges += o.chain_edges;
    return *this;
  }
};

// Wall-clock seconds spent building (for benchmarks and reports); zero for what was not built.
struct Build_statistics {
  double stabbing = 0;       // the stabbing grid for the t = 0 answers (first closed-mode query)
  double keys = 0;           // the one sort of the keys, shared by all quadrants
  double partition[4] = {};  // per quadrant (Quadrant_2::index()): keys by reflection, AL1, AL2, Mf/Ms/Mt
  double location[4] = {};   // per quadrant: the point-location structure
};

}  // namespace staircast

#endif
