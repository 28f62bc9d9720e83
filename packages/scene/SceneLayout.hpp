#pragma once
// What a validated "Scene" sublist will build, before any particle exists:
// its lattice boxes in ID order (the lattice, then one single-cell box per
// extra particle) and its solids; for Type = Terrain, the terrain lattice
// (each rank's columns, counted over all ranks) in place of the boxes of the
// lattice. From it the driver counts particles by kind
// (the memory estimate) and checks probes against the walls; buildScene turns
// it into particles.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include "core/Kernel.hpp"
#include "scene/Drop.hpp"
#include "scene/ExtraParticles.hpp"
#include "scene/LatticeBox.hpp"
#include "scene/SolitaryWave.hpp"
#include "scene/TerrainLattice.hpp"

namespace nami {

template <int Dim>
struct AxisBox {
  Point<Dim> lower{};
  Point<Dim> upper{};
};

/// Particles of a layout by kind; extra particles count as fluid.
struct ParticleCounts {
  GlobalId fluid = 0;
  GlobalId wall = 0;
  GlobalId dummy = 0;
  GlobalId total() const { return fluid + wall + dummy; }
};

template <int Dim>
struct SceneLayout {
  std::vector<LatticeBox<Dim>> boxes;
  GlobalId latticeEnd = 0;  ///< IDs below are the lattice, the rest the extra particles
  std::vector<ExtraParticle<Dim>> extras;
  DropSettings<Dim> drop;  ///< Type = Drop only
  double spacing = 0.0;
  /// Where the layout moved a deck's corner (a Tank scene's boxes go on one
  /// lattice), one line each, for the run log.
  std::vector<std::string> notes;
  /// Type = Tank: the inner box (fluid side, on the lattice) and the wall thickness around it.
  std::optional<AxisBox<Dim>> tankInner;
  double wallThickness = 0.0;
  /// The obstacle as its particles fill it (the extent rounded to whole spacings).
  std::optional<AxisBox<Dim>> obstacle;
  /// Scene/Solitary Wave, its still level the water column's top (Type = Tank only).
  std::optional<SolitaryWave> solitaryWave;
  /// Type = Terrain: the lattice on the bed (IDs [0, its total)); the boxes
  /// then hold the extra particles only.
  std::shared_ptr<const TerrainLattice<Dim>> terrain;

  ParticleCounts counts() const;
  /// The solid a point lies in by more than `margin`, as a phrase naming its
  /// parameter ("the wall of the tank 'Nami/Scene/Tank'"); empty when none.
  /// Above the rim of a tank is outside its wall.
  std::string solidContaining(const Point<Dim>& p, double margin) const;
};

/// Throws InputError naming the parameters of a box thinner than one spacing,
/// a water column outside its tank or overlapping the obstacle, an extra
/// particle inside a lattice particle's cell, Initial Pressure = Exact
/// without a Drop, and a solitary wave whose Depth is not the water column's
/// or whose crest would rise above the tank's rim. Collective (a terrain's
/// columns are shared among the ranks); throws the same InputError on every rank.
template <int Dim>
SceneLayout<Dim> sceneLayout(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& sceneList,
                             const Kernel<Dim>& kernel);

}  // namespace nami
