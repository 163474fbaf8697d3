// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The exact uniform grid (docs/grid.md): the conventional space subdivision, cells listing the rectangles
// that meet them, walked along the ray with exact predicates. Models RayTracer_2; name "grid".
#ifndef STAIRCAST_TRACE_UNIFORM_GRID_TRACER_2_H
#define STAIRCAST_TRACE_UNIFORM_GRID_TRACER_2_H

#include <staircast/kernel/internal/Both_axes.h>
#include <staircast/kernel/internal/Large_array.h>
#include <staircast/kernel/internal/Parallel_chunks.h>
#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/internal/Canonical_query_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/trace/internal/Grid_axis_2.h>
#include <staircast/trace/internal/Hits_in_order.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace staircast {
namespace internal {

// The columns and rows of a grid over a box: about `cells` cells shaped like the box.
template <class FT>
std::pair<Grid_axis_2<FT>, Grid_axis_2<FT>> grid_axes(const Rectangle_2<FT>& box, double cells)
{
  const double w = CGAL::to_double(box.xmax) - CGAL::to_double(box.xmin), h = CGAL::to_double(box.ymax) - CGAL::to_double(box.ymin);
  cells = std::max(1.0, std::min(cells, 1e9));
  double nx = 1, ny = 1;
  if (w > 0 && h > 0 && std::isfinite(w / h)) {
    nx = std::ceil(std::sqrt(cells * w / h));
    nx = std::max(1.0, std::min(nx, cells));
    ny = std::max(1.0, std::ceil(cells / nx));
  } else if (w > 0) {
    nx = cells;  // a box of zero height (or one so flat its aspect overflows): one row
  } else if (h > 0) {
    ny = cells;
  }
  return {Grid_axis_2<FT>(box.xmin, box.xmax, static_cast<std::size_t>(nx)), Grid_axis_2<FT>(box.ymin, box.ymax, static_cast<std::size_t>(ny))};
}

}  // namespace internal

template <class Traits_>
class Uniform_grid_tracer_2 {
 public:
  using Traits = Traits_;
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Hit = Ray_hit_2<FT>;
  using Scene = Scene_2<FT>;
  static_assert(internal::is_ray_shooting_traits<Traits>::value, STAIRCAST_TRAITS_CONCEPT_MESSAGE);

  // O(n + cells + listings) (docs/grid.md). About `cells_per_rectangle * n` cells.
  // Throws std::length_error when the listings exceed 32-bit offsets (then estimated_bytes is over 16 GiB).
  // With `local_partition_from` > 0, every cell that lists at least that many rectangles also carries the
  // staircase partition of its rectangles clipped to the cell (TR1 on the cell: docs/grid.md, "Local
  // partitions"), and the walk asks it instead of testing the list.
  explicit Uniform_grid_tracer_2(Scene scene, const Traits& traits = Traits(), double cells_per_rectangle = 1.0,
                                 std::size_t local_partition_from = 0)
      : scene_(std::move(scene)), traits_(traits)
  {
    std::tie(columns_, rows_) = internal::grid_axes(scene_.box(), cells_per_rectangle * static_cast<double>(scene_.size()));
    const std::size_t n = scene_.size(), nx = columns_.count(), cells = nx * rows_.count();
    if (n > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("the grid's rectangles exceed 2^32");
    // Every rectangle's columns and rows, found once (columns and rows on two threads for large scenes).
    internal::Large_vector<std::uint32_t> span(4 * n);  // c0, c1, r0, r1 of rectangle i at 4i
    const auto& in = scene_.rectangles();
    internal::both_axes(n >= parallel_from, [&] {
      for (std::size_t i = 0; i < n; ++i) {
        span[4 * i] = static_cast<std::uint32_t>(columns_.first_meeting(in[i].xmin));
        span[4 * i + 1] = static_cast<std::uint32_t>(columns_.last_meeting(in[i].xmax));
      }
      return 0;
    }, [&] {
      for (std::size_t i = 0; i < n; ++i) {
        span[4 * i + 2] = static_cast<std::uint32_t>(rows_.first_meeting(in[i].ymin));
        span[4 * i + 3] = static_cast<std::uint32_t>(rows_.last_meeting(in[i].ymax));
      }
      return 0;
    });
    const auto for_each_cell_of = [&](std::size_t i, auto f) {
      for (std::size_t r = span[4 * i + 2]; r <= span[4 * i + 3]; ++r)
        for (std::size_t c = span[4 * i]; c <= span[4 * i + 1]; ++c) f(r * nx + c);
    };
    const internal::Large_vector<std::uint32_t> position = sort_by_cell(span, cells);
    // The lists in increasing scene index (the first rectangle of a list holding the origin is the least),
    // naming positions in rects_.
    internal::Large_vector<std::uint32_t> next(cells + 1, 0);
    std::size_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      total += std::size_t(span[4 * i + 1] - span[4 * i] + 1) * (span[4 * i + 3] - span[4 * i + 2] + 1);
      for_each_cell_of(i, [&](std::size_t cell) { ++next[cell + 1]; });
    }
    if (total > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("the grid's listings exceed 2^32 entries");
    for (std::size_t c = 0; c < cells; ++c) next[c + 1] += next[c];
    offset_.assign(next.begin(), next.end());
    entries_.resize(total);
    for (std::size_t i = 0; i < n; ++i) for_each_cell_of(i, [&](std::size_t cell) { entries_[next[cell]++] = position[i]; });
    if (local_partition_from > 0) build_local_partitions(local_partition_from);
  }

  static constexpr const char* name() { return "grid"; }
  // Builds the local partitions' structures now (else each quadrant's on its first use).
  void build_all(bool parallel = false) const
  {
    for (const auto& l : locals_) l->tracer.build_all(parallel);
  }
  std::size_t local_partitions() const { return locals_.size(); }
  const Scene& scene() const { return scene_; }
  std::size_t columns() const { return columns_.count(); }
  std::size_t rows() const { return rows_.count(); }
  std::size_t listings() const { return entries_.size(); }

  // The structure's bytes beyond the scene, exactly as the constructor will allocate them; O(n), nothing built.
  static std::size_t estimated_bytes(const Scene& scene, double cells_per_rectangle = 1.0)
  {
    const auto axes = internal::grid_axes(scene.box(), cells_per_rectangle * static_cast<double>(scene.size()));
    const std::size_t cells = axes.first.count() * axes.second.count();
    return 4 * (cells + 1) + 4 * listings(scene.rectangles(), axes.first, axes.second) + axes.first.bytes() + axes.second.bytes() +
           scene.size() * (sizeof(Rectangle_2<FT>) + sizeof(std::uint32_t));
  }
  // What the build needs at its peak: the structure, the fill cursor of every cell, and per rectangle its
  // columns and rows and its position in the cell order.
  static std::size_t estimated_build_bytes(const Scene& scene, double cells_per_rectangle = 1.0)
  {
    const auto axes = internal::grid_axes(scene.box(), cells_per_rectangle * static_cast<double>(scene.size()));
    return estimated_bytes(scene, cells_per_rectangle) + 4 * (axes.first.count() * axes.second.count() + 1) + 20 * scene.size();
  }
  std::size_t bytes() const
  {
    std::size_t local = local_of_.capacity() * sizeof(std::uint32_t);
    for (const auto& l : locals_) local += l->tracer.bytes() + l->position.capacity() * sizeof(std::uint32_t);
    return (offset_.capacity() + entries_.capacity() + id_.capacity()) * sizeof(std::uint32_t) + rects_.capacity() * sizeof(Rectangle_2<FT>) +
           columns_.bytes() + rows_.bytes() + local;
  }

  Hit first_hit(const Ray& ray, Origin_mode mode = Origin_mode::closed) const { return first_hit(ray, mode, internal::No_skip()); }

  // The first hit among the rectangles i with skip(i) false. Precondition: !ray.has_zero_direction().
  template <class Skip>
  Hit first_hit(const Ray& ray, Origin_mode mode, const Skip& skip) const
  {
    const Query q(traits_, ray, &scene_.box());
    const internal::Entry<FT> exit = q.box_exit(scene_.box());
    if (!exit.valid()) return Hit::make_miss();
    internal::Entry<FT> best;
    std::size_t inside = Hit::no_rectangle;
    const auto scan = [&](std::size_t cell) {
      if (const Local* local = local_partition(cell)) {
        const Hit h = local->tracer.first_hit(ray, mode, local_skip(q, *local, mode, skip));
        if (!h.is_hit()) return false;
        const std::uint32_t j = local->position[h.rectangle()];
        if (h.feature() == Hit_feature::inside) {  // mode closed, the origin in this cell: the least index holding it
          inside = id_[j];
          return true;
        }
        const internal::Entry<FT> e = q.entry(rects_[j], id_[j]);  // the clipped rectangle's entry is the rectangle's
        if (q.before(e, best)) best = e;
        return false;
      }
      for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k) {
        const std::uint32_t j = entries_[k];
        const std::size_t i = id_[j];
        if (skip(i)) continue;
        const auto& r = rects_[j];
        if (q.origin_in(r)) {
          if (mode == Origin_mode::closed) {
            inside = i;  // lists are in increasing index and every rectangle holding the origin is in the first cell
            return true;
          }
          continue;
        }
        const internal::Entry<FT> e = q.entry(r, i);
        if (q.before(e, best)) best = e;
      }
      return false;
    };
    // Done after a cell when the best entry is reached no later than the line the ray leaves it by.
    walk(q, scan, [&](bool vertical, const FT& line) {
      return best.valid() && (vertical ? entry_not_after_vertical(q, best, line) : entry_not_after_horizontal(q, best, line));
    });
    if (inside != Hit::no_rectangle) return q.make_inside(inside);
    return q.make_hit(best.valid() ? best : exit);
  }

  // The rays' first hits on `threads` threads (0: all cores).
  std::vector<Hit> trace_batch(const std::vector<Ray>& rays, Origin_mode mode = Origin_mode::closed, unsigned threads = 0) const
  {
    return internal::first_hits(*this, rays, mode, threads, 1024);
  }
  // The same into `hits`, resized to the rays' count (its storage reused: nothing allocated when it is
  // large enough); after an exception its content is unspecified.
  void trace_batch(const std::vector<Ray>& rays, std::vector<Hit>& hits, Origin_mode mode = Origin_mode::closed, unsigned threads = 0) const
  {
    internal::first_hits(*this, rays, mode, threads, 1024, hits);
  }

  // Is some rectangle met at a parameter 0 <= t <= t_max? Precondition: t_max >= 0, d != 0.
  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    const Query q(traits_, ray, &scene_.box());
    if (!q.box_exit(scene_.box()).valid()) return false;
    const auto compare_t = traits_.compare_ray_parameter_2_object();
    bool found = false;
    walk(q, [&](std::size_t cell) {
      if (const Local* local = local_partition(cell)) {
        const Hit h = local->tracer.first_hit(ray, mode, local_skip(q, *local, mode, internal::No_skip()));
        if (!h.is_hit()) return false;
        if (h.feature() == Hit_feature::inside) return found = true;
        const std::uint32_t j = local->position[h.rectangle()];
        return found = internal::entry_not_after(q, compare_t, q.entry(rects_[j], id_[j]), t_max);
      }
      for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k) {
        const auto& r = rects_[entries_[k]];
        if (q.origin_in(r)) {
          if (mode == Origin_mode::closed) return found = true;
          continue;
        }
        const internal::Entry<FT> e = q.entry(r, id_[entries_[k]]);
        if (e.valid() && internal::entry_not_after(q, compare_t, e, t_max)) return found = true;
      }
      return false;
    }, [&](bool vertical, const FT& line) { return reached_not_before(compare_t, ray, vertical, line, t_max); });
    return found;
  }

  // The hits of the rectangles i with skip(i) false that the ray meets at a parameter t <= *t_max (any t
  // when t_max is null), by the exact t of their entries, ties by i (internal::hits_in_order). One walk,
  // to the cell the ray leaves at or after t_max (or out of the box), every listed rectangle tested (a
  // local partition's hits taken in order from it), then a sort of the entries that drops the repeats of a
  // rectangle listed in several cells (internal::Found_hits). Precondition: d != 0, t_max null or >= 0.
  template <class Skip>
  std::vector<Hit> hits_in_order(const Ray& ray, const FT* t_max, Origin_mode mode, const Skip& skip) const
  {
    const Query q(traits_, ray, &scene_.box());
    if (!q.box_exit(scene_.box()).valid()) return {};
    const auto compare_t = traits_.compare_ray_parameter_2_object();
    internal::Found_hits<Traits> found(q, traits_, t_max, mode);
    walk(q, [&](std::size_t cell) {
      if (const Local* local = local_partition(cell)) {
        // The clipped part's hit stands for the rectangle's, whose own entry is no later.
        for (const Hit& h : internal::hits_in_order(local->tracer, ray, t_max, mode, local_skip(q, *local, mode, skip))) {
          const std::uint32_t j = local->position[h.rectangle()];
          found.take(rects_[j], id_[j]);
        }
        return false;
      }
      for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k) {
        const std::uint32_t j = entries_[k];
        if (!skip(static_cast<std::size_t>(id_[j]))) found.take(rects_[j], id_[j]);
      }
      return false;
    }, [&](bool vertical, const FT& line) { return t_max && reached_not_before(compare_t, ray, vertical, line, *t_max); });
    return found.hits();
  }

  // Calls f(i) for every rectangle i that contains the point (closed), in the order of a cell's list.
  template <class F>
  void for_each_containing(const FT& x, const FT& y, F f) const
  {
    const auto& box = scene_.box();
    if (!box.contains(x, y)) return;
    const std::size_t cell = rows_.last_meeting(y) * columns_.count() + columns_.last_meeting(x);
    for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k)
      if (rects_[entries_[k]].contains(x, y)) f(static_cast<std::size_t>(id_[entries_[k]]));
  }

 private:
  using Query = internal::Canonical_query_2<Traits>;
  using Axis = internal::Grid_axis_2<FT>;
  static constexpr std::size_t parallel_from = 1 << 16;  // rectangles from which the build uses two threads

  // f(i, c0, c1, r0, r1) for every rectangle: the columns c0..c1 and rows r0..r1 it meets.
  template <class Rects, class F>
  static void for_each_span(const Rects& rects, const Axis& columns, const Axis& rows, F f)
  {
    for (std::size_t i = 0; i < rects.size(); ++i) {
      const auto& r = rects[i];
      f(i, columns.first_meeting(r.xmin), columns.last_meeting(r.xmax), rows.first_meeting(r.ymin), rows.last_meeting(r.ymax));
    }
  }
  template <class Rects>
  static std::size_t listings(const Rects& rects, const Axis& columns, const Axis& rows)
  {
    std::size_t total = 0;
    for_each_span(rects, columns, rows, [&](std::size_t, std::size_t c0, std::size_t c1, std::size_t r0, std::size_t r1) {
      total += (c1 - c0 + 1) * (r1 - r0 + 1);
    });
    return total;
  }

  // The tracer's own copy of the rectangles, in the order of the cell of their lower-left corner (row by
  // row; by index within a cell): the rectangles a cell lists then lie together in memory, mostly in the
  // cell's own stretch, so that a walk reads a few cache lines per cell instead of one per rectangle.
  // id_[j] is the scene's index of rects_[j]; returns the inverse, the position in rects_ of each scene
  // index. A counting sort, stable.
  internal::Large_vector<std::uint32_t> sort_by_cell(const internal::Large_vector<std::uint32_t>& span, std::size_t cells)
  {
    const auto& in = scene_.rectangles();
    const std::size_t nx = columns_.count();
    internal::Large_vector<std::uint32_t> start(cells + 1, 0), position(in.size());
    const auto cell_of = [&](std::size_t i) { return std::size_t(span[4 * i + 2]) * nx + span[4 * i]; };
    for (std::size_t i = 0; i < in.size(); ++i) ++start[cell_of(i) + 1];
    for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
    id_.resize(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      position[i] = start[cell_of(i)]++;
      id_[position[i]] = static_cast<std::uint32_t>(i);
    }
    rects_.reserve(in.size());
    for (std::uint32_t i : id_) rects_.push_back(in[i]);
    return position;
  }

  // The walk's position: a cell and the direction of each step in original indices (+1, -1; 0 for an axis
  // the ray does not move along).
  struct Position {
    std::ptrdiff_t column, row;
    int step_x, step_y;
  };

  // The cell the walk starts in (docs/grid.md, "One query", step 2). Precondition: the ray meets the box.
  Position first_cell(const Query& q) const
  {
    const Ray& ray = q.ray();
    Position p;
    p.step_x = q.moves_x() ? (q.quadrant().flip_x() ? -1 : 1) : 0;
    p.step_y = q.moves_y() ? (q.quadrant().flip_y() ? 1 : -1) : 0;
    const auto& box = scene_.box();
    if (q.origin_in(box)) {
      p.column = static_cast<std::ptrdiff_t>(p.step_x < 0 ? columns_.first_meeting(ray.ox) : columns_.last_meeting(ray.ox));
      p.row = static_cast<std::ptrdiff_t>(p.step_y < 0 ? rows_.first_meeting(ray.oy) : rows_.last_meeting(ray.oy));
      return p;
    }
    // On the near side the ray enters by, the canonical side of a point is the sign of its canonical
    // coordinate minus the crossing's (POSITIVE above the crossing on the x side, beyond it on the y side).
    const auto original = [](CGAL::Sign canonical, bool flip) { return flip ? static_cast<CGAL::Sign>(-canonical) : canonical; };
    const internal::Entry<FT> in = q.entry(box, Hit::no_rectangle);
    if (in.vertical) {
      // Through the near x side x = c: the canonical first column; the row from the boundaries' sides.
      p.column = q.quadrant().flip_x() ? static_cast<std::ptrdiff_t>(columns_.count()) - 1 : 0;
      p.row = entry_cell(rows_, q.quadrant().flip_y(), [&](const FT& y) { return original(q.side(*in.coordinate, y), q.quadrant().flip_y()); });
    } else {
      p.row = q.quadrant().flip_y() ? 0 : static_cast<std::ptrdiff_t>(rows_.count()) - 1;
      p.column = entry_cell(columns_, !q.quadrant().flip_x(), [&](const FT& x) { return original(q.side(x, *in.coordinate), q.quadrant().flip_x()); });
    }
    return p;
  }

  // The cell of `axis` that holds the point u where the ray crosses a side of the box: the one the ray moves
  // into along this axis (`up`: towards +infinity). sign_at(v) is the sign of v - u for a boundary v, from
  // the side predicate, so it is monotone along the axis.
  template <class Sign_at>
  static std::ptrdiff_t entry_cell(const Axis& axis, bool up, Sign_at sign_at)
  {
    std::size_t lo = 0, hi = axis.count() - 1;  // the answer lies in [lo, hi]
    while (lo < hi) {
      if (!up) {  // the least cell whose upper boundary is not below u
        const std::size_t mid = lo + (hi - lo) / 2;
        if (sign_at(axis.bound(mid + 1)) != CGAL::NEGATIVE) hi = mid;
        else lo = mid + 1;
      } else {  // the greatest cell whose lower boundary is not above u
        const std::size_t mid = lo + (hi - lo + 1) / 2;
        if (sign_at(axis.bound(mid)) != CGAL::POSITIVE) lo = mid;
        else hi = mid - 1;
      }
    }
    return static_cast<std::ptrdiff_t>(lo);
  }

  // Walks the cells from the first one: visit(cell) true stops there; else stop_after(vertical, line), given
  // the line the ray leaves the cell by (docs/grid.md, "One query", steps 4 and 5), true stops after it.
  template <class Visit, class Stop_after>
  void walk(const Query& q, Visit visit, Stop_after stop_after) const
  {
    Position p = first_cell(q);
    const std::ptrdiff_t nx = static_cast<std::ptrdiff_t>(columns_.count()), ny = static_cast<std::ptrdiff_t>(rows_.count());
    const std::ptrdiff_t far_x_offset = p.step_x < 0 ? 0 : 1, far_y_offset = p.step_y > 0 ? 1 : 0;  // the far boundaries
    for (std::ptrdiff_t steps = 0; steps <= nx + ny; ++steps) {
      if (visit(static_cast<std::size_t>(p.row * nx + p.column))) return;
      const FT& far_x = columns_.bound(static_cast<std::size_t>(p.column + far_x_offset));
      const FT& far_y = rows_.bound(static_cast<std::size_t>(p.row + far_y_offset));
      // Through the far x side, the far y side, or the corner (both); never along an axis the ray keeps.
      bool step_column = p.step_x != 0, step_row = p.step_y != 0;
      if (step_column && step_row) {
        const CGAL::Sign at_corner = q.side(far_x, far_y);  // canonical: NEGATIVE leaves by the far x side
        step_column = at_corner != CGAL::POSITIVE;
        step_row = at_corner != CGAL::NEGATIVE;
      }
      if (stop_after(step_column, step_column ? far_x : far_y)) return;
      if (step_column) {
        p.column += p.step_x;
        if (p.column < 0 || p.column >= nx) return;
      }
      if (step_row) {
        p.row += p.step_y;
        if (p.row < 0 || p.row >= ny) return;
      }
    }
  }

  // Is the cell's exit line x = line (`vertical`) or y = line reached at t >= t_max? Then nothing beyond the
  // cell is met by t_max.
  template <class Compare_t>
  static bool reached_not_before(const Compare_t& compare_t, const Ray& ray, bool vertical, const FT& line, const FT& t_max)
  {
    return compare_t(line, vertical ? ray.ox : ray.oy, vertical ? ray.dx : ray.dy, vertical ? ray.dx_lo : ray.dy_lo, t_max) != CGAL::SMALLER;
  }

  // Is entry b reached at a parameter no later than the vertical line x = c (canonical)?
  static bool entry_not_after_vertical(const Query& q, const internal::Entry<FT>& b, const FT& c)
  {
    if (b.vertical) return q.compare_x(*b.coordinate, c) != CGAL::LARGER;
    return q.side(c, *b.coordinate) != CGAL::NEGATIVE;  // side(c, y) >= 0: the line y is reached first or together
  }
  // ... no later than the horizontal line y = c?
  static bool entry_not_after_horizontal(const Query& q, const internal::Entry<FT>& b, const FT& c)
  {
    if (!b.vertical) return q.compare_y(*b.coordinate, c) != CGAL::SMALLER;  // canonical y decreases along the ray
    return q.side(*b.coordinate, c) != CGAL::POSITIVE;
  }

  // A dense cell's staircase partition: TR1 on the cell's rectangles clipped to it, the cell its box, local
  // index j naming rects_[position[j]]. The lists are in increasing scene index, and so are the local indices.
  struct Local {
    Staircase_tracer_2<Traits> tracer;
    std::vector<std::uint32_t> position;
  };
  const Local* local_partition(std::size_t cell) const
  {
    if (local_of_.empty() || local_of_[cell] == 0) return nullptr;
    return locals_[local_of_[cell] - 1].get();
  }
  // What the local partition skips: what the caller skips, and in mode exclude_origin every rectangle holding
  // the origin (its clipped part in a later cell does not hold the origin, but the ray is inside it there).
  template <class Skip>
  auto local_skip(const Query& q, const Local& local, Origin_mode mode, const Skip& skip) const
  {
    return [&q, &local, mode, &skip, this](std::size_t j) {
      const std::uint32_t p = local.position[j];
      return skip(static_cast<std::size_t>(id_[p])) || (mode == Origin_mode::exclude_origin && q.origin_in(rects_[p]));
    };
  }
  void build_local_partitions(std::size_t from)
  {
    const std::size_t nx = columns_.count(), cells = nx * rows_.count();
    for (std::size_t cell = 0; cell < cells; ++cell) {
      if (offset_[cell + 1] - offset_[cell] < from) continue;
      const std::size_t c = cell % nx, r = cell / nx;
      const Rectangle_2<FT> box{columns_.bound(c), rows_.bound(r), columns_.bound(c + 1), rows_.bound(r + 1)};
      std::vector<Rectangle_2<FT>> clipped;
      std::vector<std::uint32_t> position;
      for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k) {
        const Rectangle_2<FT>& a = rects_[entries_[k]];
        // Clipping by min and max of input coordinates and cell bounds: exact.
        clipped.push_back({a.xmin < box.xmin ? box.xmin : a.xmin, a.ymin < box.ymin ? box.ymin : a.ymin,
                           box.xmax < a.xmax ? box.xmax : a.xmax, box.ymax < a.ymax ? box.ymax : a.ymax});
        position.push_back(entries_[k]);
      }
      if (local_of_.empty()) local_of_.assign(cells, 0);
      locals_.push_back(std::make_unique<const Local>(Local{Staircase_tracer_2<Traits>(Scene(std::move(clipped), box), traits_), std::move(position)}));
      local_of_[cell] = static_cast<std::uint32_t>(locals_.size());
    }
  }

  Scene scene_;
  Traits traits_;
  Axis columns_, rows_;
  std::vector<std::unique_ptr<const Local>> locals_;
  internal::Large_vector<std::uint32_t> local_of_;  // per cell: 1 + its index in locals_, 0 for none (empty: no local partitions)
  internal::Large_vector<Rectangle_2<FT>> rects_;  // in cell order (sort_by_cell)
  internal::Large_vector<std::uint32_t> id_;        // the scene's index of rects_[j]
  internal::Large_vector<std::uint32_t> offset_, entries_;  // per cell, its stretch of entries_ (indices into rects_)
};

}  // namespace staircast

#endif
