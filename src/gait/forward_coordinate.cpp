#include "predgait/gait/forward_coordinate.hpp"

#include <cmath>

#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/tree_data.hpp"

namespace predgait::gait {

int forwardCoordinateIndex(const Model& model, const std::string& name) {
  multibody::TreeData data(model.tree());
  multibody::forwardKinematics(model.tree(), data, Eigen::VectorXd::Zero(model.numCoordinates()));
  // The ground-frame direction of translation j at q = 0.
  auto direction = [&](int j) -> Eigen::Vector3d {
    const int node = model.tree().coordinateNode(j);
    return data.rotation[node] * model.tree().node(node).axis;
  };
  auto isForward = [&](int j) {
    const Coordinate& c = model.coordinate(j);
    return c.floatingBase && c.kind == AxisKind::Translation && direction(j).x() > 0.99;
  };
  std::string forward;
  for (int j = 0; j < model.numCoordinates() && forward.empty(); ++j)
    if (isForward(j)) forward = model.coordinate(j).name;
  const std::string rule = "the forward coordinate must be the x translation of the floating base (the direction of "
                           "travel, whose displacement over the half cycle is the speed)";
  const std::string hint = forward.empty() ? "; model " + model.name() + " has none"
                                           : ": \"" + forward + "\" in model " + model.name();
  const int j = model.findCoordinate(name);
  if (j < 0)
    throw Error("gait problem: forward_coordinate \"" + name + "\": model " + model.name() +
                " has no such coordinate; " + rule + hint);
  if (isForward(j)) return j;
  const Coordinate& c = model.coordinate(j);
  std::string what;
  if (c.kind != AxisKind::Translation) {
    what = "a rotation";
  } else if (!c.floatingBase) {
    what = "a translation of joint " + c.joint + ", not of the floating base";
  } else {
    const Eigen::Vector3d d = direction(j);
    const int axis = std::abs(d.y()) > 0.99 ? 1 : std::abs(d.z()) > 0.99 ? 2 : std::abs(d.x()) > 0.99 ? 0 : -1;
    what = axis == 1   ? "the floating base's vertical (y) translation"
           : axis == 2 ? "the floating base's lateral (z) translation"
           : axis == 0 ? "the floating base's translation along -x (backwards)"
                       : "a floating-base translation oblique to the ground axes";
  }
  throw Error("gait problem: forward_coordinate \"" + name + "\" is " + what + "; " + rule + hint);
}

}  // namespace predgait::gait
