// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Requests for the partition's records ahead of use (TR1's memory-access schemes, docs/tr1.md). Each asks
// for cache lines only; no answer depends on them. Every index formed lies in its array.
#ifndef STAIRCAST_TRACE_INTERNAL_PARTITION_PREFETCH_H
#define STAIRCAST_TRACE_INTERNAL_PARTITION_PREFETCH_H

#include <staircast/kernel/internal/Checks.h>
#include <staircast/kernel/internal/Large_array.h>
#include <staircast/partition/Staircase_partition_2.h>

#include <algorithm>
#include <cassert>
#include <cstdint>

namespace staircast {
namespace internal {

// Every cache line of the lower-chain records first..last.
template <class FT>
void prefetch_records(const Staircase_partition_2<FT>& p, std::size_t first, std::size_t last)
{
  using Record = typename Staircase_partition_2<FT>::Lower_position;
  STAIRCAST_CHECK(first <= last && last < p.lower_record_count());
  // Addresses as integers: a pointer stepped past the array's end would be undefined even unread.
  const std::uintptr_t from = reinterpret_cast<std::uintptr_t>(p.lower_records() + first);
  const std::uintptr_t to = reinterpret_cast<std::uintptr_t>(p.lower_records() + last) + sizeof(Record) - 1;
  for (std::uintptr_t at = from; at < to; at += 64) prefetch(reinterpret_cast<const void*>(at));
  prefetch(reinterpret_cast<const void*>(to));
}

// The records a search of the candidates lo..hi reads: its first probes, or, when the range is short, every
// line of lo..hi + 1 (the crossed edge's record and the vertex that ends it are read after the search);
// with the Mf pieces kept, also the first-piece indices of the range (the paper's narrowing reads the
// crossed edge's next).
template <class FT>
void prefetch_search(const Staircase_partition_2<FT>& p, int lo, int hi)
{
  STAIRCAST_CHECK(0 <= lo && lo <= hi + 1 && static_cast<std::size_t>(hi) < p.lower_record_count());
  if (p.has_pieces()) {
    prefetch(p.first_piece_indices() + lo);
    prefetch(p.first_piece_indices() + hi);
  }
  const int count = hi - lo + 1;
  if (count <= 8) {
    prefetch_records(p, static_cast<std::size_t>(lo), static_cast<std::size_t>(hi) + 1);
    return;
  }
  for (int at : {lo, lo + count / 4, lo + count / 2, lo + (3 * count) / 4, hi}) prefetch(p.lower_records() + at);
}

// The record that the search of the region below the edge at pos probes first (the middle of the edge's
// span), asked for before it is known whether that edge is crossed: a search's probes ask for it, so that
// whichever probe turns out to be the crossing, its successor's first record is on the way.
template <class FT>
void prefetch_first_probe_below(const Staircase_partition_2<FT>& p, int pos)
{
  const int first = p.lower_edge_span_first(pos);
  if (first == Staircase_partition_2<FT>::none) return;  // a box side: no region below, no next search
  const int probe = first + (p.lower_edge_span_last(pos) + 1 - first) / 2;
  STAIRCAST_CHECK(0 <= probe && static_cast<std::size_t>(probe) < p.lower_record_count());
  prefetch(p.lower_records() + probe);
}

// The records around pos (pos - 1 .. pos + 3, within the array): where a walk is guessed to cross a chain
// near the edge at pos, before it knows.
template <class FT>
void prefetch_around(const Staircase_partition_2<FT>& p, int pos)
{
  const std::size_t last = p.lower_record_count() - 1;
  const std::size_t first = pos > 0 ? static_cast<std::size_t>(pos) - 1 : 0;
  prefetch_records(p, std::min(first, last), std::min(first + 4, last));
}

// The cache line of the Mf pieces of the edge at pos (the paper's narrowing reads them next).
template <class FT>
void prefetch_pieces(const Staircase_partition_2<FT>& p, int pos)
{
  if (!p.has_pieces()) return;
  const auto piece = p.lower_edge_piece_begin(pos);
  STAIRCAST_CHECK(0 <= piece && static_cast<std::size_t>(piece) <= p.mf_piece_count());
  prefetch(p.mf_pieces() + piece);
}

}  // namespace internal
}  // namespace staircast

#endif
