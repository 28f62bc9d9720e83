#include "boundaries/TableFile.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace nami {

std::vector<std::vector<double>> readTableColumns(const std::string& path, int minColumns, int maxColumns,
                                                  const std::string& columnNames)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  const std::string expected =
      minColumns == maxColumns
          ? std::to_string(minColumns) + " numbers (" + columnNames + ")"
          : std::to_string(minColumns) + " to " + std::to_string(maxColumns) + " numbers (" + columnNames + ")";
  std::vector<std::vector<double>> columns;
  std::string line;
  int number = 0;
  bool headerSeen = false;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank
    std::istringstream row(line);
    std::vector<double> values;
    std::string word;
    // A first line whose first word is no number is a header (benchmark files
    // come with "time(s) water surface(m)"), skipped.
    if (columns.empty() && !headerSeen) {
      std::istringstream first(line);
      first >> word;
      char* end = nullptr;
      std::strtod(word.c_str(), &end);
      headerSeen = true;
      if (end == word.c_str()) continue;
    }
    while (row >> word) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(word, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != word.size())
        throw std::runtime_error("'" + path + "' line " + std::to_string(number) + ": '" + word +
                                 "' is not a number; expected " + expected);
      values.push_back(v);
    }
    const int n = static_cast<int>(values.size());
    if (n < minColumns || n > maxColumns || (!columns.empty() && n != static_cast<int>(columns.size())))
      throw std::runtime_error("'" + path + "' line " + std::to_string(number) + ": " + std::to_string(n) +
                               " number(s); expected " + expected +
                               (columns.empty() ? "" : ", as many on every row as on the first"));
    if (columns.empty()) columns.resize(n);
    for (int c = 0; c < n; ++c) columns[c].push_back(values[c]);
  }
  if (columns.empty()) throw std::runtime_error("'" + path + "' holds no row; expected rows of " + expected);
  return columns;
}

}  // namespace nami
