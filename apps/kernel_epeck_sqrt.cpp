// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The simulator under the square-root-capable exact kernel (glass scenes under epeck or exact); its own
// translation unit, the only one that compiles CORE's expression numbers.
#include "kernel_commands.h"

#include <staircast/kernel/Kernel_with_sqrt.h>

namespace staircast_app {

Sim_result simulate_with_sqrt_kernel(const Simulate_args& args, const Path_sink& sink)
{
  return simulate_scene<staircast::Kernel_epeck_sqrt>(args, sink);
}

}  // namespace staircast_app
