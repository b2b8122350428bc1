// The OpenSim importer's groundwork: errors, property lookup, the tree of
// named components with its socket paths, the ignore list and the
// model-level sets (osim_import_context.hpp).
#include <cctype>
#include <cmath>
#include <memory>
#include <set>
#include <string_view>

#include "osim_import_context.hpp"
#include "predgait/core/error.hpp"

namespace predgait::osim_import {

namespace {

const std::set<std::string>& supportedJointTypes() {
  static const std::set<std::string> types = {"PinJoint",  "SliderJoint",    "PlanarJoint", "WeldJoint",  "FreeJoint",
                                              "BallJoint", "GimbalJoint",    "UniversalJoint", "CustomJoint"};
  return types;
}

}  // namespace

const std::set<std::string>& muscleTypes() {
  static const std::set<std::string> types = {"DeGrooteFregly2016Muscle", "Thelen2003Muscle",
                                              "Millard2012EquilibriumMuscle", "Schutte1993Muscle",
                                              "Schutte1993Muscle_Deprecated"};
  return types;
}

// ------------------------------------------------------------ errors
[[noreturn]] void Importer::fail(const XMLElement* at, const std::string& element, const std::string& message) const {
  throw InputError(SourceLocation{file_, at ? at->GetLineNum() : 0}, element, message);
}

// What OpenSim accepts and the dynamics survive: a warning, or an error
// in strict mode (or where `fatal`).
void Importer::warnOrFail(const XMLElement* at, const std::string& element, const std::string& message, bool fatal) {
  if (fatal || options_.strict) fail(at, element, message + (fatal ? "" : " (strict mode)"));
  spec_.warnings.push_back(InputError(SourceLocation{file_, at ? at->GetLineNum() : 0}, element, message).what());
}

std::string Importer::nameOf(const XMLElement* e) {
  const char* n = e ? e->Attribute("name") : nullptr;
  return n ? std::string(text::trim(n)) : std::string();
}

// `Type name="..."` of the nearest element that carries a name.
std::string Importer::describe(const XMLElement* e) {
  for (const XMLElement* cur = e; cur; cur = cur->Parent() ? cur->Parent()->ToElement() : nullptr)
    if (cur->Attribute("name")) return std::string(cur->Name()) + " name=" + inQuotes(cur->Attribute("name"));
  return e ? e->Name() : "";
}

std::string Importer::component(const XMLElement* e) {
  return std::string(e->Name()) + " name=" + inQuotes(nameOf(e));
}

[[noreturn]] void Importer::unsupported(const XMLElement* e, const std::string& why) const {
  fail(e, component(e), "not supported: " + why);
}

// ------------------------------------------------------------ properties

std::string_view Importer::textOf(const XMLElement* p) const {
  const char* t = p->GetText();
  return t ? text::trim(t) : std::string_view();
}

// Numbers of a property's text; OpenSim writes SimTK vectors as "~[a,b]".
std::vector<double> Importer::numbers(const XMLElement* p, bool allowInfinite) const {
  std::string raw(textOf(p));
  for (char& c : raw)
    if (c == '~' || c == '[' || c == ']' || c == ',') c = ' ';
  std::vector<double> out;
  for (std::string_view token : text::splitWhitespace(raw)) {
    double v = 0.0;
    const text::NumberStatus status = text::parseNumber(token, v);
    if (status == text::NumberStatus::NotANumber)
      fail(p, "<" + std::string(p->Name()) + "> " + inQuotes(token) + " is not a number");
    if (status == text::NumberStatus::NotFinite && !(allowInfinite && std::isinf(v)))
      fail(p, "<" + std::string(p->Name()) + "> " + inQuotes(token) + " is not a finite number");
    out.push_back(v);
  }
  return out;
}

double Importer::number(const XMLElement* p, bool allowInfinite) const {
  const std::vector<double> v = numbers(p, allowInfinite);
  if (v.size() != 1)
    fail(p, "<" + std::string(p->Name()) + "> needs one number, got " + std::to_string(v.size()));
  return v[0];
}

double Importer::numberOr(const XMLElement* owner, const char* name, double fallback, bool allowInfinite) const {
  const XMLElement* p = child(owner, name);
  return p ? number(p, allowInfinite) : fallback;
}

Eigen::Vector3d Importer::vector3(const XMLElement* p) const {
  const std::vector<double> v = numbers(p);
  if (v.size() != 3)
    fail(p, "<" + std::string(p->Name()) + "> needs 3 numbers, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d Importer::vector3Or(const XMLElement* owner, const char* name, const Eigen::Vector3d& fallback) const {
  const XMLElement* p = child(owner, name);
  return p ? vector3(p) : fallback;
}

bool Importer::booleanOr(const XMLElement* owner, const char* name, bool fallback) const {
  const XMLElement* p = child(owner, name);
  if (!p) return fallback;
  const std::string_view v = textOf(p);
  if (v == "true") return true;
  if (v == "false") return false;
  fail(p, "<" + std::string(name) + "> " + inQuotes(v) + " must be true or false");
}

std::string Importer::stringOf(const XMLElement* owner, const char* name) const {
  const XMLElement* p = child(owner, name);
  return p ? std::string(textOf(p)) : std::string();
}

double Importer::positive(const XMLElement* owner, const char* name, double fallback) const {
  const double v = numberOr(owner, name, fallback);
  if (!(v > 0.0)) fail(child(owner, name) ? child(owner, name) : owner, "<" + std::string(name) + "> must be positive");
  return v;
}

double Importer::nonNegative(const XMLElement* owner, const char* name, double fallback) const {
  const double v = numberOr(owner, name, fallback);
  if (v < 0.0) fail(child(owner, name) ? child(owner, name) : owner, "<" + std::string(name) + "> must not be negative");
  return v;
}

// ------------------------------------------------------------ component tree
void Importer::index(const XMLElement* e, Node* parentNode) {
  // <defaults> holds templates of each type ("default"), not components.
  if (std::string_view(e->Name()) == "defaults") return;
  Node* here = parentNode;
  std::string name = nameOf(e);
  // Model-level sets are named after their type ("bodyset") when unnamed.
  if (name.empty() && parentNode == root() && endsWith(e->Name(), "Set")) {
    name = e->Name();
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (e == model_) {
    nodes_.push_back(std::make_unique<Node>());
    here = nodes_.back().get();
    here->element = e;
    nodeOf_[e] = here;
  } else if (!name.empty()) {
    nodes_.push_back(std::make_unique<Node>());
    here = nodes_.back().get();
    here->element = e;
    here->name = name;
    here->parent = parentNode;
    // Two components of one name in one set (two bodies "shank"): socket
    // paths to either are ambiguous, and OpenSim refuses such a model too.
    // Deeper down the first wins, and a socket path through it is refused.
    if (const auto [first, added] = parentNode->children.emplace(name, here); !added) {
      const bool modelLevel = parentNode == root() || (parentNode->parent == root() && endsWith(parentNode->element->Name(), "Set"));
      if (modelLevel) failDuplicate(first->second, e);
      if (!first->second->duplicate) first->second->duplicate = e;
    }
    nodeOf_[e] = here;
  }
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) index(c, here);
}

Node* Importer::owningNode(const XMLElement* e) const {
  for (const XMLElement* cur = e; cur; cur = cur->Parent() ? cur->Parent()->ToElement() : nullptr) {
    auto it = nodeOf_.find(cur);
    if (it != nodeOf_.end()) return it->second;
  }
  return root();
}

Node* Importer::walk(Node* start, std::string_view path) const {
  Node* cur = start;
  size_t i = 0;
  while (cur && i <= path.size()) {
    size_t j = path.find('/', i);
    if (j == std::string_view::npos) j = path.size();
    const std::string_view segment = path.substr(i, j - i);
    i = j + 1;
    if (segment.empty() || segment == ".") continue;
    if (segment == "..") {
      cur = cur->parent;
      continue;
    }
    auto it = cur->children.find(std::string(segment));
    cur = it == cur->children.end() ? nullptr : it->second;
  }
  return cur;
}

// A socket's connectee: absolute paths from the model, relative ones from
// the socket's owner, then (as a lenient fallback) from its ancestors.
const XMLElement* Importer::resolve(const XMLElement* owner, const XMLElement* socket, const std::string& path) const {
  if (path.empty()) fail(socket, "<" + std::string(socket->Name()) + "> is empty");
  Node* found = nullptr;
  if (path[0] == '/') {
    found = walk(root(), path);
  } else {
    for (Node* from = owningNode(owner); from && !found; from = from->parent) found = walk(from, path);
  }
  if (!found || found == root())
    fail(socket, "<" + std::string(socket->Name()) + "> " + inQuotes(path) + " names no component of the model");
  for (const Node* n = found; n && n != root(); n = n->parent)
    if (n->duplicate) failDuplicate(n, n->duplicate, socket, path);
  return found->element;
}

void Importer::failDuplicate(const Node* first, const XMLElement* second, const XMLElement* socket,
                             const std::string& path) const {
  std::string where;
  for (const Node* n = first->parent; n && n != root(); n = n->parent) where = "/" + n->name + where;
  fail(second, component(second),
       "a second component named " + inQuotes(first->name) + " in " + (where.empty() ? std::string("the model") : where) +
           " (the first is <" + first->element->Name() + "> at line " + std::to_string(first->element->GetLineNum()) +
           ")" + (socket ? ", so <" + std::string(socket->Name()) + "> " + inQuotes(path) + " at line " +
                               std::to_string(socket->GetLineNum()) + " is ambiguous"
                         : std::string()) +
           ": components of one owner need unique names, as socket paths name them");
}

const XMLElement* Importer::socketTarget(const XMLElement* owner, const char* socket) const {
  const XMLElement* s = child(owner, socket);
  if (!s) fail(owner, "missing <" + std::string(socket) + ">");
  return resolve(owner, s, std::string(textOf(s)));
}

// ------------------------------------------------------------ ignore list
bool Importer::ignored(const std::string& name) {
  auto it = ignore_.find(name);
  if (it == ignore_.end()) return false;
  it->second = true;
  return true;
}

void Importer::recordIgnored(const XMLElement* e, const std::string& reason) {
  IgnoredComponentSpec c;
  c.type = e->Name();
  c.name = nameOf(e);
  c.reason = reason;
  c.source = SourceLocation{file_, e->GetLineNum()}.str();
  c.where = SourceLocation{file_, e->GetLineNum()};
  for (const IgnoredComponentSpec& other : spec_.ignoredComponents)
    if (other.type == c.type && other.name == c.name) return;
  spec_.ignoredComponents.push_back(std::move(c));
}

void Importer::checkIgnoreListUsed() const {
  for (const auto& [name, used] : ignore_)
    if (!used)
      throw InputError(SourceLocation{file_, 0}, "",
                       "ignore " + inQuotes(name) +
                           ": the model has no force, constraint, path point or wrap object of that name");
}

// ------------------------------------------------------------ model level
void Importer::readModelProperties() {
  if (const XMLElement* g = child(model_, "gravity")) {
    spec_.gravity = vector3(g);
    spec_.gravityWhere = SourceLocation{file_, g->GetLineNum()};
  }
  const std::string length = stringOf(model_, "length_units");
  if (!length.empty() && length != "meters" && length != "m")
    fail(child(model_, "length_units"), component(model_), "length_units " + inQuotes(length) + ": only meters are supported");
  const std::string force = stringOf(model_, "force_units");
  if (!force.empty() && force != "N" && force != "newtons" && force != "Newtons")
    fail(child(model_, "force_units"), component(model_), "force_units " + inQuotes(force) + ": only N are supported");
}

// Objects of a Model-level set (BodySet, ForceSet, ...).
std::vector<const XMLElement*> Importer::setObjects(const char* setName) const {
  std::vector<const XMLElement*> out;
  for (const XMLElement* set = model_->FirstChildElement(setName); set; set = set->NextSiblingElement(setName))
    if (const XMLElement* objects = child(set, "objects"))
      for (const XMLElement* o = objects->FirstChildElement(); o; o = o->NextSiblingElement()) out.push_back(o);
  return out;
}

bool Importer::isForceTag(std::string_view tag) const {
  return muscleTypes().count(std::string(tag)) || endsWith(tag, "Force") || endsWith(tag, "Muscle") ||
         endsWith(tag, "Actuator") || endsWith(tag, "Ligament") || endsWith(tag, "Spring") ||
         endsWith(tag, "Damper") || tag == "ExpressionBasedCoordinateForce";
}

void Importer::collectComponents() {
  auto take = [&](const XMLElement* e) {
    const std::string_view tag = e->Name();
    if (tag == "Body") bodies_.push_back(e);
    else if (isJointTag(tag)) joints_.push_back(e);
    else if (tag == "ContactSphere" || tag == "ContactHalfSpace" || tag == "ContactMesh" || tag == "ContactCylinder" ||
             tag == "ContactEllipsoid" || tag == "ContactBrick")
      contactGeometry_.push_back(e);
    else if (endsWith(tag, "Constraint")) constraints_.push_back(e);
    else if (tag == "PhysicalOffsetFrame" || tag == "Marker" || tag == "Station") {
      // Frames are found through sockets; markers and stations carry no physics.
    } else if (endsWith(tag, "Controller") || endsWith(tag, "Probe") || endsWith(tag, "Reporter")) {
      // Controllers, probes and reporters play no part in a predictive problem.
    } else {
      forces_.push_back(e);  // every other component acts as a force (and may be unsupported)
    }
  };
  for (const XMLElement* e : setObjects("BodySet")) {
    if (openSim3_ && takeOpenSim3Body(e)) continue;
    take(e);
  }
  for (const XMLElement* e : setObjects("JointSet")) take(e);
  for (const XMLElement* e : setObjects("ContactGeometrySet")) take(e);
  for (const XMLElement* e : setObjects("ConstraintSet")) take(e);
  for (const XMLElement* e : setObjects("ForceSet")) take(e);
  for (const XMLElement* e : setObjects("ComponentSet")) take(e);
  if (const XMLElement* components = child(model_, "components"))
    for (const XMLElement* e = components->FirstChildElement(); e; e = e->NextSiblingElement()) take(e);
  for (const XMLElement* e : joints_)
    if (!supportedJointTypes().count(e->Name()))
      unsupported(e, "predgait imports PinJoint, SliderJoint, PlanarJoint, WeldJoint, FreeJoint, BallJoint, "
                     "GimbalJoint, UniversalJoint and CustomJoint");
  for (const XMLElement* e : bodies_)
    if (ignore_.count(nameOf(e))) fail(e, component(e), "bodies cannot be ignored (a skeleton without it would differ)");
  for (const XMLElement* e : joints_)
    if (ignore_.count(nameOf(e))) fail(e, component(e), "joints cannot be ignored (a skeleton without it would differ)");
}

}  // namespace predgait::osim_import
