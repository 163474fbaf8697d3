// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Everything a Staircase_tracer_2 owns: the scene, the shared key sort, the four quadrant structures (the
// partition, its point location, the memory scheme of its walks) and the stabbing grid, each built on
// first use, once, safely from several threads. Kept on the heap behind the tracer, so that moving the
// tracer keeps every address the structures and queries hold.
#ifndef STAIRCAST_TRACE_INTERNAL_STAIRCASE_STRUCTURES_H
#define STAIRCAST_TRACE_INTERNAL_STAIRCASE_STRUCTURES_H

#include <staircast/kernel/internal/Stopwatch.h>
#include <staircast/trace/Stabbing_grid_2.h>
#include <staircast/trace/Staircase_tracer_options.h>
#include <staircast/trace/internal/Region_walk.h>
#include <staircast/trace/internal/Tr1_tuning.h>

#include <array>
#include <atomic>
#include <future>
#include <memory>
#include <mutex>

namespace staircast {
namespace internal {

// One quadrant's structure: the partition as the walks read it, its point location, and how single walks
// of it meet memory (decided once, from its size: Tr1_tuning).
template <class Traits, class Point_location>
struct Quadrant_structure : Searched_partition<typename Traits::FT> {
  Quadrant_structure(Staircase_partition_2<typename Traits::FT>&& p, Narrowing n) : Searched_partition<typename Traits::FT>{std::move(p), n} {}
  Point_location location;
  Memory_scheme scheme;
  std::size_t bytes() const { return this->partition.bytes() + location.bytes(); }
};

template <class Traits, class Point_location>
class Staircase_structures {
 public:
  using FT = typename Traits::FT;
  using Scene = Scene_2<FT>;
  using Partition = Staircase_partition_2<FT>;
  using Structure = Quadrant_structure<Traits, Point_location>;

  Staircase_structures(Scene scene, const Traits& traits, Tracer_options options, const Tr1_tuning& tuning)
      : scene_(std::move(scene)), traits_(traits), options_(options), tuning_(tuning), context_(traits_, scene_)
  {
  }
  Staircase_structures(const Staircase_structures&) = delete;
  Staircase_structures& operator=(const Staircase_structures&) = delete;

  const Scene& scene() const { return scene_; }
  const Traits& traits() const { return traits_; }
  const Tr1_tuning& tuning() const { return tuning_; }
  const Walk_context<Traits>& context() const { return context_; }

  // The structure of quadrant q, built on first use. A query after the build pays one acquire load.
  const Structure& structure(Quadrant_2 q) const
  {
    Slot& slot = slots_[static_cast<std::size_t>(q.index())];
    if (const Structure* built = slot.ready.load(std::memory_order_acquire)) return *built;
    std::call_once(slot.once, [&] {
      const auto& keys = base_keys();
      Partition_options build;
      build.keep_pieces = options_.narrowing == Narrowing::mf_pieces;
      auto st = time_into(slot.partition_seconds,
                          [&] { return std::make_unique<Structure>(Partition(scene_, keys, q, build), options_.narrowing); });
      time_into(slot.location_seconds, [&] { st->location = Point_location(st->partition, scene_.size(), tuning_); });
      st->scheme = memory_scheme_for(st->bytes(), tuning_, Point_location::has_anchor_grid);
      st->pieces_ahead = st->scheme.ask_ahead;
      slot.structure = std::move(st);
      slot.ready.store(slot.structure.get(), std::memory_order_release);
    });
    return *slot.structure;
  }
  bool is_built(Quadrant_2 q) const { return slots_[static_cast<std::size_t>(q.index())].ready.load(std::memory_order_acquire) != nullptr; }

  // The four quadrant structures. With `parallel`: the key sort first, one axis per core (the other
  // thread waits for it), then each thread builds two quadrants, one after the other on the memory the one
  // before freed.
  void build_quadrants(bool parallel) const
  {
    if (!parallel) {
      const Block_reuse_scope reuse;
      base_keys();  // sorted once; every quadrant derives its keys from it
      for (Quadrant_2 q : Quadrant_2::all()) structure(q);
      return;
    }
    // A future, not a bare thread: an exception on either thread reaches the caller (the future's
    // destructor waits for the other thread first).
    std::future<void> other = std::async(std::launch::async, [&] {
      const Block_reuse_scope reuse;
      structure(Quadrant_2::all()[0]);  // waits for the keys
      structure(Quadrant_2::all()[2]);
    });
    {
      const Block_reuse_scope reuse;
      base_keys(true);
      structure(Quadrant_2::all()[1]);
      structure(Quadrant_2::all()[3]);
    }
    other.get();
  }

  // The stabbing grid (t = 0 answers in mode closed), built on first use; with `parallel`, its two axes
  // are sorted on two threads.
  const Stabbing_grid_2<FT>& stabbing(bool parallel = false) const
  {
    if (const Stabbing_grid_2<FT>* built = stabbing_slot_.ready.load(std::memory_order_acquire)) return *built;
    std::call_once(stabbing_slot_.once, [&] {
      stabbing_slot_.grid = time_into(stabbing_slot_.seconds, [&] { return std::make_unique<Stabbing_grid_2<FT>>(scene_, parallel); });
      stabbing_slot_.ready.store(stabbing_slot_.grid.get(), std::memory_order_release);
    });
    return *stabbing_slot_.grid;
  }

  // Memory of everything built so far: the quadrant structures, the shared key tables, the stabbing grid.
  std::size_t bytes() const
  {
    std::size_t total = 0;
    for (const Slot& slot : slots_)
      if (const Structure* st = slot.ready.load(std::memory_order_acquire)) total += st->bytes();
    if (key_slot_.keys) total += key_slot_.keys->bytes();
    if (const Stabbing_grid_2<FT>* grid = stabbing_slot_.ready.load(std::memory_order_acquire)) total += grid->bytes();
    return total;
  }
  // Build times so far. Read it after the builds it reports on have finished.
  Build_statistics build_statistics() const
  {
    Build_statistics b;
    b.stabbing = stabbing_slot_.seconds;
    b.keys = key_slot_.seconds;
    for (std::size_t i = 0; i < 4; ++i) {
      b.partition[i] = slots_[i].partition_seconds;
      b.location[i] = slots_[i].location_seconds;
    }
    return b;
  }

 private:
  // The keys of quadrant x+y-, sorted once (O(n log n)); the other quadrants derive theirs in O(n). With
  // `parallel`, the two axes are sorted on two threads.
  const typename Partition::Keys& base_keys(bool parallel = false) const
  {
    std::call_once(key_slot_.once, [&] {
      key_slot_.keys = time_into(key_slot_.seconds, [&] { return std::make_unique<typename Partition::Keys>(scene_, Quadrant_2(false, false), parallel); });
    });
    return *key_slot_.keys;
  }

  // Each slot is built once (std::call_once); `ready` publishes the result.
  struct Slot {
    std::once_flag once;
    std::atomic<const Structure*> ready{nullptr};
    std::unique_ptr<Structure> structure;
    double partition_seconds = 0, location_seconds = 0;
  };
  struct Stabbing_slot {
    std::once_flag once;
    std::atomic<const Stabbing_grid_2<FT>*> ready{nullptr};
    std::unique_ptr<Stabbing_grid_2<FT>> grid;
    double seconds = 0;
  };
  struct Key_slot {
    std::once_flag once;
    std::unique_ptr<typename Partition::Keys> keys;
    double seconds = 0;
  };

  const Scene scene_;
  const Traits traits_;
  const Tracer_options options_;
  const Tr1_tuning tuning_;
  const Walk_context<Traits> context_;
  mutable std::array<Slot, 4> slots_;
  mutable Stabbing_slot stabbing_slot_;
  mutable Key_slot key_slot_;
};

}  // namespace internal
}  // namespace staircast

#endif
