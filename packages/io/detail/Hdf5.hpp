#pragma once
// The few HDF5 operations that snapshots and checkpoints share: owning
// handles, parallel files, row blocks written and read collectively, and
// attributes (internal: not installed with the package, so that HDF5's
// headers stay out of Nami's public ones).
#include <string>
#include <vector>

#include <hdf5.h>
#include <mpi.h>

namespace nami::detail {

/// While alive, HDF5 does not print its error stack: every failure becomes an
/// exception that carries HDF5's own reason instead (see hdf5Failure).
class Hdf5Quiet {
 public:
  Hdf5Quiet();
  ~Hdf5Quiet();
  Hdf5Quiet(const Hdf5Quiet&) = delete;
  Hdf5Quiet& operator=(const Hdf5Quiet&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// std::runtime_error("<what>: <HDF5's innermost reason>").
[[noreturn]] void hdf5Failure(const std::string& what);

/// Collective over comm (none when MPI_COMM_NULL): throws on every rank when
/// `ok` is false on any, with HDF5's reason where it failed. A collective
/// call that failed on some ranks only (a full disk seen by the ranks that
/// write) must not let the others go on to the next one and wait there
/// (see core/AgreedError.hpp).
void agreeOrThrow(bool ok, const std::string& what, MPI_Comm comm);

/// Owns one HDF5 identifier and closes it with the matching H5?close.
class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  /// Throws (hdf5Failure(what)) if id is negative, i.e. the call that made it failed.
  H5Handle(hid_t id, Closer closer, const std::string& what);
  ~H5Handle();
  H5Handle(H5Handle&& other) noexcept;
  H5Handle& operator=(H5Handle&& other) noexcept;
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;

  hid_t get() const { return id_; }
  /// Closes now and reports a failure, which the destructor cannot.
  void close(const std::string& what);
  /// Lets go of the identifier without closing it. For a file whose write
  /// failed (a full disk): its close would fail too and leave it half
  /// closed, and HDF5's own clean-up at exit crashes on such a file; left
  /// open, the clean-up closes it once and the run ends with its error.
  void abandon() { id_ = -1; }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

/// Collective over comm. Creation truncates an existing file.
H5Handle createParallelFile(const std::string& path, MPI_Comm comm);
H5Handle openParallelFile(const std::string& path, MPI_Comm comm);

/// Collective: flushes to storage (MPI_File_sync) and closes, what a rename
/// may publish; a failed flush throws on every rank.
void flushAndClose(H5Handle& file, const std::string& path, MPI_Comm comm);

/// Counts a file for abandonedHdf5Files().
void countAbandonedFile();

/// Collective: creates `path`, runs write(file id), then flushes and closes
/// it. When writing fails (a full disk), the file is abandoned (see
/// H5Handle::abandon and io/AbandonedFiles.hpp) and the exception goes on.
template <class Write>
void writeParallelFile(const std::string& path, MPI_Comm comm, Write write)
{
  H5Handle file = createParallelFile(path, comm);
  try {
    write(file.get());
    flushAndClose(file, path, comm);
  } catch (...) {
    file.abandon();
    countAbandonedFile();
    throw;
  }
}

/// This rank's rows [offset, offset + count) of `total` rows, and the ranks
/// that transfer theirs together (a failure on one is every one's).
struct RowBlock {
  hsize_t offset = 0;
  hsize_t count = 0;
  hsize_t total = 0;
  MPI_Comm comm = MPI_COMM_NULL;
};
/// Rows of consecutive ranks follow each other in rank order (MPI_Exscan).
RowBlock stackRows(long long localRows, MPI_Comm comm);
/// The contiguous share total * r / size .. total * (r + 1) / size of rank r.
RowBlock shareRows(hsize_t total, MPI_Comm comm);

/// Creates dataset `name` of block.total rows (columns == 0: a 1-D dataset)
/// and writes this rank's rows from `data` (row-major), collectively.
void writeRows(hid_t where, const std::string& name, hid_t fileType, hid_t memType, const void* data,
               const RowBlock& block, hsize_t columns);
/// Reads this rank's rows of an existing dataset into `data` (row-major), collectively.
void readRows(hid_t where, const std::string& name, hid_t memType, void* data, const RowBlock& block, hsize_t columns);
/// Extent of each dimension of dataset `name`.
std::vector<hsize_t> datasetShape(hid_t where, const std::string& name);

/// Scalar attributes; every rank writes the same value (collective in parallel HDF5).
void writeAttribute(hid_t object, const std::string& name, double value);
void writeAttribute(hid_t object, const std::string& name, long long value);
double readDoubleAttribute(hid_t object, const std::string& name);
long long readIntegerAttribute(hid_t object, const std::string& name);
std::vector<std::string> attributeNames(hid_t object);

/// A text of any length as a 1-D byte dataset: written from rank 0's copy
/// (collective; the others pass the same text or any), read whole by every rank.
void writeText(hid_t where, const std::string& name, const std::string& text, MPI_Comm comm);
std::string readText(hid_t where, const std::string& name);
/// Names of the links in a group, in name order.
std::vector<std::string> linkNames(hid_t group);

}  // namespace nami::detail
