// The OpenSim importer's frames: the OpenSim 3 layout (joints inside
// bodies, frames by name and offset), frames reduced to their bodies, the
// ground and the bodies (osim_import_context.hpp).
#include <optional>
#include <string_view>

#include "osim_import_context.hpp"

namespace predgait::osim_import {

Eigen::Matrix3d bodyFixedXyz(const Eigen::Vector3d& angles) {
  return (Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

RigidTransform compose(const RigidTransform& a, const RigidTransform& b) {
  RigidTransform out;
  out.rotation = a.rotation * b.rotation;
  out.translation = a.rotation * b.translation + a.translation;
  return out;
}

RigidTransform inverse(const RigidTransform& x) {
  RigidTransform out;
  out.rotation = x.rotation.transpose();
  out.translation = -(out.rotation * x.translation);
  return out;
}

Eigen::Vector3d apply(const RigidTransform& x, const Eigen::Vector3d& p) { return x.rotation * p + x.translation; }

// ------------------------------------------------------------ OpenSim 3
// An OpenSim 3 Body holds its joint (<Joint><CustomJoint .../></Joint>);
// the ground is the Body without one. Returns true for the ground (not a
// body of the model); collects the joint of any other.
bool Importer::takeOpenSim3Body(const XMLElement* b) {
  const XMLElement* holder = child(b, "Joint");
  const XMLElement* joint = holder ? holder->FirstChildElement() : nullptr;
  if (joint) {
    if (joint->NextSiblingElement()) fail(joint->NextSiblingElement(), component(b), "a body has one joint");
    joints_.push_back(joint);
    return false;
  }
  if (ground3_)
    fail(b, component(b), "a second body without a joint (OpenSim 3: only the ground, here " +
                              inQuotes(nameOf(ground3_)) + ", has none)");
  ground3_ = b;
  return true;
}

const XMLElement* Importer::openSim3Body(const XMLElement* at, const std::string& name) const {
  if (ground3_ && nameOf(ground3_) == name) return ground3_;
  for (const XMLElement* b : bodies_)
    if (nameOf(b) == name) return b;
  fail(at, "body " + inQuotes(name) + " is not defined");
}

// The frames OpenSim 3 gives by name and offset where OpenSim 4 has socket
// paths: a joint's parent (parent_body, location_in_parent,
// orientation_in_parent) and child (its own body, location, orientation);
// a path point's <body>; a contact geometry's <body_name>.
BodyFrame Importer::openSim3Frame(const XMLElement* owner, const char* socket) const {
  const std::string_view which = socket;
  auto offset = [&](const XMLElement* body, const char* location, const char* orientation) {
    BodyFrame f = frame(body);
    RigidTransform x;
    x.translation = vector3Or(owner, location, Eigen::Vector3d::Zero());
    x.rotation = bodyFixedXyz(vector3Or(owner, orientation, Eigen::Vector3d::Zero()));
    f.inBody = compose(f.inBody, x);
    return f;
  };
  auto named = [&](const char* property) {
    const XMLElement* p = child(owner, property);
    if (!p) fail(owner, component(owner), "missing <" + std::string(property) + "> (OpenSim 3)");
    return frame(openSim3Body(p, std::string(textOf(p))));
  };
  if (isJointTag(owner->Name()) && which == "socket_parent_frame")
    return offset(openSim3Body(child(owner, "parent_body") ? child(owner, "parent_body") : owner,
                               stringOf(owner, "parent_body")),
                  "location_in_parent", "orientation_in_parent");
  if (isJointTag(owner->Name()) && which == "socket_child_frame") {
    const XMLElement* holder = owner->Parent() ? owner->Parent()->ToElement() : nullptr;
    const XMLElement* body = holder && holder->Parent() ? holder->Parent()->ToElement() : nullptr;
    if (!body || std::string_view(body->Name()) != "Body") fail(owner, "an OpenSim 3 joint belongs to a Body's <Joint>");
    return offset(body, "location", "orientation");
  }
  if (which == "socket_parent_frame") return named("body");
  if (which == "socket_frame") return named("body_name");
  fail(owner, component(owner), "missing <" + std::string(socket) + ">");
}

// A joint's coordinates: <coordinates> (OpenSim 4) or
// <CoordinateSet><objects> (OpenSim 3).
const XMLElement* Importer::coordinateList(const XMLElement* joint) const {
  if (const XMLElement* list = child(joint, "coordinates")) return list;
  const XMLElement* set = openSim3_ ? child(joint, "CoordinateSet") : nullptr;
  return set ? child(set, "objects") : nullptr;
}

// OpenSim 3 bodies give inertia_xx ... inertia_yz, OpenSim 4 one <inertia>.
std::optional<Eigen::Matrix3d> Importer::openSim3Inertia(const XMLElement* b) const {
  static const char* names[6] = {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"};
  if (!openSim3_ || !child(b, names[0])) return std::nullopt;
  double v[6];
  for (int i = 0; i < 6; ++i) v[i] = numberOr(b, names[i], 0.0);
  Eigen::Matrix3d inertia;
  inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  return inertia;
}

// ------------------------------------------------------------ frames
BodyFrame Importer::frame(const XMLElement* e, int depth) const {
  if (depth > 64) fail(e, "frames refer to each other in a loop");
  const std::string_view tag = e->Name();
  if (tag == "Body" || tag == "Ground") return BodyFrame{nameOf(e), RigidTransform()};
  if (tag == "PhysicalOffsetFrame") {
    BodyFrame parent = frame(socketTarget(e, "socket_parent"), depth + 1);
    RigidTransform offset;
    offset.translation = vector3Or(e, "translation", Eigen::Vector3d::Zero());
    offset.rotation = bodyFixedXyz(vector3Or(e, "orientation", Eigen::Vector3d::Zero()));
    parent.inBody = compose(parent.inBody, offset);
    return parent;
  }
  unsupported(e, "as a frame (predgait resolves Body, Ground and PhysicalOffsetFrame frames)");
}

BodyFrame Importer::socketFrame(const XMLElement* owner, const char* socket) const {
  if (openSim3_ && !child(owner, socket)) return openSim3Frame(owner, socket);
  return frame(socketTarget(owner, socket));
}

// ------------------------------------------------------------ ground and bodies
void Importer::buildGround() {
  const XMLElement* ground = openSim3_ ? ground3_ : child(model_, "Ground");
  groundName_ = ground ? nameOf(ground) : "ground";
  if (groundName_.empty()) groundName_ = "ground";
  spec_.groundLink = groundName_;
  LinkSpec link;
  link.name = groundName_;
  link.where = SourceLocation{file_, ground ? ground->GetLineNum() : model_->GetLineNum()};
  spec_.links.push_back(link);
}

void Importer::buildBodies() {
  for (const XMLElement* b : bodies_) {
    LinkSpec link;
    link.name = nameOf(b);
    link.where = SourceLocation{file_, b->GetLineNum()};
    link.hasInertial = true;
    if (link.name.empty()) fail(b, "a Body needs a name");
    if (link.name == groundName_) fail(b, component(b), "a body may not share the ground's name");
    if (spec_.findLink(link.name)) fail(b, component(b), "duplicate body name " + inQuotes(link.name));
    link.mass = numberOr(b, "mass", 0.0);
    if (!(link.mass > 0.0))
      fail(child(b, "mass") ? child(b, "mass") : b, component(b),
           "<mass> must be positive: predgait needs a mass and an inertia on every body");
    const Eigen::Vector3d com = vector3Or(b, "mass_center", Eigen::Vector3d::Zero());
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    if (const XMLElement* p = child(b, "inertia")) {
      const std::vector<double> v = numbers(p);
      if (v.size() != 6) fail(p, component(b), "<inertia> needs 6 numbers (Ixx Iyy Izz Ixy Ixz Iyz), got " +
                                                   std::to_string(v.size()));
      inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
      const InertiaProblem problem = inertiaProblem(inertia);
      if (!problem.message.empty()) warnOrFail(p, component(b), problem.message, problem.breaksDynamics);
    } else if (const std::optional<Eigen::Matrix3d> old = openSim3Inertia(b)) {
      inertia = *old;
      const InertiaProblem problem = inertiaProblem(inertia);
      if (!problem.message.empty()) warnOrFail(child(b, "inertia_xx"), component(b), problem.message, problem.breaksDynamics);
    } else {
      fail(b, component(b), "missing <inertia>");
    }
    const RigidTransform& X = linkFrame(link.name);
    link.centerOfMass = apply(X, com);
    const Eigen::Matrix3d I = X.rotation * inertia * X.rotation.transpose();
    link.inertia = 0.5 * (I + I.transpose());
    spec_.links.push_back(std::move(link));
  }
}

// The body frame in predgait's link frame (identity unless a joint moved it).
const RigidTransform& Importer::linkFrame(const std::string& body) const {
  static const RigidTransform identity;
  auto it = linkFromBody_.find(body);
  return it == linkFromBody_.end() ? identity : it->second;
}

// A point given in an OpenSim frame, in predgait's link frame.
std::pair<std::string, RigidTransform> Importer::frameInLink(const BodyFrame& f) const {
  return {f.body, compose(linkFrame(f.body), f.inBody)};
}

}  // namespace predgait::osim_import
