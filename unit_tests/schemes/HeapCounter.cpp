#include "schemes/HeapCounter.hpp"

#include <malloc.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

// glibc's own allocator, which the replacements below forward to.
extern "C" {
void* __libc_malloc(std::size_t size);
void __libc_free(void* block);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* block, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {
// Only the thread that made the counter counts: MPI's progress threads
// allocate at their own pace. No locks: one thread writes these.
thread_local bool counting = false;
long long liveBytes = 0, peakBytes = 0, liveBlocks = 0;
bool active = false;

void allocated(void* block)
{
  if (!counting || block == nullptr) return;
  liveBytes += static_cast<long long>(malloc_usable_size(block));
  ++liveBlocks;
  if (liveBytes > peakBytes) peakBytes = liveBytes;
}

void freeing(void* block)
{
  if (!counting || block == nullptr) return;
  liveBytes -= static_cast<long long>(malloc_usable_size(block));
  --liveBlocks;
}

bool powerOfTwo(std::size_t n)
{
  return n != 0 && (n & (n - 1)) == 0;
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) noexcept
{
  void* block = __libc_malloc(size);
  allocated(block);
  return block;
}

void free(void* block) noexcept
{
  freeing(block);
  __libc_free(block);
}

void* calloc(std::size_t count, std::size_t size) noexcept
{
  void* block = __libc_calloc(count, size);
  allocated(block);
  return block;
}

void* realloc(void* block, std::size_t size) noexcept
{
  const long long before = (counting && block) ? static_cast<long long>(malloc_usable_size(block)) : 0;
  void* moved = __libc_realloc(block, size);
  if (!counting) return moved;
  if (moved == nullptr && size != 0) return moved;  // failed: the old block stays
  if (block) {
    liveBytes -= before;
    --liveBlocks;
  }
  allocated(moved);
  return moved;
}

void* memalign(std::size_t alignment, std::size_t size) noexcept
{
  void* block = __libc_memalign(alignment, size);
  allocated(block);
  return block;
}

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept
{
  return memalign(alignment, size);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept
{
  if (!powerOfTwo(alignment) || alignment % sizeof(void*) != 0) return EINVAL;
  void* block = memalign(alignment, size);
  if (block == nullptr) return ENOMEM;
  *out = block;
  return 0;
}

void* valloc(std::size_t size) noexcept
{
  return memalign(static_cast<std::size_t>(sysconf(_SC_PAGESIZE)), size);
}

void* pvalloc(std::size_t size) noexcept
{
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  return memalign(page, (size + page - 1) / page * page);
}
}

namespace nami::testing {

HeapCounter::HeapCounter()
{
  if (active) throw std::logic_error("one HeapCounter at a time");
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  active = true;
  liveBytes = peakBytes = liveBlocks = 0;
  counting = true;
}

HeapCounter::~HeapCounter()
{
  counting = false;
  active = false;
}

long long HeapCounter::live() const
{
  return liveBytes;
}

long long HeapCounter::peak() const
{
  return peakBytes;
}

long long HeapCounter::blocks() const
{
  return liveBlocks;
}

void HeapCounter::resetPeak()
{
  peakBytes = liveBytes;
}

}  // namespace nami::testing
