// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Ray_hit_2<FT>: the one result type of every tracer (docs/contract.md, "Output").
#ifndef STAIRCAST_KERNEL_RAY_HIT_2_H
#define STAIRCAST_KERNEL_RAY_HIT_2_H

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace staircast {

enum class Hit_kind : std::uint8_t { hit, exit, miss };

// Where the ray meets the rectangle; `exit` and `miss` for the two non-hit outcomes.
enum class Hit_feature : std::uint8_t { left, right, bottom, top, corner, inside, exit, miss };

inline const char* to_string(Hit_feature f)
{
  switch (f) {
    case Hit_feature::left: return "left";
    case Hit_feature::right: return "right";
    case Hit_feature::bottom: return "bottom";
    case Hit_feature::top: return "top";
    case Hit_feature::corner: return "corner";
    case Hit_feature::inside: return "inside";
    case Hit_feature::exit: return "exit";
    case Hit_feature::miss: return "miss";
  }
  return "?";
}

// Mode of a query: `closed` treats an origin on or inside a rectangle as a hit at t = 0; `exclude_origin`
// ignores every rectangle that contains the origin (secondary rays leaving a surface).
enum class Origin_mode : std::uint8_t { closed, exclude_origin };

template <class FT>
class Ray_hit_2 {
 public:
  static constexpr std::size_t no_rectangle = static_cast<std::size_t>(-1);

  static Ray_hit_2 make_hit(std::size_t rect, Hit_feature f, FT t, FT x, FT y)
  {
    assert(f != Hit_feature::exit && f != Hit_feature::miss);
    return Ray_hit_2(Hit_kind::hit, rect, f, std::move(t), std::move(x), std::move(y));
  }
  static Ray_hit_2 make_exit(FT t, FT x, FT y)
  {
    return Ray_hit_2(Hit_kind::exit, no_rectangle, Hit_feature::exit, std::move(t), std::move(x), std::move(y));
  }
  static Ray_hit_2 make_miss() { return Ray_hit_2(Hit_kind::miss, no_rectangle, Hit_feature::miss, FT(0), FT(0), FT(0)); }

  Hit_kind kind() const { return kind_; }
  bool is_hit() const { return kind_ == Hit_kind::hit; }
  bool is_exit() const { return kind_ == Hit_kind::exit; }
  bool is_miss() const { return kind_ == Hit_kind::miss; }

  // Precondition: is_hit().
  std::size_t rectangle() const { assert(is_hit()); return rect_; }
  Hit_feature feature() const { return feature_; }
  // Precondition: !is_miss().
  const FT& t() const { assert(!is_miss()); return t_; }
  const FT& x() const { assert(!is_miss()); return x_; }
  const FT& y() const { assert(!is_miss()); return y_; }

  // Same outcome, rectangle and feature (not t or the point, which depend on rounding).
  bool same_answer(const Ray_hit_2& o) const
  {
    return kind_ == o.kind_ && feature_ == o.feature_ && rect_ == o.rect_;
  }

 private:
  Ray_hit_2(Hit_kind k, std::size_t r, Hit_feature f, FT t, FT x, FT y)
      : kind_(k), feature_(f), rect_(r), t_(std::move(t)), x_(std::move(x)), y_(std::move(y))
  {
  }

  Hit_kind kind_;
  Hit_feature feature_;
  std::size_t rect_;
  FT t_, x_, y_;
};

}  // namespace staircast

#endif
