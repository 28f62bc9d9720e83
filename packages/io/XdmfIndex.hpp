#pragma once
// The XDMF file that makes a series of HDF5 snapshots one time-dependent data
// set for ParaView or VisIt: a temporal collection of point clouds (Polyvertex
// grids), each naming the datasets of its own .h5 file. The index is the list
// itself; it can be read back, so a restarted run continues the series.
#include <string>
#include <utility>
#include <vector>

#include "core/Dimension.hpp"

namespace nami {

/// One point array of a snapshot, stored as dataset /<name> of its file.
struct XdmfAttribute {
  std::string name;
  int columns = 1;       ///< 1: a scalar (N), 3: a vector (N x 3)
  bool integer = false;  ///< int64 instead of double
};

/// One snapshot file; its points are dataset /position (N x 3 doubles), and
/// /connectivity (int64 0 .. N-1) makes each point a vertex cell.
struct XdmfSnapshot {
  std::string file;  ///< relative to the directory of the index
  double time = 0.0;
  long step = 0;
  GlobalId count = 0;
  int floatBytes = 8;  ///< 8: /position and the float fields are doubles; 4: single precision
  std::vector<XdmfAttribute> attributes;
};

class XdmfIndex {
 public:
  explicit XdmfIndex(std::string path) : path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  const std::vector<XdmfSnapshot>& snapshots() const { return snapshots_; }

  /// Appends a snapshot; one of the same file is replaced (a step written again).
  void add(XdmfSnapshot snapshot);
  /// Keeps the snapshots at times <= time.
  void dropAfter(double time);
  /// Replaces the list by the one in the file; an absent file is an empty
  /// list. Throws std::runtime_error naming the file if it cannot be parsed.
  void load();
  /// Writes the file under a temporary name and renames it over the old one,
  /// so that a crash never leaves a truncated index.
  void save() const;

 private:
  std::string path_;
  std::vector<XdmfSnapshot> snapshots_;
};

}  // namespace nami
