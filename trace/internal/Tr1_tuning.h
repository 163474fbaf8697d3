// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Every threshold and count of TR1 that was chosen by measurement (docs/tr1.md, "Memory-access schemes";
// docs/benchmarks.md has the measurements), in one place that tests can reach: they set the thresholds to
// zero to run every scheme on small scenes. None of them changes an answer.
#ifndef STAIRCAST_TRACE_INTERNAL_TR1_TUNING_H
#define STAIRCAST_TRACE_INTERNAL_TR1_TUNING_H

#include <cstddef>
#include <cstdint>

namespace staircast {
namespace internal {

struct Tr1_tuning {
  // Anchors per axis and quadrant of the anchor grid: anchor_density * sqrt(n), at least 1.
  double anchor_density = 1.0;
  // trace_batch interleaves the walks of several rays from this many rectangles on; below, the structures
  // stay in the caches and the interleaving only costs.
  std::size_t interleave_from = 20000;
  // From these sizes of the quadrant structures a walk reads (one structure for a single query, those of
  // all the quadrants a batch uses for trace_batch), single walks ask for memory ahead, look ahead along
  // the line, and are walked in pieces.
  std::size_t ask_ahead_from_bytes = std::size_t(8) << 20;
  std::size_t look_ahead_from_bytes = std::size_t(32) << 20;
  std::size_t pieces_from_bytes = std::size_t(24) << 20;
  // A piece starts at every piece_lines-th anchor row (column) after the origin's.
  std::size_t piece_lines = 32;

  static constexpr int counted_run = 8;           // runs of at most this many candidates are counted
  static constexpr std::size_t lanes = 8;         // walks interleaved by trace_batch
  static constexpr std::size_t pieces = 8;        // pieces of one line walked at a time
  static constexpr std::size_t batch_chunk = 256; // rays a thread of trace_batch takes at a time
  static constexpr double cells_ahead = 12;       // anchor cells the look-ahead runs ahead of the walk
};

// How single walks of a structure meet the memory they wait for (docs/tr1.md).
struct Memory_scheme {
  bool ask_ahead = false;   // every probe asks for the next search's first probe, every range for its records
  bool look_ahead = false;  // and a cursor along the line asks for the chains it will meet
  bool in_pieces = false;   // the line walked in interleaved pieces from the anchor rows it crosses
};

// The scheme for walks over `bytes` of quadrant structures; looking ahead and pieces need an anchor grid.
inline Memory_scheme memory_scheme_for(std::size_t bytes, const Tr1_tuning& tuning, bool has_anchor_grid)
{
  Memory_scheme s;
  s.ask_ahead = bytes >= tuning.ask_ahead_from_bytes;
  s.look_ahead = has_anchor_grid && bytes >= tuning.look_ahead_from_bytes;
  s.in_pieces = has_anchor_grid && bytes >= tuning.pieces_from_bytes;
  return s;
}

}  // namespace internal
}  // namespace staircast

#endif
