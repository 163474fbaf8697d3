// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Scene_2<FT>: closed axis-parallel rectangles in a closed box (docs/contract.md, "Input").
#ifndef STAIRCAST_KERNEL_SCENE_2_H
#define STAIRCAST_KERNEL_SCENE_2_H

#include <CGAL/number_utils.h>

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace staircast {

// A closed rectangle [xmin, xmax] x [ymin, ymax]; zero width or height allowed. Kept as four numbers rather
// than a kernel Iso_rectangle_2: reading coordinates back from an Epeck object allocates lazy nodes.
template <class FT>
struct Rectangle_2 {
  FT xmin, ymin, xmax, ymax;

  bool is_valid() const { return !(xmax < xmin) && !(ymax < ymin); }
  bool contains(const FT& x, const FT& y) const { return !(x < xmin) && !(xmax < x) && !(y < ymin) && !(ymax < y); }
  bool contains(const Rectangle_2& r) const
  {
    return !(r.xmin < xmin) && !(xmax < r.xmax) && !(r.ymin < ymin) && !(ymax < r.ymax);
  }
};

template <class FT>
class Scene_2 {
 public:
  using Rectangle = Rectangle_2<FT>;

  Scene_2() = default;
  // Precondition (checked, std::invalid_argument): rectangles non-empty and valid; the box, when given,
  // contains all of them. Without a box the bounding box of the rectangles is used (no arithmetic).
  explicit Scene_2(std::vector<Rectangle> rectangles, std::optional<Rectangle> box = std::nullopt)
      : rectangles_(std::move(rectangles))
  {
    if (rectangles_.empty()) throw std::invalid_argument("the scene has no rectangles");
    for (std::size_t i = 0; i < rectangles_.size(); ++i)
      if (!rectangles_[i].is_valid())
        throw std::invalid_argument("rectangle " + std::to_string(i) + " has xmin > xmax or ymin > ymax");
    if (box) {
      if (!box->is_valid()) throw std::invalid_argument("the box has xmin > xmax or ymin > ymax");
      for (std::size_t i = 0; i < rectangles_.size(); ++i)
        if (!box->contains(rectangles_[i]))
          throw std::invalid_argument("rectangle " + std::to_string(i) + " is not inside the box");
      box_ = *box;
    } else {
      box_ = rectangles_.front();
      for (const Rectangle& r : rectangles_) {
        if (r.xmin < box_.xmin) box_.xmin = r.xmin;
        if (r.ymin < box_.ymin) box_.ymin = r.ymin;
        if (box_.xmax < r.xmax) box_.xmax = r.xmax;
        if (box_.ymax < r.ymax) box_.ymax = r.ymax;
      }
    }
  }

  const std::vector<Rectangle>& rectangles() const { return rectangles_; }
  const Rectangle& rectangle(std::size_t i) const { return rectangles_[i]; }
  std::size_t size() const { return rectangles_.size(); }
  const Rectangle& box() const { return box_; }

 private:
  std::vector<Rectangle> rectangles_;
  Rectangle box_{};
};

// The same scene in another number type (e.g. the double input read once, converted for every kernel).
template <class FT_to, class FT_from>
Scene_2<FT_to> convert_scene(const Scene_2<FT_from>& s)
{
  const auto conv = [](const Rectangle_2<FT_from>& r) {
    return Rectangle_2<FT_to>{FT_to(r.xmin), FT_to(r.ymin), FT_to(r.xmax), FT_to(r.ymax)};
  };
  std::vector<Rectangle_2<FT_to>> rects;
  rects.reserve(s.size());
  for (const auto& r : s.rectangles()) rects.push_back(conv(r));
  return Scene_2<FT_to>(std::move(rects), conv(s.box()));
}

}  // namespace staircast

#endif
