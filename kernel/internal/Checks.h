// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// STAIRCAST_CHECK(condition): an internal precondition (an index inside its array, also where the address is
// only handed to a prefetch), checked in debug builds and in the checked builds of the sanitizer suite and
// the fuzzers (STAIRCAST_CHECKED, which keep NDEBUG for their speed); a violation prints its place and aborts,
// which fails those runs. Nothing in release builds.
#ifndef STAIRCAST_KERNEL_INTERNAL_CHECKS_H
#define STAIRCAST_KERNEL_INTERNAL_CHECKS_H

#include <cstdio>
#include <cstdlib>

namespace staircast {
namespace internal {

[[noreturn]] inline void check_failed(const char* condition, const char* file, int line)
{
  std::fprintf(stderr, "%s:%d: staircast internal check failed: %s\n", file, line, condition);
  std::abort();
}

}  // namespace internal
}  // namespace staircast

#if !defined(NDEBUG) || defined(STAIRCAST_CHECKED)
#define STAIRCAST_CHECK(condition) ((condition) ? static_cast<void>(0) : ::staircast::internal::check_failed(#condition, __FILE__, __LINE__))
#else
#define STAIRCAST_CHECK(condition) static_cast<void>(0)
#endif

#endif
