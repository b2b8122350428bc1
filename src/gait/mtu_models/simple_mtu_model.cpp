#include "predgait/gait/mtu_models/simple_mtu_model.hpp"

#include "predgait/model/force_element_parameters.hpp"

namespace predgait::gait {

SimpleMtuModel::SimpleMtuModel(const MtuModelSetup& setup) {
  const Model& model = setup.model;
  const ModelSpec& spec = model.spec();
  const double bodyWeight = model.totalMass() * spec.gravity.norm();
  for (size_t m = 0; m < spec.muscles.size(); ++m) {
    const MuscleSpec& ms = spec.muscles[m];
    const geometry::MuscleGeometry& g = setup.geometry.muscles[m];
    // The seed study's rest length: every spanned coordinate mid-range.
    Eigen::VectorXd mid(g.coordinates.size());
    for (size_t j = 0; j < g.coordinates.size(); ++j) {
      const Coordinate& c = model.coordinate(g.coordinates[j]);
      mid[j] = 0.5 * (c.lower + c.upper);
    }
    muscle::SimpleMtuParameters p =
        simpleMtuParameters(ms, g.fit.polynomial.value(mid), setup.settings.simplePassiveStiffness);
    if (setup.settings.simpleMaxForceBodyWeights > 0.0)
      p.maxIsometricForce = ms.maxForceScale * setup.settings.simpleMaxForceBodyWeights * bodyWeight;
    parameters_.push_back(p);
  }
}

void SimpleMtuModel::evaluate(int mtu, const double* in, MtuEvaluation& out) const {
  muscle::SimpleMtuOutput s;
  muscle::evaluateSimpleMtu(parameters_[mtu], in[kMtuLength], in[kMtuActivation], s);
  out.force = s.force;
  out.dForce[kMtuLength] = s.dForce_dLength;
  out.dForce[kMtuActivation] = s.dForce_dActivation;
}

std::vector<MtuOutput> SimpleMtuModel::outputs() const {
  return {{"normalized_tendon_forces", "_normalized_tendon_force"}};
}

void SimpleMtuModel::evaluateOutputs(int mtu, const double*, const MtuEvaluation& e, double* values) const {
  values[0] = e.force / parameters_[mtu].maxIsometricForce;
}

}  // namespace predgait::gait
