#pragma once
// The XDMF file that makes a series of HDF5 snapshots one time-dependent data
// set for ParaView or VisIt: a temporal collection of point clouds (Polyvertex
// grids), each naming the datasets of its own .h5 file. The index is the list
// itself; it can be read back, so a restarted run continues the series.
//
// A run adds one snapshot at a time: append() writes only the new grids over
// the file's closing tags, so the cost of a snapshot's entry does not grow
// with the number before it. An append cut short (a crash, a full disk) is
// undone or, after a crash, repaired by load(), which keeps every whole grid.
#include <cstdint>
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
  /// list. A file that ends inside a grid (an append cut short by a crash) is
  /// read up to its last whole grid. Throws std::runtime_error naming the file
  /// if it cannot be parsed.
  void load();
  /// Writes the file under a temporary name and renames it over the old one,
  /// so that a crash never leaves a truncated index.
  void save();
  /// Writes the snapshots added since the last save() or append() in place of
  /// the file's closing tags, when only additions at the end happened since
  /// and the file is as this index left it (its size and closing tags);
  /// otherwise save(). A failed write restores the file's old end and throws.
  void append();

 private:
  std::string path_;
  std::vector<XdmfSnapshot> snapshots_;
  // What the file holds as this index last wrote it: the first `written_`
  // snapshots, in `fileBytes_` bytes. `appendable_` is false after a change
  // that is not an addition at the end (a replacement, dropAfter, load).
  std::size_t written_ = 0;
  std::uintmax_t fileBytes_ = 0;
  bool appendable_ = false;
};

}  // namespace nami
