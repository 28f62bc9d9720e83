// Closed triangle meshes: the same cube read from binary STL, ASCII STL and
// OBJ (quads, slashed corners, negative indices) with its corners merged,
// its volume and an inward-wound copy turned round; the vertical sections
// against the shapes' analytic sections: an octahedron sampled on lines
// through its edges and apexes, a cube triangulated on a fine grid sampled
// on every vertex and edge of it, a hollow cube, and two boxes that touch.
// Bad files are refused with the reason named: holes, edges of three
// triangles, turned triangles, no volume, malformed and truncated files.
// Each rank reads its own copy.
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "common/MeshFiles.hpp"
#include "structures/TriangleMesh.hpp"

namespace {
using namespace nami;
using Triangle = std::array<SpacePoint, 3>;

// The files written here, removed at exit.
struct WrittenFiles {
  std::vector<std::string> paths;
  ~WrittenFiles()
  {
    for (const auto& p : paths) std::remove(p.c_str());
  }
} written;

std::string fileName(const std::string& name)
{
  written.paths.push_back("mesh_" + std::to_string(Teuchos::DefaultComm<int>::getComm()->getRank()) + "_" + name);
  return written.paths.back();
}

std::string writeText(const std::string& name, const std::string& text)
{
  const std::string path = fileName(name);
  std::ofstream(path) << text;
  return path;
}

std::string writeAsciiStl(const std::string& name, const std::vector<Triangle>& triangles)
{
  const std::string path = fileName(name);
  testing::writeAsciiStl(path, triangles);
  return path;
}

std::string writeBinaryStl(const std::string& name, const std::vector<Triangle>& triangles, const char* header = "")
{
  const std::string path = fileName(name);
  testing::writeBinaryStl(path, triangles, header);
  return path;
}

std::vector<Triangle> box(const SpacePoint& lo, const SpacePoint& hi)
{
  return testing::boxTriangles(lo, hi);
}

std::vector<Triangle> turned(std::vector<Triangle> t)
{
  for (auto& x : t) std::swap(x[1], x[2]);
  return t;
}

// The unit cube with each face cut into n x n squares, each split along a
// diagonal: a line through the top's diagonals misses the bottom's.
std::vector<Triangle> finelyCutCube(int n)
{
  std::vector<Triangle> t;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          auto p = [&](int a, int b) {
            SpacePoint q{};
            q[axis] = side;
            q[u] = static_cast<double>(a) / n;
            q[v] = static_cast<double>(b) / n;
            return q;
          };
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis. The
          // far faces are split along one diagonal, the near ones along the other.
          Triangle a{p(i, j), p(i + 1, j), p(i + 1, j + 1)}, b{p(i, j), p(i + 1, j + 1), p(i, j + 1)};
          if (side == 0) {
            a = {p(i, j), p(i + 1, j), p(i, j + 1)};
            b = {p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)};
            std::swap(a[1], a[2]);
            std::swap(b[1], b[2]);
          }
          t.push_back(a);
          t.push_back(b);
        }
  return t;
}

// |x| + |y| + |z| <= r.
std::vector<Triangle> octahedron(double r)
{
  std::vector<Triangle> t;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2) {
        Triangle f{SpacePoint{sx * r, 0, 0}, SpacePoint{0, sy * r, 0}, SpacePoint{0, 0, sz * r}};
        if (sx * sy * sz < 0) std::swap(f[1], f[2]);
        t.push_back(f);
      }
  return t;
}

std::string meshError(const std::string& path)
{
  try {
    readTriangleMesh(path);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

bool mentions(const std::string& message, const std::string& part)
{
  return message.find(part) != std::string::npos;
}

TEUCHOS_UNIT_TEST(TriangleMesh, TheSameCubeFromEveryFormat)
{
  const auto cube = box({1, 2, 3}, {2, 4, 7});
  const std::string obj =
      "# the same box from quads, with texture and normal indices and relative corners\n"
      "mtllib box.mtl\no box\n"
      "v 1 2 3\nv 2 2 3\nv 2 4 3\nv 1 4 3\nv 1 2 7\nv 2 2 7\nv 2 4 7\nv 1 4 7\nvt 0 0\nvn 0 0 1\n"
      "f 1/1/1 4/1/1 3/1/1 2/1/1\nf 5//1 6//1 7//1 8//1\nf 1 2 6 5\nf 4 8 7 3\nf -8 -4 -1 -5\nf 2 3 7 6\n";
  const std::vector<std::string> files = {writeBinaryStl("cube.stl", cube), writeAsciiStl("cube_ascii.STL", cube),
                                          writeText("cube.obj", obj),
                                          writeBinaryStl("cube_solid_header.stl", cube, "solid but binary")};
  for (const auto& file : files) {
    out << file << "\n";
    const TriangleMesh mesh = readTriangleMesh(file);
    TEST_EQUALITY(mesh.vertices.size(), 8u);
    TEST_EQUALITY(mesh.triangles.size(), 12u);
    TEST_FLOATING_EQUALITY(mesh.volume(), 8.0, 1e-12);
    TEST_ASSERT(mesh.lower == (SpacePoint{1, 2, 3}));
    TEST_ASSERT(mesh.upper == (SpacePoint{2, 4, 7}));
  }
  const TriangleMesh inward = readTriangleMesh(writeAsciiStl("inward.stl", turned(cube)));
  TEST_FLOATING_EQUALITY(inward.volume(), 8.0, 1e-12);
  const VerticalSections s(inward, {1, 2}, {2, 4}, 0.1);
  const auto in = s.inside(1.3, 2.9);
  TEST_EQUALITY(in.size(), 1u);
  if (in.size() == 1) {
    TEST_EQUALITY(in[0].first, 3.0);
    TEST_EQUALITY(in[0].second, 7.0);
  }
}

TEUCHOS_UNIT_TEST(TriangleMesh, OctahedronSectionsThroughEdgesAndApexes)
{
  const double r = 1.0;
  const TriangleMesh mesh = readTriangleMesh(writeBinaryStl("octahedron.stl", octahedron(r)));
  TEST_FLOATING_EQUALITY(mesh.volume(), 4.0 / 3.0, 1e-12);
  const VerticalSections s(mesh, {-1, -1}, {1, 1}, 0.07);
  int checked = 0;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {  // x = 0 and y = 0 are the projections of 4 edges; (0, 0) of both apexes
      const double x = 0.1 * i, y = 0.1 * j, half = r - std::abs(x) - std::abs(y);
      const auto in = s.inside(x, y);
      if (half <= 1e-12) {
        TEST_EQUALITY(in.size(), 0u);
        continue;
      }
      TEST_EQUALITY(in.size(), 1u);
      if (in.size() != 1) continue;
      TEST_FLOATING_EQUALITY(in[0].first, -half, 1e-9);
      TEST_FLOATING_EQUALITY(in[0].second, half, 1e-9);
      ++checked;
    }
  TEST_EQUALITY(checked, 181);  // the points with |i| + |j| <= 9: 2 x 9 x 10 + 1
}

TEUCHOS_UNIT_TEST(TriangleMesh, FinelyCutCubeOnEveryVertexAndEdge)
{
  const int n = 4;
  auto cubes = finelyCutCube(n);
  for (const auto& t : box({0, 0, 2}, {1, 1.2, 3})) cubes.push_back(t);  // a box above, with its own diagonals
  const TriangleMesh mesh = readTriangleMesh(writeAsciiStl("fine_cube.stl", cubes));
  TEST_EQUALITY(mesh.vertices.size(), static_cast<std::size_t>(6 * n * n + 2 + 8));
  TEST_FLOATING_EQUALITY(mesh.volume(), 1.0 + 1.2, 1e-12);
  const VerticalSections s(mesh, {0, 0}, {1, 1.3}, 0.3);
  for (int i = 1; i < 4 * n; ++i)
    for (int j = 1; j < 4 * n; ++j) {  // steps of a quarter square: vertices, edges, diagonals, interiors
      // A point counted twice or not at all on a face of the cube would lose or merge the box above.
      const auto in = s.inside(static_cast<double>(i) / (4 * n), static_cast<double>(j) / (4 * n));
      TEST_EQUALITY(in.size(), 2u);
      if (in.size() != 2) continue;
      TEST_ASSERT(in[0] == (std::pair<double, double>(0.0, 1.0)));
      TEST_ASSERT(in[1] == (std::pair<double, double>(2.0, 3.0)));
    }
  TEST_EQUALITY(s.inside(-0.01, 0.5).size(), 0u);
  TEST_EQUALITY(s.inside(0.5, 1.01).size(), 1u);  // the box above only
  TEST_EQUALITY(s.inside(0.5, 1.25).size(), 0u);
}

TEUCHOS_UNIT_TEST(TriangleMesh, HollowAndTouchingSolids)
{
  auto hollow = box({0, 0, 0}, {1, 1, 1});
  for (const auto& t : turned(box({0.25, 0.25, 0.25}, {0.75, 0.75, 0.75}))) hollow.push_back(t);
  const TriangleMesh shell = readTriangleMesh(writeBinaryStl("hollow.stl", hollow));
  TEST_FLOATING_EQUALITY(shell.volume(), 1.0 - 0.125, 1e-12);
  const auto in = VerticalSections(shell, {0, 0}, {1, 1}, 0.1).inside(0.5, 0.4);
  TEST_EQUALITY(in.size(), 2u);
  if (in.size() == 2) {
    TEST_ASSERT(in[0] == (std::pair<double, double>(0.0, 0.25)));
    TEST_ASSERT(in[1] == (std::pair<double, double>(0.75, 1.0)));
  }
  auto stack = box({0, 0, 0}, {1, 1, 1});
  for (const auto& t : box({0.2, 0.2, 1}, {0.8, 0.8, 2})) stack.push_back(t);
  // A smaller box standing on the first, sharing no vertex with it: two closed shells that touch.
  const TriangleMesh two = readTriangleMesh(writeBinaryStl("stack.stl", stack));
  const auto joined = VerticalSections(two, {0, 0}, {1, 1}, 0.1).inside(0.3, 0.6);
  TEST_EQUALITY(joined.size(), 1u);
  if (joined.size() == 1) TEST_ASSERT(joined[0] == (std::pair<double, double>(0.0, 2.0)));
}

TEUCHOS_UNIT_TEST(TriangleMesh, BadFilesAreRefusedWithTheReason)
{
  auto cube = box({0, 0, 0}, {1, 1, 1});
  TEST_ASSERT(mentions(meshError("no_such_mesh.stl"), "cannot open 'no_such_mesh.stl'"));
  TEST_ASSERT(mentions(meshError(writeText("cube.ply", "ply\n")), "neither the extension .stl nor .obj"));

  auto open = cube;
  open.pop_back();
  open.pop_back();  // the +z face's two triangles... or whichever face came last: a square hole
  const std::string hole = meshError(writeBinaryStl("open.stl", open));
  out << hole << "\n";
  TEST_ASSERT(mentions(hole, "is not a closed surface: 4 edges belong to one triangle only"));

  auto fin = cube;  // a triangle hanging from an edge of the cube, closed into a flat double sheet
  fin.push_back({SpacePoint{0, 0, 0}, SpacePoint{1, 0, 0}, SpacePoint{0.5, -1, 0}});
  fin.push_back({SpacePoint{1, 0, 0}, SpacePoint{0, 0, 0}, SpacePoint{0.5, -1, 0}});
  const std::string three = meshError(writeBinaryStl("fin.stl", fin));
  out << three << "\n";
  TEST_ASSERT(mentions(three, "1 edges belong to more than two triangles, e.g. (0, 0, 0) - (1, 0, 0)"));

  auto flipped = cube;
  std::swap(flipped[3][1], flipped[3][2]);
  const std::string turn = meshError(writeAsciiStl("flipped.stl", flipped));
  out << turn << "\n";
  TEST_ASSERT(mentions(turn, "inconsistent orientation"));

  const Triangle sheet{SpacePoint{0, 0, 0}, SpacePoint{1, 0, 0}, SpacePoint{0, 1, 0}};
  const std::string flat = meshError(writeBinaryStl("flat.stl", {sheet, turned({sheet})[0]}));
  TEST_ASSERT(mentions(flat, "encloses no volume"));

  const std::string four = meshError(
      writeText("quad.stl",
                "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 "
                "0\nendloop\nendfacet\nendsolid q\n"));
  TEST_ASSERT(mentions(four, "line 8: facet 0 has 4 vertices; accepted: 3"));
  TEST_ASSERT(
      mentions(meshError(writeText("bad_number.stl", "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1.0e\n")),
               "line 4: '1.0e' is not a finite number"));
  TEST_ASSERT(mentions(meshError(writeText("keyword.stl", "solid q\nfacet normal 0 0 1\nloop\n")),
                       "line 3: 'loop' is not an ASCII STL keyword"));
  TEST_ASSERT(mentions(meshError(writeText("cut.stl", "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n")),
                       "ends inside facet 0"));
  std::string truncated = writeBinaryStl("truncated.stl", cube);
  {
    std::ifstream in(truncated, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() - 7);
  }
  TEST_ASSERT(mentions(meshError(truncated), "neither binary STL"));
  TEST_ASSERT(mentions(meshError(writeText("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")),
                       "line 4: face corner 9 names no vertex (the file has 3)"));
  TEST_ASSERT(mentions(meshError(writeText("short.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n")),
                       "line 3: a face needs at least 3 corners, found 2"));
  TEST_ASSERT(mentions(meshError(writeText("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")),
                       "face corner '0' is not a vertex index"));
  TEST_ASSERT(mentions(meshError(writeText("empty.obj", "# nothing\n")), "holds no triangle"));
}

}  // namespace
