#pragma once
// Closed triangle meshes for structures of any shape: binary and ASCII STL
// and Wavefront OBJ, read into shared vertices (STL repeats a vertex in
// every facet; equal coordinates are merged) and checked to enclose a
// volume: every edge belongs to exactly two triangles that run it in
// opposite directions. Triangles are oriented outwards on return.
//
// VerticalSections answers the question a column lattice asks of a solid:
// where along the vertical line through a horizontal point the line is
// inside. Each triangle not parallel to the vertical is an entry (facing
// down) or an exit (facing up); a point on an edge or a vertex shared by
// triangles of one layer counts for exactly one of them (the top-left rule
// of rasterisers, evaluated the same way for both triangles of an edge), so
// lattice columns through edges and vertices see the same solid as the
// others.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace nami {

/// A mesh file that cannot be used: missing, malformed (the message names
/// the line or facet), or not a closed surface (the message names an edge).
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using SpacePoint = std::array<double, 3>;

struct TriangleMesh {
  std::vector<SpacePoint> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise seen from outside
  SpacePoint lower{}, upper{};                          ///< bounding box of the vertices

  /// Enclosed volume (positive for outward triangles).
  double volume() const;
};

/// "Auto" picks STL for .stl and OBJ for .obj (any case); "STL" tells binary
/// from ASCII by the file size a binary file's triangle count implies.
/// Throws MeshError for a file that cannot be opened, an unknown extension
/// with Auto, a malformed or truncated file, a face with an index out of
/// range, no triangle, and a surface that is not closed: an edge of one
/// triangle only (a hole), of more than two (surfaces meeting along a
/// line), or run the same way by both its triangles (inconsistent
/// orientation); or that encloses no volume. Triangles whose corners
/// coincide are dropped. The triangles of a mesh whose volume comes out
/// negative (wound inwards) are turned round.
TriangleMesh readTriangleMesh(const std::string& path, const std::string& format = "Auto");

/// The formats accepted by readTriangleMesh, for parameter documentation.
inline const std::array<const char*, 3> meshFormats{"Auto", "STL", "OBJ"};

class VerticalSections {
 public:
  /// Keeps the triangles whose horizontal extent meets [lower, upper] (x, y),
  /// binned on cells of about `cell` for lookup.
  VerticalSections(const TriangleMesh& mesh, const std::array<double, 2>& lower, const std::array<double, 2>& upper,
                   double cell);

  /// Where the vertical line through (x, y) is inside the mesh: disjoint
  /// half-open intervals [enter, leave) of z, increasing; empty outside.
  std::vector<std::pair<double, double>> inside(double x, double y) const;

 private:
  struct Face {
    std::array<SpacePoint, 3> corner;  ///< counter-clockwise in the horizontal projection
    bool exit = false;                 ///< faces up: the line leaves the solid through it
  };
  std::vector<Face> faces_;
  std::array<double, 2> lower_{};
  double cell_ = 1.0;
  long long nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_, members_;  ///< faces of bin b: members_[start_[b] .. start_[b + 1])
};

}  // namespace nami
