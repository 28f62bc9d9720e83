#pragma once
// Basic types shared by every package, and the one place that lists the
// spatial dimensions Nami is built for.
#include <array>
#include <cstdint>

namespace nami {

using Real = double;
using GlobalId = long long;  // Tpetra global ordinal (the one Debian's Trilinos instantiates)
using LocalIndex = int;      // Tpetra local ordinal

template <int Dim>
using Point = std::array<double, Dim>;

}  // namespace nami

// Explicit instantiation of a class template for every supported dimension.
// Used once, at the end of the .cpp file that defines the template.
#define NAMI_INSTANTIATE_FOR_DIMENSIONS(Template) \
  template class Template<2>;                     \
  template class Template<3>;
