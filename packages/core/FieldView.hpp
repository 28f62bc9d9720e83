#pragma once
// Raw, column-major access to one field's values on this rank: owned
// particles first (0 .. numOwned-1), then ghosts. What neighbour loops use.
#include <cstddef>

namespace nami {

template <class T>
struct BasicFieldView {
  T* data = nullptr;
  std::size_t stride = 0;  ///< distance between components (>= number of local particles)
  int components = 0;

  T& operator()(int i, int c = 0) const { return data[i + c * stride]; }
  T* component(int c) const { return data + c * stride; }
};

using FieldView = BasicFieldView<double>;
using ConstFieldView = BasicFieldView<const double>;

}  // namespace nami
