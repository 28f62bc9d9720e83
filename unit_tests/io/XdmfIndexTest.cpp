// The XDMF index written one snapshot at a time: an appended file is the
// file written whole, byte for byte; an append cut short by a crash is read
// up to its last whole grid; a failed append leaves the file as it was; a
// file changed behind the index's back is written whole.
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "IoTestSupport.hpp"
#include "io/XdmfIndex.hpp"

namespace nami {
namespace {

XdmfSnapshot snapshot(long step)
{
  XdmfSnapshot s;
  s.file = "snap_" + std::to_string(step) + ".h5";
  s.time = 0.125 * step + 1.0 / 3.0;
  s.step = step;
  s.count = 1000 + step;
  s.attributes = {{"id", 1, true}, {"pressure", 1, false}, {"velocity", 3, false}};
  return s;
}

std::string bytesOf(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The file that save() writes for the snapshots of `steps`, written elsewhere.
std::string wholeWrite(const std::string& dir, const std::vector<long>& steps)
{
  XdmfIndex whole(dir + "/whole.xmf");
  for (long s : steps) whole.add(snapshot(s));
  whole.save();
  return bytesOf(whole.path());
}

std::string directory(const std::string& name)
{
  return testing::freshDirectory(*Teuchos::DefaultComm<int>::getComm(), name);
}

TEUCHOS_UNIT_TEST(XdmfIndex, AppendedFileIsTheWholeWrite)
{
  const std::string dir = directory("xdmf_append");
  XdmfIndex index(dir + "/snap.xmf");
  std::vector<long> steps;
  for (long s = 0; s < 6; ++s) {
    index.add(snapshot(s));
    index.append();
    steps.push_back(s);
    TEST_EQUALITY(bytesOf(index.path()), wholeWrite(dir, steps));
  }
  // Two at once, then a step written again (a replacement: written whole).
  index.add(snapshot(6));
  index.add(snapshot(7));
  index.append();
  steps.insert(steps.end(), {6, 7});
  TEST_EQUALITY(bytesOf(index.path()), wholeWrite(dir, steps));
  index.add(snapshot(3));
  index.append();
  TEST_EQUALITY(bytesOf(index.path()), wholeWrite(dir, {0, 1, 2, 4, 5, 6, 7, 3}));
  XdmfIndex reread(index.path());
  reread.load();
  TEST_EQUALITY(reread.snapshots().size(), 8u);
  if (reread.snapshots().size() == 8u) TEST_EQUALITY(reread.snapshots()[7].time, snapshot(3).time);
}

TEUCHOS_UNIT_TEST(XdmfIndex, CutShortAppendIsReadToItsLastWholeGrid)
{
  const std::string dir = directory("xdmf_cut");
  const std::string path = dir + "/snap.xmf";
  const std::string three = wholeWrite(dir, {0, 1, 2});
  const std::string two = wholeWrite(dir, {0, 1});
  const std::size_t tail = std::string("    </Grid>\n  </Domain>\n</Xdmf>\n").size();
  // Cut inside the third grid, right after it (no closing tags), and inside the closing tags.
  const std::size_t third = two.size() - tail;
  for (std::size_t cut : {third + 1, third + 200, three.size() - tail - 3, three.size() - tail, three.size() - 5}) {
    {
      std::ofstream(path, std::ios::binary | std::ios::trunc) << three.substr(0, cut);
    }
    XdmfIndex index(path);
    index.load();
    const std::size_t expected = cut >= three.size() - tail ? 3u : 2u;
    out << "cut at " << cut << " of " << three.size() << ": " << index.snapshots().size() << " snapshots\n";
    TEST_EQUALITY(index.snapshots().size(), expected);
    for (std::size_t k = 0; k < std::min(expected, index.snapshots().size()); ++k) {
      TEST_EQUALITY(index.snapshots()[k].time, snapshot(static_cast<long>(k)).time);
      TEST_EQUALITY(index.snapshots()[k].count, snapshot(static_cast<long>(k)).count);
    }
    // The next snapshot repairs the file: it is written whole.
    index.add(snapshot(9));
    index.append();
    TEST_EQUALITY(bytesOf(path),
                  wholeWrite(dir, expected == 3u ? std::vector<long>{0, 1, 2, 9} : std::vector<long>{0, 1, 9}));
  }
  // Not an index at all: refused, naming the file.
  {
    std::ofstream(path, std::ios::trunc) << "<Xdmf><Domain>";
  }
  XdmfIndex broken(path);
  TEST_THROW(broken.load(), std::runtime_error);
}

TEUCHOS_UNIT_TEST(XdmfIndex, FailedAppendLeavesTheFileAsItWas)
{
  const std::string dir = directory("xdmf_full");
  XdmfIndex index(dir + "/snap.xmf");
  index.add(snapshot(0));
  index.add(snapshot(1));
  index.append();
  const std::string before = bytesOf(index.path());
  // A file-size limit a few bytes past the file: the append's write fails part way (EFBIG).
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit tight = old;
  tight.rlim_cur = before.size() + 100;
  setrlimit(RLIMIT_FSIZE, &tight);
  index.add(snapshot(2));
  std::string message;
  try {
    index.append();
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previousHandler);
  out << "message: " << message << "\n";
  TEST_ASSERT(message.find("cannot append to XDMF index \"" + index.path() + "\"") != std::string::npos);
  TEST_ASSERT(message.find("File too large") != std::string::npos);
  TEST_EQUALITY(bytesOf(index.path()), before);
  // With room again, the snapshot goes in after the others.
  index.append();
  TEST_EQUALITY(bytesOf(index.path()), wholeWrite(dir, {0, 1, 2}));
}

TEUCHOS_UNIT_TEST(XdmfIndex, FileChangedBehindTheIndexIsWrittenWhole)
{
  const std::string dir = directory("xdmf_changed");
  XdmfIndex index(dir + "/snap.xmf");
  index.add(snapshot(0));
  index.append();
  // Another writer's index of the same size but another end, then a longer one.
  std::string other = bytesOf(index.path());
  other[other.size() - 3] = 'X';
  {
    std::ofstream(index.path(), std::ios::binary | std::ios::trunc) << other;
  }
  index.add(snapshot(1));
  index.append();
  TEST_EQUALITY(bytesOf(index.path()), wholeWrite(dir, {0, 1}));
  {
    std::ofstream(index.path(), std::ios::binary | std::ios::app) << "\n";
  }
  index.add(snapshot(2));
  index.append();
  TEST_EQUALITY(bytesOf(index.path()), wholeWrite(dir, {0, 1, 2}));
  std::filesystem::remove(index.path());
  index.add(snapshot(3));
  index.append();
  TEST_EQUALITY(bytesOf(index.path()), wholeWrite(dir, {0, 1, 2, 3}));
}

}  // namespace
}  // namespace nami
