#pragma once
// Checkpoint and restart: every field of a ParticleSet, and the state of the
// run, in one parallel HDF5 file that any number of ranks can read back.
//
// File layout: attributes nami_checkpoint (format version), dimension, time,
// step; dataset /id (int64, N); /fields/<name> (double, N x components) for
// every field; group /scalars with one double attribute per state scalar;
// group /provenance with one text (a byte dataset) per entry. Rows are owned
// particles only, in rank order of the writing run.
#include <map>
#include <memory>
#include <string>

#include <Teuchos_RCP.hpp>

#include "core/ParticleSet.hpp"

namespace nami {

/// What a restarted run needs besides the particles.
struct CheckpointState {
  double time = 0.0;
  long step = 0;
  std::map<std::string, double> scalars;
  /// What the state depends on (the deck's dimension, spacing, kernel, scene),
  /// as text, for the restarted run to compare with its own.
  std::map<std::string, std::string> provenance;
};

/// Collective. Writes `path + ".tmp"`, then renames it to `path` once every
/// rank has closed it, so a crash mid-write leaves the previous checkpoint
/// intact. Throws std::runtime_error (on every rank) if any rank failed, and
/// then `path` is untouched.
template <int Dim>
void writeCheckpoint(const std::string& path, const ParticleSet<Dim>& particles, const CheckpointState& state);

/// Collective over comm, which may have any number of ranks: rank r owns rows
/// total * r / size .. total * (r + 1) / size of the file, with every stored
/// field. Throws std::runtime_error naming the path if the file is missing,
/// not a checkpoint, damaged, or holds a particle set of another dimension.
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> readCheckpoint(const std::string& path,
                                                 const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                                 CheckpointState& state);

}  // namespace nami
