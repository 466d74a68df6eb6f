#pragma once
/// \file
/// Transparent huge pages for large, freshly allocated arrays. On this VM a 4 kB page fault costs
/// ~6 µs, more than a tet10 element kernel (~2 µs): a 100 MB matrix touched for the first time
/// spends ~0.15 s in faults. THP is in "madvise" mode on Debian, so large arrays ask for it
/// (512× fewer faults). Advisory only: a kernel without THP ignores it.
#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace stiffx::fem {

/// Advises huge pages for the 2 MB-aligned part of [begin, begin + n) (arrays under 8 MB: no-op).
template <class T>
void advise_huge_pages(T* begin, std::size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const std::size_t bytes = n * sizeof(T);
  if (bytes < 4 * kHuge) return;
  const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(begin) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(begin) + bytes) & ~(kHuge - 1);
  if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)begin;
  (void)n;
#endif
}

}  // namespace stiffx::fem
