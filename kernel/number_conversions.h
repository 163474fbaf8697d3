// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The values of kernel numbers: exactly (as CGAL::Exact_rational), as the nearest double (correctly rounded
// also for exact numbers, where CGAL::to_double truncates), and as exact fractions p/q in lowest terms.
#ifndef STAIRCAST_KERNEL_NUMBER_CONVERSIONS_H
#define STAIRCAST_KERNEL_NUMBER_CONVERSIONS_H

#include <staircast/kernel/internal/number_traits.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Fraction_traits.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

namespace staircast {

namespace internal {
template <class FT>
decltype(auto) exact_value(const FT& x)
{
  if constexpr (std::is_floating_point<FT>::value) return CGAL::Exact_rational(x);
  else if constexpr (Is_lazy_exact_nt<FT>::value) return CGAL::exact(x);
  else return (x);
}
}  // namespace internal

// The double nearest to x (ties to even), also for exact numbers: CGAL::to_double of a rational truncates.
template <class FT>
double nearest_double(const FT& x)
{
  if constexpr (std::is_floating_point<FT>::value) {
    return static_cast<double>(x);
  } else {
    const auto& e = internal::exact_value(x);
    using ET = std::decay_t<decltype(e)>;
    const std::pair<double, double> iv = CGAL::to_interval(e);
    if (iv.first == iv.second) return iv.first;
    // Beyond the largest double: IEEE rounds to infinity from half an ulp above DBL_MAX (2^1024 - 2^970).
    constexpr double max = std::numeric_limits<double>::max();
    if (!std::isfinite(iv.second)) return e < ET(max) + ET(std::ldexp(1.0, 970)) ? max : iv.second;
    if (!std::isfinite(iv.first)) return e > ET(-max) - ET(std::ldexp(1.0, 970)) ? -max : iv.first;
    // iv.first < e < iv.second are adjacent doubles (to_interval is tight for rationals).
    const ET mid = (ET(iv.first) + ET(iv.second)) / ET(2);
    const CGAL::Comparison_result c = CGAL::compare(e, mid);
    if (c == CGAL::SMALLER) return iv.first;
    if (c == CGAL::LARGER) return iv.second;
    // Exactly half-way: the one with an even mantissa.
    int exp_lo;
    const double m_lo = std::frexp(iv.first, &exp_lo);
    const double scaled = std::ldexp(m_lo, 53);
    return std::fmod(scaled, 2.0) == 0.0 ? iv.first : iv.second;
  }
}

// An exact number as "p/q" in lowest terms, or "p" when it is an integer.
template <class FT>
std::string exact_fraction(const FT& x)
{
  const auto& e = internal::exact_value(x);
  using ET = std::decay_t<decltype(e)>;
  using FTr = CGAL::Fraction_traits<ET>;
  typename FTr::Numerator_type num;
  typename FTr::Denominator_type den;
  typename FTr::Decompose()(e, num, den);
  std::ostringstream out;
  out << num;
  if (den != typename FTr::Denominator_type(1)) out << '/' << den;
  return out.str();
}

}  // namespace staircast

#endif
