#pragma once
// A raster file that cannot be read as its format: missing, malformed (the
// message names the line), or not a regular grid. The scene turns it into an
// InputError naming its parameter.
#include <stdexcept>
#include <string>

namespace nami {

class RasterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nami
