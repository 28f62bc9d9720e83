#pragma once
// A time series of probe readings in a CSV file: a header line
// "# time[s], <names>", then one row "time, values..." per sample, each number
// in the shortest form that reads back to the same double, flushed at once so
// that a crash loses nothing already measured.
//
// Samples are taken at a fixed rate from whatever time steps the solver takes:
// a step is due at the first call and whenever it reaches the next point of
// the grid t_0 + n * interval (t_0 the first row's time); recording moves the
// next sample to the first grid point after it. The grid is computed by
// multiplication, not by adding up intervals, so a resumed series lands on
// exactly the same points as an uninterrupted one.
//
// With a communicator, only its rank 0 touches the file; every rank keeps the
// same schedule, so due() agrees everywhere, and learns of a failed write
// (the constructor and record() are then collective). Without one (null),
// this process writes. A failed write (a full disk) throws
// std::runtime_error naming the file and the reason, after cutting the file
// back to its last whole line.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <Teuchos_RCP.hpp>

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami {

class ProbeSeries {
 public:
  using Comm = Teuchos::Comm<int>;

  /// Starts a new file at `path` (replacing one that exists) holding only the
  /// header. sampleInterval >= 0; 0 samples every call. Column names may not
  /// contain commas or line breaks.
  ProbeSeries(std::string path, std::vector<std::string> columnNames, double sampleInterval,
              Teuchos::RCP<const Comm> comm = Teuchos::null);

  /// Continues the series of an interrupted run at restartTime: keeps the
  /// header and the rows with time <= restartTime (an unfinished last line is
  /// dropped), rewrites the file atomically (a temporary file renamed over
  /// it) and appends from there, with the schedule an uninterrupted run would
  /// have had after the last kept row. A missing or empty file starts a new
  /// series. Collective over comm; throws std::runtime_error on every rank
  /// when the file's header is not the one these columns give.
  static ProbeSeries resume(std::string path, std::vector<std::string> columnNames, double sampleInterval,
                            double restartTime, Teuchos::RCP<const Comm> comm = Teuchos::null);

  ProbeSeries(ProbeSeries&&) = default;
  ProbeSeries& operator=(ProbeSeries&&) = default;

  const std::string& path() const { return path_; }
  const std::vector<std::string>& columnNames() const { return names_; }
  double sampleInterval() const { return interval_; }
  /// Whether a sample is due at this time.
  bool due(double time) const;
  /// The time from which the next sample is due (meaningless before the first row).
  double nextSampleTime() const { return next_; }

  /// Appends the row "time, values..." (one value per column; read on the
  /// writing rank only) and schedules the next sample. Throws
  /// std::runtime_error on every rank when the write failed.
  void record(double time, const std::vector<double>& values);

  /// The header line, without its line break.
  static std::string header(const std::vector<std::string>& columnNames);

 private:
  struct Resumed {};
  ProbeSeries(Resumed, std::string path, std::vector<std::string> columnNames, double sampleInterval,
              Teuchos::RCP<const Comm> comm);
  void startFile();
  /// startFile() on the writer; throws on every rank when it failed.
  void startFileOnAllRanks();
  /// Writes and flushes `text`; on failure cuts the file back and throws.
  void append(const std::string& text);
  void schedule(double recordedTime);

  std::string path_;
  std::vector<std::string> names_;
  double interval_;
  Teuchos::RCP<const Comm> comm_;
  bool writer_;
  std::ofstream out_;
  std::uintmax_t written_ = 0;  // bytes of whole lines in the file
  bool started_ = false;        // whether the series has a row, and so a grid origin
  double origin_ = 0.0;         // t_0
  double next_ = 0.0;
};

}  // namespace nami
