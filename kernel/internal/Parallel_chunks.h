// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// for_chunks: a batch of independent queries split over threads, exceptions carried back to the caller;
// first_hits: a tracer's batch of rays that way.
#ifndef STAIRCAST_KERNEL_INTERNAL_PARALLEL_CHUNKS_H
#define STAIRCAST_KERNEL_INTERNAL_PARALLEL_CHUNKS_H

#include <algorithm>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace staircast {
namespace internal {

// Runs work(begin, end) over [0, n) in chunks on `threads` threads (1: this one alone). An exception on any
// thread is rethrown here once all have stopped.
template <class Work>
void for_chunks(std::size_t n, unsigned threads, std::size_t chunk, Work work)
{
  threads = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(threads, (n + chunk - 1) / chunk)));
  if (threads <= 1) {
    for (std::size_t b = 0; b < n; b += chunk) work(b, std::min(n, b + chunk));
    return;
  }
  const std::size_t per = (n + threads - 1) / threads;
  std::exception_ptr failure;
  std::once_flag failed;
  const auto part = [&](unsigned t) {
    try {
      if (t * per < n) work(t * per, std::min(n, (t + 1) * per));
    } catch (...) {
      std::call_once(failed, [&] { failure = std::current_exception(); });
    }
  };
  std::vector<std::thread> pool;
  unsigned started = 1;
  try {
    for (; started < threads; ++started) pool.emplace_back(part, started);
  } catch (const std::system_error&) {
    // The system refused another thread: this one takes the parts not started.
  }
  part(0);
  for (unsigned t = started; t < threads; ++t) part(t);
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

// The first hits of `rays` by tracer.first_hit(ray, mode) into `hits`, resized to the rays' count (its
// storage reused), in order, on `threads` threads (0: all cores), in chunks of `chunk` rays.
template <class Tracer, class Ray, class Mode>
void first_hits(const Tracer& tracer, const std::vector<Ray>& rays, Mode mode, unsigned threads, std::size_t chunk,
                std::vector<typename Tracer::Hit>& hits)
{
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  hits.resize(rays.size(), Tracer::Hit::make_miss());
  for_chunks(rays.size(), threads, chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) hits[i] = tracer.first_hit(rays[i], mode);
  });
}
// ... and returned.
template <class Tracer, class Ray, class Mode>
std::vector<typename Tracer::Hit> first_hits(const Tracer& tracer, const std::vector<Ray>& rays, Mode mode, unsigned threads, std::size_t chunk)
{
  std::vector<typename Tracer::Hit> hits;
  first_hits(tracer, rays, mode, threads, chunk, hits);
  return hits;
}

}  // namespace internal
}  // namespace staircast

#endif
