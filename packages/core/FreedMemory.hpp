#pragma once
// Hands the free pages of the heap back to the operating system, when there
// are enough of them to matter.
//
// glibc keeps memory that a program frees: a large array freed in the middle
// of the heap stays resident until the pages are reused, so the transient
// structures of the set-up and of each rebuild (maps, plans, the migrating
// fields, the list being counted) would add to the peak resident memory of
// every later phase. Called once those structures are gone (after a
// migration, after a rebuild), malloc_trim(0) releases every whole free page
// (madvise). It is paid twice: a madvise and its TLB flush for each free
// chunk, then a page fault when the memory is used again. On the
// development VM that came to about 12 ms a trim on a rank of the 2D dam
// break with 1-4 MB free, where trimming at every rebuild doubled the run
// time (doc/performance.md). So the pages go back only when the free heap
// holds at least kFreeHeapWorthReturning: at 1e6 3D particles on two ranks
// a rebuild frees 20-100 MB per rank (the trim then saves about 7 % of the
// peak, for 1-3 % of the run time); at 1e4 particles a rank the pages are
// less than the libraries' own footprint. A no-op outside glibc.
#include <cstddef>
#include <cstdint>
#include <cstdlib>  // defines __GLIBC__ on glibc
#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace nami {

/// Free heap bytes (glibc's fordblks) from which releaseFreedMemory trims.
inline constexpr std::size_t kFreeHeapWorthReturning = std::size_t{32} << 20;

/// Allocations from this size on are mapped on their own and unmapped when
/// freed (glibc's M_MMAP_THRESHOLD; its default rises with the largest
/// array freed, up to 32 MiB). The fields, maps and rows made again at each
/// rebuild are that large from about 5e5 particles a rank (a field of three
/// components from 1.8e5, the compact rows from 5e4): mapped, they
/// cannot leave the heap's holes that made the peak creep up over a long run
/// (doc/performance.md, "A rebuild's peak memory"). Smaller runs are not
/// affected. The passes' per-step scratch must not be allocated anew each
/// step at this size, or each step faults it in: it comes from ScratchArray.
inline constexpr std::size_t kMappedFrom = std::size_t{4} << 20;

/// Sets glibc's mapping threshold to kMappedFrom, and its trim threshold to
/// kFreeHeapWorthReturning: a fixed mapping threshold also fixes the trim
/// threshold at its 128 KiB default (the dynamic rule keeps it at twice the
/// mapping threshold), and the heap's top would then go back to the system
/// whenever a pass frees its temporaries, to be faulted in again by the next
/// (the 2D dam break's list build took twice as long). A no-op outside
/// glibc. Called once, at the start of a program.
inline void mapLargeAllocations()
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMappedFrom));
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(kFreeHeapWorthReturning));
#endif
}

/// Asks for transparent huge pages (2 MiB) over the whole 2 MiB blocks of a
/// mapped array that nothing has written yet (madvise MADV_HUGEPAGE; a
/// no-op for arrays smaller than kMappedFrom, or where the kernel does not
/// offer them). An array made again at each rebuild is faulted in anew each
/// time it is mapped; in 4 KiB pages that is one fault per 4 KiB, which on
/// the development VM made a rebuild's migration nearly three times as long.
inline void adviseHugePages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < kMappedFrom) return;
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto first = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (first + huge - 1) & ~(huge - 1), end = (first + bytes) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

inline void releaseFreedMemory()
{
#if defined(__GLIBC__) && __GLIBC_PREREQ(2, 33)
  if (mallinfo2().fordblks >= kFreeHeapWorthReturning) malloc_trim(0);
#elif defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace nami
