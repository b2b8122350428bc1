#pragma once
// The length of a muscle path as a function of the coordinates, for
// central-difference checks of moment arms (numdiff::checkJacobian).
#include <Eigen/Core>

#include "predgait/geometry/muscle_path.hpp"
#include "predgait/model/model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/numdiff/central_difference.hpp"

namespace predgait::testing {

inline numdiff::VectorFunction pathLengthFunction(const Model& model, const geometry::MusclePath& path) {
  return [&model, &path](const Eigen::VectorXd& q) {
    multibody::TreeData data(model.tree());
    multibody::forwardKinematics(model.tree(), data, q);
    geometry::PathGeometry out;
    geometry::evaluatePath(model, data, path, q, out);
    return Eigen::VectorXd::Constant(1, out.length);
  };
}

}  // namespace predgait::testing
