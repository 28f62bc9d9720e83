#pragma once
// Snapshots for visualisation: one parallel HDF5 file per output step, and an
// XDMF index over all of them that ParaView opens as one time series.
//
// <dir>/<prefix>_<step, 7 digits>.h5 holds the owned particles in rank order:
// /id (int64, N), /position (N x 3; z = 0 in 2D), /connectivity (the vertex
// cells, 0 .. N-1), each scalar field (N) and each vector field (N x 3), in
// double or single precision, and attributes time and step. <dir>/<prefix>.xmf
// lists every snapshot this writer wrote (see XdmfIndex).
#include <string>
#include <vector>

#include "core/ParticleSet.hpp"
#include "io/XdmfIndex.hpp"

namespace nami {

template <int Dim>
class SnapshotWriter {
 public:
  /// fieldNames: fields written besides /id and /position, each with 1 or Dim
  /// components (repeats and "position" are ignored). singlePrecision: the
  /// position and the fields stored as 4-byte floats (half the bytes; about
  /// seven digits, enough to look at), /id and /connectivity as they are.
  SnapshotWriter(std::string directory, std::string prefix, std::vector<std::string> fieldNames,
                 bool singlePrecision = false);

  /// Collective over particles.comm(). Creates the directory if needed;
  /// rank 0 rewrites the index once every rank has written its rows. Throws
  /// std::invalid_argument naming a field that the set lacks or that has an
  /// unsupported number of components, std::runtime_error (on every rank) if
  /// writing failed, and then the index is unchanged.
  void write(const ParticleSet<Dim>& particles, double time, long step);

  /// For a restarted run: continues the existing index, without the snapshots
  /// later than `time` (those the run will write again). Reads the file on
  /// the calling rank, so call it on every rank; the file on disk changes at
  /// the next write().
  void resumeAfter(double time);

  std::string snapshotPath(long step) const;
  const std::string& indexPath() const { return index_.path(); }
  const XdmfIndex& index() const { return index_; }

 private:
  std::string directory_;
  std::string prefix_;
  std::vector<std::string> fieldNames_;
  bool singlePrecision_ = false;
  XdmfIndex index_;
};

}  // namespace nami
