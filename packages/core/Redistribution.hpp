#pragma once
// What a rebuild decides: which particles each rank owns next, which it keeps
// as ghosts, and who holds each of them now. Planned by the neighbors package
// (plain vectors, no Trilinos), carried out by ParticleSet with Tpetra.
#include <vector>

#include "core/Dimension.hpp"

namespace nami {

struct Redistribution {
  std::vector<GlobalId> owned;   ///< new owned IDs, in storage order
  std::vector<int> ownedSource;  ///< rank that owns each of them before the change
  std::vector<GlobalId> ghosts;  ///< new ghost IDs, in storage order (blocked by owner)
  std::vector<int> ghostOwner;   ///< rank that owns each ghost after the change
  std::vector<int> ghostSource;  ///< rank that owns each ghost before the change
};

}  // namespace nami
