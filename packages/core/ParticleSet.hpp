#pragma once
// The particles of one run, distributed over MPI ranks.
//
// Owned particles are a one-to-one Tpetra::Map of persistent particle IDs;
// each field is a Tpetra::MultiVector on the overlap map (owned, then ghosts),
// and the owned values are a view of its first rows, so a ghost refresh is one
// reused Tpetra::Import into the same storage. Fields are registered by name
// and allocated only when a component asks for one.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_RCP.hpp>
#include <Tpetra_Import_fwd.hpp>
#include <Tpetra_Map_fwd.hpp>
#include <Tpetra_MultiVector_fwd.hpp>

#include "core/Dimension.hpp"
#include "core/FieldView.hpp"
#include "core/Redistribution.hpp"

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami {

/// Names of the fields every component agrees on.
namespace fields {
inline const std::string position = "position";  // Dim components
inline const std::string velocity = "velocity";  // Dim components
inline const std::string density = "density";
inline const std::string pressure = "pressure";
inline const std::string mass = "mass";
inline const std::string kind = "kind";  // a ParticleKind, stored as a number
/// Dim components, on runs with moving walls only: the wall's acceleration at
/// wall and dummy particles (0 on fixed ones), for the Adami wall pressure.
inline const std::string wallAcceleration = "wall acceleration";
/// On runs with open boundaries only: 0 for a particle in no buffer, else the
/// label of the open boundary whose buffer holds it; minus the label for one
/// discarded behind that buffer, moving on with it until the next rebuild
/// drops it (boundaries/OpenBoundary.hpp).
inline const std::string openBoundary = "open boundary";
/// With Scheme/Free Surface Detector = Position Divergence only: 1 on the
/// fluid particles the detector puts on the free surface (P = 0), 0 on every
/// other (operators/FreeSurface.hpp); without it the surface is rho < beta rho0.
inline const std::string freeSurface = "free surface";
/// On terrain scenes with buildings only: 1 + the index of the building a
/// wall or dummy particle belongs to (scene/TerrainBuildings.hpp), 0 elsewhere.
inline const std::string building = "building";
}  // namespace fields

enum class ParticleKind { Fluid = 0, Wall = 1, Dummy = 2 };

template <int Dim>
class ParticleSet {
 public:
  using Comm = Teuchos::Comm<int>;
  using Map = Tpetra::Map<LocalIndex, GlobalId>;
  using MultiVector = Tpetra::MultiVector<double, LocalIndex, GlobalId>;
  using Import = Tpetra::Import<LocalIndex, GlobalId>;

  /// A set owning the given IDs on this rank (one-to-one over comm), no ghosts,
  /// with the position and kind fields allocated.
  ParticleSet(Teuchos::RCP<const Comm> comm, const std::vector<GlobalId>& ownedIds);
  ~ParticleSet();

  const Teuchos::RCP<const Comm>& comm() const { return comm_; }
  int numOwned() const { return numOwned_; }
  int numGhosts() const { return numLocal_ - numOwned_; }
  int numLocal() const { return numLocal_; }
  GlobalId numGlobal() const;
  /// Persistent ID of local particle i (owned or ghost).
  GlobalId id(int i) const { return ids_[i]; }
  const GlobalId* ids() const { return ids_; }

  const Teuchos::RCP<const Map>& ownedMap() const { return ownedMap_; }
  const Teuchos::RCP<const Map>& overlapMap() const { return overlapMap_; }
  /// The Import owned -> overlap that refreshes ghosts (null when there are none).
  const Teuchos::RCP<const Import>& haloImport() const { return halo_; }

  /// Allocates a zero field with the given number of components; a no-op if
  /// it exists with that many, an error if it exists with another count.
  void addField(const std::string& name, int components = 1);
  bool hasField(const std::string& name) const;
  std::vector<std::string> fieldNames() const;
  /// Bytes held by all fields and maps on this rank.
  std::size_t bytes() const;

  FieldView field(const std::string& name);
  ConstFieldView field(const std::string& name) const;
  /// The Tpetra view of a field's owned rows.
  MultiVector& owned(const std::string& name);

  /// Copies owned values of the named fields into the ghost rows.
  void updateGhosts(const std::vector<std::string>& names);

  /// Moves to a new owned/ghost distribution, carrying every field along.
  void redistribute(const Redistribution& plan);

  /// Collective: adds owned particles with the given new IDs (unused on
  /// every rank) after the owned ones, every field zero there, and drops the
  /// ghosts (a rebuild makes them again). Returns the local index of the
  /// first new particle.
  int append(const std::vector<GlobalId>& newIds);

 private:
  struct Field;
  Field& find(const std::string& name) const;
  void adoptIds();

  Teuchos::RCP<const Comm> comm_;
  Teuchos::RCP<const Map> ownedMap_;
  Teuchos::RCP<const Map> overlapMap_;
  Teuchos::RCP<const Import> halo_;
  std::map<std::string, std::unique_ptr<Field>> fields_;
  const GlobalId* ids_ = nullptr;
  int numOwned_ = 0;
  int numLocal_ = 0;
};

}  // namespace nami
