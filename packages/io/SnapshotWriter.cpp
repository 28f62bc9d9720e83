#include "io/SnapshotWriter.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <system_error>

#include <Teuchos_Comm.hpp>

#include "core/AgreedError.hpp"
#include "core/RawMpi.hpp"
#include "io/detail/FieldRows.hpp"
#include "io/detail/Hdf5.hpp"

namespace nami {

namespace {
std::string fileName(const std::string& prefix, long step)
{
  char digits[32];
  std::snprintf(digits, sizeof digits, "%07ld", step);
  return prefix + "_" + digits + ".h5";
}

std::string joined(const std::vector<std::string>& names)
{
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "(none)" : text;
}

// The point arrays of a snapshot, /id first; checked before any collective
// call, so that a bad request fails on every rank alike instead of hanging.
template <int Dim>
std::vector<XdmfAttribute> attributesOf(const ParticleSet<Dim>& particles, const std::vector<std::string>& names)
{
  std::vector<XdmfAttribute> attributes{{"id", 1, true}};
  for (const std::string& name : names) {
    if (name == "id" || name == "connectivity")
      throw std::invalid_argument("snapshot field \"" + name + "\": a name reserved for a dataset of the snapshot");
    if (!particles.hasField(name))
      throw std::invalid_argument("snapshot field \"" + name +
                                  "\" is not in the particle set, which has: " + joined(particles.fieldNames()));
    const int components = particles.field(name).components;
    if (components != 1 && components != Dim)
      throw std::invalid_argument("snapshot field \"" + name + "\" has " + std::to_string(components) +
                                  " components; snapshots hold scalars (1) and vectors (" + std::to_string(Dim) + ")");
    attributes.push_back({name, components == 1 ? 1 : 3, false});
  }
  return attributes;
}

// Rank 0 runs `action`; every rank learns whether it threw, and throws too.
template <class Action>
void onRootAgreed(const Teuchos::Comm<int>& comm, const std::string& what, Action action)
{
  const std::string error = rootActionError(comm, comm.getRank() == 0, action);
  if (!error.empty()) throw std::runtime_error(what + ": " + error);
}
}  // namespace

template <int Dim>
SnapshotWriter<Dim>::SnapshotWriter(std::string directory, std::string prefix, std::vector<std::string> fieldNames,
                                    bool singlePrecision)
    : directory_(std::move(directory)),
      prefix_(std::move(prefix)),
      singlePrecision_(singlePrecision),
      index_((std::filesystem::path(directory_) / (prefix_ + ".xmf")).string())
{
  for (std::string& name : fieldNames)
    if (name != fields::position && std::find(fieldNames_.begin(), fieldNames_.end(), name) == fieldNames_.end())
      fieldNames_.push_back(std::move(name));
}

template <int Dim>
std::string SnapshotWriter<Dim>::snapshotPath(long step) const
{
  return (std::filesystem::path(directory_) / fileName(prefix_, step)).string();
}

template <int Dim>
void SnapshotWriter<Dim>::resumeAfter(double time)
{
  index_.load();
  index_.dropAfter(time);
}

template <int Dim>
void SnapshotWriter<Dim>::write(const ParticleSet<Dim>& particles, double time, long step)
{
  const std::vector<XdmfAttribute> attributes = attributesOf(particles, fieldNames_);
  detail::Hdf5Quiet quiet;
  const MPI_Comm comm = rawMpiComm(*particles.comm());
  const bool root = particles.comm()->getRank() == 0;
  onRootAgreed(*particles.comm(), "cannot create snapshot directory \"" + directory_ + "\"",
               [&] { std::filesystem::create_directories(directory_); });

  const std::string path = snapshotPath(step);
  const int n = particles.numOwned();
  detail::RowBlock block;
  std::string error;
  try {
    detail::writeParallelFile(path, comm, [&](hid_t h5) {
      detail::writeAttribute(h5, "time", time);
      detail::writeAttribute(h5, "step", static_cast<long long>(step));
      block = detail::stackRows(n, comm);
      detail::writeRows(h5, "id", H5T_STD_I64LE, H5T_NATIVE_LLONG, particles.ids(), block, 0);
      // Point i is vertex cell i. ParaView's XDMF 2 reader makes these cells
      // itself, its XDMF 3 reader only from an explicit list; without cells it
      // draws nothing but Point Gaussians.
      std::vector<long long> vertices(n);
      std::iota(vertices.begin(), vertices.end(), static_cast<long long>(block.offset));
      detail::writeRows(h5, "connectivity", H5T_STD_I64LE, H5T_NATIVE_LLONG, vertices.data(), block, 0);
      // Three coordinates in 2D as well: ParaView's XYZ geometry wants them.
      // HDF5 converts the doubles to the file's type as it writes.
      const hid_t floatType = singlePrecision_ ? H5T_IEEE_F32LE : H5T_IEEE_F64LE;
      const std::vector<double> x = detail::ownedRows(particles.field(fields::position), n, 3);
      detail::writeRows(h5, "position", floatType, H5T_NATIVE_DOUBLE, x.data(), block, 3);
      for (const XdmfAttribute& a : attributes) {
        if (a.integer) continue;  // /id, written above
        const std::vector<double> rows = detail::ownedRows(particles.field(a.name), n, a.columns);
        detail::writeRows(h5, a.name, floatType, H5T_NATIVE_DOUBLE, rows.data(), block, a.columns == 1 ? 0 : a.columns);
      }
    });
  } catch (const std::exception& e) {
    error = e.what();
  }
  error = agreedError(*particles.comm(), error);
  if (!error.empty()) {
    // The index still lists only whole snapshots; the cut-off file goes.
    std::error_code ignored;
    if (root && std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ignored)))
      std::filesystem::remove(path, ignored);
    throw std::runtime_error("snapshot \"" + path + "\" not written: " + error);
  }

  // Every rank keeps the same list, so that any of them could write it; only
  // rank 0 does, after every rank has closed the snapshot it points to.
  XdmfIndex updated = index_;
  updated.add(
      {fileName(prefix_, step), time, step, static_cast<GlobalId>(block.total), singlePrecision_ ? 4 : 8, attributes});
  onRootAgreed(*particles.comm(), "cannot update XDMF index \"" + index_.path() + "\"", [&] { updated.append(); });
  index_ = std::move(updated);
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(SnapshotWriter)

}  // namespace nami
