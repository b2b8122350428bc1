#include "predgait/core/xml_syntax_error.hpp"

#include <tinyxml2.h>

#include "predgait/core/text_numbers.hpp"

namespace predgait::detail {

InputError xmlSyntaxError(const tinyxml2::XMLDocument& doc, const std::string& file) {
  std::string what;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "the document is empty"; break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: what = "the element is not closed by its own end tag"; break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: what = "malformed or repeated attribute"; break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: what = "malformed element"; break;
    case tinyxml2::XML_ERROR_PARSING_TEXT: what = "malformed text"; break;
    case tinyxml2::XML_ERROR_PARSING_CDATA: what = "malformed CDATA section"; break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT: what = "malformed comment"; break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: what = "malformed declaration"; break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: what = "malformed markup"; break;
    case tinyxml2::XML_ERROR_PARSING: what = "the document ends before its elements are closed"; break;
    default: what = doc.ErrorName(); break;
  }
  // tinyxml2 names the element it was reading, if any, after "name=".
  std::string element = "xml";
  const std::string detail = doc.ErrorStr();
  const std::string marker = "XMLElement name=";
  const size_t at = detail.find(marker);
  if (at != std::string::npos) {
    std::string name = detail.substr(at + marker.size());
    name = std::string(text::trim(name.substr(0, name.find_first_of(" \t\n"))));
    if (!name.empty()) element = name;
  }
  return InputError(SourceLocation{file, doc.ErrorLineNum()}, element, "XML syntax error: " + what);
}

}  // namespace predgait::detail
