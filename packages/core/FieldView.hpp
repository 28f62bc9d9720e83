#pragma once
// Raw, column-major access to one field's values on this rank: owned
// particles first (0 .. numOwned-1), then ghosts. What neighbour loops use.
#include <cstddef>
#include <type_traits>

namespace nami {

template <class T>
struct BasicFieldView {
  T* data = nullptr;
  std::size_t stride = 0;  ///< distance between components (>= number of local particles)
  int components = 0;

  BasicFieldView() = default;
  BasicFieldView(T* d, std::size_t s, int c) : data(d), stride(s), components(c) {}
  /// A writable view converts to a read-only one.
  template <class U, class = std::enable_if_t<std::is_same_v<const U, T> && !std::is_same_v<U, T>>>
  BasicFieldView(const BasicFieldView<U>& other) : data(other.data), stride(other.stride), components(other.components)
  {
  }

  T& operator()(int i, int c = 0) const { return data[i + c * stride]; }
  T* component(int c) const { return data + c * stride; }
};

using FieldView = BasicFieldView<double>;
using ConstFieldView = BasicFieldView<const double>;

}  // namespace nami
