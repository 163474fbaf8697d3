// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef STAIRCAST_KERNEL_INTERNAL_NUMBER_TRAITS_H
#define STAIRCAST_KERNEL_INTERNAL_NUMBER_TRAITS_H

#include <CGAL/Lazy_exact_nt.h>

#include <type_traits>

namespace staircast {
namespace internal {

template <class T> struct Is_lazy_exact_nt : std::false_type {};
template <class ET> struct Is_lazy_exact_nt<CGAL::Lazy_exact_nt<ET>> : std::true_type {};

}  // namespace internal
}  // namespace staircast

#endif
