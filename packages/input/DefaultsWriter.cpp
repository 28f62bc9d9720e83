#include "input/DefaultsWriter.hpp"

#include "input/ParameterSpec.hpp"
#include "input/ValueText.hpp"

namespace nami {
namespace {

std::string escaped(const std::string& text)
{
  std::string xml;
  for (const char c : text) {
    switch (c) {
      case '&':
        xml += "&amp;";
        break;
      case '<':
        xml += "&lt;";
        break;
      case '>':
        xml += "&gt;";
        break;
      case '"':
        xml += "&quot;";
        break;
      case '\'':
        xml += "&apos;";
        break;
      default:
        xml += c;
    }
  }
  return xml;
}

// An XML comment may not contain "--" nor end in "-", and has no escapes.
std::string commentText(const std::string& text)
{
  std::string comment;
  for (const char c : text) {
    if (c == '-' && !comment.empty() && comment.back() == '-') comment += ' ';
    comment += c;
  }
  if (!comment.empty() && comment.back() == '-') comment += ' ';
  return comment;
}

void writeComment(std::ostream& out, const std::string& indent, const std::string& doc, const std::string& accepted)
{
  const std::string text = doc + (!doc.empty() && !accepted.empty() ? "; " : "") + accepted;
  if (!text.empty()) out << indent << "<!-- " << commentText(text) << " -->\n";
}

void writeList(std::ostream& out, const Teuchos::ParameterList& list, const std::string& name,
               const std::string& indent)
{
  out << indent << "<ParameterList name=\"" << escaped(name) << "\">\n";
  const std::string inner = indent + "  ";
  for (auto it = list.begin(); it != list.end(); ++it) {
    const Teuchos::ParameterEntry& entry = list.entry(it);
    if (entry.isList()) {
      const auto& sublist = Teuchos::any_cast<Teuchos::ParameterList>(entry.getAny(false));
      writeComment(out, inner, entry.docString(), isFreeForm(sublist) ? "free-form, passed on unvalidated" : "");
      writeList(out, sublist, list.name(it), inner);
    } else {
      const std::string accepted = acceptedText(entry);
      writeComment(out, inner, entry.docString(), accepted.empty() ? "" : "accepted: " + accepted);
      out << inner << "<Parameter name=\"" << escaped(list.name(it)) << "\" type=\""
          << escaped(entry.getAny(false).typeName()) << "\" value=\"" << escaped(valueText(entry.getAny(false)))
          << "\"/>\n";
    }
  }
  out << indent << "</ParameterList>\n";
}

}  // namespace

void writeDocumentedDefaults(std::ostream& out, const Teuchos::ParameterList& valid, const std::string& rootName)
{
  writeList(out, valid, rootName, "");
}

}  // namespace nami
