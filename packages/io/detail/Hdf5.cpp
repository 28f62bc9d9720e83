#include "io/detail/Hdf5.hpp"

#include <stdexcept>
#include <utility>

#include "core/AgreedError.hpp"
#include "io/AbandonedFiles.hpp"

namespace nami::detail {

Hdf5Quiet::Hdf5Quiet()
{
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Hdf5Quiet::~Hdf5Quiet()
{
  H5Eset_auto2(H5E_DEFAULT, func_, data_);
}

namespace {
herr_t keepInnermost(unsigned depth, const H5E_error2_t* error, void* reason)
{
  // Walking upward, depth 0 is where the failure was first detected: the
  // errno or MPI message, which says more than the API-level "unable to ...".
  if (depth == 0 && error->desc != nullptr) *static_cast<std::string*>(reason) = error->desc;
  return 0;
}
}  // namespace

std::string hdf5Reason(const std::string& what)
{
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keepInnermost, &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason.empty() ? what : what + ": " + reason;
}

void hdf5Failure(const std::string& what)
{
  throw std::runtime_error(hdf5Reason(what));
}

void agreeOrThrow(bool ok, const std::string& what, MPI_Comm comm)
{
  const std::string reason = ok ? std::string() : hdf5Reason(what);
  const std::string error = comm == MPI_COMM_NULL ? reason : agreedError(comm, reason);
  if (!error.empty()) throw std::runtime_error(error);
}

H5Handle::H5Handle(hid_t id, Closer closer, const std::string& what) : id_(id), closer_(closer)
{
  if (id_ < 0) hdf5Failure(what);
}

H5Handle::~H5Handle()
{
  if (id_ >= 0) closer_(id_);
}

H5Handle::H5Handle(H5Handle&& other) noexcept
    : id_(std::exchange(other.id_, -1)), closer_(std::exchange(other.closer_, nullptr))
{
}

H5Handle& H5Handle::operator=(H5Handle&& other) noexcept
{
  if (this != &other) {
    if (id_ >= 0) closer_(id_);
    id_ = std::exchange(other.id_, -1);
    closer_ = std::exchange(other.closer_, nullptr);
  }
  return *this;
}

void H5Handle::close(const std::string& what)
{
  const hid_t id = std::exchange(id_, -1);
  if (id >= 0 && closer_(id) < 0) hdf5Failure(what);
}

namespace {
H5Handle mpioAccess(MPI_Comm comm)
{
  H5Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate(H5P_FILE_ACCESS)");
  if (H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL) < 0) hdf5Failure("H5Pset_fapl_mpio");
  return fapl;
}
}  // namespace

H5Handle createParallelFile(const std::string& path, MPI_Comm comm)
{
  H5Handle fapl = mpioAccess(comm);
  return H5Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose,
                  "cannot create HDF5 file \"" + path + "\"");
}

H5Handle openParallelFile(const std::string& path, MPI_Comm comm)
{
  H5Handle fapl = mpioAccess(comm);
  return H5Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose,
                  "cannot open HDF5 file \"" + path + "\"");
}

void flushAndClose(H5Handle& file, const std::string& path, MPI_Comm comm)
{
  agreeOrThrow(H5Fflush(file.get(), H5F_SCOPE_GLOBAL) >= 0, "cannot flush \"" + path + "\"", comm);
  file.close("cannot close \"" + path + "\"");
}

namespace {
int abandoned = 0;
}  // namespace

void countAbandonedFile()
{
  ++abandoned;
}

RowBlock stackRows(long long localRows, MPI_Comm comm)
{
  long long offset = 0, total = 0;
  MPI_Exscan(&localRows, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  MPI_Allreduce(&localRows, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return {static_cast<hsize_t>(offset), static_cast<hsize_t>(localRows), static_cast<hsize_t>(total), comm};
}

RowBlock shareRows(hsize_t total, MPI_Comm comm)
{
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const hsize_t begin = total * rank / size, end = total * (rank + 1) / size;
  return {begin, end - begin, total, comm};
}

namespace {
// Explicit, because a null in or out cannot tell: an empty vector's data() is null.
enum class Direction { Read, Write };

// One collective transfer of this rank's rows; ranks without rows still take
// part (select none), because H5FD_MPIO_COLLECTIVE needs every rank.

void transferRows(hid_t dataset, const std::string& name, hid_t memType, Direction direction, const void* in, void* out,
                  const RowBlock& block, hsize_t columns)
{
  const int rank = columns == 0 ? 1 : 2;
  const hsize_t start[2] = {block.offset, 0}, count[2] = {block.count, columns};
  H5Handle fileSpace(H5Dget_space(dataset), H5Sclose, "H5Dget_space " + name);
  H5Handle memSpace(H5Screate_simple(rank, count, nullptr), H5Sclose, "H5Screate_simple " + name);
  if (block.count == 0) {
    if (H5Sselect_none(fileSpace.get()) < 0 || H5Sselect_none(memSpace.get()) < 0) hdf5Failure("H5Sselect_none");
  } else if (H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0) {
    hdf5Failure("rows " + std::to_string(block.offset) + " + " + std::to_string(block.count) + " of dataset " + name);
  }
  H5Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose, "H5Pcreate(H5P_DATASET_XFER)");
  if (H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE) < 0) hdf5Failure("H5Pset_dxpl_mpio");
  double dummy = 0.0;  // HDF5 rejects a null buffer even when nothing is selected
  const bool read = direction == Direction::Read;
  const herr_t status =
      read ? H5Dread(dataset, memType, memSpace.get(), fileSpace.get(), transfer.get(), block.count ? out : &dummy)
           : H5Dwrite(dataset, memType, memSpace.get(), fileSpace.get(), transfer.get(), block.count ? in : &dummy);
  agreeOrThrow(status >= 0, (read ? "cannot read dataset " : "cannot write dataset ") + name, block.comm);
}
}  // namespace

void writeRows(hid_t where, const std::string& name, hid_t fileType, hid_t memType, const void* data,
               const RowBlock& block, hsize_t columns)
{
  const hsize_t dims[2] = {block.total, columns};
  H5Handle space(H5Screate_simple(columns == 0 ? 1 : 2, dims, nullptr), H5Sclose, "H5Screate_simple " + name);
  H5Handle create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "H5Pcreate(H5P_DATASET_CREATE)");
  // Every row is written right away, so filling with zeros first is wasted I/O.
  if (H5Pset_fill_time(create.get(), H5D_FILL_TIME_NEVER) < 0) hdf5Failure("H5Pset_fill_time");
  H5Handle dataset(H5Dcreate2(where, name.c_str(), fileType, space.get(), H5P_DEFAULT, create.get(), H5P_DEFAULT),
                   H5Dclose, "cannot create dataset " + name);
  // An empty dataset has no storage to write to (HDF5 refuses the transfer).
  if (block.total > 0) transferRows(dataset.get(), name, memType, Direction::Write, data, nullptr, block, columns);
  dataset.close("cannot close dataset " + name);
}

void readRows(hid_t where, const std::string& name, hid_t memType, void* data, const RowBlock& block, hsize_t columns)
{
  H5Handle dataset(H5Dopen2(where, name.c_str(), H5P_DEFAULT), H5Dclose, "no dataset " + name);
  if (block.total > 0) transferRows(dataset.get(), name, memType, Direction::Read, nullptr, data, block, columns);
}

std::vector<hsize_t> datasetShape(hid_t where, const std::string& name)
{
  H5Handle dataset(H5Dopen2(where, name.c_str(), H5P_DEFAULT), H5Dclose, "no dataset " + name);
  H5Handle space(H5Dget_space(dataset.get()), H5Sclose, "H5Dget_space " + name);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) hdf5Failure("H5Sget_simple_extent_ndims " + name);
  std::vector<hsize_t> dims(rank);
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0)
    hdf5Failure("H5Sget_simple_extent_dims " + name);
  return dims;
}

namespace {
void writeScalarAttribute(hid_t object, const std::string& name, hid_t fileType, hid_t memType, const void* value)
{
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate(H5S_SCALAR)");
  H5Handle attribute(H5Acreate2(object, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                     "cannot create attribute " + name);
  if (H5Awrite(attribute.get(), memType, value) < 0) hdf5Failure("cannot write attribute " + name);
  attribute.close("cannot close attribute " + name);
}

void readScalarAttribute(hid_t object, const std::string& name, hid_t memType, void* value)
{
  H5Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "no attribute " + name);
  H5Handle space(H5Aget_space(attribute.get()), H5Sclose, "H5Aget_space " + name);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw std::runtime_error("attribute " + name + " is not a scalar");
  if (H5Aread(attribute.get(), memType, value) < 0) hdf5Failure("cannot read attribute " + name);
}

herr_t collectAttributeName(hid_t, const char* name, const H5A_info_t*, void* names)
{
  try {
    static_cast<std::vector<std::string>*>(names)->emplace_back(name);
    return 0;
  } catch (...) {  // an exception must not unwind through HDF5's C frames
    return -1;
  }
}

herr_t collectLinkName(hid_t, const char* name, const H5L_info_t*, void* names)
{
  try {
    static_cast<std::vector<std::string>*>(names)->emplace_back(name);
    return 0;
  } catch (...) {
    return -1;
  }
}
}  // namespace

void writeAttribute(hid_t object, const std::string& name, double value)
{
  writeScalarAttribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void writeAttribute(hid_t object, const std::string& name, long long value)
{
  writeScalarAttribute(object, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, &value);
}

double readDoubleAttribute(hid_t object, const std::string& name)
{
  double value = 0.0;
  readScalarAttribute(object, name, H5T_NATIVE_DOUBLE, &value);
  return value;
}

long long readIntegerAttribute(hid_t object, const std::string& name)
{
  long long value = 0;
  readScalarAttribute(object, name, H5T_NATIVE_LLONG, &value);
  return value;
}

void writeText(hid_t where, const std::string& name, const std::string& text, MPI_Comm comm)
{
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  long long length = static_cast<long long>(text.size());
  MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, comm);
  const hsize_t total = static_cast<hsize_t>(length);
  const RowBlock block{0, rank == 0 ? total : 0, total, comm};
  writeRows(where, name, H5T_STD_U8LE, H5T_NATIVE_UCHAR, text.data(), block, 0);
}

std::string readText(hid_t where, const std::string& name)
{
  const std::vector<hsize_t> shape = datasetShape(where, name);
  if (shape.size() != 1) throw std::runtime_error("dataset " + name + " is not one-dimensional");
  std::string text(shape[0], '\0');
  readRows(where, name, H5T_NATIVE_UCHAR, text.data(), RowBlock{0, shape[0], shape[0]}, 0);
  return text;
}

std::vector<std::string> attributeNames(hid_t object)
{
  std::vector<std::string> names;
  if (H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, nullptr, collectAttributeName, &names) < 0)
    hdf5Failure("cannot list attributes");
  return names;
}

std::vector<std::string> linkNames(hid_t group)
{
  std::vector<std::string> names;
  if (H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, collectLinkName, &names) < 0)
    hdf5Failure("cannot list group members");
  return names;
}

}  // namespace nami::detail

namespace nami {

int abandonedHdf5Files()
{
  return detail::abandoned;
}

}  // namespace nami
