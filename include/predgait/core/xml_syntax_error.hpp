#pragma once
// The one-line error for a file that tinyxml2 could not parse, shared by the
// model-file parser and the OpenSim importer (tinyxml2 is declared, not
// included, so this header needs no tinyxml2 headers to be installed).
#include <string>

#include "predgait/core/error.hpp"

namespace tinyxml2 {
class XMLDocument;
}

namespace predgait::detail {

/// "FILE:LINE: <ELEMENT>: XML syntax error: WHAT" for a document whose
/// Parse() failed; ELEMENT is the element tinyxml2 was reading, or "xml".
InputError xmlSyntaxError(const tinyxml2::XMLDocument& doc, const std::string& file);

}  // namespace predgait::detail
