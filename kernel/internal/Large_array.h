// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Large_vector<T>: a std::vector whose blocks of 8 MiB and more are aligned to 2 MiB and advised as
// transparent huge pages (Linux, madvise(MADV_HUGEPAGE)); smaller blocks come from std::allocator.
//
// Why: a large build writes a gigabyte or so of fresh arrays, which in 4 KiB pages is a quarter of a
// million page faults, and a ray crossing a few hundred regions of a large structure misses the TLB at
// almost every region (docs/benchmarks.md, "Huge pages"). 2 MiB pages divide both by 512. The advice is
// only advice: where the kernel refuses it (THP "never") the memory is ordinary memory. In a virtual machine
// whose host maps the guest's memory in small pages, the host's half of each translation remains.
// Cost: at most 2 MiB of unused tail per large block (the block is rounded up to whole huge pages).
// Define STAIRCAST_NO_HUGE_PAGES to use std::allocator throughout.
#ifndef STAIRCAST_KERNEL_INTERNAL_LARGE_ARRAY_H
#define STAIRCAST_KERNEL_INTERNAL_LARGE_ARRAY_H

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__) && !defined(STAIRCAST_NO_HUGE_PAGES)
#include <sys/mman.h>
#if defined(MADV_HUGEPAGE)
#define STAIRCAST_HUGE_PAGES 1
#endif
#endif

namespace staircast {
namespace internal {

// While a Block_reuse_scope is alive on a thread, the large blocks freed on that thread are kept, and a
// later request of (nearly) the same size there takes one back instead of fresh memory from the system;
// the scope frees what is left when it ends. Why: the kernel clears every fresh page before handing it out,
// and one thread building several partitions of a scene one after another frees and asks for the same
// temporary arrays (hundreds of bytes per rectangle) each time.
class Block_reuse_scope {
 public:
  Block_reuse_scope() : previous_(current()) { current() = this; }
  ~Block_reuse_scope()
  {
    for (const Block& b : blocks_) std::free(b.address);
    current() = previous_;
  }
  Block_reuse_scope(const Block_reuse_scope&) = delete;
  Block_reuse_scope& operator=(const Block_reuse_scope&) = delete;

  static Block_reuse_scope*& current()
  {
    thread_local Block_reuse_scope* scope = nullptr;
    return scope;
  }
  // The smallest kept block of at least `bytes` and at most 1/8 more, or null.
  void* take(std::size_t bytes)
  {
    std::size_t best = blocks_.size();
    for (std::size_t i = 0; i < blocks_.size(); ++i)
      if (blocks_[i].bytes >= bytes && blocks_[i].bytes - bytes <= bytes / 8 && (best == blocks_.size() || blocks_[i].bytes < blocks_[best].bytes))
        best = i;
    if (best == blocks_.size()) return nullptr;
    void* p = blocks_[best].address;
    blocks_.erase(blocks_.begin() + static_cast<std::ptrdiff_t>(best));
    return p;
  }
  bool keep(void* p, std::size_t bytes)
  {
    try {
      blocks_.push_back(Block{p, bytes});
    } catch (...) {
      return false;  // no room to note it: the caller frees it
    }
    return true;
  }

 private:
  struct Block {
    void* address;
    std::size_t bytes;
  };
  std::vector<Block> blocks_;
  Block_reuse_scope* previous_;
};

template <class T>
class Large_array_allocator {
 public:
  using value_type = T;

  Large_array_allocator() noexcept = default;
  template <class U>
  Large_array_allocator(const Large_array_allocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
#if defined(STAIRCAST_HUGE_PAGES)
    if (is_large(n)) {
      if (n > std::numeric_limits<std::size_t>::max() / sizeof(T) - huge_page) throw std::bad_array_new_length();
      const std::size_t bytes = rounded(n);
      if (Block_reuse_scope* scope = Block_reuse_scope::current())
        if (void* kept = scope->take(bytes)) return static_cast<T*>(kept);
      void* p = nullptr;
      if (posix_memalign(&p, alignment(), bytes) != 0) throw std::bad_alloc();
      (void)madvise(p, bytes, MADV_HUGEPAGE);  // advice: on failure the pages are ordinary ones
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>().allocate(n);
  }

  void deallocate(T* p, std::size_t n) noexcept
  {
#if defined(STAIRCAST_HUGE_PAGES)
    if (is_large(n)) {
      Block_reuse_scope* scope = Block_reuse_scope::current();
      if (!scope || !scope->keep(p, rounded(n))) std::free(p);
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }

  friend bool operator==(const Large_array_allocator&, const Large_array_allocator&) noexcept { return true; }
  friend bool operator!=(const Large_array_allocator&, const Large_array_allocator&) noexcept { return false; }

 private:
  static constexpr std::size_t huge_page = std::size_t(2) << 20;
  static constexpr std::size_t threshold = std::size_t(8) << 20;
  static bool is_large(std::size_t n) { return n >= threshold / sizeof(T); }
  static std::size_t rounded(std::size_t n) { return (n * sizeof(T) + huge_page - 1) / huge_page * huge_page; }
  static std::size_t alignment() { return alignof(T) > huge_page ? alignof(T) : huge_page; }
};

template <class T>
using Large_vector = std::vector<T, Large_array_allocator<T>>;

// Advises the whole 2 MiB pages inside [p, p + bytes) of memory obtained elsewhere (a std::vector's
// storage) as huge pages, before they are first touched. Only advice; nothing where it does not apply.
inline void advise_huge_pages(void* p, std::size_t bytes)
{
#if defined(STAIRCAST_HUGE_PAGES)
  constexpr std::uintptr_t huge_page = std::uintptr_t(2) << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + huge_page - 1) / huge_page * huge_page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes) / huge_page * huge_page;
  if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// Asks for the cache line at p ahead of its use, where the address is known several steps early (a list
// of vertex ids to be visited) and a dependent load would otherwise wait for memory at each step.
// The empty volatile asm is what keeps the request: GCC counts __builtin_prefetch as free of side effects,
// so a function that only prefetches (and is not inlined early) is found pure and every call to it is
// deleted as dead code (tests/prefetch_emitted.sh checks the object code).
inline void prefetch(const void* p)
{
#if defined(__GNUC__)
  __builtin_prefetch(p, 0, 3);
  asm volatile("" : : "r"(p));
#else
  (void)p;
#endif
}

}  // namespace internal
}  // namespace staircast

#endif
