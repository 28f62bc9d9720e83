#pragma once
// Line-by-line reading of whitespace-separated numbers for the text raster
// readers, with the line number for their messages.
#include <fstream>
#include <string>
#include <vector>

namespace nami {

class TextNumbers {
 public:
  /// Throws RasterError when the file cannot be opened.
  explicit TextNumbers(const std::string& path);

  /// Reads the next line into words(); false at the end of the file.
  bool nextLine();
  long long lineNumber() const { return line_; }
  const std::vector<std::string>& words() const { return words_; }
  /// Word k of the current line as a number; throws RasterError naming the
  /// file, the line and the word when it is not one, followed by `accepted`.
  double number(std::size_t k, const std::string& accepted = "") const;
  /// Whether word k reads as a number.
  bool isNumber(std::size_t k) const;
  /// "'path', line N: " for messages.
  std::string where() const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::string text_;
  std::vector<std::string> words_;
  long long line_ = 0;
};

}  // namespace nami
