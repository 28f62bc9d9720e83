#include "io/Checkpoint.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <Teuchos_Comm.hpp>

#include "core/AgreedError.hpp"
#include "core/RawMpi.hpp"
#include "io/detail/FieldRows.hpp"
#include "io/detail/Hdf5.hpp"

namespace nami {

namespace {
using detail::H5Handle;

// Bumped whenever the layout changes, so that an old build refuses a new file
// instead of misreading it.
constexpr long long formatVersion = 2;

template <int Dim>
void writeFile(const std::string& file, const ParticleSet<Dim>& particles, const CheckpointState& state, MPI_Comm comm)
{
  detail::writeParallelFile(file, comm, [&](hid_t h5) {
    detail::writeAttribute(h5, "nami_checkpoint", formatVersion);
    detail::writeAttribute(h5, "dimension", static_cast<long long>(Dim));
    detail::writeAttribute(h5, "time", state.time);
    detail::writeAttribute(h5, "step", static_cast<long long>(state.step));
    {
      H5Handle scalars(H5Gcreate2(h5, "scalars", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                       "cannot create group /scalars");
      for (const auto& [name, value] : state.scalars) detail::writeAttribute(scalars.get(), name, value);
    }
    {
      H5Handle provenance(H5Gcreate2(h5, "provenance", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                          "cannot create group /provenance");
      for (const auto& [name, text] : state.provenance) detail::writeText(provenance.get(), name, text, comm);
    }

    const detail::RowBlock block = detail::stackRows(particles.numOwned(), comm);
    detail::writeRows(h5, "id", H5T_STD_I64LE, H5T_NATIVE_LLONG, particles.ids(), block, 0);
    H5Handle fields(H5Gcreate2(h5, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                    "cannot create group /fields");
    // fieldNames() is sorted, hence the same on every rank, as the collective
    // dataset creation below requires.
    for (const std::string& name : particles.fieldNames()) {
      const ConstFieldView f = particles.field(name);
      const std::vector<double> rows = detail::ownedRows(f, particles.numOwned());
      detail::writeRows(fields.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, rows.data(), block, f.components);
    }
    fields.close("cannot close group /fields");
  });
}
}  // namespace

template <int Dim>
void writeCheckpoint(const std::string& path, const ParticleSet<Dim>& particles, const CheckpointState& state)
{
  detail::Hdf5Quiet quiet;
  const MPI_Comm comm = rawMpiComm(*particles.comm());
  const bool root = particles.comm()->getRank() == 0;
  const std::string tmp = path + ".tmp";
  std::string error;
  try {
    writeFile(tmp, particles, state, comm);
  } catch (const std::exception& e) {
    error = e.what();
  }
  // Every rank has closed the file (or failed) past this point.
  error = agreedError(*particles.comm(), error);
  if (!error.empty()) {
    std::error_code ignored;
    if (root && std::filesystem::is_regular_file(std::filesystem::symlink_status(tmp, ignored)))
      std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("checkpoint \"" + path + "\" not written (the previous one is kept): " + error);
  }
  // Rename replaces the old checkpoint atomically: a reader sees the old file
  // or the new one, never a partial one.
  int renamed = 1;
  std::error_code ec;
  if (root) {
    std::filesystem::rename(tmp, path, ec);
    renamed = ec ? 0 : 1;
  }
  MPI_Bcast(&renamed, 1, MPI_INT, 0, comm);  // nobody returns before the new file is in place
  if (!renamed)
    throw std::runtime_error("checkpoint \"" + path + "\": cannot rename \"" + tmp + "\" to it" +
                             (root ? ": " + ec.message() : std::string()));
}

template <int Dim>
std::unique_ptr<ParticleSet<Dim>> readCheckpoint(const std::string& path,
                                                 const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                                 CheckpointState& state)
{
  detail::Hdf5Quiet quiet;
  const MPI_Comm mpi = rawMpiComm(*comm);
  try {
    H5Handle h5 = detail::openParallelFile(path, mpi);
    if (H5Aexists(h5.get(), "nami_checkpoint") <= 0) throw std::runtime_error("not a Nami checkpoint");
    const long long version = detail::readIntegerAttribute(h5.get(), "nami_checkpoint");
    if (version != formatVersion)
      throw std::runtime_error("checkpoint format " + std::to_string(version) + ", this build reads format " +
                               std::to_string(formatVersion));
    const long long dim = detail::readIntegerAttribute(h5.get(), "dimension");
    if (dim != Dim)
      throw std::runtime_error("holds a " + std::to_string(dim) + "D particle set, but this run is " +
                               std::to_string(Dim) + "D");
    CheckpointState read;
    read.time = detail::readDoubleAttribute(h5.get(), "time");
    read.step = static_cast<long>(detail::readIntegerAttribute(h5.get(), "step"));
    {
      H5Handle scalars(H5Gopen2(h5.get(), "scalars", H5P_DEFAULT), H5Gclose, "no group /scalars");
      for (const std::string& name : detail::attributeNames(scalars.get()))
        read.scalars[name] = detail::readDoubleAttribute(scalars.get(), name);
    }
    {
      H5Handle provenance(H5Gopen2(h5.get(), "provenance", H5P_DEFAULT), H5Gclose, "no group /provenance");
      for (const std::string& name : detail::linkNames(provenance.get()))
        read.provenance[name] = detail::readText(provenance.get(), name);
    }

    const std::vector<hsize_t> idShape = detail::datasetShape(h5.get(), "id");
    if (idShape.size() != 1) throw std::runtime_error("dataset /id is not one-dimensional");
    const hsize_t total = idShape[0];
    const detail::RowBlock block = detail::shareRows(total, mpi);
    std::vector<GlobalId> ids(block.count);
    detail::readRows(h5.get(), "id", H5T_NATIVE_LLONG, ids.data(), block, 0);
    auto particles = std::make_unique<ParticleSet<Dim>>(comm, ids);

    H5Handle fields(H5Gopen2(h5.get(), "fields", H5P_DEFAULT), H5Gclose, "no group /fields");
    for (const std::string& name : detail::linkNames(fields.get())) {
      const std::vector<hsize_t> shape = detail::datasetShape(fields.get(), name);
      if (shape.size() != 2 || shape[0] != total || shape[1] < 1)
        throw std::runtime_error("field \"" + name + "\" is not " + std::to_string(total) + " x components");
      const int components = static_cast<int>(shape[1]);
      particles->addField(name, components);
      std::vector<double> rows(block.count * shape[1]);
      detail::readRows(fields.get(), name, H5T_NATIVE_DOUBLE, rows.data(), block, shape[1]);
      detail::setOwnedRows(particles->field(name), rows, particles->numOwned());
    }
    state = read;
    return particles;
  } catch (const std::exception& e) {
    throw std::runtime_error("checkpoint \"" + path + "\": " + e.what());
  }
}

template void writeCheckpoint<2>(const std::string&, const ParticleSet<2>&, const CheckpointState&);
template void writeCheckpoint<3>(const std::string&, const ParticleSet<3>&, const CheckpointState&);
template std::unique_ptr<ParticleSet<2>> readCheckpoint<2>(const std::string&,
                                                           const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                           CheckpointState&);
template std::unique_ptr<ParticleSet<3>> readCheckpoint<3>(const std::string&,
                                                           const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                           CheckpointState&);

}  // namespace nami
