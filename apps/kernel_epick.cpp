// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
// The CLI's commands instantiated for the 'epick' kernel (one kernel per translation unit: parallel builds).
#include "kernel_commands.h"

STAIRCAST_INSTANTIATE_COMMANDS(staircast::Kernel_epick)
