#include "predgait/model/model.hpp"

#include <cctype>
#include <filesystem>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "predgait/core/text_numbers.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/physical_ranges.hpp"
#include "predgait/model/simbody_model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/tree_data.hpp"

namespace predgait {

namespace {

// The links welded to a node, summed about its origin in its axes.
void storeMass(const MassSum& sum, multibody::TreeNode& node) {
  node.mass = sum.mass;
  if (sum.mass <= 0.0) return;
  node.centerOfMass = sum.centerOfMass();
  node.inertiaAboutCom = sum.inertiaAboutCenterOfMass();
}

// The mirror of an axis given in ground: the reflection z -> -z (x forward,
// y up, z right). A translation along u mirrors to one along M u; a rotation
// about u (an axial vector) to one about -M u.
Eigen::Vector3d mirroredAxis(const Eigen::Vector3d& inGround, bool rotation) {
  const Eigen::Vector3d m = Eigen::Vector3d(1.0, 1.0, -1.0).cwiseProduct(inGround);
  return rotation ? Eigen::Vector3d(-m) : m;
}

std::string formatVector(const Eigen::Vector3d& v) {
  std::ostringstream ss;
  ss.precision(4);
  ss << "(" << v.x() << " " << v.y() << " " << v.z() << ")";
  return ss.str();
}

}  // namespace

std::string mirroredName(const std::string& name) {
  if (text::endsWith(name, "_l")) return name.substr(0, name.size() - 2) + "_r";
  if (text::endsWith(name, "_r")) return name.substr(0, name.size() - 2) + "_l";
  return name;
}

Model Model::fromFile(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".osim")
    throw InputError({path, 0}, "model file",
                     "Model::fromFile reads predgait model files (URDF); an OpenSim model is read by "
                     "run::readModelFile (predgait/run/model_file.hpp) or importOsimFile");
  return Model(parseModelFile(path));
}

Model::Model(ModelSpec spec) : spec_(std::make_shared<const ModelSpec>(std::move(spec))) {
  buildTree();
  buildMirrorMap();
  simbody_ = std::make_shared<const SimbodyModel>(*this);
}

void Model::buildTree() {
  const ModelSpec& s = *spec_;
  std::map<std::string, std::vector<const JointSpec*>> childJoints;
  for (const JointSpec& j : s.joints) childJoints[j.parent].push_back(&j);

  std::vector<multibody::TreeNode> nodes;
  std::vector<MassSum> massOfNode;
  std::vector<std::pair<int, std::string>> coupledNodes;  // node, coordinate name
  bodies_.clear();
  Body ground;
  ground.name = s.groundLink;
  bodies_.push_back(ground);

  // Depth-first from the ground, joints in file order: each joint's nodes
  // are created just before its child's subtree, so nodes are in preorder
  // and the node order is the coordinate order.
  std::function<void(const std::string&, int, const RigidTransform&)> visit =
      [&](const std::string& link, int parentNode, const RigidTransform& linkInNode) {
        const auto found = childJoints.find(link);
        if (found == childJoints.end()) return;
        for (const JointSpec* joint : found->second) {
          const LinkSpec* child = s.findLink(joint->child);
          if (!child) throw InputError(joint->where, "joint name=\"" + joint->name + "\"", "unknown child link");
          const RigidTransform jointInNode = linkInNode * joint->origin;
          Body body;
          body.name = child->name;
          body.mass = child->hasInertial ? child->mass : 0.0;
          body.centerOfMass = child->centerOfMass;
          body.inertia = child->inertia;
          if (joint->axes.empty()) {
            // Welded: the child rides on the parent's node.
            body.node = parentNode;
            body.inNode = jointInNode;
            if (parentNode >= 0) massOfNode[parentNode].add(*child, jointInNode);
          } else {
            int parent = parentNode;
            for (size_t a = 0; a < joint->axes.size(); ++a) {
              const AxisSpec& axis = joint->axes[a];
              multibody::TreeNode node;
              node.name = axis.coordinate;
              node.parent = parent;
              node.kind = axis.kind == AxisKind::Rotation ? multibody::NodeKind::Revolute
                                                          : multibody::NodeKind::Prismatic;
              if (a == 0) {
                node.placementRotation = jointInNode.rotation;
                node.placementTranslation = jointInNode.translation;
              }
              node.axis = axis.direction.normalized();
              parent = static_cast<int>(nodes.size());
              massOfNode.emplace_back();
              if (axis.function) {
                // A coupled axis: its coordinate is numbered once every direct axis is.
                node.name = joint->name + ":" + axis.coordinate + ":" + std::to_string(a);
                node.coupling = std::make_shared<const CoordinateFunction>(*axis.function);
                coupledNodes.emplace_back(static_cast<int>(nodes.size()), axis.coordinate);
                nodes.push_back(node);
                continue;
              }
              node.coordinate = static_cast<int>(coordinates_.size());
              nodes.push_back(node);
              Coordinate c;
              c.name = axis.coordinate;
              c.kind = axis.kind;
              c.joint = joint->name;
              c.floatingBase = (joint->parent == s.groundLink);
              coordinates_.push_back(c);
            }
            body.node = parent;
            body.inNode = RigidTransform();
            massOfNode[parent].add(*child, body.inNode);
          }
          bodies_.push_back(body);
          visit(child->name, body.node, body.inNode);
        }
      };
  visit(s.groundLink, -1, RigidTransform());
  for (size_t i = 0; i < nodes.size(); ++i) storeMass(massOfNode[i], nodes[i]);
  for (const auto& [node, coordinate] : coupledNodes) {
    nodes[node].coordinate = findCoordinate(coordinate);
    if (nodes[node].coordinate < 0)
      throw InputError({s.file, 0}, "joint axis " + nodes[node].name,
                       "follows coordinate \"" + coordinate + "\", which no axis drives directly");
  }
  tree_ = std::make_shared<const multibody::KinematicTree>(std::move(nodes), s.gravity);

  for (Coordinate& c : coordinates_) {
    const CoordinateSpec* cs = s.findCoordinate(c.name);
    if (!cs) throw InputError({s.file, 0}, "coordinate name=\"" + c.name + "\"", "no coordinate specification");
    c.lower = cs->lower;
    c.upper = cs->upper;
    c.defaultValue = cs->defaultValue;
    c.damping = cs->damping;
    c.limitTorque = cs->limitTorque;
  }
}

std::string Model::coordinateElement(const std::string& name) const {
  // Mirror settings live on <predgait:coordinate>, whatever defines the coordinate.
  return spec_->openSim ? elementWords(*spec_).element(ModelElementKind::Coordinate, name)
                        : "predgait:coordinate name=\"" + name + "\"";
}

void Model::buildMirrorMap() {
  const ModelSpec& s = *spec_;
  // Axis directions in ground at the default posture decide the signs
  // (mirroredAxis).
  multibody::TreeData data(*tree_);
  multibody::forwardKinematics(*tree_, data, defaultCoordinates());
  auto groundAxis = [&](int coordinate) -> Eigen::Vector3d {
    const int i = tree_->coordinateNode(coordinate);
    return data.rotation[i] * tree_->node(i).axis;
  };

  for (int i = 0; i < numCoordinates(); ++i) {
    Coordinate& c = coordinates_[i];
    const CoordinateSpec* cs = s.findCoordinate(c.name);
    const std::string element = coordinateElement(c.name);
    const std::string partnerLabel = partnerName(*cs);
    const int partner = findCoordinate(partnerLabel);
    // OpenSim files have no mirror property: the names pair the sides.
    if (partner < 0 && s.openSim)
      throw InputError(cs->where, element,
                       "has no mirror partner: predgait pairs an OpenSim model's left and right coordinates by their "
                       "names (_l and _r endings), and the model has no coordinate \"" + partnerLabel +
                           "\"; give the other side that coordinate, remove this one's leg with a remove_links model "
                           "edit (docs/model-edits.md), or convert the model (predgait convert) and name its partner "
                           "with mirror=\"...\" on a <predgait:coordinate> element");
    if (partner < 0)
      throw InputError(cs->where, element,
                       "mirror partner \"" + partnerLabel + "\" does not exist (name it with mirror=\"...\")");
    if (coordinates_[partner].kind != c.kind)
      throw InputError(cs->where, element,
                       "mirror partner \"" + partnerLabel + "\" is not the same kind of axis (rotation/translation)");
    c.mirror = partner;
    if (cs->mirrorSign) {
      c.mirrorSign = *cs->mirrorSign;
      continue;
    }
    const Eigen::Vector3d mirrored = mirroredAxis(groundAxis(i), c.kind == AxisKind::Rotation);
    const double d = mirrored.dot(groundAxis(partner));
    if (std::abs(d - 1.0) < 1e-6) {
      c.mirrorSign = 1;
    } else if (std::abs(d + 1.0) < 1e-6) {
      c.mirrorSign = -1;
    } else {
      throw InputError(cs->where, element,
                       "cannot derive the mirror sign: the mirrored axis " + formatVector(mirrored) +
                           " is not parallel to the axis " + formatVector(groundAxis(partner)) + " of \"" +
                           partnerLabel + "\" at the default posture (give mirror_sign=\"+1\" or \"-1\")");
    }
  }
  for (int i = 0; i < numCoordinates(); ++i) {
    const Coordinate& c = coordinates_[i];
    const Coordinate& p = coordinates_[c.mirror];
    if (p.mirror != i || p.mirrorSign != c.mirrorSign) {
      const CoordinateSpec* cs = s.findCoordinate(c.name);
      throw InputError(cs->where, coordinateElement(c.name),
                       "mirror map is not symmetric: \"" + c.name + "\" -> \"" + p.name + "\" (sign " +
                           std::to_string(c.mirrorSign) + ") but \"" + p.name + "\" -> \"" +
                           coordinates_[p.mirror].name + "\" (sign " + std::to_string(p.mirrorSign) + ")");
    }
  }
  for (Body& b : bodies_) {
    const int partner = findBody(mirroredName(b.name));
    b.mirror = partner >= 0 ? partner : findBody(b.name);
  }
}

std::string Model::coupledAxesMirrorProblem() const {
  if (!tree_->hasCoupledNodes()) return "";
  multibody::TreeData data(*tree_);
  multibody::forwardKinematics(*tree_, data, defaultCoordinates());
  auto groundAxis = [&](int k) -> Eigen::Vector3d { return data.rotation[k] * tree_->node(k).axis; };
  for (int c = 0; c < numCoordinates(); ++c) {
    const Coordinate& right = coordinates_[c];
    const Coordinate& left = coordinates_[right.mirror];
    const std::vector<int>& a = tree_->coordinateNodes(c);
    const std::vector<int>& b = tree_->coordinateNodes(right.mirror);
    const std::string pair = "coordinate \"" + right.name + "\" and its mirror \"" + left.name + "\"";
    if (a.size() != b.size())
      return pair + " drive " + std::to_string(a.size() - 1) + " and " + std::to_string(b.size() - 1) + " coupled axes";
    for (size_t i = 1; i < a.size(); ++i) {
      const multibody::TreeNode& na = tree_->node(a[i]);
      const multibody::TreeNode& nb = tree_->node(b[i]);
      const std::string which = pair + ", coupled axis " + std::to_string(i) + ": ";
      if (na.kind != nb.kind) return which + "a rotation against a translation";
      const Eigen::Vector3d mirrored = mirroredAxis(groundAxis(a[i]), na.kind == multibody::NodeKind::Revolute);
      const double d = mirrored.dot(groundAxis(b[i]));
      if (std::abs(std::abs(d) - 1.0) > 1e-6) return which + "the axes are not mirror images at the default posture";
      const double sign = d > 0.0 ? 1.0 : -1.0;
      for (int k = 0; k <= 10; ++k) {
        const double q = right.lower + (right.upper - right.lower) * k / 10.0;
        const double fa = na.coupling->value(q), fb = nb.coupling->value(right.mirrorSign * q);
        if (std::abs(fb - sign * fa) > 1e-9 * (1.0 + std::abs(fa)))
          return which + "the functions differ at " + right.name + " = " + text::shortNumber(q) + " (" +
                 text::shortNumber(fa) + " against " + text::shortNumber(sign * fb) + " mirrored)";
      }
    }
  }
  return "";
}

int Model::findCoordinate(const std::string& name) const {
  for (int i = 0; i < numCoordinates(); ++i)
    if (coordinates_[i].name == name) return i;
  return -1;
}

int Model::findBody(const std::string& name) const {
  for (size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].name == name) return static_cast<int>(i);
  return -1;
}

double Model::totalMass() const {
  double m = 0.0;
  for (const Body& b : bodies_) m += b.mass;
  return m;
}

multibody::Station Model::station(int body, const Eigen::Vector3d& pointInLink) const {
  const Body& b = bodies_.at(body);
  return multibody::Station{b.node, b.inNode.rotation * pointInLink + b.inNode.translation};
}

multibody::Station Model::station(const std::string& link, const Eigen::Vector3d& pointInLink) const {
  const int b = findBody(link);
  if (b < 0) throw Error("model " + name() + ": no link named \"" + link + "\"");
  return station(b, pointInLink);
}

Eigen::VectorXd Model::defaultCoordinates() const {
  Eigen::VectorXd q(numCoordinates());
  for (int i = 0; i < numCoordinates(); ++i) q[i] = coordinates_[i].defaultValue;
  return q;
}

Eigen::VectorXd Model::lowerBounds() const {
  Eigen::VectorXd q(numCoordinates());
  for (int i = 0; i < numCoordinates(); ++i) q[i] = coordinates_[i].lower;
  return q;
}

Eigen::VectorXd Model::upperBounds() const {
  Eigen::VectorXd q(numCoordinates());
  for (int i = 0; i < numCoordinates(); ++i) q[i] = coordinates_[i].upper;
  return q;
}

}  // namespace predgait
