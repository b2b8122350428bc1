// Model-file parser: URDF + predgait extension elements -> ModelSpec.
//
// The text is read twice. tinyxml2 reads it first and everything is validated
// there, because tinyxml2 knows line numbers and urdfdom does not; the
// ModelSpec is filled from that pass. urdfdom, the reference URDF reader, then
// reads the same text as a gate on standard URDF (its complaints are reported
// with the file name), and its joint frames are compared with ours so that a
// divergence in, e.g., the rpy convention cannot go unnoticed.
//
// The parser's sections: model_parse_context.hpp.
#include "predgait/model/model_parser.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <mutex>
#include <string_view>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "model_parse_context.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/model/physical_ranges.hpp"

namespace predgait {
namespace model_parse {
namespace {

constexpr std::string_view kPrefix = "predgait:";

// Where each extension element may appear (the names of its possible parents).
const std::map<std::string, std::vector<std::string>, std::less<>>& extensionPlacement() {
  static const std::vector<std::string> functionParents = {"predgait:location", "predgait:multiplier",
                                                           "predgait:axis"};
  static const std::map<std::string, std::vector<std::string>, std::less<>> placement = [] {
    std::map<std::string, std::vector<std::string>, std::less<>> m = {
        {"predgait:axis", {"joint"}},
        {"predgait:coordinate", {"robot"}},
        {"predgait:limit_torque", {"predgait:coordinate"}},
        {"predgait:muscle", {"robot"}},
        {"predgait:point", {"predgait:muscle"}},
        {"predgait:path_wrap", {"predgait:muscle"}},
        {"predgait:wrap", {"robot"}},
        {"predgait:condition", {"predgait:point"}},
        {"predgait:location", {"predgait:point"}},
        {"predgait:contact", {"robot"}},
        {"predgait:motor", {"robot"}},
        {"predgait:gravity", {"robot"}},
        {"predgait:ground_plane", {"robot"}},
        {"predgait:ignored", {"robot"}},
    };
    for (const char* f : kFunctionElements) m.emplace(f, functionParents);
    return m;
  }();
  return placement;
}

// Collects urdfdom's error messages instead of letting them reach stderr.
class CaptureUrdfdomErrors : public console_bridge::OutputHandler {
public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

// console_bridge's handler and level are process-global: serialise our use of
// them and restore both afterwards, even on an exception.
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, std::vector<std::string>& messages) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  CaptureUrdfdomErrors capture;
  struct Restore {
    console_bridge::LogLevel level = console_bridge::getLogLevel();
    ~Restore() {
      console_bridge::restorePreviousOutputHandler();
      console_bridge::setLogLevel(level);
    }
  } restore;
  console_bridge::useOutputHandler(&capture);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    capture.messages.push_back(e.what());
    model.reset();
  }
  messages = capture.messages;
  return model;
}

}  // namespace

ModelSpec Parser::parse(const std::string& xml) {
  tinyxml2::XMLDocument doc;
  doc.Parse(xml.c_str(), xml.size());
  if (doc.Error()) failSyntax(doc);

  robot_ = doc.RootElement();
  if (!robot_) throw InputError(SourceLocation{file_, 0}, "", "the file holds no XML element");
  if (std::string_view(robot_->Name()) != "robot")
    fail(robot_, "the top element must be <robot>, not <" + std::string(robot_->Name()) + ">");
  if (const XMLElement* extra = robot_->NextSiblingElement())
    fail(extra, "a model file holds one <robot> element and nothing after it");
  spec_.name = requiredName(robot_, "name");
  spec_.file = file_;

  checkNamespace();
  checkExtensionPlacement(robot_);

  for (const XMLElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
    std::string_view tag = e->Name();
    if (tag == "link") parseLink(e);
  }
  for (const XMLElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
    std::string_view tag = e->Name();
    if (tag == "joint") parseJoint(e);
  }
  checkTree();

  for (const XMLElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
    std::string_view tag = e->Name();
    if (tag == "predgait:coordinate") parseCoordinateOverride(e);
  }
  finishCoordinates();

  // Wrap surfaces first: muscles name them, wherever they stand in the file.
  for (const XMLElement* e = robot_->FirstChildElement("predgait:wrap"); e; e = e->NextSiblingElement("predgait:wrap"))
    parseWrap(e);

  for (const XMLElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
    std::string_view tag = e->Name();
    if (tag == "predgait:muscle") parseMuscle(e);
    else if (tag == "predgait:contact") parseContact(e);
    else if (tag == "predgait:motor") parseMotor(e);
    else if (tag == "predgait:gravity") parseGravity(e);
    else if (tag == "predgait:ground_plane") parseGroundPlane(e);
    else if (tag == "predgait:ignored") parseIgnored(e);
  }
  checkMirrors();
  checkPhysicalRanges(spec_);

  checkWithUrdfdom(xml);
  return std::move(spec_);
}

// ------------------------------------------------------------ document-wide checks
void Parser::checkNamespace() const {
  for (const tinyxml2::XMLAttribute* a = robot_->FirstAttribute(); a; a = a->Next()) {
    std::string_view name = a->Name();
    if (name == "xmlns:predgait" && std::string_view(a->Value()) != kModelFormatNamespace)
      fail(robot_, "xmlns:predgait=" + inQuotes(a->Value()) + " is not a model format this predgait reads (" +
                       kModelFormatNamespace + ")");
    if (name != "xmlns:predgait" && std::string_view(a->Value()) == kModelFormatNamespace)
      fail(robot_, "the predgait namespace must be bound to the prefix \"predgait\" (xmlns:predgait), not " +
                       inQuotes(name));
  }
  if (!robot_->Attribute("xmlns:predgait")) {
    if (const XMLElement* first = firstExtensionElement(robot_))
      fail(first, std::string("extension elements need xmlns:predgait=") + inQuotes(kModelFormatNamespace) +
                      " on <robot>");
  }
}

const XMLElement* Parser::firstExtensionElement(const XMLElement* e) const {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (startsWith(c->Name(), kPrefix)) return c;
    if (const XMLElement* inner = firstExtensionElement(c)) return inner;
  }
  return nullptr;
}

// Every predgait:* element anywhere in the file must be known and in its
// place: a misspelt or misplaced one would otherwise be silently ignored.
void Parser::checkExtensionPlacement(const XMLElement* e) const {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    std::string_view name = c->Name();
    if (startsWith(name, kPrefix)) {
      const auto& placement = extensionPlacement();
      auto it = placement.find(name);
      if (it == placement.end()) {
        std::string known;
        for (const auto& [k, parent] : placement) known += (known.empty() ? "" : ", ") + k;
        fail(c, "unknown predgait element <" + std::string(name) + "> (known: " + known + ")");
      }
      const std::vector<std::string>& parents = it->second;
      if (std::find(parents.begin(), parents.end(), e->Name()) == parents.end()) {
        std::string where;
        for (const std::string& p : parents) where += (where.empty() ? "<" : "> or <") + p;
        fail(c, "<" + std::string(name) + "> belongs inside " + where + ">, not <" + e->Name() + ">");
      }
    }
    checkExtensionPlacement(c);
  }
}

// ------------------------------------------------------------ mirrors
// Explicit partners must exist and pair up consistently; the rest is
// derived later from the _l/_r names.
template <class T>
void Parser::checkMirrorsOf(const std::vector<T>& items, const std::vector<const XMLElement*>& elements,
                    const char* what) const {
  auto find = [&](const std::string& name) -> size_t {
    for (size_t i = 0; i < items.size(); ++i)
      if (items[i].name == name) return i;
    return items.size();
  };
  for (size_t i = 0; i < items.size(); ++i) {
    const T& item = items[i];
    if (!item.mirror) continue;
    size_t p = find(*item.mirror);
    if (p == items.size())
      fail(elements[i], "mirror " + std::string(what) + " " + inQuotes(*item.mirror) + " is not defined");
    const T& partner = items[p];
    if (partner.mirror && *partner.mirror != item.name)
      fail(elements[p], "mirror " + inQuotes(*partner.mirror) + " contradicts " + std::string(what) + " " +
                            inQuotes(item.name) + ", which names " + inQuotes(partner.name) + " as its mirror");
  }
}

void Parser::checkMirrors() const {
  for (const PendingCoordinate& c : coordinates_) {
    if (!c.spec.mirror) continue;
    auto it = coordinateIndex_.find(*c.spec.mirror);
    if (it == coordinateIndex_.end())
      fail(c.overrideAt, "mirror coordinate " + inQuotes(*c.spec.mirror) + " is not defined");
    const PendingCoordinate& partner = coordinates_[it->second];
    if (partner.spec.mirror && *partner.spec.mirror != c.spec.name)
      fail(partner.overrideAt, "mirror " + inQuotes(*partner.spec.mirror) + " contradicts coordinate " +
                                   inQuotes(c.spec.name) + ", which names " + inQuotes(partner.spec.name) +
                                   " as its mirror");
    if (c.spec.mirrorSign && partner.spec.mirrorSign && *c.spec.mirrorSign != *partner.spec.mirrorSign)
      fail(partner.overrideAt, "mirror_sign differs from that of its partner " + inQuotes(c.spec.name));
  }
  checkMirrorsOf(spec_.muscles, muscleElements_, "muscle");
  checkMirrorsOf(spec_.contacts, contactElements_, "contact");
  checkMirrorsOf(spec_.motors, motorElements_, "motor");
}

// ------------------------------------------------------------ urdfdom
void Parser::checkWithUrdfdom(const std::string& xml) const {
  std::vector<std::string> messages;
  urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(xml, messages);
  if (!model || !messages.empty()) {
    std::string reason;
    for (const std::string& m : messages) reason += (reason.empty() ? "" : "; ") + m;
    if (reason.empty()) reason = "no reason given";
    fail(robot_, "the URDF parser (urdfdom) rejects the file: " + reason);
  }
  // Same text, two readers: their joint frames must agree.
  for (const JointSpec& joint : spec_.joints) {
    urdf::JointConstSharedPtr u = model->getJoint(joint.name);
    bool same = u && u->parent_link_name == joint.parent && u->child_link_name == joint.child;
    if (same) {
      const urdf::Pose& pose = u->parent_to_joint_origin_transform;
      Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
      Eigen::Vector3d p(pose.position.x, pose.position.y, pose.position.z);
      same = (q.toRotationMatrix() - joint.origin.rotation).norm() < 1e-9 &&
             (p - joint.origin.translation).norm() < 1e-9 * (1.0 + p.norm());
    }
    if (!same)
      throw Error(file_ + ": internal error: urdfdom and predgait read joint " + inQuotes(joint.name) +
                  " differently");
  }
}

}  // namespace model_parse

ModelSpec parseModelString(const std::string& xml, const std::string& fileNameForMessages) {
  return model_parse::Parser(fileNameForMessages).parse(xml);
}

ModelSpec parseModelFile(const std::string& path) {
  return parseModelString(readInputFile(path, "model file"), path);
}

}  // namespace predgait
