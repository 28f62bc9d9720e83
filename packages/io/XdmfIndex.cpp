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

#include <fcntl.h>
#include <unistd.h>
#include <Teuchos_StringInputSource.hpp>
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

const std::string kHead =
    "<?xml version=\"1.0\" ?>\n"
    "<Xdmf Version=\"3.0\">\n"
    "  <Domain>\n"
    "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
// The closing tags: what append() writes over.
const std::string kTail =
    "    </Grid>\n"
    "  </Domain>\n"
    "</Xdmf>\n";
// The end of one snapshot's grid (the collection's own closes at 4 spaces).
const std::string kGridEnd = "\n      </Grid>\n";

std::string wholeFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error("cannot be read");
  return text.str();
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
  const auto kept = std::remove_if(snapshots_.begin(), snapshots_.end(),
                                   [&](const XdmfSnapshot& s) { return s.file == snapshot.file; });
  if (kept != snapshots_.end()) appendable_ = false;
  snapshots_.erase(kept, snapshots_.end());
  snapshots_.push_back(std::move(snapshot));
}

void XdmfIndex::dropAfter(double time)
{
  const auto kept =
      std::remove_if(snapshots_.begin(), snapshots_.end(), [&](const XdmfSnapshot& s) { return s.time > time; });
  if (kept != snapshots_.end()) appendable_ = false;
  snapshots_.erase(kept, snapshots_.end());
}

void XdmfIndex::load()
{
  appendable_ = false;
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec)) {
    snapshots_.clear();
    return;
  }
  try {
    std::string text = wholeFile(path_);
    // An append cut short ends inside a grid: closed after its last whole one.
    const bool ours = text.compare(0, kHead.size(), kHead) == 0;
    const bool closed =
        text.size() >= kTail.size() && text.compare(text.size() - kTail.size(), kTail.size(), kTail) == 0;
    if (ours && !closed) {
      const auto end = text.rfind(kGridEnd);
      text = end == std::string::npos ? kHead : text.substr(0, end + kGridEnd.size());
      text += kTail;
    }
    const Teuchos::XMLObject xdmf = Teuchos::StringInputSource(text).getObject();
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

void XdmfIndex::save()
{
  appendable_ = false;
  std::ostringstream os;
  os << kHead;
  for (const XdmfSnapshot& s : snapshots_) writeGrid(os, s);
  os << kTail;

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
  written_ = snapshots_.size();
  fileBytes_ = os.str().size();
  appendable_ = true;
}

void XdmfIndex::append()
{
  if (!appendable_) return save();
  const int fd = ::open(path_.c_str(), O_RDWR);
  if (fd < 0) return save();
  // The file must still end as this index left it.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path_, ec);
  std::string end(kTail.size(), '\0');
  const off_t at = static_cast<off_t>(fileBytes_ - kTail.size());
  const bool asLeft = !ec && size == fileBytes_ &&
                      ::pread(fd, end.data(), end.size(), at) == static_cast<ssize_t>(end.size()) && end == kTail;
  if (!asLeft) {
    ::close(fd);
    return save();
  }
  std::ostringstream os;
  for (std::size_t k = written_; k < snapshots_.size(); ++k) writeGrid(os, snapshots_[k]);
  os << kTail;
  const std::string text = os.str();
  errno = 0;
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::pwrite(fd, text.data() + done, text.size() - done, at + static_cast<off_t>(done));
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  if (done < text.size()) {
    const std::string reason = errno ? std::strerror(errno) : "a short write";
    // The old end back: the closing tags were overwritten in place, within the old size.
    const bool restored = ::ftruncate(fd, static_cast<off_t>(fileBytes_)) == 0 &&
                          ::pwrite(fd, kTail.data(), kTail.size(), at) == static_cast<ssize_t>(kTail.size());
    ::close(fd);
    if (!restored) appendable_ = false;
    throw std::runtime_error("cannot append to XDMF index \"" + path_ + "\": " + reason);
  }
  if (::close(fd) != 0) {
    appendable_ = false;
    throw std::runtime_error("cannot append to XDMF index \"" + path_ + "\": " + std::strerror(errno));
  }
  written_ = snapshots_.size();
  fileBytes_ += text.size() - kTail.size();
}

}  // namespace nami
