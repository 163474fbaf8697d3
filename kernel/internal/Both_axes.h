// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// both_axes(parallel, x, y): the results of x() and y(), with `parallel` y() on a thread of its own while
// this one runs x(). The key tables and the stabbing grid sort their two axes this way (each sort is a
// pass over all rectangles, and the two are independent).
#ifndef STAIRCAST_KERNEL_INTERNAL_BOTH_AXES_H
#define STAIRCAST_KERNEL_INTERNAL_BOTH_AXES_H

#include <future>
#include <utility>

namespace staircast {
namespace internal {

template <class X, class Y>
auto both_axes(bool parallel, X x, Y y) -> std::pair<decltype(x()), decltype(y())>
{
  if (!parallel) {
    auto first = x();  // x before y, as on two threads
    return {std::move(first), y()};
  }
  // A future, not a bare thread: an exception of y() reaches the caller at get(); if x() throws, the
  // future's destructor waits for y() before the stack it reads is gone.
  std::future<decltype(y())> other = std::async(std::launch::async, y);
  auto first = x();
  return {std::move(first), other.get()};
}

}  // namespace internal
}  // namespace staircast

#endif
