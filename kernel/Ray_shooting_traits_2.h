// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Ray_shooting_traits_2<K>: the geometric traits every staircast algorithm is parameterised by. It inherits
// the CGAL kernel K and adds only what the algorithms need (docs/concepts/RayShootingTraits_2.md):
//   Side_of_ray_2            sign(dx*(vy-oy) - dy*(vx-ox)), exact for every exact-predicates kernel
//   Compare_ray_parameter_2  compare (c - o)/d with a given parameter, exactly
//   Construct_hit_2          t and the point on a line x = c or y = c (the one construction)
// Decisions never use constructed values: the ray is kept as its input numbers (Query_ray_2), a direction
// through two double points as its rounded difference and the rounding error, never rounded.
#ifndef STAIRCAST_KERNEL_RAY_SHOOTING_TRAITS_2_H
#define STAIRCAST_KERNEL_RAY_SHOOTING_TRAITS_2_H

#include <staircast/kernel/internal/filtered_side.h>
#include <staircast/kernel/internal/number_traits.h>
#include <staircast/kernel/Query_ray_2.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <limits>
#include <type_traits>

namespace staircast {

// How a kernel's number type evaluates the side predicate.
enum class Side_evaluation {
  rounded,         // plain double arithmetic (Simple_cartesian<double>): may be wrong near ties
  filtered_double, // double input, exact: floating-point filter with exact fallback (Epick)
  lazy_exact,      // Lazy_exact_nt (Epeck): the double filter when the inputs are doubles, else exact
  native_exact     // an exact number type (Simple_cartesian<Exact_rational>)
};

namespace internal {

template <class K>
constexpr Side_evaluation side_evaluation_of()
{
  using FT = typename K::FT;
  if constexpr (std::is_same<FT, double>::value)
    return K::Has_filtered_predicates ? Side_evaluation::filtered_double : Side_evaluation::rounded;
  else if constexpr (Is_lazy_exact_nt<FT>::value)
    return Side_evaluation::lazy_exact;
  else
    return Side_evaluation::native_exact;
}

// Lazy numbers built from doubles carry a point interval; the fast double filter then applies.
template <class FT>
bool is_exact_double(const FT& x, double& value)
{
  const std::pair<double, double> iv = CGAL::to_interval(x);
  value = iv.first;
  return iv.first == iv.second;
}

// The side sign on doubles, for the direction (dx + dx_lo, dy + dy_lo).
inline CGAL::Sign double_side_sign(double dx, double dy, double ox, double oy, double vx, double vy, double dx_lo, double dy_lo)
{
  if (dx_lo != 0 || dy_lo != 0) return residual_side_sign(dx, dy, ox, oy, vx, vy, dx_lo, dy_lo);
  return filtered_side_sign(dx, dy, ox, oy, vx, vy);
}

template <class FT>
CGAL::Sign lazy_side_sign(const FT& dx, const FT& dy, const FT& ox, const FT& oy, const FT& vx, const FT& vy, double dx_lo, double dy_lo)
{
  double d[6];
  if (is_exact_double(dx, d[0]) && is_exact_double(dy, d[1]) && is_exact_double(ox, d[2]) &&
      is_exact_double(oy, d[3]) && is_exact_double(vx, d[4]) && is_exact_double(vy, d[5]))
    return double_side_sign(d[0], d[1], d[2], d[3], d[4], d[5], dx_lo, dy_lo);
  {
    // Interval filter on the approximations, without growing the lazy DAG.
    CGAL::Protect_FPU_rounding<true> protection;
    using I = CGAL::Interval_nt<false>;
    const I det = (I(CGAL::to_interval(dx)) + I(dx_lo)) * (I(CGAL::to_interval(vy)) - I(CGAL::to_interval(oy))) -
                  (I(CGAL::to_interval(dy)) + I(dy_lo)) * (I(CGAL::to_interval(vx)) - I(CGAL::to_interval(ox)));
    if (det.inf() > 0) return CGAL::POSITIVE;
    if (det.sup() < 0) return CGAL::NEGATIVE;
  }
  using ET = std::decay_t<decltype(CGAL::exact(dx))>;
  return CGAL::sign((CGAL::exact(dx) + ET(dx_lo)) * (CGAL::exact(vy) - CGAL::exact(oy)) -
                    (CGAL::exact(dy) + ET(dy_lo)) * (CGAL::exact(vx) - CGAL::exact(ox)));
}

// sign(a - b - t*(d + d_lo)) exactly for doubles: interval filter, then exact.
inline CGAL::Sign filtered_sign_of_difference(double a, double b, double t, double d, double d_lo = 0)
{
  {
    CGAL::Protect_FPU_rounding<true> protection;
    using I = CGAL::Interval_nt<false>;
    const I v = (I(a) - I(b)) - I(t) * (I(d) + I(d_lo));
    if (v.inf() > 0) return CGAL::POSITIVE;
    if (v.sup() < 0) return CGAL::NEGATIVE;
    if (v.inf() == 0 && v.sup() == 0) return CGAL::ZERO;
  }
#ifdef CGAL_HAS_MPZF
  using Exact = CGAL::Mpzf;
#else
  using Exact = CGAL::Exact_rational;
#endif
  return CGAL::sign((Exact(a) - Exact(b)) - Exact(t) * (Exact(d) + Exact(d_lo)));
}

// The same for lazy numbers, as lazy_side_sign decides the side: on the doubles when every number is one,
// else an interval filter on the approximations, else exact.
template <class FT>
CGAL::Sign lazy_sign_of_difference(const FT& a, const FT& b, const FT& t, const FT& d, double d_lo)
{
  double v[4];
  if (is_exact_double(a, v[0]) && is_exact_double(b, v[1]) && is_exact_double(t, v[2]) && is_exact_double(d, v[3]))
    return filtered_sign_of_difference(v[0], v[1], v[2], v[3], d_lo);
  {
    CGAL::Protect_FPU_rounding<true> protection;
    using I = CGAL::Interval_nt<false>;
    const I w = (I(CGAL::to_interval(a)) - I(CGAL::to_interval(b))) - I(CGAL::to_interval(t)) * (I(CGAL::to_interval(d)) + I(d_lo));
    if (w.inf() > 0) return CGAL::POSITIVE;
    if (w.sup() < 0) return CGAL::NEGATIVE;
  }
  using ET = std::decay_t<decltype(CGAL::exact(d))>;
  return CGAL::sign((CGAL::exact(a) - CGAL::exact(b)) - CGAL::exact(t) * (CGAL::exact(d) + ET(d_lo)));
}

}  // namespace internal

template <class K>
class Ray_shooting_traits_2 : public K {
 public:
  using Kernel = K;
  using FT = typename K::FT;
  using Point_2 = typename K::Point_2;
  using Ray = Query_ray_2<FT>;

  static constexpr Side_evaluation side_evaluation = internal::side_evaluation_of<K>();
  // True when every decision of the algorithms is exact on the input numbers.
  static constexpr bool has_exact_predicates = side_evaluation != Side_evaluation::rounded;
  // True when t and the hit point are exact too.
  static constexpr bool has_exact_constructions =
      side_evaluation == Side_evaluation::lazy_exact || side_evaluation == Side_evaluation::native_exact;

  Ray_shooting_traits_2() = default;
  explicit Ray_shooting_traits_2(const K& k) : K(k) {}

  // Side_of_ray_2: sign(dx*(vy - oy) - dy*(vx - ox)). POSITIVE when v is to the left of the ray's line
  // (counterclockwise from d), NEGATIVE to the right, ZERO on it. Precondition: none (d may be zero).
  struct Side_of_ray_2 {
    CGAL::Sign operator()(const Ray& r, const FT& vx, const FT& vy) const
    {
      if constexpr (side_evaluation == Side_evaluation::filtered_double) {
        if (r.has_residual()) return internal::residual_side_sign(r.dx, r.dy, r.ox, r.oy, vx, vy, r.dx_lo, r.dy_lo);
        return internal::filtered_side_sign(r.dx, r.dy, r.ox, r.oy, vx, vy);
      }
      else if constexpr (side_evaluation == Side_evaluation::lazy_exact)
        return internal::lazy_side_sign(r.dx, r.dy, r.ox, r.oy, vx, vy, r.dx_lo, r.dy_lo);
      else if constexpr (side_evaluation == Side_evaluation::native_exact) {
        if (r.has_residual()) return CGAL::sign((r.dx + FT(r.dx_lo)) * (vy - r.oy) - (r.dy + FT(r.dy_lo)) * (vx - r.ox));
      }
      return CGAL::sign(r.dx * (vy - r.oy) - r.dy * (vx - r.ox));
    }
  };
  Side_of_ray_2 side_of_ray_2_object() const { return Side_of_ray_2(); }

  // A ray prepared for many side tests: under Epeck, whether its four numbers are doubles is found once
  // (each test then reads only the two coordinates of its point). Same results as Side_of_ray_2.
  struct Prepared_ray {
    const Ray* ray = nullptr;
    bool doubles = false;  // the ray's numbers are exactly these doubles (always for FT = double)
    double dx = 0, dy = 0, ox = 0, oy = 0;
    double dx_lo = 0, dy_lo = 0;  // the direction's residual (Query_ray_2::through)
    double static_bound = -1;  // >= 0: every point tested lies in a box, and this bounds the filter's error
  };
  Prepared_ray prepare_ray(const Ray& r) const
  {
    Prepared_ray p;
    p.ray = &r;
    if constexpr (side_evaluation == Side_evaluation::lazy_exact || side_evaluation == Side_evaluation::native_exact) {
      p.doubles = internal::is_exact_double(r.dx, p.dx) && internal::is_exact_double(r.dy, p.dy) &&
                  internal::is_exact_double(r.ox, p.ox) && internal::is_exact_double(r.oy, p.oy);
      p.dx_lo = r.dx_lo;
      p.dy_lo = r.dy_lo;
    } else {
      p.doubles = true;
      p.dx = r.dx;
      p.dy = r.dy;
      p.ox = r.ox;
      p.oy = r.oy;
      p.dx_lo = r.dx_lo;
      p.dy_lo = r.dy_lo;
    }
    return p;
  }
  // The same for a ray whose side tests all take points of the box [xmin, xmax] x [ymin, ymax] (a tracer's
  // scene box): a static filter, its error bound computed here once, decides most tests with the
  // determinant and two comparisons. Same results as prepare_ray(r).
  Prepared_ray prepare_ray(const Ray& r, const FT& xmin, const FT& xmax, const FT& ymin, const FT& ymax) const
  {
    Prepared_ray p = prepare_ray(r);
    if constexpr (side_evaluation != Side_evaluation::rounded) {
      double b[4];
      if (p.doubles && internal::is_exact_double(xmin, b[0]) && internal::is_exact_double(xmax, b[1]) &&
          internal::is_exact_double(ymin, b[2]) && internal::is_exact_double(ymax, b[3]))
        p.static_bound = internal::static_side_bound(p.dx, p.dy, p.ox, p.oy, b[0], b[1], b[2], b[3], p.dx_lo, p.dy_lo);
    }
    return p;
  }
  struct Side_of_prepared_ray_2 {
    CGAL::Sign operator()(const Prepared_ray& p, const FT& vx, const FT& vy) const
    {
      if constexpr (side_evaluation == Side_evaluation::filtered_double) {
        if (p.static_bound >= 0)
          return internal::static_filtered_side_sign(p.static_bound, p.dx, p.dy, p.ox, p.oy, vx, vy, p.dx_lo, p.dy_lo);
      }
      if constexpr (side_evaluation == Side_evaluation::lazy_exact) {
        double x, y;
        if (p.doubles && internal::is_exact_double(vx, x) && internal::is_exact_double(vy, y))
          return internal::double_side_sign(p.dx, p.dy, p.ox, p.oy, x, y, p.dx_lo, p.dy_lo);
      }
      return unprepared(p, vx, vy);
    }
    // Out of line, so that the static filter's path stays small enough to be inlined into the loops.
    [[gnu::noinline]] static CGAL::Sign unprepared(const Prepared_ray& p, const FT& vx, const FT& vy) { return Side_of_ray_2()(*p.ray, vx, vy); }
    // The same, given hx, hy: the point's coordinates as doubles when they are exactly doubles, else NaN
    // (the tracers keep such hints beside their coordinates). An exact kernel then decides with the double
    // filter without reading its numbers; the result is the same.
    CGAL::Sign operator()(const Prepared_ray& p, const FT& vx, const FT& vy, double hx, double hy) const
    {
      return (*this)(p, [&]() -> const FT& { return vx; }, [&]() -> const FT& { return vy; }, hx, hy);
    }
    // The same with the numbers given by callables that return them (const FT&), called only when the
    // doubles do not decide: a tracer's records can then hold the hints alone and find a number elsewhere.
    template <class Number_x, class Number_y, std::enable_if_t<std::is_invocable_r<const FT&, Number_x>::value, int> = 0>
    CGAL::Sign operator()(const Prepared_ray& p, Number_x vx, Number_y vy, double hx, double hy) const
    {
      if constexpr (side_evaluation == Side_evaluation::lazy_exact || side_evaluation == Side_evaluation::native_exact) {
        if (p.doubles && hx == hx && hy == hy) {
          if (p.static_bound >= 0)
            return internal::static_filtered_side_sign(p.static_bound, p.dx, p.dy, p.ox, p.oy, hx, hy, p.dx_lo, p.dy_lo);
          return internal::double_side_sign(p.dx, p.dy, p.ox, p.oy, hx, hy, p.dx_lo, p.dy_lo);
        }
      }
      return (*this)(p, vx(), vy());
    }
  };
  Side_of_prepared_ray_2 side_of_prepared_ray_2_object() const { return Side_of_prepared_ray_2(); }

  // Count_negative_sides_2: for `count` points given by their double hints (hx(i), hy(i), i in [0, count);
  // NaN: not exactly a double), the number whose Side_of_prepared_ray_2 times `factor` (+1 or -1) is
  // NEGATIVE, or -1 when the doubles alone do not decide every one of them (a point on or near the line, a
  // NaN hint, a ray prepared without a box or with numbers that are not doubles): the caller then decides
  // them one by one. Every test is independent of the others, so no branch depends on a sign (the callers
  // count a monotone run of a chain, whose outcome follows no pattern).
  struct Count_negative_sides_2 {
    template <class Hint_x, class Hint_y>
    int operator()(const Prepared_ray& p, int factor, int count, Hint_x hx, Hint_y hy) const
    {
      double bound;
      if constexpr (side_evaluation == Side_evaluation::rounded) {
        bound = 0;  // its side test is the sign of this very determinant; a zero is the caller's tie
      } else {
        if (!(p.static_bound >= 0)) return -1;  // also no box, or numbers that are not doubles
        bound = p.static_bound;
      }
      const double f = factor;
      bool decided = true;
      int negative = 0;
      for (int i = 0; i < count; ++i) {
        // The expression of static_filtered_side_sign, so the same rounding and the same bound.
        const double det = p.dx * (hy(i) - p.oy) - p.dy * (hx(i) - p.ox);
        decided &= std::fabs(det) > bound;  // false for NaN
        negative += det * f < 0;
      }
      return decided ? negative : -1;
    }
  };
  Count_negative_sides_2 count_negative_sides_2_object() const { return Count_negative_sides_2(); }

  // Compare_ray_parameter_2: compares the parameter t = (c - o)/d at which a ray coordinate o + t*d reaches
  // c with the given t_max; d_lo is the component's residual (Query_ray_2::dx_lo, dy_lo), read when FT is
  // double. Precondition: d != 0. Exact for exact-predicates kernels.
  struct Compare_ray_parameter_2 {
    CGAL::Comparison_result operator()(const FT& c, const FT& o, const FT& d, const FT& t_max) const { return (*this)(c, o, d, 0.0, t_max); }
    CGAL::Comparison_result operator()(const FT& c, const FT& o, const FT& d, double d_lo, const FT& t_max) const
    {
      CGAL::Sign s;
      if constexpr (side_evaluation == Side_evaluation::filtered_double)
        s = internal::filtered_sign_of_difference(c, o, t_max, d, d_lo);
      else if constexpr (side_evaluation == Side_evaluation::lazy_exact)
        s = internal::lazy_sign_of_difference(c, o, t_max, d, d_lo);
      else if constexpr (side_evaluation == Side_evaluation::native_exact)
        s = CGAL::sign((c - o) - t_max * (d + FT(d_lo)));
      else
        s = CGAL::sign((c - o) - t_max * d);
      // (c - o)/d - t_max has the sign of ((c - o) - t_max*d) * sign(d).
      return static_cast<CGAL::Comparison_result>(CGAL::sign(d) == CGAL::NEGATIVE ? -s : s);
    }
  };
  Compare_ray_parameter_2 compare_ray_parameter_2_object() const { return Compare_ray_parameter_2(); }

  // Construct_hit_2: the parameter and point where the ray meets the line x = c (vertical == true) or
  // y = c. The point's coordinate on the line is c itself, so it lies exactly on the side that was hit.
  // Precondition: the ray's component across the line is non-zero.
  struct Construct_hit_2 {
    // The operands are chosen by the line, not the code: which line a hit is on is as random as the rays.
    void operator()(const Ray& r, bool vertical, const FT& c, FT& t, FT& x, FT& y) const
    {
      const FT* const o[2] = {&r.ox, &r.oy};
      const FT* const d[2] = {&r.dx, &r.dy};
      const double d_lo[2] = {r.dx_lo, r.dy_lo};
      FT* const out[2] = {&x, &y};
      const int across = vertical ? 0 : 1, along = 1 - across;  // indices, not branches
      construct(c, *o[across], *d[across], d_lo[across], *o[along], *d[along], d_lo[along], t, *out[along]);
      *out[across] = c;
    }

   private:
    // t = (c - o) / d across the line and the other coordinate o_along + t * d_along. A zero component
    // keeps its coordinate exactly (inf * 0 is NaN). In double, a difference that overflowed, a t out of
    // the normal range (overflowed, or subnormal: no precision left for t * d_along) and a product t *
    // d_along that overflowed (the coordinate itself is finite: it lies in the box) are formed again in
    // long double, whose exponent range holds every such quotient and product of doubles; so is a direction
    // with a residual (d + d_lo is not a double).
    static void construct(const FT& c, const FT& o, const FT& d, double d_lo, const FT& o_along, const FT& d_along,
                          double d_along_lo, FT& t, FT& along)
    {
      t = (c - o) / d;
      if constexpr (std::is_same<FT, double>::value) {
        const FT magnitude = std::fabs(t);
        const bool in_normal_range = magnitude >= std::numeric_limits<FT>::min() && magnitude <= std::numeric_limits<FT>::max();
        const bool product_overflows = d_along != 0 && !std::isfinite(t * d_along);
        if ((!in_normal_range || product_overflows || d_lo != 0 || d_along_lo != 0) && c != o) {
          using Wide = long double;
          const Wide wide_t = (Wide(c) - Wide(o)) / (Wide(d) + Wide(d_lo));
          t = static_cast<FT>(wide_t);
          along = d_along == 0 ? o_along : static_cast<FT>(Wide(o_along) + wide_t * (Wide(d_along) + Wide(d_along_lo)));
          return;
        }
      } else if constexpr (side_evaluation != Side_evaluation::rounded) {
        if (d_lo != 0 || d_along_lo != 0) {
          t = (c - o) / (d + FT(d_lo));
          along = internal::sign_of(d_along) == CGAL::ZERO ? o_along : FT(o_along + t * (d_along + FT(d_along_lo)));
          return;
        }
      }
      along = internal::sign_of(d_along) == CGAL::ZERO ? o_along : FT(o_along + t * d_along);
    }
  };
  Construct_hit_2 construct_hit_2_object() const { return Construct_hit_2(); }
};

}  // namespace staircast

#endif
