#include "terrain/TextNumbers.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "terrain/RasterError.hpp"

namespace nami {

namespace {
bool parse(const std::string& word, double& value)
{
  char* end = nullptr;
  errno = 0;
  value = std::strtod(word.c_str(), &end);
  return end != word.c_str() && *end == '\0' && errno != ERANGE;
}
}  // namespace

TextNumbers::TextNumbers(const std::string& path) : path_(path), in_(path)
{
  if (!in_) throw RasterError("cannot open '" + path + "' (no such file, or not readable)");
}

bool TextNumbers::nextLine()
{
  if (!std::getline(in_, text_)) return false;
  ++line_;
  words_.clear();
  std::size_t k = 0;
  while (true) {
    k = text_.find_first_not_of(" \t\r,", k);
    if (k == std::string::npos) break;
    const std::size_t end = text_.find_first_of(" \t\r,", k);
    words_.push_back(text_.substr(k, end == std::string::npos ? std::string::npos : end - k));
    if (end == std::string::npos) break;
    k = end;
  }
  return true;
}

bool TextNumbers::isNumber(std::size_t k) const
{
  double v = 0.0;
  return k < words_.size() && parse(words_[k], v);
}

double TextNumbers::number(std::size_t k, const std::string& accepted) const
{
  double v = 0.0;
  if (k >= words_.size() || !parse(words_[k], v))
    throw RasterError(where() + (k < words_.size() ? "'" + words_[k] + "' is not a number" : "a number is missing") +
                      accepted);
  return v;
}

std::string TextNumbers::where() const
{
  return "'" + path_ + "', line " + std::to_string(line_) + ": ";
}

}  // namespace nami
