#pragma once
// Hands the free pages of the heap back to the operating system.
//
// glibc keeps memory that a program frees: a large array freed in the middle
// of the heap stays resident until the pages are reused, so the transient
// structures of the set-up and of each rebuild (maps, plans, the migrating
// fields, the list being counted) would add to the peak resident memory of
// every later phase. Called once those structures are gone (after a
// migration, after a rebuild), malloc_trim(0) releases every whole free page
// (madvise), at the cost of a walk of the free lists: microseconds to a few
// milliseconds, against seconds per rebuild at scale. A no-op elsewhere.
#include <cstdlib>  // defines __GLIBC__ on glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace nami {

inline void releaseFreedMemory()
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace nami
