// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The conservative floating-point filter of the bounding-box hierarchy (docs/bvh.md, "The filter"): for one
// ray, enlarged parameter intervals of boxes stored as doubles. It only ever answers "may be met": a box
// the exact ray meets at some 0 <= t* <= t_bound always passes when h bounds t_bound from above. No decision
// of the answer is taken here.
#ifndef STAIRCAST_TRACE_INTERNAL_RAY_BOX_FILTER_2_H
#define STAIRCAST_TRACE_INTERNAL_RAY_BOX_FILTER_2_H

#include <staircast/kernel/Query_ray_2.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#if defined(__GNUC__)
#define STAIRCAST_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define STAIRCAST_ALWAYS_INLINE inline
#endif

namespace staircast {
namespace internal {

// An axis-parallel box of doubles, closed.
struct Double_box_2 {
  double xmin, ymin, xmax, ymax;
};

#if defined(__GNUC__)
// Four floats as one vector (GCC and Clang vector extensions: one SSE register on x86-64).
typedef float Float_quad __attribute__((vector_size(16)));  // a node's four boxes' coordinates of one kind
typedef std::int32_t Integer_quad __attribute__((vector_size(16)));

// Bit c set when lane c of a comparison's result is true (all ones).
inline unsigned lane_mask(Integer_quad m)
{
#if defined(__SSE__)
  typedef float Sse_quad __attribute__((vector_size(16)));
  return static_cast<unsigned>(__builtin_ia32_movmskps(reinterpret_cast<Sse_quad>(m)));
#else
  return static_cast<unsigned>((m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8));
#endif
}
#endif

// a if `first`, else b, by the bits.
inline float select_float(bool first, float a, float b)
{
  std::uint32_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  const std::uint32_t mask = -static_cast<std::uint32_t>(first);
  x = (x & mask) | (y & ~mask);
  std::memcpy(&a, &x, sizeof a);
  return a;
}

// The float next to f (not NaN, not the end of the range stepped beyond it) towards +infinity (`up`) or
// -infinity, by its bits: the float line is ordered as the integers of sign and magnitude.
inline float float_step(float f, bool up)
{
  if (f == 0) return up ? std::numeric_limits<float>::denorm_min() : -std::numeric_limits<float>::denorm_min();
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits += 2 * static_cast<std::uint32_t>((f > 0) == up) - 1;  // away from zero on the side of `up`, else towards it
  std::memcpy(&f, &bits, sizeof f);
  return f;
}
// v rounded to single precision in a chosen direction (the ends of the float range stand for what lies
// beyond them only as far as the direction allows: 1e300 rounds down to FLT_MAX, up to +infinity).
// The choice between f and its neighbour is made by a mask, not a branch: whether the nearest float lies
// above or below v is as random as v, and a traversal lowers its bound to such a v at every better hit.
inline float float_toward_minus_infinity(double v)
{
  const float f = static_cast<float>(v);
  return select_float(static_cast<double>(f) > v, float_step(f, false), f);  // -infinity never rounds above v
}
inline float float_toward_plus_infinity(double v)
{
  const float f = static_cast<float>(v);
  return select_float(static_cast<double>(f) < v, float_step(f, true), f);
}
inline float float_toward_zero(double v) { return v < 0 ? float_toward_plus_infinity(v) : float_toward_minus_infinity(v); }
inline float float_away_from_zero(double v) { return v < 0 ? float_toward_minus_infinity(v) : float_toward_plus_infinity(v); }

// A number's enclosing interval of doubles: the number itself for double.
template <class FT>
std::pair<double, double> enclosing_interval(const FT& v)
{
  if constexpr (std::is_same<FT, double>::value) return {v, v};
  else return CGAL::to_interval(v);
}

// The closed rectangle's enclosing box of doubles.
template <class Rect>
Double_box_2 enclosing_box(const Rect& r)
{
  return {enclosing_interval(r.xmin).first, enclosing_interval(r.ymin).first, enclosing_interval(r.xmax).second,
          enclosing_interval(r.ymax).second};
}

class Ray_box_filter_2 {
 public:
  // Coordinates within this magnitude keep every t finite, and boxes rounded to single precision finite too.
  static constexpr double range = 0x1p100;
  static constexpr double relative = 0x1p-38;   // the relative enlargement of a parameter
  static constexpr double floor = 0x1p-1000;    // the absolute enlargement (products below the normal range)
  // The node test in single precision: coordinates, origins and 1 / d within this magnitude keep every
  // product finite in float.
  static constexpr double single_range = 0x1p60;
  static constexpr double single_relative = 0x1p-20;
  // The boxes a node test takes (Bvh_wide_node_2::width), each coordinate kind an array of them.
  static constexpr int node_width = 4;

  // `scene_magnitude`: no coordinate of a box the filter will see exceeds it in magnitude.
  template <class FT>
  Ray_box_filter_2(const Query_ray_2<FT>& ray, double scene_magnitude)
  {
#if defined(__GNUC__)
    if constexpr (std::is_same<FT, double>::value) {
      if (!ray.has_residual() && set_exact_in_single_range(ray.ox, ray.oy, ray.dx, ray.dy, scene_magnitude)) return;
    }
#endif
    const bool scene_in_range = scene_magnitude <= range;
    const auto ox = enclosing_interval(ray.ox), oy = enclosing_interval(ray.oy);
    const auto dx = enclosing_interval(ray.dx), dy = enclosing_interval(ray.dy);
    const double larger = std::max(std::max(std::fabs(dx.first), std::fabs(dx.second)), std::max(std::fabs(dy.first), std::fabs(dy.second)));
    scale_exponent_ = exponent_of(larger);  // d 2^-scale_exponent_ has its larger component in [1, 2)
    // The power of two as a factor when it is a normal double (then the products are exact but for
    // components far smaller than the larger one, which are not sound anyway), else by ldexp.
    scale_ = scale_exponent_ > -1000 && scale_exponent_ < 1000 ? power_of_two(-scale_exponent_) : 0;
    const bool in_range = scene_in_range && std::isfinite(larger) && larger > 0 && within_range(ox) && within_range(oy);
    const CGAL::Sign sx = CGAL::sign(ray.dx), sy = CGAL::sign(ray.dy);
    x_ = make_axis(ox, dx, ray.dx_lo, sx, in_range);
    y_ = make_axis(oy, dy, ray.dy_lo, sy, in_range);
    order_ = (sx == CGAL::NEGATIVE ? 1 : 0) | (sy == CGAL::NEGATIVE ? 2 : 0);
#if defined(__GNUC__)
    single_ = Single::none;
    // Single precision when both axes are sound, or one is and the ray does not move along the other.
    const bool x_single = x_.sound && std::fabs(x_.o) <= single_range && std::fabs(x_.inv) <= single_range;
    const bool y_single = y_.sound && std::fabs(y_.o) <= single_range && std::fabs(y_.inv) <= single_range;
    const bool x_still = sx == CGAL::ZERO, y_still = sy == CGAL::ZERO;
    if (scene_magnitude <= single_range && (x_single || x_still) && (y_single || y_still) && !(x_still && y_still)) {
      set_single(x_still, y_still, scene_magnitude);
    }
#endif
  }

  // The same numbers, member by member (the constructor's shortcut is checked against its general path).
  bool operator==(const Ray_box_filter_2& o) const
  {
    const auto same = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    const auto same_axis = [&](const Axis& a, const Axis& b) {
      return a.sound == b.sound && same(a.o, b.o) && same(a.inv, b.inv) && same(a.slack, b.slack) && same(a.uncertainty, b.uncertainty) &&
             same(a.reach_lo, b.reach_lo) && same(a.reach_hi, b.reach_hi);
    };
    bool equal = same_axis(x_, o.x_) && same_axis(y_, o.y_) && order_ == o.order_ && scale_exponent_ == o.scale_exponent_ && same(scale_, o.scale_);
#if defined(__GNUC__)
    const auto same_single = [&](const Single_axis& a, const Single_axis& b) {
      return same(a.low, b.low) && same(a.low_offset, b.low_offset) && same(a.high, b.high) && same(a.high_offset, b.high_offset) && a.near == b.near && a.far == b.far;
    };
    equal = equal && single_ == o.single_;
    if (single_ != Single::none && single_ != Single::x_still) equal = equal && same_single(sx_, o.sx_) && same(qx_, o.qx_);
    if (single_ != Single::none && single_ != Single::y_still) equal = equal && same_single(sy_, o.sy_) && same(qy_, o.qy_);
    if (single_ == Single::x_still || single_ == Single::y_still) equal = equal && same(still_lo_, o.still_lo_) && same(still_hi_, o.still_hi_);
#endif
    return equal;
  }

  // Which of the W = node_width boxes of a node may be met no later than h (hf: h rounded up to a float),
  // `boxes` their xmin[W], ymin[W], xmax[W], ymax[W] in single precision: bit c of the result for box c,
  // key[c] its key (a lower bound of its first parameter). An inverted box (xmin > xmax or ymin > ymax: an
  // empty slot) never passes.
  STAIRCAST_ALWAYS_INLINE unsigned meets_node(const float* boxes, double h, float hf, float* key) const
  {
    constexpr int W = node_width;
#if defined(__GNUC__)
    if (single_ != Single::none) {
      if (single_ == Single::both) return meets4_single<Single::both>(boxes, hf, key);
      if (single_ == Single::x_still) return meets4_single<Single::x_still>(boxes, hf, key);
      return meets4_single<Single::y_still>(boxes, hf, key);
    }
#endif
    unsigned mask = 0;
    for (int c = 0; c < W; ++c) {
      double k = 0;
      if (meets_general(boxes[c], boxes[W + c], boxes[2 * W + c], boxes[3 * W + c], h, k)) mask |= 1u << c;
      key[c] = float_toward_minus_infinity(k);
    }
    return mask;
  }

  // A node's children sit in slots by position (Bvh_build_2::arrange): bit 0 of a slot towards larger x,
  // bit 1 towards larger y. Child c ^ child_order() is then roughly the c-th nearest for this ray (the order
  // reversed along each axis on which the ray moves towards -infinity).
  int child_order() const { return order_; }

  // An upper bound, in the filter's units, of the parameter at which the ray crosses the vertical line
  // x = c (`vertical`) or the horizontal line y = c; +infinity when that axis is not sound.
  template <class FT>
  double upper_at_line(bool vertical, const FT& c) const
  {
    const Axis* const axes[2] = {&x_, &y_};
    const Axis& a = *axes[vertical ? 0 : 1];  // an index, not a branch: the line is as random as the rays
    if (!a.sound) return std::numeric_limits<double>::infinity();
    if constexpr (std::is_same<FT, double>::value) {
      return a.upper((c - a.o) * a.inv);
    } else {
      const auto iv = enclosing_interval(c);
      return std::max(a.upper((iv.first - a.o) * a.inv), a.upper((iv.second - a.o) * a.inv));
    }
  }
  // An upper bound, in the filter's units, of the ray parameter t >= 0 given in the ray's own units.
  template <class FT>
  double upper_of_parameter(const FT& t) const
  {
    const double up = std::ldexp(enclosing_interval(t).second, scale_exponent_);
    return up + (relative * std::fabs(up) + floor);
  }

 private:
  struct Axis {
    bool sound = false;
    double o = 0, inv = 0, slack = 0;  // sound: the origin, 1 / scaled d, the absolute enlargement
    double uncertainty = 0;            // sound: how far the true origin may lie from o
    // Not sound: a box is reachable along this axis only if its upper end >= reach_lo and lower end <= reach_hi.
    double reach_lo = -std::numeric_limits<double>::infinity(), reach_hi = std::numeric_limits<double>::infinity();

    void interval(double lo_b, double hi_b, double& lo, double& hi) const
    {
      const double t0 = (lo_b - o) * inv, t1 = (hi_b - o) * inv;
      lo = lower(std::min(t0, t1));
      hi = upper(std::max(t0, t1));
    }
    double lower(double t) const { return t - (relative * std::fabs(t) + slack); }
    double upper(double t) const { return t + (relative * std::fabs(t) + slack); }
  };

  double scaled(double v) const { return scale_ != 0 ? v * scale_ : std::ldexp(v, -scale_exponent_); }
  // 2^e for a normal exponent e (-1022 <= e <= 1023).
  static double power_of_two(int e)
  {
    const std::uint64_t bits = static_cast<std::uint64_t>(e + 1023) << 52;
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  // The e with v in [2^e, 2^(e+1)), v > 0 finite (0 for anything else, which is never sound).
  static int exponent_of(double v)
  {
    if (!(v > 0) || !std::isfinite(v)) return 0;
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const int biased = static_cast<int>(bits >> 52);
    if (biased > 0) return biased - 1023;
    int e = 0;
    (void)std::frexp(v, &e);  // below the normal range
    return e - 1;
  }

  static bool within_range(const std::pair<double, double>& iv) { return std::fabs(iv.first) <= range && std::fabs(iv.second) <= range; }

  // A sound axis: the origin's lower end o, how far the true origin may lie above it, 1 / scaled d.
  static Axis sound_axis(double o, double uncertainty, double inv)
  {
    Axis a;
    a.sound = true;
    a.o = o;
    a.uncertainty = uncertainty;
    a.inv = inv;
    a.slack = uncertainty * std::fabs(inv) * (1 + 0x1p-30) + floor;
    return a;
  }

  // The axis of a ray that does not move along it from o: a box must contain o on it.
  static Axis still_axis(double o)
  {
    Axis a;
    a.reach_lo = a.reach_hi = o;
    return a;
  }

  Axis make_axis(const std::pair<double, double>& o, const std::pair<double, double>& d, double residual, CGAL::Sign s, bool in_range) const
  {
    Axis a;
    const double lo = scaled(d.first), hi = scaled(d.second);
    const double mid = lo / 2 + hi / 2;
    const double uncertainty = (hi - lo) / 2 + std::fabs(scaled(residual));
    if (in_range && s != CGAL::ZERO && std::fabs(mid) >= 0x1p-400 && uncertainty <= 0x1p-40 * std::fabs(mid))
      return sound_axis(o.first, o.second - o.first, 1.0 / mid);
    if (s != CGAL::NEGATIVE) a.reach_lo = o.first;   // moving up (or not at all): the box must not lie below
    if (s != CGAL::POSITIVE) a.reach_hi = o.second;  // moving down (or not at all): the box must not lie above
    return a;
  }

#if defined(__GNUC__)
  // The constructor for an exact double direction (no residual) when the general path would take the
  // single-precision test with both axes sound, or with one sound and the ray still along the other: the
  // same numbers, without its intervals, its signs and its range checks (their outcome is known). False,
  // with nothing set, for any other ray.
  bool set_exact_in_single_range(double ox, double oy, double dx, double dy, double scene_magnitude)
  {
    const double larger = std::max(std::fabs(dx), std::fabs(dy));
    if (!(scene_magnitude <= single_range && std::fabs(ox) <= single_range && std::fabs(oy) <= single_range &&
          larger >= std::numeric_limits<double>::min() && larger <= std::numeric_limits<double>::max()))
      return false;
    const int e = exponent_of(larger);
    if (!(e > -1000 && e < 1000)) return false;
    const double scale = power_of_two(-e);
    const double mx = dx * scale, my = dy * scale;  // exact: both are at least 2^-400 below, or zero
    const bool x_still = dx == 0, y_still = dy == 0;  // not both: the larger is normal
    if (!((x_still || std::fabs(mx) >= 0x1p-400) && (y_still || std::fabs(my) >= 0x1p-400))) return false;
    const double ix = 1.0 / (x_still ? 1.0 : mx), iy = 1.0 / (y_still ? 1.0 : my);  // unused on a still axis
    if (!((x_still || std::fabs(ix) <= single_range) && (y_still || std::fabs(iy) <= single_range))) return false;
    scale_exponent_ = e;
    scale_ = scale;
    order_ = (dx < 0 ? 1 : 0) | (dy < 0 ? 2 : 0);
    x_ = x_still ? still_axis(ox) : sound_axis(ox, 0, ix);
    y_ = y_still ? still_axis(oy) : sound_axis(oy, 0, iy);
    set_single(x_still, y_still, scene_magnitude);
    return true;
  }

  // The single-precision test from the axes x_ and y_, the ray still along at most one of them: each moving
  // axis's constants (coordinate kinds xmin 0, ymin 1, xmax 2, ymax 3), and on a still axis the origin's
  // interval rounded outwards.
  void set_single(bool x_still, bool y_still, double scene_magnitude)
  {
    single_ = x_still ? Single::x_still : y_still ? Single::y_still : Single::both;
    if (!x_still) sx_ = make_single(x_, scene_magnitude, 0), qx_ = spread(sx_);
    if (!y_still) sy_ = make_single(y_, scene_magnitude, 1), qy_ = spread(sy_);
    if (x_still || y_still) {
      const Axis& still = x_still ? x_ : y_;
      const float lo = float_toward_minus_infinity(still.reach_lo), hi = float_toward_plus_infinity(still.reach_hi);
      still_lo_ = Float_quad{lo, lo, lo, lo};
      still_hi_ = Float_quad{hi, hi, hi, hi};
    }
  }

  // How the node test runs: in double precision (none), or in single with both axes sound, or with one
  // sound and the ray still along the other.
  enum class Single { none, both, x_still, y_still };
  // One axis of the single-precision node test: a box's lower bound of t on this axis is
  // b_near * low - low_offset, its upper bound b_far * high - high_offset, with b_near, b_far read from the
  // node's arrays of kind `near` and `far` (0 xmin, 1 ymin, 2 xmax, 3 ymax). `low` is 1 / d shrunk by
  // the relative margin, `high` grown by it; the offsets carry o / d and the absolute margin A, which
  // bounds every rounding of the float products relative to the coordinates' magnitude and the origin's
  // rounding to a double (docs/bvh.md, "The filter", nodes).
  struct Single_axis {
    float low, low_offset, high, high_offset;
    std::ptrdiff_t near, far;  // the arrays' offsets in the node's bounds: kind * node_width
  };
  // The same four numbers, each in every lane (the node test's operands, set once per ray).
  struct Quad_axis {
    Float_quad low, low_offset, high, high_offset;
  };
  static Quad_axis spread(const Single_axis& a)
  {
    return Quad_axis{Float_quad{a.low, a.low, a.low, a.low}, Float_quad{a.low_offset, a.low_offset, a.low_offset, a.low_offset},
                     Float_quad{a.high, a.high, a.high, a.high}, Float_quad{a.high_offset, a.high_offset, a.high_offset, a.high_offset}};
  }
  // Rounding the four numbers to the nearest float is covered by the margins: |low| stays below
  // |1 / d| (1 - 2^-21), |high| above |1 / d| (1 + 2^-21), and each offset within 2^-24 of its magnitude,
  // at most a sixteenth of the margin, of its double value.
  // `min_kind`: the axis's lower coordinate kind (0 for x, 1 for y); its upper one is min_kind + 2.
  static Single_axis make_single(const Axis& a, double magnitude, int min_kind)
  {
    const double m = std::fabs(a.inv);
    const double margin = 2 * (single_relative * (magnitude + std::fabs(a.o)) * m + 2 * a.uncertainty * m) + 0x1p-100;
    Single_axis s;
    s.low = static_cast<float>(a.inv * (1 - single_relative));
    s.high = static_cast<float>(a.inv * (1 + single_relative));
    s.low_offset = static_cast<float>(static_cast<double>(s.low) * a.o + margin);
    s.high_offset = static_cast<float>(static_cast<double>(s.high) * a.o - 2 * margin);
    const int toward_minus = a.inv < 0;  // an index, not a branch: the sign is the ray's
    s.near = (min_kind + 2 * toward_minus) * node_width;
    s.far = (min_kind + 2 - 2 * toward_minus) * node_width;
    return s;
  }
  // The four boxes of a node, from `boxes` (the first of them in each array). On an axis the ray
  // does not move along (`still`), the parameter interval is the whole line and the box must contain the
  // origin's coordinate: its float interval, rounded outwards, meets the origin's, rounded outwards too.
  // An inverted box fails on every axis: its near coordinate gives an infinite lower bound and its far one
  // an infinite upper bound of the other sign (the factors are finite and not zero), and on a still axis
  // its interval is empty.
  template <Single kind>
  unsigned meets4_single(const float* boxes, float hf, float* key) const
  {
    constexpr int W = node_width;
    static_assert(W == 4, "one float vector per coordinate kind");
    const Float_quad zero{0, 0, 0, 0};
    const Float_quad bound{hf, hf, hf, hf};
    Float_quad k, lim;
    Integer_quad reach{-1, -1, -1, -1};  // all lanes true
    if (kind != Single::x_still) {
      const Float_quad lx = load4(boxes + sx_.near) * qx_.low - qx_.low_offset, hx = load4(boxes + sx_.far) * qx_.high - qx_.high_offset;
      k = lx, lim = hx;
    } else {
      reach = load4(boxes) <= still_hi_ && load4(boxes + 2 * W) >= still_lo_;
    }
    if (kind != Single::y_still) {
      const Float_quad ly = load4(boxes + sy_.near) * qy_.low - qy_.low_offset, hy = load4(boxes + sy_.far) * qy_.high - qy_.high_offset;
      if (kind == Single::both) {
        k = lane_max(k, ly);
        lim = lane_min(lim, hy);
      } else {
        k = ly, lim = hy;
      }
    } else {
      reach = load4(boxes + W) <= still_hi_ && load4(boxes + 3 * W) >= still_lo_;
    }
    k = k < zero ? zero : k;
    lim = lim < bound ? lim : bound;
    const Integer_quad m = (k <= lim) & reach;
    std::memcpy(key, &k, sizeof k);
    return lane_mask(m);
  }
  static Float_quad lane_max(Float_quad a, Float_quad b) { return a < b ? b : a; }
  static Float_quad lane_min(Float_quad a, Float_quad b) { return a < b ? a : b; }
  static Float_quad load4(const float* p)
  {
    Float_quad v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }

#endif

  bool meets_general(double xmin, double ymin, double xmax, double ymax, double h, double& key) const
  {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (!(xmin <= xmax && ymin <= ymax)) return false;  // an empty slot
    double lx = -inf, hx = inf, ly = -inf, hy = inf;
    if (x_.sound) x_.interval(xmin, xmax, lx, hx);
    else if (xmax < x_.reach_lo || x_.reach_hi < xmin) return false;
    if (y_.sound) y_.interval(ymin, ymax, ly, hy);
    else if (ymax < y_.reach_lo || y_.reach_hi < ymin) return false;
    key = std::max(std::max(lx, ly), 0.0);
    return key <= std::min(std::min(hx, hy), h);
  }

  Axis x_, y_;
#if defined(__GNUC__)
  Single_axis sx_, sy_;
  Quad_axis qx_, qy_;
  Single single_;  // how the node test runs
  Float_quad still_lo_, still_hi_;  // single_ x_still or y_still: the origin's interval on that axis
#endif
  // Every constructor path sets these and single_; the rest only where its test reads them.
  int order_;  // child_order()
  int scale_exponent_;
  double scale_;  // 2^-scale_exponent_, or 0 when that is not a normal double
};

}  // namespace internal
}  // namespace staircast

#endif
