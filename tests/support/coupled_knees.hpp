#pragma once
// The 3D test biped with knees whose centre slides with the knee angle, as
// in OpenSim's gait2392 / Rajagopal models (a CustomJoint whose translations
// are SimmSplines of the knee angle): two coupled translation axes before
// each knee rotation. The knot values follow the shape of gait2392's knee
// translations (Delp et al. 1990: a few mm forward-backward, ~1 cm vertical
// over the flexion range), shifted so that the knee centre is where the
// model file puts it at full extension. Test data only.
#include <string>

#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_spec.hpp"

namespace predgait::testing {

inline ModelSpec withCoupledKnees(ModelSpec spec) {
  const std::vector<double> angle = {-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066,
                                     -0.174533, 0.0, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944};
  const std::vector<double> forward = {-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031,
                                       -0.0045, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525};
  const std::vector<double> vertical = {-0.0046, 0.0098, 0.019, 0.0204, 0.0165, 0.0094, 0.0028,
                                        0.0, -0.0033, -0.0063, -0.0103, -0.0139, -0.0163};
  for (JointSpec& joint : spec.joints) {
    if (joint.name.rfind("knee", 0) != 0 || joint.axes.size() != 1) continue;
    const std::string knee = joint.axes[0].coordinate;
    AxisSpec x, y;
    x.kind = y.kind = AxisKind::Translation;
    x.direction = Eigen::Vector3d::UnitX();
    y.direction = Eigen::Vector3d::UnitY();
    x.coordinate = y.coordinate = knee;
    x.function = CoordinateFunction::simmSpline(angle, forward);
    y.function = CoordinateFunction::simmSpline(angle, vertical);
    x.where = y.where = joint.axes[0].where;
    joint.axes.insert(joint.axes.begin(), {x, y});
  }
  return spec;
}

}  // namespace predgait::testing
