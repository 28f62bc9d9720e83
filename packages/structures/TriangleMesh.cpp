#include "structures/TriangleMesh.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "structures/detail/NumberText.hpp"

namespace nami {

namespace {

using detail::numberText;

std::string pointText(const SpacePoint& p)
{
  return "(" + numberText(p[0]) + ", " + numberText(p[1]) + ", " + numberText(p[2]) + ")";
}

std::string lowerCase(std::string s)
{
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> words(const std::string& line)
{
  std::vector<std::string> w;
  std::istringstream is(line);
  for (std::string s; is >> s;) w.push_back(s);
  return w;
}

double numberAt(const std::string& token, const std::string& where)
{
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
    throw MeshError(where + ": '" + token + "' is not a finite number");
  return x;
}

// Corners with the same coordinates become one vertex.
class Welder {
 public:
  std::uint32_t add(const SpacePoint& p)
  {
    const auto [at, inserted] = index_.emplace(p, static_cast<std::uint32_t>(vertices.size()));
    if (inserted) vertices.push_back(p);
    return at->second;
  }
  std::vector<SpacePoint> vertices;

 private:
  struct Hash {
    std::size_t operator()(const SpacePoint& p) const
    {
      std::size_t h = 0;
      for (double x : p) h = h * 1000003u ^ std::hash<double>()(x == 0.0 ? 0.0 : x);  // -0 and +0 alike
      return h;
    }
  };
  std::unordered_map<SpacePoint, std::uint32_t, Hash> index_;
};

struct RawMesh {
  Welder welder;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  void add(const SpacePoint& a, const SpacePoint& b, const SpacePoint& c)
  {
    triangles.push_back({welder.add(a), welder.add(b), welder.add(c)});
  }
};

void readBinaryStl(std::ifstream& in, std::uint32_t count, const std::string& path, RawMesh& mesh)
{
  in.seekg(84);
  char record[50];
  for (std::uint32_t t = 0; t < count; ++t) {
    if (!in.read(record, 50)) throw MeshError("'" + path + "': binary STL ends inside facet " + std::to_string(t));
    std::array<SpacePoint, 3> corner{};
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) {
        float x = 0.0f;  // little-endian IEEE single, as the format has it
        std::memcpy(&x, record + 12 + 12 * v + 4 * a, 4);
        if (!std::isfinite(x))
          throw MeshError("'" + path + "': binary STL facet " + std::to_string(t) + " has a non-finite coordinate");
        corner[static_cast<std::size_t>(v)][static_cast<std::size_t>(a)] = x;
      }
    mesh.add(corner[0], corner[1], corner[2]);
  }
}

void readAsciiStl(std::ifstream& in, const std::string& path, RawMesh& mesh)
{
  std::string line;
  long long number = 0, facet = 0;
  std::vector<SpacePoint> loop;
  bool inLoop = false;
  while (std::getline(in, line)) {
    ++number;
    const auto w = words(line);
    if (w.empty()) continue;
    const std::string key = lowerCase(w[0]);
    const std::string where = "'" + path + "' line " + std::to_string(number);
    if (key == "vertex") {
      if (!inLoop) throw MeshError(where + ": a vertex outside 'outer loop'");
      if (w.size() != 4) throw MeshError(where + ": a vertex needs 3 numbers, found " + std::to_string(w.size() - 1));
      loop.push_back({numberAt(w[1], where), numberAt(w[2], where), numberAt(w[3], where)});
    } else if (key == "outer") {
      inLoop = true;
      loop.clear();
    } else if (key == "endloop") {
      if (loop.size() != 3)
        throw MeshError(where + ": facet " + std::to_string(facet) + " has " + std::to_string(loop.size()) +
                        " vertices; accepted: 3 (a triangle)");
      mesh.add(loop[0], loop[1], loop[2]);
      inLoop = false;
      ++facet;
    } else if (key != "solid" && key != "endsolid" && key != "facet" && key != "endfacet") {
      throw MeshError(where + ": '" + w[0] + "' is not an ASCII STL keyword");
    }
  }
  if (inLoop) throw MeshError("'" + path + "': ASCII STL ends inside facet " + std::to_string(facet));
}

// A face corner "i", "i/t", "i//n" or "i/t/n": 1-based, or negative from the
// last vertex read.
long long objIndex(const std::string& token, long long vertices, const std::string& where)
{
  const std::string head = token.substr(0, token.find('/'));
  char* end = nullptr;
  errno = 0;
  const long long i = std::strtoll(head.c_str(), &end, 10);
  if (head.empty() || *end != '\0' || errno == ERANGE || i == 0)
    throw MeshError(where + ": face corner '" + token + "' is not a vertex index (1-based, or negative)");
  return i > 0 ? i - 1 : vertices + i;
}

void readObj(std::ifstream& in, const std::string& path, RawMesh& mesh)
{
  std::vector<SpacePoint> points;
  std::vector<std::pair<std::vector<long long>, long long>> faces;  // corners and the line
  std::string line;
  long long number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto w = words(line.substr(0, line.find('#')));
    if (w.empty()) continue;
    const std::string where = "'" + path + "' line " + std::to_string(number);
    if (w[0] == "v") {
      if (w.size() < 4 || w.size() > 5)
        throw MeshError(where + ": a vertex needs 3 numbers (and an optional weight), found " +
                        std::to_string(w.size() - 1));
      points.push_back({numberAt(w[1], where), numberAt(w[2], where), numberAt(w[3], where)});
    } else if (w[0] == "f") {
      if (w.size() < 4)
        throw MeshError(where + ": a face needs at least 3 corners, found " + std::to_string(w.size() - 1));
      std::vector<long long> corners;
      for (std::size_t k = 1; k < w.size(); ++k)
        corners.push_back(objIndex(w[k], static_cast<long long>(points.size()), where));
      faces.emplace_back(std::move(corners), number);
    }  // normals, texture coordinates, groups, materials, lines: nothing a solid needs
  }
  for (const auto& [corners, at] : faces)
    for (long long c : corners)
      if (c < 0 || c >= static_cast<long long>(points.size()))
        throw MeshError("'" + path + "' line " + std::to_string(at) + ": face corner " + std::to_string(c + 1) +
                        " names no vertex (the file has " + std::to_string(points.size()) + ")");
  for (const auto& [corners, at] : faces)  // polygons as fans from their first corner
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)
      mesh.add(points[static_cast<std::size_t>(corners[0])], points[static_cast<std::size_t>(corners[k])],
               points[static_cast<std::size_t>(corners[k + 1])]);
}

// Every edge in exactly two triangles that run it in opposite directions.
void requireClosed(const TriangleMesh& mesh, const std::string& path)
{
  struct Uses {
    int forward = 0, backward = 0;  ///< runs from the smaller vertex index to the larger, and back
  };
  std::unordered_map<std::uint64_t, Uses> edges;
  edges.reserve(mesh.triangles.size() * 2);
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t u = t[static_cast<std::size_t>(e)], v = t[static_cast<std::size_t>((e + 1) % 3)];
      Uses& uses = edges[(static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v)];
      (u < v ? uses.forward : uses.backward) += 1;
    }
  long long count[3] = {0, 0, 0};        // edges of one triangle, of more than two, run the same way twice
  std::uint64_t example[3] = {0, 0, 0};  // the smallest such edge key: the same message whatever the hash order
  for (const auto& [key, uses] : edges) {
    const int n = uses.forward + uses.backward;
    const int kind = n == 1 ? 0 : n > 2 ? 1 : uses.forward == 1 ? -1 : 2;
    if (kind < 0) continue;
    if (count[kind]++ == 0 || key < example[kind]) example[kind] = key;
  }
  auto edgeText = [&](std::uint64_t key) {
    return pointText(mesh.vertices[key >> 32]) + " - " + pointText(mesh.vertices[key & 0xffffffffu]);
  };
  const std::string head = "'" + path + "' is not a closed surface: ";
  const std::string accepted = "; accepted: a closed, consistently oriented triangle mesh (watertight)";
  if (count[0] > 0)
    throw MeshError(head + std::to_string(count[0]) + " edges belong to one triangle only (a hole), e.g. " +
                    edgeText(example[0]) + accepted);
  if (count[1] > 0)
    throw MeshError(head + std::to_string(count[1]) + " edges belong to more than two triangles, e.g. " +
                    edgeText(example[1]) + accepted);
  if (count[2] > 0)
    throw MeshError(head + std::to_string(count[2]) +
                    " edges are run the same way by both their triangles (inconsistent orientation), e.g. " +
                    edgeText(example[2]) + accepted);
}

}  // namespace

double TriangleMesh::volume() const
{
  double v = 0.0;
  for (const auto& t : triangles) {  // relative to the lower corner, for rounding
    SpacePoint p[3];
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) p[k][a] = vertices[t[k]][a] - lower[a];
    v += p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) - p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
         p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
  }
  return v / 6.0;
}

TriangleMesh readTriangleMesh(const std::string& path, const std::string& format)
{
  std::string kind = format;
  if (kind == "Auto") {
    const std::string name = lowerCase(path);
    auto endsWith = [&](const std::string& s) {
      return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
    };
    kind = endsWith(".stl") ? "STL" : endsWith(".obj") ? "OBJ" : "";
    if (kind.empty())
      throw MeshError("'" + path + "' has neither the extension .stl nor .obj; accepted with Format = Auto: " +
                      "those, or name the Format (STL or OBJ)");
  }
  if (kind != "STL" && kind != "OBJ") throw MeshError("format '" + format + "'; accepted: Auto, STL or OBJ");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError("cannot open '" + path + "'");
  RawMesh raw;
  if (kind == "OBJ") {
    readObj(in, path, raw);
  } else {
    in.seekg(0, std::ios::end);
    const auto size = static_cast<unsigned long long>(in.tellg());
    in.seekg(0);
    char head[84] = {};
    in.read(head, 84);
    std::uint32_t count = 0;
    std::memcpy(&count, head + 80, 4);
    if (size >= 84 && size == 84ULL + 50ULL * count) {  // binary: its size is what its count says
      readBinaryStl(in, count, path, raw);
    } else {
      const std::string start(head, static_cast<std::size_t>(std::min<unsigned long long>(size, 84)));
      const auto w = words(start);
      if (w.empty() || lowerCase(w[0]) != "solid")
        throw MeshError("'" + path + "' is neither binary STL (its size, " + std::to_string(size) +
                        " bytes, is not 84 + 50 x its triangle count) nor ASCII STL (it does not start with 'solid')");
      in.clear();
      in.seekg(0);
      readAsciiStl(in, path, raw);
    }
  }
  TriangleMesh mesh;
  mesh.vertices = std::move(raw.welder.vertices);
  for (const auto& t : raw.triangles)
    if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) mesh.triangles.push_back(t);
  if (mesh.triangles.empty()) throw MeshError("'" + path + "' holds no triangle");
  mesh.lower = mesh.upper = mesh.vertices[mesh.triangles[0][0]];
  for (const SpacePoint& p : mesh.vertices)
    for (int a = 0; a < 3; ++a) {
      mesh.lower[a] = std::min(mesh.lower[a], p[a]);
      mesh.upper[a] = std::max(mesh.upper[a], p[a]);
    }
  requireClosed(mesh, path);
  double box = 1.0;
  for (int a = 0; a < 3; ++a) box *= mesh.upper[a] - mesh.lower[a];
  const double v = mesh.volume();
  if (!(std::abs(v) > 1e-12 * box))
    throw MeshError("'" + path + "' encloses no volume (" + numberText(v) + "); accepted: a solid");
  if (v < 0.0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

namespace {
// Twice the signed area of (u, v, p) in the horizontal plane, always
// computed from the lexicographically smaller end, so that the two
// triangles of an edge see exactly opposite values.
double edgeSide(const SpacePoint& u, const SpacePoint& v, double x, double y)
{
  const bool swap = v[0] < u[0] || (v[0] == u[0] && v[1] < u[1]);
  const SpacePoint& s = swap ? v : u;
  const SpacePoint& t = swap ? u : v;
  const double e = (t[0] - s[0]) * (y - s[1]) - (t[1] - s[1]) * (x - s[0]);
  return swap ? -e : e;
}

// A point on the edge u -> v (of a counter-clockwise triangle) belongs to
// it when the edge runs down, or along +x: as if the point were moved by
// (1, eps); of an edge's two triangles exactly one qualifies.
bool ownsEdge(const SpacePoint& u, const SpacePoint& v)
{
  const double dy = v[1] - u[1];
  return dy < 0.0 || (dy == 0.0 && v[0] - u[0] > 0.0);
}
}  // namespace

VerticalSections::VerticalSections(const TriangleMesh& mesh, const std::array<double, 2>& lower,
                                   const std::array<double, 2>& upper, double cell)
    : lower_(lower), cell_(cell)
{
  for (const auto& t : mesh.triangles) {
    Face f;
    for (int k = 0; k < 3; ++k) f.corner[k] = mesh.vertices[t[k]];
    const double area = edgeSide(f.corner[0], f.corner[1], f.corner[2][0], f.corner[2][1]);
    if (area == 0.0) continue;  // vertical: the line passes it by
    f.exit = area > 0.0;        // counter-clockwise from above: the outward normal points up
    if (!f.exit) std::swap(f.corner[1], f.corner[2]);
    bool meets = true;
    for (int a = 0; a < 2; ++a) {
      const double lo = std::min({f.corner[0][a], f.corner[1][a], f.corner[2][a]});
      const double hi = std::max({f.corner[0][a], f.corner[1][a], f.corner[2][a]});
      meets = meets && hi >= lower[a] && lo <= upper[a];
    }
    if (meets) faces_.push_back(f);
  }
  // Bins: no more than about 4 per face kept and 2^24 in all, whatever the cell.
  const double wide = std::max(upper[0] - lower[0], 0.0), deep = std::max(upper[1] - lower[1], 0.0);
  const double most = std::min<double>(1 << 24, 4.0 * static_cast<double>(faces_.size()) + 1.0);
  while ((wide / cell_ + 1.0) * (deep / cell_ + 1.0) > most) cell_ *= 2.0;
  nx_ = static_cast<long long>(wide / cell_) + 1;
  ny_ = static_cast<long long>(deep / cell_) + 1;
  auto binRange = [&](const Face& f, int a, long long n) {
    const double lo = std::min({f.corner[0][a], f.corner[1][a], f.corner[2][a]});
    const double hi = std::max({f.corner[0][a], f.corner[1][a], f.corner[2][a]});
    const long long b0 = std::clamp(static_cast<long long>(std::floor((lo - lower_[a]) / cell_)), 0LL, n - 1);
    const long long b1 = std::clamp(static_cast<long long>(std::floor((hi - lower_[a]) / cell_)), 0LL, n - 1);
    return std::make_pair(b0, b1);
  };
  start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    if (pass == 1) members_.resize(start_.back());
    for (std::size_t k = 0; k < faces_.size(); ++k) {
      const auto [i0, i1] = binRange(faces_[k], 0, nx_);
      const auto [j0, j1] = binRange(faces_[k], 1, ny_);
      for (long long j = j0; j <= j1; ++j)
        for (long long i = i0; i <= i1; ++i) {
          const auto b = static_cast<std::size_t>(j * nx_ + i);
          if (pass == 0)
            ++start_[b + 1];
          else
            members_[fill[b]++] = static_cast<std::uint32_t>(k);
        }
    }
    if (pass == 0)
      for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  }
}

std::vector<std::pair<double, double>> VerticalSections::inside(double x, double y) const
{
  std::vector<std::pair<double, double>> intervals;
  const double fi = std::floor((x - lower_[0]) / cell_), fj = std::floor((y - lower_[1]) / cell_);
  if (!(fi >= 0.0 && fj >= 0.0 && fi < static_cast<double>(nx_) && fj < static_cast<double>(ny_))) return intervals;
  const auto b = static_cast<std::size_t>(static_cast<long long>(fj) * nx_ + static_cast<long long>(fi));
  std::vector<std::pair<double, int>> crossings;  // z, and +1 entering / -1 leaving
  for (std::uint32_t m = start_[b]; m < start_[b + 1]; ++m) {
    const Face& f = faces_[members_[m]];
    double w[3];
    bool in = true;
    for (int k = 0; k < 3 && in; ++k) {
      const SpacePoint &u = f.corner[(k + 1) % 3], &v = f.corner[(k + 2) % 3];
      w[k] = edgeSide(u, v, x, y);  // the weight of corner k
      in = w[k] > 0.0 || (w[k] == 0.0 && ownsEdge(u, v));
    }
    if (!in) continue;
    const double sum = w[0] + w[1] + w[2];
    // From the first corner, so that a level face gives its own elevation exactly.
    const double z0 = f.corner[0][2];
    const double z = z0 + (w[1] * (f.corner[1][2] - z0) + w[2] * (f.corner[2][2] - z0)) / sum;
    crossings.emplace_back(z, f.exit ? -1 : +1);
  }
  // Entries first where an exit and an entry meet, so that touching solids join.
  std::sort(crossings.begin(), crossings.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second > b.second);
  });
  int depth = 0;
  double enter = 0.0;
  for (const auto& [z, step] : crossings) {
    if (depth <= 0 && depth + step > 0) enter = z;
    if (depth > 0 && depth + step <= 0 && z > enter) intervals.emplace_back(enter, z);
    depth += step;
  }
  return intervals;
}

}  // namespace nami
