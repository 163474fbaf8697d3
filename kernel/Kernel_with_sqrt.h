// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The square-root-capable exact kernel, for refraction (docs/simulate.md). Apart from Supported_kernels.h:
// it brings CORE's expression numbers, costly to compile, and only the simulator of glass scenes needs it.
#ifndef STAIRCAST_KERNEL_KERNEL_WITH_SQRT_H
#define STAIRCAST_KERNEL_KERNEL_WITH_SQRT_H

#include <staircast/kernel/Supported_kernels.h>

#include <staircast/kernel/number_conversions.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel_with_sqrt.h>

#include <string>

namespace CORE {
// CORE's expressions are not made from CGAL::Exact_rational: through the fraction's text (exact).
inline Expr rational_to(const CGAL::Exact_rational& q, Expr*) { return Expr(BigRat(staircast::exact_fraction(q))); }
// `digits` correct significant decimal digits of an expression (approximated to 4 bits a digit and more; the
// stream output of Expr prints only what its current approximation holds).
inline std::string decimal_digits(const Expr& e, int digits)
{
  return e.approx(extLong(4 * digits + 16), extLong::getPosInfty()).toString(digits, false);
}
}  // namespace CORE

namespace staircast {

using Kernel_epeck_sqrt = CGAL::Exact_predicates_exact_constructions_kernel_with_sqrt;
template <> struct Kernel_name<Kernel_epeck_sqrt> { static constexpr const char* value = "epeck-sqrt"; };

}  // namespace staircast

#endif
