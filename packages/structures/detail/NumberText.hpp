#pragma once
// A number as a message shows it (the shortest form ostream gives), for the
// errors of the footprint and mesh readers.
#include <sstream>
#include <string>

namespace nami::detail {

inline std::string numberText(double x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace nami::detail
