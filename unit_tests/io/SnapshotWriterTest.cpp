// Snapshots: two steps written in parallel, read back serially with the plain
// HDF5 C API (every ID once, every value exactly f(id), z = 0 in 2D, vertex
// cells, time and step attributes), and the XDMF index parsed as XML; a field the set lacks is
// refused before anything is written; resumeAfter drops later snapshots; an
// index that cannot be written (a full disk) fails on every rank and leaves
// the index as it was.
#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <vector>

#include <hdf5.h>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_FileInputSource.hpp>
#include <Teuchos_UnitTestHarness.hpp>
#include <Teuchos_XMLObject.hpp>

#include "IoTestSupport.hpp"
#include "io/SnapshotWriter.hpp"

namespace {
using namespace nami;

// Whole dataset, serially: what a post-processing script sees.
template <class T>
std::vector<T> readDataset(hid_t file, const char* name, hid_t type, std::vector<hsize_t>& dims)
{
  const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(dataset);
  dims.assign(H5Sget_simple_extent_ndims(space), 0);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  std::vector<T> values(n);
  if (H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) values.clear();
  H5Sclose(space);
  H5Dclose(dataset);
  return values;
}

template <class T>
T readAttribute(hid_t file, const char* name, hid_t type)
{
  T value{};
  const hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
  H5Aread(attribute, type, &value);
  H5Aclose(attribute);
  return value;
}

const Teuchos::XMLObject& child(const Teuchos::XMLObject& parent, const std::string& tag)
{
  const int i = parent.findFirstChild(tag);
  if (i < 0) throw std::runtime_error("no <" + tag + "> in <" + parent.getTag() + ">");
  return parent.getChild(i);
}

std::string content(const Teuchos::XMLObject& item)
{
  std::string text;
  for (int i = 0; i < item.numContentLines(); ++i) text += item.getContentLine(i);
  text.erase(0, text.find_first_not_of(" \n\t"));
  text.erase(text.find_last_not_of(" \n\t") + 1);
  return text;
}

template <int Dim>
void checkSnapshotFile(const std::string& path, GlobalId total, int n, double time, long step, int salt,
                       Teuchos::FancyOStream& out, bool& success)
{
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  TEST_ASSERT(file >= 0);
  if (file < 0) return;
  std::vector<hsize_t> idDims, xDims, pDims, vDims;
  const auto ids = readDataset<long long>(file, "id", H5T_NATIVE_LLONG, idDims);
  std::vector<hsize_t> cellDims;
  const auto cells = readDataset<long long>(file, "connectivity", H5T_NATIVE_LLONG, cellDims);
  const auto x = readDataset<double>(file, "position", H5T_NATIVE_DOUBLE, xDims);
  const auto p = readDataset<double>(file, "pressure", H5T_NATIVE_DOUBLE, pDims);
  const auto v = readDataset<double>(file, "velocity", H5T_NATIVE_DOUBLE, vDims);
  TEST_EQUALITY(readAttribute<double>(file, "time", H5T_NATIVE_DOUBLE), time);
  TEST_EQUALITY(readAttribute<long long>(file, "step", H5T_NATIVE_LLONG), step);
  H5Fclose(file);

  const std::vector<hsize_t> rows{static_cast<hsize_t>(total)}, rows3{static_cast<hsize_t>(total), 3};
  TEST_COMPARE_ARRAYS(idDims, rows);
  TEST_COMPARE_ARRAYS(cellDims, rows);
  long long wrongCells = 0;
  for (std::size_t j = 0; j < cells.size(); ++j) wrongCells += cells[j] != static_cast<long long>(j);
  TEST_EQUALITY_CONST(wrongCells, 0);
  TEST_COMPARE_ARRAYS(xDims, rows3);
  TEST_COMPARE_ARRAYS(pDims, rows);
  TEST_COMPARE_ARRAYS(vDims, rows3);
  if (ids.size() != rows[0] || x.size() != 3 * rows[0] || p.size() != rows[0] || v.size() != 3 * rows[0]) return;

  std::vector<int> seen(total, 0);
  int badId = 0, badPosition = 0, badPressure = 0, badVelocity = 0;
  for (std::size_t j = 0; j < ids.size(); ++j) {
    const GlobalId id = ids[j];
    if (id < 0 || id >= total || seen[id]++ > 0) {
      ++badId;
      continue;
    }
    const Point<Dim> at = testing::latticePoint<Dim>(id, n);
    for (int a = 0; a < 3; ++a) badPosition += x[3 * j + a] != (a < Dim ? at[a] : 0.0);
    badPressure += p[j] != testing::valueOf(id, 0, 1 + salt);
    for (int a = 0; a < 3; ++a) badVelocity += v[3 * j + a] != (a < Dim ? testing::valueOf(id, a, 2 + salt) : 0.0);
  }
  TEST_EQUALITY_CONST(badId, 0);
  TEST_EQUALITY_CONST(std::count(seen.begin(), seen.end(), 1), total);
  TEST_EQUALITY_CONST(badPosition, 0);
  TEST_EQUALITY_CONST(badPressure, 0);
  TEST_EQUALITY_CONST(badVelocity, 0);
}

template <int Dim>
void checkSnapshots(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  // A folder that does not exist yet: the writer creates it.
  const std::string dir = testing::freshDirectory(*comm, "snapshots" + std::to_string(Dim) + "d") + "/out";
  const int n = Dim == 2 ? 10 : 5;
  auto particles = testing::makeParticles<Dim>(comm, n);
  const GlobalId total = particles->numGlobal();
  SnapshotWriter<Dim> writer(dir, "snap", {fields::pressure, fields::velocity});
  const double times[2] = {0.0, 0.125};
  const long steps[2] = {0, 10};
  for (int k = 0; k < 2; ++k) {
    testing::setValues(*particles, fields::pressure, 1 + 10 * k);
    testing::setValues(*particles, fields::velocity, 2 + 10 * k);
    writer.write(*particles, times[k], steps[k]);
  }
  TEST_EQUALITY(writer.snapshotPath(10), dir + "/snap_0000010.h5");
  TEST_EQUALITY(writer.indexPath(), dir + "/snap.xmf");
  TEST_ASSERT(!std::filesystem::exists(writer.indexPath() + ".tmp"));
  if (comm->getRank() != 0) return;

  for (int k = 0; k < 2; ++k)
    checkSnapshotFile<Dim>(writer.snapshotPath(steps[k]), total, n, times[k], steps[k], 10 * k, out, success);

  const Teuchos::XMLObject xdmf = Teuchos::FileInputSource(writer.indexPath()).getObject();
  TEST_EQUALITY(xdmf.getTag(), "Xdmf");
  const Teuchos::XMLObject& series = child(child(xdmf, "Domain"), "Grid");
  TEST_EQUALITY(series.getAttribute("CollectionType"), "Temporal");
  TEST_EQUALITY(series.numChildren(), 2);
  for (int k = 0; k < std::min(2, series.numChildren()); ++k) {
    const Teuchos::XMLObject& grid = series.getChild(k);
    const std::string file = k == 0 ? "snap_0000000.h5" : "snap_0000010.h5";
    TEST_EQUALITY(grid.getAttribute("GridType"), "Uniform");
    TEST_EQUALITY(std::stod(child(grid, "Time").getAttribute("Value")), times[k]);
    TEST_EQUALITY(child(grid, "Topology").getAttribute("TopologyType"), "Polyvertex");
    TEST_EQUALITY(std::stoll(child(grid, "Topology").getAttribute("NumberOfElements")), total);
    TEST_EQUALITY(content(child(child(grid, "Topology"), "DataItem")), file + ":/connectivity");
    TEST_EQUALITY(child(child(grid, "Geometry"), "DataItem").getAttribute("Dimensions"), std::to_string(total) + " 3");
    TEST_EQUALITY(content(child(child(grid, "Geometry"), "DataItem")), file + ":/position");
    std::set<std::string> attributes;
    for (int i = 0; i < grid.numChildren(); ++i) {
      const Teuchos::XMLObject& a = grid.getChild(i);
      if (a.getTag() != "Attribute") continue;
      attributes.insert(a.getAttribute("Name") + ":" + a.getAttribute("AttributeType"));
      TEST_EQUALITY(content(child(a, "DataItem")), file + ":/" + a.getAttribute("Name"));
    }
    const std::set<std::string> expected{"id:Scalar", "pressure:Scalar", "velocity:Vector"};
    TEST_ASSERT(attributes == expected);
  }
}

}  // namespace

TEUCHOS_UNIT_TEST(Snapshot, WritesParallelHdf5AndXdmf2D)
{
  checkSnapshots<2>(out, success);
}
TEUCHOS_UNIT_TEST(Snapshot, WritesParallelHdf5AndXdmf3D)
{
  checkSnapshots<3>(out, success);
}

// Single precision: the position and the fields as 4-byte floats holding the
// doubles rounded to float, the IDs and cells still 8-byte integers, and the
// index saying so per dataset and reading it back.
TEUCHOS_UNIT_TEST(Snapshot, SinglePrecisionStoresFloats)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string dir = testing::freshDirectory(*comm, "snapshots_single") + "/out";
  const int n = 5;
  auto particles = testing::makeParticles<3>(comm, n);
  const GlobalId total = particles->numGlobal();
  SnapshotWriter<3> writer(dir, "snap", {fields::pressure, fields::velocity}, true);
  testing::setValues(*particles, fields::pressure, 1);
  testing::setValues(*particles, fields::velocity, 2);
  writer.write(*particles, 0.5, 7);
  if (comm->getRank() != 0) return;

  const hid_t file = H5Fopen(writer.snapshotPath(7).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  TEST_ASSERT(file >= 0);
  if (file < 0) return;
  const auto storedBytes = [&](const char* name) {
    const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
    const hid_t type = H5Dget_type(dataset);
    const std::size_t size = H5Tget_size(type);
    H5Tclose(type);
    H5Dclose(dataset);
    return static_cast<int>(size);
  };
  TEST_EQUALITY_CONST(storedBytes("position"), 4);
  TEST_EQUALITY_CONST(storedBytes("pressure"), 4);
  TEST_EQUALITY_CONST(storedBytes("velocity"), 4);
  TEST_EQUALITY_CONST(storedBytes("id"), 8);
  TEST_EQUALITY_CONST(storedBytes("connectivity"), 8);
  std::vector<hsize_t> dims;
  const auto ids = readDataset<long long>(file, "id", H5T_NATIVE_LLONG, dims);
  const auto x = readDataset<float>(file, "position", H5T_NATIVE_FLOAT, dims);
  const auto p = readDataset<float>(file, "pressure", H5T_NATIVE_FLOAT, dims);
  H5Fclose(file);
  TEST_EQUALITY(static_cast<GlobalId>(ids.size()), total);
  TEST_EQUALITY(static_cast<GlobalId>(p.size()), total);
  int badPosition = 0, badPressure = 0;
  for (std::size_t j = 0; j < ids.size() && j < p.size(); ++j) {
    const Point<3> at = testing::latticePoint<3>(ids[j], n);
    for (int a = 0; a < 3; ++a) badPosition += x[3 * j + a] != static_cast<float>(at[a]);
    badPressure += p[j] != static_cast<float>(testing::valueOf(ids[j], 0, 1));
  }
  TEST_EQUALITY_CONST(badPosition, 0);
  TEST_EQUALITY_CONST(badPressure, 0);

  const Teuchos::XMLObject xdmf = Teuchos::FileInputSource(writer.indexPath()).getObject();
  const Teuchos::XMLObject& grid = child(child(child(xdmf, "Domain"), "Grid"), "Grid");
  TEST_EQUALITY(child(child(grid, "Geometry"), "DataItem").getAttribute("Precision"), "4");
  TEST_EQUALITY(child(child(grid, "Topology"), "DataItem").getAttribute("Precision"), "8");
  for (int i = 0; i < grid.numChildren(); ++i) {
    const Teuchos::XMLObject& a = grid.getChild(i);
    if (a.getTag() != "Attribute") continue;
    TEST_EQUALITY(child(a, "DataItem").getAttribute("Precision"), a.getAttribute("Name") == "id" ? "8" : "4");
  }
  XdmfIndex reread(writer.indexPath());
  reread.load();
  TEST_EQUALITY_CONST(reread.snapshots().size(), 1u);
  if (!reread.snapshots().empty()) TEST_EQUALITY_CONST(reread.snapshots()[0].floatBytes, 4);
}

TEUCHOS_UNIT_TEST(Snapshot, MissingFieldIsRefused)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string dir = testing::freshDirectory(*comm, "missing_field");
  auto particles = testing::makeParticles<2>(comm, 10);
  SnapshotWriter<2> writer(dir, "snap", {fields::pressure, "temperature"});
  std::string message;
  try {
    writer.write(*particles, 0.0, 0);
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  out << "message: " << message << "\n";
  TEST_ASSERT(message.find("\"temperature\"") != std::string::npos);
  TEST_ASSERT(message.find("pressure") != std::string::npos && message.find("velocity") != std::string::npos);
  TEST_ASSERT(!std::filesystem::exists(writer.snapshotPath(0)));
  TEST_ASSERT(!std::filesystem::exists(writer.indexPath()));
}

TEUCHOS_UNIT_TEST(Snapshot, ResumeAfterDropsLaterSnapshots)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string dir = testing::freshDirectory(*comm, "resume");
  auto particles = testing::makeParticles<2>(comm, 10);
  const GlobalId total = particles->numGlobal();
  const std::vector<double> times{0.0, 0.1, 0.2, 0.3};
  {
    SnapshotWriter<2> first(dir, "snap", {fields::pressure, fields::velocity});
    for (long step = 0; step < 4; ++step) first.write(*particles, times[step], step);
    TEST_EQUALITY(first.index().snapshots().size(), 4u);
  }

  // The restarted run: resumes from the checkpoint at t = 0.15, and writes step 2 again.
  SnapshotWriter<2> restarted(dir, "snap", {fields::pressure});
  restarted.resumeAfter(0.15);
  TEST_EQUALITY(restarted.index().snapshots().size(), 2u);
  restarted.write(*particles, times[2], 2);

  XdmfIndex onDisk(restarted.indexPath());
  onDisk.load();
  const auto& s = onDisk.snapshots();
  TEST_EQUALITY(s.size(), 3u);
  for (std::size_t k = 0; k < std::min<std::size_t>(3, s.size()); ++k) {
    TEST_EQUALITY(s[k].time, times[k]);
    TEST_EQUALITY(s[k].step, static_cast<long>(k));
    TEST_EQUALITY(s[k].count, total);
    TEST_EQUALITY(s[k].file, "snap_000000" + std::to_string(k) + ".h5");
  }
  if (s.size() == 3) {
    // Kept entries keep the arrays they were written with; the new one has its own.
    TEST_EQUALITY(s[1].attributes.size(), 3u);
    TEST_EQUALITY(s[2].attributes.size(), 2u);
    if (s[1].attributes.size() == 3) {
      TEST_EQUALITY(s[1].attributes[0].name, "id");
      TEST_ASSERT(s[1].attributes[0].integer);
      TEST_EQUALITY(s[1].attributes[2].name, fields::velocity);
      TEST_EQUALITY(s[1].attributes[2].columns, 3);
    }
  }

  // Resuming where no index exists starts an empty one.
  SnapshotWriter<2> fresh(dir, "other", {});
  fresh.resumeAfter(1.0);
  TEST_EQUALITY(fresh.index().snapshots().size(), 0u);
}

TEUCHOS_UNIT_TEST(Snapshot, RanksWithoutParticlesTakePart)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string dir = testing::freshDirectory(*comm, "few_snapshot");
  const bool last = comm->getRank() == comm->getSize() - 1;
  ParticleSet<2> particles(comm, last ? std::vector<GlobalId>{7, 3} : std::vector<GlobalId>{});
  SnapshotWriter<2> writer(dir, "snap", {fields::kind});
  writer.write(particles, 1.5, 3);
  if (comm->getRank() != 0) return;
  const hid_t file = H5Fopen(writer.snapshotPath(3).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  TEST_ASSERT(file >= 0);
  if (file < 0) return;
  std::vector<hsize_t> dims;
  const auto ids = readDataset<long long>(file, "id", H5T_NATIVE_LLONG, dims);
  H5Fclose(file);
  TEST_COMPARE_ARRAYS(ids, std::vector<long long>({7, 3}));
}

TEUCHOS_UNIT_TEST(Snapshot, FailedIndexWriteKeepsTheIndex)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string dir = testing::freshDirectory(*comm, "index_full");
  auto particles = testing::makeParticles<2>(comm, 6);
  SnapshotWriter<2> writer(dir, "snap", {fields::pressure});
  writer.write(*particles, 0.0, 0);
  writer.write(*particles, 0.1, 1);
  // The index's temporary file on a full disk: every write to it fails
  // (ENOSPC). A step written again replaces its entry, so the index is
  // written whole, through that file (an addition is appended: XdmfIndexTest).
  const std::string tmp = writer.indexPath() + ".tmp";
  if (comm->getRank() == 0) std::filesystem::create_symlink("/dev/full", tmp);
  comm->barrier();
  std::string message;
  try {
    writer.write(*particles, 0.1, 1);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  out << message << "\n";
  TEST_ASSERT(message.find("cannot update XDMF index \"" + writer.indexPath() + "\"") != std::string::npos);
  TEST_ASSERT(message.find("No space left on device") != std::string::npos);
  TEST_EQUALITY(writer.index().snapshots().size(), 2u);
  XdmfIndex onDisk(writer.indexPath());
  onDisk.load();
  TEST_EQUALITY(onDisk.snapshots().size(), 2u);

  // With room again, the next snapshot is listed after the others.
  comm->barrier();
  if (comm->getRank() == 0) std::filesystem::remove(tmp);
  comm->barrier();
  writer.write(*particles, 0.2, 2);
  onDisk.load();
  TEST_EQUALITY(onDisk.snapshots().size(), 3u);
  if (onDisk.snapshots().size() == 3) TEST_EQUALITY(onDisk.snapshots()[2].step, 2L);
}
