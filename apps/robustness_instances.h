// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The robustness cases per kernel are instantiated in apps/kernel_*.cpp, one kernel per translation unit;
// the commands that run them (robustness, report) only declare them.
#ifndef STAIRCAST_APPS_ROBUSTNESS_INSTANCES_H
#define STAIRCAST_APPS_ROBUSTNESS_INSTANCES_H

#include <staircast/validate/robustness.h>

namespace staircast {
extern template Robustness_outcome run_robustness_case<Kernel_double>(const Robustness_case&, const Robustness_oracle&);
extern template Robustness_outcome run_robustness_case<Kernel_epick>(const Robustness_case&, const Robustness_oracle&);
extern template Robustness_outcome run_robustness_case<Kernel_epeck>(const Robustness_case&, const Robustness_oracle&);
extern template Robustness_outcome run_robustness_case<Kernel_exact>(const Robustness_case&, const Robustness_oracle&);
}  // namespace staircast

#endif
