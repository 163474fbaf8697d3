// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef STAIRCAST_KERNEL_INTERNAL_NUMBER_TRAITS_H
#define STAIRCAST_KERNEL_INTERNAL_NUMBER_TRAITS_H

#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <type_traits>

namespace staircast {
namespace internal {

template <class T> struct Is_lazy_exact_nt : std::false_type {};
template <class ET> struct Is_lazy_exact_nt<CGAL::Lazy_exact_nt<ET>> : std::true_type {};

// CGAL::sign, without a branch for a double (not NaN): a ray's direction signs are set up once per query and
// are as random as the rays, so comparisons that branch are mispredicted half the time.
template <class FT>
CGAL::Sign sign_of(const FT& x)
{
  if constexpr (std::is_same<FT, double>::value) return static_cast<CGAL::Sign>(static_cast<int>(x > 0) - static_cast<int>(x < 0));
  else return CGAL::sign(x);
}

}  // namespace internal
}  // namespace staircast

#endif
