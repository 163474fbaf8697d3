// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The memory budget a method's structure is held against before it is built (docs/manual.md, "Choosing a
// method"): what `auto` and the command-line tool use when the caller names none.
#ifndef STAIRCAST_TRACE_MEMORY_BUDGET_H
#define STAIRCAST_TRACE_MEMORY_BUDGET_H

#include <cstddef>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace staircast {

// Half of the machine's physical memory (8 GiB where the system does not say).
inline std::size_t default_memory_budget()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) / 2;
#endif
  return std::size_t(8) << 30;
}

}  // namespace staircast

#endif
