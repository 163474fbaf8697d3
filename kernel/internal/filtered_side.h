// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The one degree-2 predicate of staircast, sign(dx*(vy-oy) - dy*(vx-ox)), evaluated exactly on double
// input: a semi-static floating-point filter first, an exact multiprecision fallback when the filter cannot
// certify the sign (ties, which degenerate scenes are full of, and magnitudes where the error bound fails).
#ifndef STAIRCAST_KERNEL_INTERNAL_FILTERED_SIDE_H
#define STAIRCAST_KERNEL_INTERNAL_FILTERED_SIDE_H

#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/number_utils.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace staircast {
namespace internal {

// Exact evaluation. Every double is a dyadic rational, so a floating-point big number without division
// (Mpzf) represents the differences and products exactly.
inline CGAL::Sign exact_side_sign(double dx, double dy, double ox, double oy, double vx, double vy)
{
#ifdef CGAL_HAS_MPZF
  using Exact = CGAL::Mpzf;
#else
  using Exact = CGAL::Exact_rational;
#endif
  const Exact det = Exact(dx) * (Exact(vy) - Exact(oy)) - Exact(dy) * (Exact(vx) - Exact(ox));
  return CGAL::sign(det);
}

// Semi-static filter after Shewchuk's orient2d ("ccwerrboundA = (3 + 16 eps) eps"): the expression has the
// same shape (two products of rounded differences, one subtraction), and here one factor of each product is
// an input, which only lowers the error. The bound assumes no underflow and no overflow, hence the range test.
inline CGAL::Sign filtered_side_sign(double dx, double dy, double ox, double oy, double vx, double vy)
{
  constexpr double eps = std::numeric_limits<double>::epsilon() / 2;  // unit round-off 2^-53
  constexpr double bound_factor = (3.0 + 16.0 * eps) * eps;
  // Below this, products may be subnormal and the relative error bound no longer holds.
  constexpr double smallest_safe = 1e-280;
  constexpr double largest_safe = 1e280;

  const double left = dx * (vy - oy);
  const double right = dy * (vx - ox);
  const double det = left - right;
  const double detsum = std::fabs(left) + std::fabs(right);
  if (detsum >= smallest_safe && detsum <= largest_safe) {
    const double bound = bound_factor * detsum;
    if (det > bound) return CGAL::POSITIVE;
    if (-det > bound) return CGAL::NEGATIVE;
  } else if (detsum == 0.0 && std::isfinite(vy - oy) && std::isfinite(vx - ox)) {
    // Both products are exactly zero only if a factor is exactly zero (a rounded non-zero product of finite
    // numbers can be zero only by underflow, and then detsum is 0 too: exclude that by re-checking factors).
    const bool left_zero = dx == 0.0 || vy == oy;
    const bool right_zero = dy == 0.0 || vx == ox;
    if (left_zero && right_zero) return CGAL::ZERO;
  }
  return exact_side_sign(dx, dy, ox, oy, vx, vy);
}

// A static filter for one ray and every point of a box (Shewchuk's static variant of the bound above): the
// bound on |left| + |right| is taken once from the box, so each test is the determinant and two
// comparisons. Returns a negative bound when the static argument does not hold (overflow); then every test
// takes the semi-static filter.
//
// Why it holds: for v in the box, |vy - oy| <= Y = max(|ymax - oy|, |ymin - oy|), and the computed
// fl(vy - oy) <= Y (1 + eps) / (1 - eps) with Y rounded as computed; likewise for x. So the computed
// |left| + |right| <= (|dx| Y + |dy| X)(1 + 3 eps) + 2 eta (eta: the absolute error of an underflowing
// product), which (1 + 8 eps) on the rounded sum covers; the semi-static filter's error bound applied to
// that, plus 4 eta for underflow in the three roundings of the determinant, bounds the error of det.
inline double static_side_bound(double dx, double dy, double ox, double oy, double xmin, double xmax, double ymin, double ymax,
                                double dx_lo = 0, double dy_lo = 0)
{
  constexpr double eps = std::numeric_limits<double>::epsilon() / 2;
  constexpr double bound_factor = (3.0 + 16.0 * eps) * eps;
  constexpr double eta = std::numeric_limits<double>::denorm_min();
  const double x = std::max(std::fabs(xmax - ox), std::fabs(xmin - ox));
  const double y = std::max(std::fabs(ymax - oy), std::fabs(ymin - oy));
  const double sum = (std::fabs(dx) * y + std::fabs(dy) * x) * (1.0 + 8.0 * eps);
  if (!(sum <= 1e280)) return -1.0;  // overflow possible, or NaN
  // A direction residual adds dx_lo (vy - oy) - dy_lo (vx - ox) to the determinant of the rounded
  // direction, which the same argument bounds by (|dx_lo| Y + |dy_lo| X) with rounding margins.
  const double residual = (std::fabs(dx_lo) * y + std::fabs(dy_lo) * x) * (1.0 + 8.0 * eps) * (1.0 + 4.0 * eps);
  const double base = bound_factor * sum * (1.0 + 4.0 * eps) + 8.0 * eta;
  return dx_lo == 0 && dy_lo == 0 ? base : base + residual + 8.0 * eta;
}

// The side sign for a direction given exactly as (dx + dx_lo, dy + dy_lo) (Query_ray_2::through): an
// interval filter on the whole expression, then the exact sign.
inline CGAL::Sign residual_side_sign(double dx, double dy, double ox, double oy, double vx, double vy, double dx_lo, double dy_lo)
{
  {
    CGAL::Protect_FPU_rounding<true> protection;
    using I = CGAL::Interval_nt<false>;
    const I det = (I(dx) + I(dx_lo)) * (I(vy) - I(oy)) - (I(dy) + I(dy_lo)) * (I(vx) - I(ox));
    if (det.inf() > 0) return CGAL::POSITIVE;
    if (det.sup() < 0) return CGAL::NEGATIVE;
  }
#ifdef CGAL_HAS_MPZF
  using Exact = CGAL::Mpzf;
#else
  using Exact = CGAL::Exact_rational;
#endif
  const Exact det = (Exact(dx) + Exact(dx_lo)) * (Exact(vy) - Exact(oy)) - (Exact(dy) + Exact(dy_lo)) * (Exact(vx) - Exact(ox));
  return CGAL::sign(det);
}

// The semi-static filter and its exact fallback, out of line: where the static filter decides (almost
// always), its callers stay small enough for the compiler to inline them into the tracers' searches.
[[gnu::noinline]] inline CGAL::Sign filtered_side_sign_cold(double dx, double dy, double ox, double oy, double vx, double vy,
                                                             double dx_lo, double dy_lo)
{
  if (dx_lo != 0 || dy_lo != 0) return residual_side_sign(dx, dy, ox, oy, vx, vy, dx_lo, dy_lo);
  return filtered_side_sign(dx, dy, ox, oy, vx, vy);
}

// The side sign of a point of the box given to static_side_bound (bound >= 0), for the direction
// (dx + dx_lo, dy + dy_lo).
inline CGAL::Sign static_filtered_side_sign(double bound, double dx, double dy, double ox, double oy, double vx, double vy,
                                            double dx_lo = 0, double dy_lo = 0)
{
  const double det = dx * (vy - oy) - dy * (vx - ox);
  // One predictable branch (the filter almost always succeeds), then the sign without a branch: the sign
  // itself follows no pattern (binary searches), and the caller already branches on it once.
  if (std::fabs(det) > bound) return static_cast<CGAL::Sign>((det > 0) - (det < 0));
  return filtered_side_sign_cold(dx, dy, ox, oy, vx, vy, dx_lo, dy_lo);
}

}  // namespace internal
}  // namespace staircast

#endif
