#include "simulation/RunSummary.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace nami {

namespace {
std::string quoted(const std::string& s)
{
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string number(double v)
{
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

void RunSummary::set(const std::string& key, Value value)
{
  for (auto& [k, v] : entries_)
    if (k == key) {
      v = std::move(value);
      return;
    }
  entries_.emplace_back(key, std::move(value));
}

std::string RunSummary::json() const
{
  std::ostringstream os;
  os << "{\n";
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& [key, value] = entries_[i];
    os << "  " << quoted(key) << ": ";
    if (const auto* d = std::get_if<double>(&value))
      os << number(*d);
    else if (const auto* l = std::get_if<long>(&value))
      os << *l;
    else
      os << quoted(std::get<std::string>(value));
    os << (i + 1 < entries_.size() ? ",\n" : "\n");
  }
  os << "}\n";
  return os.str();
}

void RunSummary::write(const std::string& path) const
{
  const std::string tmp = path + ".tmp";
  {
    errno = 0;
    std::ofstream out(tmp);
    out << json();
    out.close();
    if (!out) {
      const std::string reason = errno ? std::strerror(errno) : "the stream failed";
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("cannot write the run summary '" + tmp + "': " + reason);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

}  // namespace nami
