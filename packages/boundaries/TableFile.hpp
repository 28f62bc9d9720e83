#pragma once
// A small numeric table in a text file: rows of numbers separated by
// whitespace or commas, '#' starting a comment, blank lines skipped, a first
// line whose first word is not a number taken as a header and skipped; every
// row with the same number of columns, within [minColumns, maxColumns].
#include <string>
#include <vector>

namespace nami {

/// The table's columns (columns[c][row]). Throws std::runtime_error naming
/// the file and the line on a missing file, a malformed row, rows of
/// different widths or no row at all; `columnNames` (e.g. "t X") goes into
/// the message.
std::vector<std::vector<double>> readTableColumns(const std::string& path, int minColumns, int maxColumns,
                                                  const std::string& columnNames);

}  // namespace nami
