// Checkpoint and restart: a set written by all ranks reads back on every rank
// count from 1 to the writers' (sub-communicators), each ID once with
// bitwise-identical values and the same state (provenance texts included);
// the write goes through a .tmp file, so a failed write leaves the previous
// checkpoint as it was; missing, damaged and wrong-dimension files are
// reported with their path.
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "IoTestSupport.hpp"
#include "io/Checkpoint.hpp"

namespace {
using namespace nami;

// Every field, position included, holds hashed values (salt = its index in
// fieldNames()), and one field has neither 1 nor Dim components.
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> checkpointedParticles(const Teuchos::RCP<const Teuchos::Comm<int>>& comm)
{
  auto particles = testing::makeParticles<Dim>(comm, Dim == 2 ? 20 : 8);
  particles->addField("stress", Dim * Dim);
  const std::vector<std::string> names = particles->fieldNames();
  for (std::size_t k = 0; k < names.size(); ++k) testing::setValues(*particles, names[k], static_cast<int>(k));
  return particles;
}

CheckpointState sampleState()
{
  CheckpointState state;
  state.time = 1.0 / 3.0;
  state.step = 1234567;
  state.scalars = {{"dt", 1e-4 / 3.0}, {"kinetic energy", 0.1}, {"nextOutput", 0.35}};
  // Texts of any length: one line, several, and one past HDF5's 64 KiB limit for attributes.
  std::string scene;
  for (int k = 0; scene.size() < 100000; ++k) scene += "Nami/Scene/Line " + std::to_string(k) + " = {0.1,0.2}\n";
  state.provenance = {{"kernel", "Wendland C2"}, {"scene", scene}, {"empty", ""}};
  return state;
}

std::string fileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The message of the std::runtime_error that `action` throws ("" if none).
std::string runtimeErrorOf(const std::function<void()>& action)
{
  try {
    action();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

template <int Dim>
void checkRestored(const ParticleSet<Dim>& read, const std::vector<std::string>& names, GlobalId total,
                   Teuchos::FancyOStream& out, bool& success)
{
  const auto& comm = *read.comm();
  TEST_EQUALITY(read.numGlobal(), total);
  const GlobalId rank = comm.getRank(), size = comm.getSize();
  TEST_EQUALITY(static_cast<GlobalId>(read.numOwned()), total * (rank + 1) / size - total * rank / size);
  TEST_COMPARE_ARRAYS(read.fieldNames(), names);

  std::vector<int> seen(total, 0), seenAll(total, 0);
  int wrong = 0;
  for (int i = 0; i < read.numOwned(); ++i) {
    const GlobalId id = read.id(i);
    if (id < 0 || id >= total) {
      ++wrong;
      continue;
    }
    ++seen[id];
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (!read.hasField(names[k])) continue;
      const ConstFieldView f = read.field(names[k]);
      for (int c = 0; c < f.components; ++c)
        wrong += !testing::sameBits(f(i, c), testing::valueOf(id, c, static_cast<int>(k)));
    }
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(total), seen.data(), seenAll.data());
  int notOnce = 0;
  for (int n : seenAll) notOnce += n != 1;
  TEST_EQUALITY_CONST(wrong, 0);
  TEST_EQUALITY_CONST(notOnce, 0);
}

void checkState(const CheckpointState& got, const CheckpointState& want, Teuchos::FancyOStream& out, bool& success)
{
  TEST_ASSERT(testing::sameBits(got.time, want.time));
  TEST_EQUALITY(got.step, want.step);
  TEST_EQUALITY(got.scalars.size(), want.scalars.size());
  for (const auto& [name, value] : want.scalars) {
    const auto it = got.scalars.find(name);
    TEST_ASSERT(it != got.scalars.end() && testing::sameBits(it->second, value));
  }
  TEST_ASSERT(got.provenance == want.provenance);
}

template <int Dim>
void checkRoundTrip(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string path = testing::freshDirectory(*comm, "roundtrip" + std::to_string(Dim) + "d") + "/run.chk";
  auto particles = checkpointedParticles<Dim>(comm);
  const std::vector<std::string> names = particles->fieldNames();
  const GlobalId total = particles->numGlobal();
  const CheckpointState state = sampleState();
  writeCheckpoint(path, *particles, state);
  TEST_ASSERT(std::filesystem::is_regular_file(path));
  TEST_ASSERT(!std::filesystem::exists(path + ".tmp"));

  // The writers' own communicator, then every smaller rank count (a restart
  // on fewer ranks); split is collective, so every rank takes part.
  for (int readers = comm->getSize(); readers >= 1; --readers) {
    const bool reads = comm->getRank() < readers;
    Teuchos::RCP<const Teuchos::Comm<int>> sub = comm;
    if (readers < comm->getSize()) sub = comm->split(reads ? 0 : 1, comm->getRank());
    if (!reads) continue;
    CheckpointState got;
    auto read = readCheckpoint<Dim>(path, sub, got);
    out << "read on " << sub->getSize() << " of " << comm->getSize() << " ranks: " << read->numOwned()
        << " particles here\n";
    TEST_EQUALITY(sub->getSize(), readers);
    checkRestored(*read, names, total, out, success);
    checkState(got, state, out, success);
  }
}
}  // namespace

TEUCHOS_UNIT_TEST(Checkpoint, RoundTripOnAnyRankCount2D)
{
  checkRoundTrip<2>(out, success);
}
TEUCHOS_UNIT_TEST(Checkpoint, RoundTripOnAnyRankCount3D)
{
  checkRoundTrip<3>(out, success);
}

TEUCHOS_UNIT_TEST(Checkpoint, FailedWriteKeepsPreviousCheckpoint)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string path = testing::freshDirectory(*comm, "atomic") + "/run.chk";
  auto particles = checkpointedParticles<2>(comm);
  const CheckpointState state = sampleState();
  writeCheckpoint(path, *particles, state);
  const std::string before = fileBytes(path);
  TEST_ASSERT(!before.empty());

  // A directory where the .tmp file goes makes H5Fcreate fail on every rank.
  if (comm->getRank() == 0) std::filesystem::create_directory(path + ".tmp");
  comm->barrier();
  CheckpointState later = state;
  later.time = 0.5;
  later.step += 100;
  testing::setValues(*particles, fields::pressure, 99);
  const std::string message = runtimeErrorOf([&] { writeCheckpoint(path, *particles, later); });
  out << "message: " << message << "\n";
  TEST_ASSERT(contains(message, path));
  TEST_ASSERT(std::filesystem::is_directory(path + ".tmp"));
  TEST_ASSERT(fileBytes(path) == before);
  CheckpointState got;
  auto read = readCheckpoint<2>(path, comm, got);
  checkState(got, state, out, success);

  // Once the obstacle is gone, the next checkpoint replaces the old one.
  comm->barrier();
  if (comm->getRank() == 0) std::filesystem::remove(path + ".tmp");
  comm->barrier();
  writeCheckpoint(path, *particles, later);
  read = readCheckpoint<2>(path, comm, got);
  checkState(got, later, out, success);
  TEST_ASSERT(!std::filesystem::exists(path + ".tmp"));
}

TEUCHOS_UNIT_TEST(Checkpoint, UnreadableFilesNameTheirPath)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string dir = testing::freshDirectory(*comm, "unreadable");
  CheckpointState got;

  const std::string missing = dir + "/missing.chk";
  std::string message = runtimeErrorOf([&] { readCheckpoint<2>(missing, comm, got); });
  out << "missing: " << message << "\n";
  TEST_ASSERT(contains(message, missing));

  const std::string garbage = dir + "/garbage.chk";
  if (comm->getRank() == 0) std::ofstream(garbage) << "not an HDF5 file\n";
  comm->barrier();
  message = runtimeErrorOf([&] { readCheckpoint<2>(garbage, comm, got); });
  out << "garbage: " << message << "\n";
  TEST_ASSERT(contains(message, garbage));

  const std::string twoD = dir + "/two.chk";
  writeCheckpoint(twoD, *checkpointedParticles<2>(comm), sampleState());
  message = runtimeErrorOf([&] { readCheckpoint<3>(twoD, comm, got); });
  out << "dimension: " << message << "\n";
  TEST_ASSERT(contains(message, twoD) && contains(message, "2D") && contains(message, "3D"));
}

TEUCHOS_UNIT_TEST(Checkpoint, RanksWithoutParticlesTakePart)
{
  // Two particles, both on the last rank: the others write and read no rows
  // but must still join every collective call.
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string path = testing::freshDirectory(*comm, "few_checkpoint") + "/run.chk";
  const bool last = comm->getRank() == comm->getSize() - 1;
  ParticleSet<3> particles(comm, last ? std::vector<GlobalId>{7, 3} : std::vector<GlobalId>{});
  testing::setValues(particles, fields::position, 0);
  writeCheckpoint(path, particles, sampleState());
  CheckpointState got;
  auto read = readCheckpoint<3>(path, comm, got);
  TEST_EQUALITY(read->numGlobal(), 2);
  int wrong = 0;
  const ConstFieldView x = read->field(fields::position);
  for (int i = 0; i < read->numOwned(); ++i)
    for (int a = 0; a < 3; ++a) wrong += !testing::sameBits(x(i, a), testing::valueOf(read->id(i), a, 0));
  TEST_EQUALITY_CONST(wrong, 0);
  checkState(got, sampleState(), out, success);
}
