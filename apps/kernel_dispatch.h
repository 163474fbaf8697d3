// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The one map from a kernel's name in the CLI to its type.
#ifndef STAIRCAST_APPS_KERNEL_DISPATCH_H
#define STAIRCAST_APPS_KERNEL_DISPATCH_H

#include <staircast/kernel/Supported_kernels.h>

#include <stdexcept>
#include <string>

namespace staircast_app {

// The names `--kernel` accepts, in the order the report lists them.
inline const char* const kernel_names[] = {"double", "epick", "epeck", "exact"};

// f(K()) for the kernel K named `kernel`; std::invalid_argument for an unknown name.
template <class F>
decltype(auto) dispatch_kernel(const std::string& kernel, F&& f)
{
  if (kernel == "double") return f(staircast::Kernel_double());
  if (kernel == "epick") return f(staircast::Kernel_epick());
  if (kernel == "epeck") return f(staircast::Kernel_epeck());
  if (kernel == "exact") return f(staircast::Kernel_exact());
  throw std::invalid_argument("unknown kernel '" + kernel + "'");
}

}  // namespace staircast_app

#endif
