// Benchmark of the XDMF index's cost per snapshot against the number of
// snapshots before it: S snapshots added one at a time, the index written
// after each, by append() and by save() (the whole file, under a temporary
// name). Prints the mean time per snapshot of each over the last tenth of
// the series; asserts nothing. One process; the index is written by rank 0.
//
//   build/drivers/nami-bench-xdmf-index --snapshots 2000 --directory /tmp/xmf
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/XdmfIndex.hpp"

namespace {
using namespace nami;
using Clock = std::chrono::steady_clock;

XdmfSnapshot snapshot(long step)
{
  XdmfSnapshot s;
  s.file = "snap_" + std::to_string(step) + ".h5";
  s.time = 0.025 * step;
  s.step = step * 40;
  s.count = 50701879;
  s.attributes = {
      {"id", 1, true}, {"kind", 1, false}, {"pressure", 1, false}, {"density", 1, false}, {"velocity", 3, false}};
  return s;
}

/// Seconds per snapshot over the last tenth of `count` snapshots, and the file's size.
template <class Write>
double lastTenth(const std::string& path, long count, Write write, std::uintmax_t& bytes)
{
  std::filesystem::remove(path);
  XdmfIndex index(path);
  double seconds = 0.0;
  const long from = count - count / 10;
  for (long s = 0; s < count; ++s) {
    index.add(snapshot(s));
    const auto t0 = Clock::now();
    write(index);
    if (s >= from) seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  bytes = std::filesystem::file_size(path);
  return seconds / static_cast<double>(count - from);
}
}  // namespace

int main(int argc, char** argv)
{
  long count = 2000;
  std::string directory = "xdmf-index-benchmark";
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string flag = argv[a];
    if (flag == "--snapshots")
      count = std::atol(argv[a + 1]);
    else if (flag == "--directory")
      directory = argv[a + 1];
    else {
      std::fprintf(stderr, "usage: %s [--snapshots S] [--directory DIR]\n", argv[0]);
      return 2;
    }
  }
  if (count < 10) {
    std::fprintf(stderr, "--snapshots: %ld; accepted: at least 10\n", count);
    return 2;
  }
  std::filesystem::create_directories(directory);
  const std::string path = (std::filesystem::path(directory) / "snap.xmf").string();
  std::uintmax_t appendedBytes = 0, savedBytes = 0;
  const double appended = lastTenth(
      path, count, [](XdmfIndex& i) { i.append(); }, appendedBytes);
  const double saved = lastTenth(
      path, count, [](XdmfIndex& i) { i.save(); }, savedBytes);
  std::printf("snapshots %ld, index %ju bytes (%ju written whole)\n", count, appendedBytes, savedBytes);
  std::printf("per snapshot over the last %ld: append %.3g s, whole write %.3g s, ratio %.3g\n", count / 10, appended,
              saved, saved / appended);
  std::filesystem::remove(path);
  return 0;
}
