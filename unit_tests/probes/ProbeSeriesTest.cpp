// A probe series samples at its fixed rate from irregular time steps, writes
// numbers that read back to the same doubles, and a series resumed at a
// restart time continues into exactly the file an uninterrupted run writes;
// a write that fails (a full disk) fails on every rank and leaves whole rows.
#include <sys/resource.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "ProbesTestSupport.hpp"
#include "probes/ProbeSeries.hpp"

namespace {
using namespace nami;

const std::vector<std::string> columns = {"sensor_1[Pa]", "sensor_1[p/(rho g H)]"};
constexpr double interval = 0.1;

// Step times from 0 to 2 with steps between 0.005 and 0.045: irregular, and
// all shorter than the interval, so each grid point n * interval gets one row.
std::vector<double> stepTimes()
{
  std::vector<double> times = {0.0};
  for (int n = 1; times.back() < 2.0; ++n) times.push_back(times.back() + 0.005 + 0.04 * testing::hashToUnit(n));
  return times;
}

std::vector<double> valuesAt(double t)
{
  return {1000.0 * t + 1.0 / 3.0, -t / 7.0};
}

// Every rank runs the series (only rank 0 writes): steps [begin, end).
void run(ProbeSeries& series, const std::vector<double>& times, std::size_t begin, std::size_t end)
{
  for (std::size_t k = begin; k < end; ++k)
    if (series.due(times[k])) series.record(times[k], valuesAt(times[k]));
}

std::string contents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Rows of a file: each line after the header, split at ", ".
std::vector<std::vector<double>> rows(const std::string& path)
{
  std::istringstream in(contents(path));
  std::string line;
  std::getline(in, line);  // the header
  std::vector<std::vector<double>> out;
  while (std::getline(in, line)) {
    std::vector<double> row;
    const char* p = line.c_str();
    for (char* next = nullptr;; p = next + 1) {
      row.push_back(std::strtod(p, &next));
      if (*next != ',') break;
    }
    out.push_back(row);
  }
  return out;
}

std::string fileName(const Teuchos::Comm<int>& comm, const std::string& what)
{
  return "probe_series_" + what + "_np" + std::to_string(comm.getSize()) + ".csv";
}
}  // namespace

TEUCHOS_UNIT_TEST(ProbeSeries, FixedRateFromIrregularSteps)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string path = fileName(*comm, "rate");
  const auto times = stepTimes();
  {
    ProbeSeries series(path, columns, interval, comm);
    run(series, times, 0, times.size());
  }
  if (comm->getRank() != 0) return;

  // Expected: the first step, then the first step at or after each n * interval.
  std::vector<double> expected;
  for (double t : times)
    if (expected.empty() || t >= static_cast<double>(expected.size()) * interval) expected.push_back(t);
  const auto written = rows(path);
  TEST_EQUALITY(contents(path).substr(0, contents(path).find('\n')), "# time[s], " + columns[0] + ", " + columns[1]);
  TEST_EQUALITY(written.size(), expected.size());
  int wrong = 0;
  for (std::size_t r = 0; r < written.size() && r < expected.size(); ++r) {
    // The numbers read back exactly.
    const auto values = valuesAt(expected[r]);
    if (written[r] != std::vector<double>{expected[r], values[0], values[1]}) ++wrong;
  }
  out << written.size() << " rows from " << times.size() << " steps, " << wrong << " wrong\n";
  TEST_EQUALITY_CONST(wrong, 0);
}

TEUCHOS_UNIT_TEST(ProbeSeries, ResumeEqualsUninterrupted)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string whole = fileName(*comm, "whole"), resumed = fileName(*comm, "resumed");
  const auto times = stepTimes();
  const std::size_t restart = times.size() / 3, crash = times.size() / 2;
  {
    ProbeSeries series(whole, columns, interval, comm);
    run(series, times, 0, times.size());
  }
  // The interrupted run goes on past its last restart point, then dies in
  // the middle of a line.
  {
    ProbeSeries series(resumed, columns, interval, comm);
    run(series, times, 0, crash);
  }
  if (comm->getRank() == 0) std::ofstream(resumed, std::ios::app) << "1.2345, 6";
  {
    ProbeSeries series = ProbeSeries::resume(resumed, columns, interval, times[restart], comm);
    if (comm->getRank() == 0) {
      const auto kept = rows(resumed);
      TEST_COMPARE(kept.size(), >, 0u);
      if (!kept.empty()) TEST_COMPARE(kept.back()[0], <=, times[restart]);
      TEST_EQUALITY(rows(whole).at(kept.size())[0] > times[restart], true);
    }
    run(series, times, restart + 1, times.size());
  }
  if (comm->getRank() == 0) {
    out << "whole run: " << rows(whole).size() << " rows; resumed at t = " << times[restart] << "\n";
    TEST_EQUALITY(contents(resumed), contents(whole));
  }
}

TEUCHOS_UNIT_TEST(ProbeSeries, ResumeWithoutFileStartsAfresh)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string path = fileName(*comm, "missing");
  if (comm->getRank() == 0) std::remove(path.c_str());
  comm->barrier();
  ProbeSeries series = ProbeSeries::resume(path, columns, interval, 1.0, comm);
  TEST_EQUALITY_CONST(series.due(1.01), true);
  series.record(1.01, valuesAt(1.01));
  TEST_EQUALITY_CONST(series.due(1.05), false);
  TEST_EQUALITY_CONST(series.due(1.11), true);
  if (comm->getRank() == 0) TEST_EQUALITY(rows(path).size(), 1u);
}

TEUCHOS_UNIT_TEST(ProbeSeries, ResumeRejectsOtherColumns)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string path = fileName(*comm, "columns");
  {
    ProbeSeries series(path, columns, interval, comm);
  }
  TEST_THROW(ProbeSeries::resume(path, {"other[Pa]"}, interval, 1.0, comm), std::runtime_error);
}

// A full disk: rank 0, the writer, may grow files to `limit` bytes only; a
// write past it fails with EFBIG (SIGXFSZ ignored), as one on a full disk
// fails with ENOSPC. The row that does not fit fails on every rank, naming
// the file and the reason, and the file keeps the rows before it, whole.
TEUCHOS_UNIT_TEST(ProbeSeries, FailedWriteFailsEveryRankAndKeepsWholeRows)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string path = fileName(*comm, "full");
  ProbeSeries series(path, columns, interval, comm);
  constexpr rlim_t limit = 600;  // the header and about ten of the 21 rows
  const bool writer = comm->getRank() == 0;
  rlimit saved{};
  void (*savedHandler)(int) = SIG_DFL;
  if (writer) {
    savedHandler = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &saved);
    const rlimit small{limit, saved.rlim_max};
    setrlimit(RLIMIT_FSIZE, &small);
  }
  std::string message;
  int recorded = 0;
  for (double t : stepTimes()) {
    if (!series.due(t)) continue;
    try {
      series.record(t, valuesAt(t));
      ++recorded;
    } catch (const std::runtime_error& e) {
      message = e.what();
      break;
    }
  }
  if (writer) {
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, savedHandler);
  }
  out << "after " << recorded << " rows: " << message << "\n";
  TEST_ASSERT(message.find("\"" + path + "\"") != std::string::npos);
  TEST_ASSERT(message.find("File too large") != std::string::npos);
  int fewest = 0, most = 0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, recorded, Teuchos::outArg(fewest));
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, recorded, Teuchos::outArg(most));
  TEST_EQUALITY(fewest, most);
  TEST_ASSERT(recorded > 0);
  if (writer) {
    const std::string text = contents(path);
    TEST_ASSERT(text.size() <= limit);
    TEST_ASSERT(!text.empty() && text.back() == '\n');
    const auto kept = rows(path);
    TEST_EQUALITY(static_cast<int>(kept.size()), recorded);
    for (const auto& row : kept) TEST_EQUALITY(row.size(), columns.size() + 1);
  }
}
