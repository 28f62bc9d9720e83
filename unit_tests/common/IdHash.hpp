#pragma once
// A deterministic pseudo-random number in [0, 1) from an integer (splitmix64):
// test particles whose positions and values depend only on their ID are the
// same at every rank count.
#include <cstdint>

namespace nami::testing {

inline double hashToUnit(std::uint64_t z)
{
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace nami::testing
