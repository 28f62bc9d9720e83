#include "probes/ProbeSeries.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <Teuchos_CommHelpers.hpp>

#include "core/AgreedError.hpp"

namespace nami {

namespace {
// Shortest decimal form that parses back to the same double.
void appendNumber(std::string& line, double value)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  line.append(buffer, result.ptr);
}

std::ofstream openFile(const std::string& path, std::ios::openmode mode)
{
  errno = 0;
  std::ofstream out(path, mode);
  if (!out)
    throw std::runtime_error("probe series: cannot open \"" + path + "\" for writing" +
                             (errno ? std::string(": ") + std::strerror(errno) : std::string()));
  return out;
}

struct KeptRows {
  bool any = false;
  double first = 0.0;  // time of the first kept row
  double last = 0.0;   // latest time kept
};

// Cuts the file at `path` down to its header and the rows with time <= until,
// replacing it atomically. A missing or empty file, or one with no such row,
// is left alone (the caller starts afresh).
KeptRows truncateAfter(const std::string& path, const std::string& header, double until)
{
  std::string text;
  if (std::ifstream in{path, std::ios::binary}) {
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  KeptRows kept;
  const std::size_t headerEnd = text.find('\n');
  if (headerEnd == std::string::npos) return kept;
  if (text.compare(0, headerEnd, header) != 0)
    throw std::runtime_error("probe series: \"" + path + "\" does not start with the header \"" + header +
                             "\"; not resuming it");
  std::string rows = text.substr(0, headerEnd + 1);
  // Only lines ended by a line break count: a last line without one was cut off mid-write.
  for (std::size_t begin = headerEnd + 1, end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
    const std::string line = text.substr(begin, end - begin);
    char* parsed = nullptr;
    const double time = std::strtod(line.c_str(), &parsed);
    if (parsed == line.c_str() || !(time <= until)) continue;
    rows += line + '\n';
    kept.first = kept.any ? kept.first : time;
    kept.last = kept.any ? std::max(kept.last, time) : time;
    kept.any = true;
  }
  if (!kept.any) return kept;

  const std::string temporary = path + ".tmp";
  {
    std::ofstream out = openFile(temporary, std::ios::out | std::ios::trunc | std::ios::binary);
    errno = 0;
    out << rows << std::flush;
    if (!out)
      throw std::runtime_error("probe series: cannot write \"" + temporary + "\"" +
                               (errno ? std::string(": ") + std::strerror(errno) : std::string()));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    throw std::runtime_error("probe series: cannot replace \"" + path + "\" by \"" + temporary + "\"");
  return kept;
}
}  // namespace

std::string ProbeSeries::header(const std::vector<std::string>& columnNames)
{
  std::string line = "# time[s]";
  for (const auto& name : columnNames) line += ", " + name;
  return line;
}

ProbeSeries::ProbeSeries(Resumed, std::string path, std::vector<std::string> columnNames, double sampleInterval,
                         Teuchos::RCP<const Comm> comm)
    : path_(std::move(path)),
      names_(std::move(columnNames)),
      interval_(sampleInterval),
      comm_(std::move(comm)),
      writer_(comm_.is_null() || comm_->getRank() == 0)
{
  if (!(interval_ >= 0.0) || !std::isfinite(interval_))
    throw std::invalid_argument("probe series \"" + path_ + "\": the sample interval must be finite and >= 0");
  for (const auto& name : names_)
    if (name.find_first_of(",\r\n") != std::string::npos)
      throw std::invalid_argument("probe series \"" + path_ + "\": column name \"" + name +
                                  "\" contains a comma or line break");
}

ProbeSeries::ProbeSeries(std::string path, std::vector<std::string> columnNames, double sampleInterval,
                         Teuchos::RCP<const Comm> comm)
    : ProbeSeries(Resumed{}, std::move(path), std::move(columnNames), sampleInterval, std::move(comm))
{
  startFileOnAllRanks();
}

void ProbeSeries::startFileOnAllRanks()
{
  std::string error;
  try {
    startFile();
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (!comm_.is_null()) error = agreedError(*comm_, error);
  if (!error.empty()) throw std::runtime_error(error);
}

void ProbeSeries::startFile()
{
  if (!writer_) return;
  out_ = openFile(path_, std::ios::out | std::ios::trunc);
  written_ = 0;
  append(header(names_) + '\n');
}

void ProbeSeries::append(const std::string& text)
{
  errno = 0;
  out_ << text << std::flush;
  if (out_) {
    written_ += text.size();
    return;
  }
  // A full disk may have taken part of the text: cut the file back to its
  // last whole line, so that it ends as the last good sample left it.
  const std::string reason = errno ? std::strerror(errno) : "the stream failed";
  out_.close();
  std::error_code ignored;
  if (std::filesystem::is_regular_file(path_, ignored)) std::filesystem::resize_file(path_, written_, ignored);
  throw std::runtime_error("probe series: cannot write to \"" + path_ + "\": " + reason);
}

ProbeSeries ProbeSeries::resume(std::string path, std::vector<std::string> columnNames, double sampleInterval,
                                double restartTime, Teuchos::RCP<const Comm> comm)
{
  ProbeSeries series(Resumed{}, std::move(path), std::move(columnNames), sampleInterval, std::move(comm));
  // What rank 0 found, for every rank: resumed (1) or new (0), origin, last kept time.
  // A failure is shared before anyone throws, so that no rank waits for the others forever.
  double found[3] = {0.0, 0.0, 0.0};
  std::string error;
  if (series.writer_) {
    try {
      const KeptRows kept = truncateAfter(series.path_, header(series.names_), restartTime);
      if (kept.any) {
        series.out_ = openFile(series.path_, std::ios::out | std::ios::app);
        series.written_ = std::filesystem::file_size(series.path_);
      }
      found[0] = kept.any ? 1.0 : 0.0;
      found[1] = kept.first;
      found[2] = kept.last;
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (!series.comm_.is_null()) {
    error = agreedError(*series.comm_, error);
    if (error.empty()) Teuchos::broadcast(*series.comm_, 0, 3, found);
  }
  if (!error.empty()) throw std::runtime_error(error);
  if (found[0] == 1.0) {
    series.started_ = true;
    series.origin_ = found[1];
    series.schedule(found[2]);
  } else {
    series.startFileOnAllRanks();
  }
  return series;
}

bool ProbeSeries::due(double time) const
{
  return !started_ || interval_ == 0.0 || time >= next_;
}

void ProbeSeries::schedule(double recordedTime)
{
  if (interval_ == 0.0) {
    next_ = recordedTime;
    return;
  }
  // The first n with origin + n interval > recordedTime; the estimate is
  // corrected against the very expression that defines the grid.
  double n = std::floor((recordedTime - origin_) / interval_) + 1.0;
  while (origin_ + (n - 1.0) * interval_ > recordedTime) n -= 1.0;
  while (origin_ + n * interval_ <= recordedTime) n += 1.0;
  next_ = origin_ + n * interval_;
}

void ProbeSeries::record(double time, const std::vector<double>& values)
{
  if (!started_) {
    started_ = true;
    origin_ = time;
  }
  schedule(time);
  std::string error;
  if (writer_) {
    if (values.size() != names_.size())
      throw std::invalid_argument("probe series \"" + path_ + "\": " + std::to_string(values.size()) + " values for " +
                                  std::to_string(names_.size()) + " columns");
    std::string line;
    appendNumber(line, time);
    for (double v : values) {
      line += ", ";
      appendNumber(line, v);
    }
    line += '\n';
    try {
      append(line);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (!comm_.is_null()) error = agreedError(*comm_, error);
  if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace nami
