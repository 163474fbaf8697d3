// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The exact uniform grid (docs/grid.md): the conventional space subdivision, cells listing the rectangles
// that meet them, walked along the ray with exact predicates. Models RayTracer_2; name "grid".
#ifndef STAIRCAST_TRACE_UNIFORM_GRID_TRACER_2_H
#define STAIRCAST_TRACE_UNIFORM_GRID_TRACER_2_H

#include <staircast/kernel/internal/Large_array.h>
#include <staircast/kernel/internal/Parallel_chunks.h>
#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/internal/Canonical_query_2.h>
#include <staircast/trace/internal/Grid_axis_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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
  explicit Uniform_grid_tracer_2(Scene scene, const Traits& traits = Traits(), double cells_per_rectangle = 1.0)
      : scene_(std::move(scene)), traits_(traits)
  {
    std::tie(columns_, rows_) = internal::grid_axes(scene_.box(), cells_per_rectangle * static_cast<double>(scene_.size()));
    const std::size_t nx = columns_.count(), cells = nx * rows_.count();
    if (listings(scene_, columns_, rows_) > std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("the grid's listings exceed 2^32 entries");
    offset_.assign(cells + 1, 0);
    for_each_span(scene_, columns_, rows_, [&](std::size_t, std::size_t c0, std::size_t c1, std::size_t r0, std::size_t r1) {
      for (std::size_t r = r0; r <= r1; ++r)
        for (std::size_t c = c0; c <= c1; ++c) ++offset_[r * nx + c + 1];
    });
    for (std::size_t c = 0; c < cells; ++c) offset_[c + 1] += offset_[c];
    entries_.resize(offset_[cells]);
    internal::Large_vector<std::uint32_t> next(offset_.begin(), offset_.end() - 1);
    for_each_span(scene_, columns_, rows_, [&](std::size_t i, std::size_t c0, std::size_t c1, std::size_t r0, std::size_t r1) {
      for (std::size_t r = r0; r <= r1; ++r)
        for (std::size_t c = c0; c <= c1; ++c) entries_[next[r * nx + c]++] = static_cast<std::uint32_t>(i);
    });
  }

  static constexpr const char* name() { return "grid"; }
  const Scene& scene() const { return scene_; }
  std::size_t columns() const { return columns_.count(); }
  std::size_t rows() const { return rows_.count(); }
  std::size_t listings() const { return entries_.size(); }

  // The structure's bytes beyond the scene, exactly as the constructor will allocate them; O(n), nothing built.
  static std::size_t estimated_bytes(const Scene& scene, double cells_per_rectangle = 1.0)
  {
    const auto axes = internal::grid_axes(scene.box(), cells_per_rectangle * static_cast<double>(scene.size()));
    const std::size_t cells = axes.first.count() * axes.second.count();
    return 4 * (cells + 1) + 4 * listings(scene, axes.first, axes.second) + axes.first.bytes() + axes.second.bytes();
  }
  // What the build needs at its peak: the structure and the fill cursor of every cell.
  static std::size_t estimated_build_bytes(const Scene& scene, double cells_per_rectangle = 1.0)
  {
    const auto axes = internal::grid_axes(scene.box(), cells_per_rectangle * static_cast<double>(scene.size()));
    return estimated_bytes(scene, cells_per_rectangle) + 4 * axes.first.count() * axes.second.count();
  }
  std::size_t bytes() const
  {
    return (offset_.capacity() + entries_.capacity()) * sizeof(std::uint32_t) + columns_.bytes() + rows_.bytes();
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
    walk(q, [&](std::size_t cell) {
      for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k) {
        const std::size_t i = entries_[k];
        if (skip(i)) continue;
        const auto& r = scene_.rectangle(i);
        if (q.origin_in(r)) {
          if (mode == Origin_mode::closed) {
            inside = i;  // lists are in increasing index and every rectangle holding the origin is in the first cell
            return Walk::stop;
          }
          continue;
        }
        const internal::Entry<FT> e = q.entry(r, i);
        if (q.before(e, best)) best = e;
      }
      return best.valid() ? Walk::stop_if_reached : Walk::go_on;
    }, best);
    if (inside != Hit::no_rectangle) return q.make_inside(inside);
    return q.make_hit(best.valid() ? best : exit);
  }

  // The rays' first hits on `threads` threads (0: all cores).
  std::vector<Hit> trace_batch(const std::vector<Ray>& rays, Origin_mode mode = Origin_mode::closed, unsigned threads = 0) const
  {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<Hit> out(rays.size(), Hit::make_miss());
    internal::for_chunks(rays.size(), threads, 1024, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) out[i] = first_hit(rays[i], mode);
    });
    return out;
  }

  // Is some rectangle met at a parameter 0 <= t <= t_max? Precondition: t_max >= 0, d != 0.
  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    const Query q(traits_, ray, &scene_.box());
    if (!q.box_exit(scene_.box()).valid()) return false;
    const auto compare_t = traits_.compare_ray_parameter_2_object();
    bool found = false;
    walk_until(q, [&](std::size_t cell) {
      for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k) {
        const auto& r = scene_.rectangle(entries_[k]);
        if (q.origin_in(r)) {
          if (mode == Origin_mode::closed) return found = true;
          continue;
        }
        const internal::Entry<FT> e = q.entry(r, entries_[k]);
        if (e.valid() && internal::entry_not_after(q, compare_t, e, t_max)) return found = true;
      }
      return false;
    }, [&](bool vertical, const FT& line) {  // the cell's exit line reached at t >= t_max: nothing later counts
      const auto& o = vertical ? ray.ox : ray.oy;
      const auto& d = vertical ? ray.dx : ray.dy;
      return compare_t(line, o, d, vertical ? ray.dx_lo : ray.dy_lo, t_max) != CGAL::SMALLER;
    });
    return found;
  }

  // Calls f(i) for every rectangle i that contains the point (closed), in increasing i.
  template <class F>
  void for_each_containing(const FT& x, const FT& y, F f) const
  {
    const auto& box = scene_.box();
    if (!box.contains(x, y)) return;
    const std::size_t cell = rows_.last_meeting(y) * columns_.count() + columns_.last_meeting(x);
    for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k)
      if (scene_.rectangle(entries_[k]).contains(x, y)) f(static_cast<std::size_t>(entries_[k]));
  }

 private:
  using Query = internal::Canonical_query_2<Traits>;
  using Axis = internal::Grid_axis_2<FT>;
  using Sides = Canonical_sides<FT>;
  enum class Walk { go_on, stop_if_reached, stop };

  // f(i, c0, c1, r0, r1) for every rectangle: the columns c0..c1 and rows r0..r1 it meets.
  template <class F>
  static void for_each_span(const Scene& scene, const Axis& columns, const Axis& rows, F f)
  {
    for (std::size_t i = 0; i < scene.size(); ++i) {
      const auto& r = scene.rectangle(i);
      f(i, columns.first_meeting(r.xmin), columns.last_meeting(r.xmax), rows.first_meeting(r.ymin), rows.last_meeting(r.ymax));
    }
  }
  static std::size_t listings(const Scene& scene, const Axis& columns, const Axis& rows)
  {
    std::size_t total = 0;
    for_each_span(scene, columns, rows, [&](std::size_t, std::size_t c0, std::size_t c1, std::size_t r0, std::size_t r1) {
      total += (c1 - c0 + 1) * (r1 - r0 + 1);
    });
    return total;
  }

  // The walk's position: a cell and the direction of each step in original indices (+1, -1; 0 for an axis
  // the ray does not move along).
  struct Position {
    std::size_t column, row;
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
      p.column = p.step_x < 0 ? columns_.first_meeting(ray.ox) : columns_.last_meeting(ray.ox);
      p.row = p.step_y < 0 ? rows_.first_meeting(ray.oy) : rows_.last_meeting(ray.oy);
      return p;
    }
    // On the near side the ray enters by, the canonical side of a point is the sign of its canonical
    // coordinate minus the crossing's (POSITIVE above the crossing on the x side, beyond it on the y side).
    const auto original = [](CGAL::Sign canonical, bool flip) { return flip ? static_cast<CGAL::Sign>(-canonical) : canonical; };
    const internal::Entry<FT> in = q.entry(box, Hit::no_rectangle);
    if (in.vertical) {
      // Through the near x side x = c: the canonical first column; the row from the boundaries' sides.
      p.column = q.quadrant().flip_x() ? columns_.count() - 1 : 0;
      p.row = entry_cell(rows_, q.quadrant().flip_y(), [&](const FT& y) { return original(q.side(*in.coordinate, y), q.quadrant().flip_y()); });
    } else {
      p.row = q.quadrant().flip_y() ? 0 : rows_.count() - 1;
      p.column = entry_cell(columns_, !q.quadrant().flip_x(), [&](const FT& x) { return original(q.side(x, *in.coordinate), q.quadrant().flip_x()); });
    }
    return p;
  }

  // The cell of `axis` that holds the point u where the ray crosses a side of the box: the one the ray moves
  // into along this axis (`up`: towards +infinity). sign_at(v) is the sign of v - u for a boundary v, from
  // the side predicate, so it is monotone along the axis.
  template <class Sign_at>
  static std::size_t entry_cell(const Axis& axis, bool up, Sign_at sign_at)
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
    return lo;
  }

  // Walks the cells from the first one. visit(cell) says whether to go on, to stop, or to stop when `best`
  // is reached no later than the line the ray leaves the cell by.
  template <class Visit>
  void walk(const Query& q, Visit visit, const internal::Entry<FT>& best) const
  {
    Position p = first_cell(q);
    const std::size_t nx = columns_.count();
    for (std::size_t steps = 0; steps <= nx + rows_.count(); ++steps) {
      const Walk w = visit(p.row * nx + p.column);
      if (w == Walk::stop) return;
      const Step s = exit_of(q, p);
      if (w == Walk::stop_if_reached && (s.vertical ? entry_not_after_vertical(q, best, *s.line) : entry_not_after_horizontal(q, best, *s.line)))
        return;
      if (!advance(p, s)) return;
    }
  }

  // The same for any_hit: visit(cell) true stops; past(vertical, line) true stops after the cell.
  template <class Visit, class Past>
  void walk_until(const Query& q, Visit visit, Past past) const
  {
    Position p = first_cell(q);
    const std::size_t nx = columns_.count();
    for (std::size_t steps = 0; steps <= nx + rows_.count(); ++steps) {
      if (visit(p.row * nx + p.column)) return;
      const Step s = exit_of(q, p);
      if (past(s.vertical, *s.line) || !advance(p, s)) return;
    }
  }

  // How the ray leaves a cell: through its far x side (vertical), its far y side, or the corner (both).
  struct Step {
    bool step_column, step_row, vertical;
    const FT* line;
  };
  Step exit_of(const Query& q, const Position& p) const
  {
    const FT& far_x = columns_.bound(p.step_x < 0 ? p.column : p.column + 1);
    const FT& far_y = rows_.bound(p.step_y > 0 ? p.row + 1 : p.row);
    Step s{false, false, false, nullptr};
    if (p.step_x == 0) s.step_row = true;
    else if (p.step_y == 0) s.step_column = true;
    else {
      const CGAL::Sign at_corner = q.side(far_x, far_y);  // canonical: NEGATIVE leaves by the far x side
      s.step_column = at_corner != CGAL::POSITIVE;
      s.step_row = at_corner != CGAL::NEGATIVE;
    }
    s.vertical = s.step_column;
    s.line = s.vertical ? &far_x : &far_y;
    return s;
  }
  // Moves to the next cell; false when the ray leaves the grid.
  bool advance(Position& p, const Step& s) const
  {
    if (s.step_column && !step(p.column, p.step_x, columns_.count())) return false;
    if (s.step_row && !step(p.row, p.step_y, rows_.count())) return false;
    return true;
  }
  static bool step(std::size_t& index, int direction, std::size_t count)
  {
    if (direction > 0) {
      if (index + 1 >= count) return false;
      ++index;
      return true;
    }
    if (direction < 0 && index > 0) {
      --index;
      return true;
    }
    return false;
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

  Scene scene_;
  Traits traits_;
  Axis columns_, rows_;
  internal::Large_vector<std::uint32_t> offset_, entries_;
};

}  // namespace staircast

#endif
