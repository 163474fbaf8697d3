// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The one degree-2 predicate of staircast, sign(dx*(vy-oy) - dy*(vx-ox)), evaluated exactly on double
// input: a semi-static floating-point filter first, an exact multiprecision fallback when the filter cannot
// certify the sign (ties, which degenerate scenes are full of, and magnitudes where the error bound fails).
#ifndef STAIRCAST_KERNEL_INTERNAL_FILTERED_SIDE_H
#define STAIRCAST_KERNEL_INTERNAL_FILTERED_SIDE_H

#include <CGAL/Mpzf.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/number_utils.h>
#include <CGAL/enum.h>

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

}  // namespace internal
}  // namespace staircast

#endif
