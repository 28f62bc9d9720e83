#pragma once
// Peak resident memory of this process (getrusage), for the bytes/particle
// figures that drivers and benchmarks print.
#include <sys/resource.h>

#include <cstddef>

namespace nami {

inline std::size_t peakResidentBytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

}  // namespace nami
