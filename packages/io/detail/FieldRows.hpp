#pragma once
// Conversion between a field's column-major view and the row-major rows
// (particle x component) that HDF5 datasets hold (internal).
#include <cstddef>
#include <vector>

#include "core/FieldView.hpp"

namespace nami::detail {

/// Rows 0 .. numOwned-1 of the field, `columns` values each: the field's
/// components, then zeros (a 2D vector padded to x, y, z for visualisation).
inline std::vector<double> ownedRows(const ConstFieldView& f, int numOwned, int columns)
{
  std::vector<double> rows(static_cast<std::size_t>(numOwned) * columns, 0.0);
  for (int c = 0; c < f.components && c < columns; ++c)
    for (int i = 0; i < numOwned; ++i) rows[static_cast<std::size_t>(i) * columns + c] = f(i, c);
  return rows;
}

inline std::vector<double> ownedRows(const ConstFieldView& f, int numOwned)
{
  return ownedRows(f, numOwned, f.components);
}

/// The inverse of ownedRows for as many columns as the field has components.
inline void setOwnedRows(const FieldView& f, const std::vector<double>& rows, int numOwned)
{
  for (int c = 0; c < f.components; ++c)
    for (int i = 0; i < numOwned; ++i) f(i, c) = rows[static_cast<std::size_t>(i) * f.components + c];
}

}  // namespace nami::detail
