// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The build of the bounding-box hierarchy (docs/bvh.md, "The tree"): the rectangles in the Morton order of
// their centres, and a four-wide tree over that order whose boxes are computed from the leaves up and
// rounded outwards to single precision. The order fixes only the tree's shape; every box encloses what
// lies below it whatever the order.
#ifndef STAIRCAST_TRACE_INTERNAL_BVH_BUILD_2_H
#define STAIRCAST_TRACE_INTERNAL_BVH_BUILD_2_H

#include <staircast/kernel/internal/Large_array.h>
#include <staircast/kernel/internal/Radix_sort.h>
#include <staircast/trace/internal/Ray_box_filter_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <thread>
#include <utility>

namespace staircast {
namespace internal {

// A node of the four-wide tree that queries walk: its children's boxes in single precision, rounded
// outwards (one cache line), and a word per child, ref << 4 | kind: kind 0 an inner node (ref its index;
// never 0, which is the root), kind 1 a leaf, the one rectangle ref of the scene; the word 0 marks an empty
// slot, whose box is inverted (xmin = ymin = +infinity, xmax = ymax = -infinity) so that no ray's node test
// passes it.
struct alignas(16) Bvh_wide_node_2 {
  // Four children: their boxes fill one cache line (eight: docs/bvh.md, "The tree").
  static constexpr int width = Ray_box_filter_2::node_width;
  float bounds[4 * width];  // child c's box: xmin at c, ymin at width + c, xmax at 2 width + c, ymax at 3 width + c
  std::uint32_t child[width];
};

// The slots of a node's `count` parts (2 to 4), by their boxes' centres: bit 0 of a slot is set for a part
// that lies towards larger x than the part in the slot without that bit, bit 1 likewise for y. The parts form
// two groups along one axis (by their centres on that axis: the lower one or two, and the rest), each of one
// part or of two ordered along the other axis; the axis and the split are those with the widest gap between
// the groups. So child c XOR s is the c-th nearest, roughly, for a ray in quadrant s (docs/bvh.md, "Batches").
inline void slots_by_position(int count, const Double_box_2* box, int* slot)
{
  constexpr int width = Bvh_wide_node_2::width;
  static_assert(width == 4, "a slot is two bits: x and y");
  if (count < 2) {
    if (count == 1) slot[0] = 0;
    return;
  }
  double cx[width], cy[width];
  for (int p = 0; p < count; ++p) cx[p] = box[p].xmin / 2 + box[p].xmax / 2, cy[p] = box[p].ymin / 2 + box[p].ymax / 2;
  // The slots with the groups along `major` (slot bit major_bit) and ordered within along `minor`
  // (minor_bit); returns the gap between the groups.
  const auto groups = [count](const double* major, const double* minor, int major_bit, int minor_bit, int* out) {
    int by_major[width] = {0, 1, 2, 3};
    for (int p = 1; p < count; ++p) {  // insertion by major
      int j = p;
      for (; j > 0 && major[p] < major[by_major[j - 1]]; --j) by_major[j] = by_major[j - 1];
      by_major[j] = p;
    }
    const auto gap = [&](int lower) { return major[by_major[lower]] - major[by_major[lower - 1]]; };
    const int lower = count == 3 && gap(2) > gap(1) ? 2 : count / 2;  // parts in the lower group
    const auto place = [&](int from, int to, int bits) {
      if (to - from == 1) {
        out[by_major[from]] = bits;
        return;
      }
      const int a = by_major[from], b = by_major[from + 1];
      const bool b_first = minor[b] < minor[a];
      out[a] = bits | (b_first ? minor_bit : 0);
      out[b] = bits | (b_first ? 0 : minor_bit);
    };
    place(0, lower, 0);
    place(lower, count, major_bit);
    return gap(lower);
  };
  int rows[width], columns[width];
  const double rows_gap = groups(cy, cx, 2, 1, rows);
  const double columns_gap = groups(cx, cy, 1, 2, columns);
  const int* best = rows_gap >= columns_gap ? rows : columns;
  std::copy(best, best + count, slot);
}

class Bvh_build_2 {
 public:
  static constexpr int width = Bvh_wide_node_2::width;
  static constexpr std::size_t max_depth = 128;        // of the implicit binary tree; bounds the wide one's
  static constexpr std::size_t parallel_from = 1 << 16;  // rectangles from which the tree is built on two threads
  static constexpr int grid_bits = 21;                 // per axis of the Morton grid: 42-bit codes

  // The leaf order of n >= 1 rectangles, box(i) the enclosing box of the i-th, `scene` enclosing them all:
  // order[k] is the index of the k-th. Keeps the sorted codes for tree().
  template <class Box_of>
  Bvh_build_2(std::size_t n, Box_of box, const Double_box_2& scene, Large_vector<std::uint32_t>& order)
  {
    const double sx = scale(scene.xmin, scene.xmax), sy = scale(scene.ymin, scene.ymax);
    Large_vector<Record> records(n), scratch;
    for (std::size_t i = 0; i < n; ++i) {
      const Double_box_2 b = box(i);
      const std::uint32_t qx = cell(b.xmin / 2 + b.xmax / 2, scene.xmin, sx), qy = cell(b.ymin / 2 + b.ymax / 2, scene.ymin, sy);
      records[i] = Record{spread(qx) | spread(qy) << 1, static_cast<std::uint32_t>(i)};
    }
    stable_radix_sort(records, scratch, [](const Record& r) { return r.code; });
    Large_vector<Record>().swap(scratch);
    order.resize(n);
    codes_.resize(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = records[k].id, codes_[k] = records[k].code;
  }

  // The four-wide tree over the leaf order, leaf_box(k) the enclosing box of the k-th rectangle and
  // leaf_id(k) its index in the scene (which its leaf's word names); returns the
  // root's word. A range of the order is halved where the highest bit of its codes changes (in the middle
  // when all are equal); a node takes a range's halves and halves its largest part until it has four, and
  // puts each in a slot by its position among the others (slots_by_position(): what the batches' order of
  // visits relies on, docs/bvh.md, "Batches").
  template <class Leaf_box, class Leaf_id>
  std::uint32_t tree(Leaf_box leaf_box, Leaf_id leaf_id, Large_vector<Bvh_wide_node_2>& wide) const
  {
    const std::size_t n = codes_.size();
    wide.clear();
    if (n == 1) return leaf_id(0) << 4 | 1u;  // one leaf
    wide.reserve(n / 2 + 1);
    Range part[width];
    const int count = parts(0, n, part);
    wide.emplace_back();
    std::uint32_t words[width] = {};
    Double_box_2 boxes[width];
    if (n >= parallel_from) {
      // The root's children on two threads, each into nodes of its own, joined after.
      Large_vector<Bvh_wide_node_2> other, mine;
      other.reserve(n / 4), mine.reserve(n / 4);  // about n / 6 nodes each
      std::thread t([&] {
        for (int c = 0; c < count / 2; ++c) std::tie(words[c], boxes[c]) = make(part[c], leaf_box, leaf_id, other);
      });
      for (int c = count / 2; c < count; ++c) std::tie(words[c], boxes[c]) = make(part[c], leaf_box, leaf_id, mine);
      t.join();
      const auto shift_other = static_cast<std::uint32_t>(wide.size()), shift_mine = static_cast<std::uint32_t>(wide.size() + other.size());
      append(wide, other, shift_other);
      append(wide, mine, shift_mine);
      for (int c = 0; c < count; ++c)  // an inner child's word names its index in its own vector (0 too)
        if (part[c].size() > 1) words[c] += (c < count / 2 ? shift_other : shift_mine) << 4;
    } else {
      for (int c = 0; c < count; ++c) std::tie(words[c], boxes[c]) = make(part[c], leaf_box, leaf_id, wide);
    }
    fill(wide[0], count, words, boxes);
    return 0;
  }

 private:
  struct Record {
    std::uint64_t code;
    std::uint32_t id;
  };
  struct Range {
    std::size_t begin, end;
    std::size_t size() const { return end - begin; }
  };

  static double scale(double lo, double hi)
  {
    const double w = hi / 2 - lo / 2;  // halves: no overflow
    return w > 0 && std::isfinite(w) ? double(1 << grid_bits) / 2 / w : 0;
  }
  static std::uint32_t cell(double v, double lo, double s)
  {
    const double q = (v / 2 - lo / 2) * s;
    if (!(q > 0)) return 0;  // also NaN
    return q >= double((1 << grid_bits) - 1) ? (1u << grid_bits) - 1 : static_cast<std::uint32_t>(q);
  }
  // The bits of v at the even positions of a 64-bit code.
  static std::uint64_t spread(std::uint32_t v)
  {
    std::uint64_t x = v;
    x = (x | x << 16) & 0x0000ffff0000ffffULL;
    x = (x | x << 8) & 0x00ff00ff00ff00ffULL;
    x = (x | x << 4) & 0x0f0f0f0f0f0f0f0fULL;
    x = (x | x << 2) & 0x3333333333333333ULL;
    x = (x | x << 1) & 0x5555555555555555ULL;
    return x;
  }

  // Where range [begin, end) of at least two is halved.
  std::size_t middle(std::size_t begin, std::size_t end) const
  {
    const std::uint64_t a = codes_[begin], b = codes_[end - 1];
    if (a == b) return begin + (end - begin) / 2;
    const std::uint64_t bit = std::uint64_t(1) << (63 - count_leading_zeros(a ^ b));
    // The first position whose code has the bit: codes are sorted and agree above it.
    return static_cast<std::size_t>(std::partition_point(codes_.begin() + begin, codes_.begin() + end, [bit](std::uint64_t c) { return (c & bit) == 0; }) -
                                    codes_.begin());
  }
  static int count_leading_zeros(std::uint64_t v)
  {
#if defined(__GNUC__)
    return __builtin_clzll(v);
#else
    int n = 0;
    for (std::uint64_t m = std::uint64_t(1) << 63; (v & m) == 0; m >>= 1) ++n;
    return n;
#endif
  }

  // A node's parts of range [begin, end) (at least two), in leaf order: its halves, the largest halved again,
  // up to `width`.
  int parts(std::size_t begin, std::size_t end, Range* part) const
  {
    const std::size_t m = middle(begin, end);
    part[0] = Range{begin, m}, part[1] = Range{m, end};
    int count = 2;
    while (count < width) {
      int largest = 0;
      for (int c = 1; c < count; ++c)
        if (part[c].size() > part[largest].size()) largest = c;
      if (part[largest].size() < 2) break;
      const Range r = part[largest];
      const std::size_t mid = middle(r.begin, r.end);
      for (int c = count; c > largest + 1; --c) part[c] = part[c - 1];  // the parts stay in leaf order
      part[largest] = Range{r.begin, mid};
      part[largest + 1] = Range{mid, r.end};
      ++count;
    }
    return count;
  }

  // The subtree of a range into `wide` (indices local to it): its word and its box.
  template <class Leaf_box, class Leaf_id>
  std::pair<std::uint32_t, Double_box_2> make(Range r, Leaf_box& leaf_box, Leaf_id& leaf_id, Large_vector<Bvh_wide_node_2>& wide) const
  {
    if (r.size() == 1) return {leaf_id(r.begin) << 4 | 1u, leaf_box(r.begin)};
    Range part[width];
    const int count = parts(r.begin, r.end, part);
    const auto me = static_cast<std::uint32_t>(wide.size());
    wide.emplace_back();
    std::uint32_t words[width] = {};
    Double_box_2 boxes[width];
    for (int c = 0; c < count; ++c) std::tie(words[c], boxes[c]) = make(part[c], leaf_box, leaf_id, wide);
    fill(wide[me], count, words, boxes);
    Double_box_2 all = boxes[0];
    for (int c = 1; c < count; ++c)
      all = {std::min(all.xmin, boxes[c].xmin), std::min(all.ymin, boxes[c].ymin), std::max(all.xmax, boxes[c].xmax), std::max(all.ymax, boxes[c].ymax)};
    return {me << 4, all};
  }

  // A node's `count` parts (words and boxes) into the slots slots_by_position() gives them; the other slots
  // empty.
  static void fill(Bvh_wide_node_2& node, int count, const std::uint32_t* words, const Double_box_2* boxes)
  {
    node = Bvh_wide_node_2{};
    for (int c = 0; c < width; ++c) {
      node.bounds[c] = node.bounds[width + c] = std::numeric_limits<float>::infinity();
      node.bounds[2 * width + c] = node.bounds[3 * width + c] = -std::numeric_limits<float>::infinity();
    }
    int slot[width];
    slots_by_position(count, boxes, slot);
    for (int p = 0; p < count; ++p) {
      const int c = slot[p];
      node.bounds[c] = float_toward_minus_infinity(boxes[p].xmin);
      node.bounds[width + c] = float_toward_minus_infinity(boxes[p].ymin);
      node.bounds[2 * width + c] = float_toward_plus_infinity(boxes[p].xmax);
      node.bounds[3 * width + c] = float_toward_plus_infinity(boxes[p].ymax);
      node.child[c] = words[p];
    }
  }

  // Appends `part` (indices local to it) to `wide`, its inner references moved by `shift`.
  static void append(Large_vector<Bvh_wide_node_2>& wide, const Large_vector<Bvh_wide_node_2>& part, std::uint32_t shift)
  {
    for (Bvh_wide_node_2 node : part) {
      for (std::uint32_t& w : node.child)
        if (w != 0 && (w & 15) == 0) w += shift << 4;
      wide.push_back(node);
    }
  }

  Large_vector<std::uint64_t> codes_;  // in leaf order
};

}  // namespace internal
}  // namespace staircast

#endif
