#include "predgait/run/model_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "predgait/core/error.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/opensim/osim_importer.hpp"

namespace predgait::run {

namespace {

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The name of the first element of an XML file (after the declaration,
// comments and processing instructions), "" if there is none in its first
// 64 KiB.
std::string rootElementName(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  for (size_t i = head.find('<'); i != std::string::npos; i = head.find('<', i)) {
    if (i + 1 >= head.size()) break;
    // Skip what is not an element: a declaration or processing instruction
    // (to "?>"), a comment (to "-->", it may hold '<'), a DOCTYPE (to '>').
    const char c = head[i + 1];
    const char* close = c == '?' ? "?>" : head.compare(i, 4, "<!--") == 0 ? "-->" : c == '!' ? ">" : nullptr;
    if (close) {
      const size_t end = head.find(close, i + 2);
      if (end == std::string::npos) break;
      i = end + std::string(close).size();
      continue;
    }
    size_t end = i + 1;
    while (end < head.size() && !std::isspace(static_cast<unsigned char>(head[end])) && head[end] != '>' &&
           head[end] != '/')
      ++end;
    return head.substr(i + 1, end - i - 1);
  }
  return "";
}

}  // namespace

ModelFileFormat modelFileFormat(const std::string& path) {
  const std::string extension = lowercase(std::filesystem::path(path).extension().string());
  if (extension == ".osim") return ModelFileFormat::Osim;
  if (extension == ".urdf" || extension == ".xml") return ModelFileFormat::Urdf;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return ModelFileFormat::Urdf;  // the URDF reader says why
  const std::string root = rootElementName(path);
  if (root == "OpenSimDocument") return ModelFileFormat::Osim;
  if (root == "robot") return ModelFileFormat::Urdf;
  throw InputError({path, 0}, "model file",
                   "neither a predgait model (URDF, root element <robot>) nor an OpenSim model (<OpenSimDocument>)" +
                       (root.empty() ? std::string(": no XML element found") : ": the root element is <" + root + ">"));
}

ModelSpec readModelFile(const std::string& path) {
  switch (modelFileFormat(path)) {
    case ModelFileFormat::Osim: return importOsimFile(path);
    case ModelFileFormat::Urdf: break;
  }
  return parseModelFile(path);
}

}  // namespace predgait::run
