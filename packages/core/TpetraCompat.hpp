#pragma once
// Local-size queries whose names changed between Trilinos releases: 13.2
// (Debian bookworm) spells them getNode*, 13.4 and later getLocal* (the old
// names are deprecated there and removed in 14). Every such call in Nami goes
// through here, so moving to a newer Trilinos is this one file.
#include <Trilinos_version.h>

namespace nami::tpetra {

#if TRILINOS_MAJOR_MINOR_VERSION >= 130400
template <class Map>
auto localNumElements(const Map& map)
{
  return map.getLocalNumElements();
}
template <class Map>
auto localElementList(const Map& map)
{
  return map.getLocalElementList();
}
template <class Matrix>
auto localNumRows(const Matrix& matrix)
{
  return matrix.getLocalNumRows();
}
template <class Matrix>
auto localNumEntries(const Matrix& matrix)
{
  return matrix.getLocalNumEntries();
}
#else
template <class Map>
auto localNumElements(const Map& map)
{
  return map.getNodeNumElements();
}
template <class Map>
auto localElementList(const Map& map)
{
  return map.getNodeElementList();
}
template <class Matrix>
auto localNumRows(const Matrix& matrix)
{
  return matrix.getNodeNumRows();
}
template <class Matrix>
auto localNumEntries(const Matrix& matrix)
{
  return matrix.getNodeNumEntries();
}
#endif

}  // namespace nami::tpetra
