#include "io/XdmfIndex.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <Teuchos_FileInputSource.hpp>
#include <Teuchos_XMLObject.hpp>

namespace nami {

namespace {
std::string escaped(const std::string& text)
{
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Seventeen digits read back as the same double, so that resumeAfter
// compares exactly the times that were written.
std::string exact(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void writeDataItem(std::ostream& os, const XdmfSnapshot& s, const std::string& dataset, int columns, bool integer)
{
  os << "          <DataItem Dimensions=\"" << s.count << (columns > 1 ? " " + std::to_string(columns) : "")
     << "\" NumberType=\"" << (integer ? "Int" : "Float") << "\" Precision=\"" << (integer ? 8 : s.floatBytes)
     << "\" Format=\"HDF\">" << escaped(s.file) << ":/" << escaped(dataset) << "</DataItem>\n";
}

void writeGrid(std::ostream& os, const XdmfSnapshot& s)
{
  os << "      <Grid Name=\"" << escaped(std::filesystem::path(s.file).stem().string()) << "\" GridType=\"Uniform\">\n"
     << "        <Time Value=\"" << exact(s.time) << "\"/>\n"
     << "        <Information Name=\"step\" Value=\"" << s.step << "\"/>\n"
     << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << s.count << "\" NodesPerElement=\"1\">\n";
  writeDataItem(os, s, "connectivity", 1, true);
  os << "        </Topology>\n"
     << "        <Geometry GeometryType=\"XYZ\">\n";
  writeDataItem(os, s, "position", 3, false);
  os << "        </Geometry>\n";
  for (const XdmfAttribute& a : s.attributes) {
    os << "        <Attribute Name=\"" << escaped(a.name) << "\" AttributeType=\""
       << (a.columns == 1 ? "Scalar" : "Vector") << "\" Center=\"Node\">\n";
    writeDataItem(os, s, a.name, a.columns, a.integer);
    os << "        </Attribute>\n";
  }
  os << "      </Grid>\n";
}

const Teuchos::XMLObject& child(const Teuchos::XMLObject& parent, const std::string& tag)
{
  const int i = parent.findFirstChild(tag);
  if (i < 0) throw std::runtime_error("<" + parent.getTag() + "> has no <" + tag + ">");
  return parent.getChild(i);
}

std::string content(const Teuchos::XMLObject& item)
{
  std::string text;
  for (int i = 0; i < item.numContentLines(); ++i) text += item.getContentLine(i);
  const auto first = text.find_first_not_of(" \t\r\n"), last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

XdmfSnapshot parseGrid(const Teuchos::XMLObject& grid)
{
  XdmfSnapshot s;
  s.time = std::stod(child(grid, "Time").getRequired("Value"));
  s.count = std::stoll(child(grid, "Topology").getRequired("NumberOfElements"));
  for (int i = 0; i < grid.numChildren(); ++i) {
    const Teuchos::XMLObject& c = grid.getChild(i);
    if (c.getTag() == "Information" && c.hasAttribute("Name") && c.getAttribute("Name") == "step")
      s.step = std::stol(c.getRequired("Value"));
    if (c.getTag() != "Attribute") continue;
    const Teuchos::XMLObject& item = child(c, "DataItem");
    const std::string dims = item.getRequired("Dimensions");
    XdmfAttribute a;
    a.name = c.getRequired("Name");
    a.columns = dims.find(' ') == std::string::npos ? 1 : std::stoi(dims.substr(dims.rfind(' ') + 1));
    a.integer = item.hasAttribute("NumberType") && item.getAttribute("NumberType") == "Int";
    s.attributes.push_back(a);
  }
  const Teuchos::XMLObject& geometry = child(child(grid, "Geometry"), "DataItem");
  if (geometry.hasAttribute("Precision")) s.floatBytes = std::stoi(geometry.getAttribute("Precision"));
  const std::string where = content(geometry);
  const auto colon = where.rfind(":/");
  if (colon == std::string::npos) throw std::runtime_error("geometry \"" + where + "\" is not <file>:/<dataset>");
  s.file = where.substr(0, colon);
  return s;
}
}  // namespace

void XdmfIndex::add(XdmfSnapshot snapshot)
{
  snapshots_.erase(std::remove_if(snapshots_.begin(), snapshots_.end(),
                                  [&](const XdmfSnapshot& s) { return s.file == snapshot.file; }),
                   snapshots_.end());
  snapshots_.push_back(std::move(snapshot));
}

void XdmfIndex::dropAfter(double time)
{
  snapshots_.erase(
      std::remove_if(snapshots_.begin(), snapshots_.end(), [&](const XdmfSnapshot& s) { return s.time > time; }),
      snapshots_.end());
}

void XdmfIndex::load()
{
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec)) {
    snapshots_.clear();
    return;
  }
  try {
    const Teuchos::XMLObject xdmf = Teuchos::FileInputSource(path_).getObject();
    if (xdmf.getTag() != "Xdmf") throw std::runtime_error("the root element is <" + xdmf.getTag() + ">, not <Xdmf>");
    const Teuchos::XMLObject& series = child(child(xdmf, "Domain"), "Grid");
    std::vector<XdmfSnapshot> read;
    for (int i = 0; i < series.numChildren(); ++i)
      if (series.getChild(i).getTag() == "Grid") read.push_back(parseGrid(series.getChild(i)));
    snapshots_ = std::move(read);
  } catch (const std::exception& e) {
    throw std::runtime_error("XDMF index \"" + path_ + "\": " + e.what());
  }
}

void XdmfIndex::save() const
{
  std::ostringstream os;
  os << "<?xml version=\"1.0\" ?>\n"
     << "<Xdmf Version=\"3.0\">\n"
     << "  <Domain>\n"
     << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfSnapshot& s : snapshots_) writeGrid(os, s);
  os << "    </Grid>\n"
     << "  </Domain>\n"
     << "</Xdmf>\n";

  // A failed write (a full disk) leaves the old index as it was.
  const std::string tmp = path_ + ".tmp";
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::trunc);
    out << os.str();
    out.close();
    if (!out) {
      const std::string reason = errno ? std::strerror(errno) : "the stream failed";
      std::error_code ignored;
      if (std::filesystem::is_regular_file(std::filesystem::symlink_status(tmp, ignored)))
        std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("cannot write XDMF index \"" + tmp + "\": " + reason);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path_, ec);
  if (ec) throw std::runtime_error("cannot rename \"" + tmp + "\" to \"" + path_ + "\": " + ec.message());
}

}  // namespace nami
