// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Wall-clock time of a piece of work, for the build statistics that structures keep and the reports print.
#ifndef STAIRCAST_KERNEL_INTERNAL_STOPWATCH_H
#define STAIRCAST_KERNEL_INTERNAL_STOPWATCH_H

#include <chrono>
#include <type_traits>
#include <utility>

namespace staircast {
namespace internal {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  // Seconds since construction.
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Runs f, stores its wall-clock seconds in `seconds` and returns what f returns.
template <class F>
decltype(auto) time_into(double& seconds, F&& f)
{
  const Stopwatch clock;
  if constexpr (std::is_void<decltype(f())>::value) {
    std::forward<F>(f)();
    seconds = clock.seconds();
  } else {
    decltype(auto) result = std::forward<F>(f)();
    seconds = clock.seconds();
    return result;
  }
}

}  // namespace internal
}  // namespace staircast

#endif
