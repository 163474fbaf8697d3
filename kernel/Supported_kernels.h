// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The kernels staircast is tested and shipped with: one type list for the tests, one name each for the CLI.
// Any other CGAL 2D kernel works too; these are the ones whose guarantees docs/contract.md states.
#ifndef STAIRCAST_KERNEL_SUPPORTED_KERNELS_H
#define STAIRCAST_KERNEL_SUPPORTED_KERNELS_H

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>

#include <tuple>

namespace staircast {

using Kernel_double = CGAL::Simple_cartesian<double>;                 // rounded, for comparison
using Kernel_epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Kernel_epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Kernel_exact = CGAL::Simple_cartesian<CGAL::Exact_rational>;

using Supported_kernels = std::tuple<Kernel_double, Kernel_epick, Kernel_epeck, Kernel_exact>;
// The kernels whose every decision is exact on double input.
using Exact_predicates_kernels = std::tuple<Kernel_epick, Kernel_epeck, Kernel_exact>;

template <class K> struct Kernel_name;
template <> struct Kernel_name<Kernel_double> { static constexpr const char* value = "double"; };
template <> struct Kernel_name<Kernel_epick> { static constexpr const char* value = "epick"; };
template <> struct Kernel_name<Kernel_epeck> { static constexpr const char* value = "epeck"; };
template <> struct Kernel_name<Kernel_exact> { static constexpr const char* value = "exact"; };

}  // namespace staircast

#endif
