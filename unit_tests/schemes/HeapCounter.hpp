#pragma once
// A measurement of heap memory for memory tests. A program linked with
// HeapCounter.cpp replaces glibc's malloc family by thin wrappers around
// glibc's own allocator (ELF symbol interposition, the way the glibc manual
// describes replacing malloc), so every allocation of the program and its
// libraries passes through them: operator new, Kokkos views, Tpetra, Belos,
// Ifpack2, MPI. While a HeapCounter lives, the wrappers add up, for the
// thread that made it, the usable size of every block allocated and freed.
//
// Accuracy: the counter also raises glibc's mmap threshold to its maximum
// (32 MiB), so that every block it sees lies on the heap, where glibc's
// usable size exceeds the size asked for by less than 24 bytes (16-byte
// granules and the 8-byte size field). A measured total is then within
// 24 bytes per block (blocks()) of the sum of the sizes the code asked for.
#include <cstddef>

namespace nami::testing {

class HeapCounter {
 public:
  /// Starts counting on the calling thread, from zero. One at a time.
  HeapCounter();
  ~HeapCounter();
  HeapCounter(const HeapCounter&) = delete;
  HeapCounter& operator=(const HeapCounter&) = delete;

  /// Bytes allocated less bytes freed since the start (usable sizes).
  long long live() const;
  /// The largest live() since the start or the last resetPeak().
  long long peak() const;
  /// Blocks allocated less blocks freed since the start.
  long long blocks() const;
  void resetPeak();

  /// Tolerance of a comparison of live() with sizes asked for: 24 bytes a block.
  static constexpr long long slackPerBlock = 24;
};

}  // namespace nami::testing
