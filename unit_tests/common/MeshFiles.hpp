#pragma once
// Closed triangle meshes for tests: a box's triangles and the STL files
// (binary and ASCII) that hold them, as an exporter writes them.
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace nami::testing {

using MeshPoint = std::array<double, 3>;
using MeshTriangle = std::array<MeshPoint, 3>;

/// The box [lo, hi] as 12 triangles, counter-clockwise seen from outside.
inline std::vector<MeshTriangle> boxTriangles(const MeshPoint& lo, const MeshPoint& hi)
{
  auto c = [&](int i, int j, int k) { return MeshPoint{i ? hi[0] : lo[0], j ? hi[1] : lo[1], k ? hi[2] : lo[2]}; };
  const int quads[6][4][3] = {
      {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
      {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
      {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
  std::vector<MeshTriangle> t;
  for (const auto& q : quads) {
    const MeshPoint a = c(q[0][0], q[0][1], q[0][2]), b = c(q[1][0], q[1][1], q[1][2]),
                    d = c(q[2][0], q[2][1], q[2][2]), e = c(q[3][0], q[3][1], q[3][2]);
    t.push_back({a, b, d});
    t.push_back({a, d, e});
  }
  return t;
}

/// Binary STL: an 80-byte header, the count, 50 bytes a triangle (4-byte floats).
inline void writeBinaryStl(const std::string& path, const std::vector<MeshTriangle>& triangles, const char* header = "")
{
  std::ofstream out(path, std::ios::binary);
  char head[80] = {};
  std::strncpy(head, header, 79);
  out.write(head, 80);
  const auto count = static_cast<std::uint32_t>(triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : triangles) {
    float record[12] = {};  // the normal (left zero), then the corners
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) record[3 + 3 * v + a] = static_cast<float>(t[v][a]);
    out.write(reinterpret_cast<const char*>(record), 48);
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

/// ASCII STL with 17 significant digits.
inline void writeAsciiStl(const std::string& path, const std::vector<MeshTriangle>& triangles)
{
  std::ofstream out(path);
  out.precision(17);
  out << "solid test\n";
  for (const auto& t : triangles) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (const auto& p : t) out << "      vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid test\n";
}

}  // namespace nami::testing
