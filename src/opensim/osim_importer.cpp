// OpenSim model importer: .osim (OpenSim 4 format) -> ModelSpec.
//
// The file is read with tinyxml2 (line numbers for every message) into a
// tree of named components, so that socket paths ("/bodyset/pelvis",
// "pelvis_offset", "../..") resolve as OpenSim resolves them. Frames are
// reduced to (body, transform in the body); each joint becomes a chain of
// predgait axes with a joint origin in the parent link. Where a joint's
// child frame, or a constant rotation of a CustomJoint, leaves the link
// frame predgait builds (the frame after the joint's last axis) different
// from OpenSim's body frame, everything fixed in that body is re-expressed
// in the link frame. Semantics and mappings: docs/opensim-import.md.
//
// The importer's sections: osim_import_context.hpp.
#include "predgait/opensim/osim_importer.hpp"

#include <filesystem>
#include <string_view>

#include "osim_import_context.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/xml_syntax_error.hpp"
#include "predgait/model/physical_ranges.hpp"

namespace predgait {

namespace osim_import {

namespace {

// OpenSim 4.0 files are version 40000; OpenSim 3 wrote 30000-series files
// (joints inside bodies, names instead of socket paths), read too.
constexpr int kFirstSupportedVersion = 30000;
constexpr int kFirstVersion4 = 40000;

}  // namespace

ModelSpec Importer::run(const std::string& xml) {
  tinyxml2::XMLDocument doc;
  doc.Parse(xml.c_str(), xml.size());
  if (doc.Error()) throw detail::xmlSyntaxError(doc, file_);
  const XMLElement* root = doc.RootElement();
  if (!root) throw InputError(SourceLocation{file_, 0}, "", "the file holds no XML element");
  if (std::string_view(root->Name()) != "OpenSimDocument")
    fail(root, root->Name(), "the top element of an OpenSim model file is <OpenSimDocument>, not <" +
                                 std::string(root->Name()) + ">");
  const int version = root->IntAttribute("Version", 0);
  if (version < kFirstSupportedVersion)
    fail(root, "OpenSimDocument",
         "document version " + std::string(root->Attribute("Version") ? root->Attribute("Version") : "(none)") +
             " predates the OpenSim 3 and 4 formats (30000 and 40000) this importer reads; open and save the model "
             "with OpenSim 4 to convert it");
  openSim3_ = version < kFirstVersion4;
  model_ = root->FirstChildElement("Model");
  if (!model_) fail(root, "OpenSimDocument", "holds no <Model>");
  spec_.name = nameOf(model_);
  if (spec_.name.empty()) spec_.name = std::filesystem::path(file_).stem().string();
  spec_.file = file_;
  spec_.openSim = true;

  index(model_, nullptr);
  readModelProperties();
  collectComponents();
  buildGround();
  buildJoints();
  buildBodies();
  buildCoordinates();
  for (const XMLElement* f : forces_) importForce(f);
  for (const XMLElement* c : constraints_) importConstraint(c);
  checkIgnoreListUsed();
  checkPhysicalRanges(spec_);
  return std::move(spec_);
}

}  // namespace osim_import

ModelSpec importOsimString(const std::string& xml, const std::string& fileNameForMessages,
                           const OsimImportOptions& options) {
  return osim_import::Importer(fileNameForMessages, options).run(xml);
}

ModelSpec importOsimFile(const std::string& path, const OsimImportOptions& options) {
  return importOsimString(readInputFile(path, "model file"), path, options);
}

}  // namespace predgait
