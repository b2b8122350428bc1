#include "predgait/gait/mtu_models/hill_mtu_model.hpp"

#include "predgait/gait/gait_problem.hpp"
#include "predgait/model/force_element_parameters.hpp"

namespace predgait::gait {

namespace {
// A compliant MTU's one own state and its rate, among its inputs.
constexpr int kNormTendonForce = kMtuFirstState;
constexpr int kNormTendonForceRate = kMtuFirstState + 1;
static_assert(int(kMtuLength) == muscle::kHillLength && int(kMtuLengtheningSpeed) == muscle::kHillLengtheningSpeed &&
                  int(kMtuActivation) == muscle::kHillActivation && kNormTendonForce == muscle::kHillNormTendonForce &&
                  kNormTendonForceRate == muscle::kHillNormTendonForceRate,
              "a compliant Hill MTU's inputs are HillMtuInputIndex's");
}  // namespace

HillMtuModel::HillMtuModel(const MtuModelSetup& setup) {
  for (const MuscleSpec& ms : setup.model.spec().muscles) {
    parameters_.push_back(hillMtuParameters(ms));
    compliant_.push_back(!(setup.settings.rigidTendons || ms.rigidTendon));
  }
}

MtuState HillMtuModel::state(int, int, const GaitProblemSettings& s) const {
  MtuState x;
  x.suffix = "_tendon_force";
  x.bounds = ocp::Bounds(0.0, s.maxNormTendonForce);
  x.rateBounds = ocp::Bounds(-s.maxNormTendonForceRate, s.maxNormTendonForceRate);
  return x;
}

void HillMtuModel::coldStart(int mtu, double length, double activation, const GaitProblemSettings& s,
                             double* states) const {
  // The tendon force in equilibrium with the activation, at rest.
  states[0] = muscle::equilibriumNormTendonForce(parameters_[mtu], length, 0.0, activation, 0.0, 0.0,
                                                 s.maxNormTendonForce);
}

std::vector<int> HillMtuModel::forceInputs(int mtu) const {
  // F = F_max F~_T, or the rigid tendon's F(l_MT, v_MT, a).
  if (compliant(mtu)) return {kNormTendonForce};
  return {kMtuLength, kMtuLengtheningSpeed, kMtuActivation};
}

std::vector<MtuResidual> HillMtuModel::residuals(int mtu) const {
  if (compliant(mtu)) return {{"tendon equilibrium", 1.0}};
  return {};
}

std::vector<int> HillMtuModel::residualInputs(int, int) const {
  return {kMtuLength, kMtuLengtheningSpeed, kMtuActivation, kNormTendonForce, kNormTendonForceRate};
}

void HillMtuModel::evaluate(int mtu, const double* in, MtuEvaluation& out) const {
  const muscle::HillMtuParameters& p = parameters_[mtu];
  if (compliant(mtu)) {
    const muscle::HillMtuInput hi{in[kMtuLength], in[kMtuLengtheningSpeed], in[kMtuActivation], in[kNormTendonForce],
                                  in[kNormTendonForceRate]};
    muscle::HillMtuOutput h;
    muscle::evaluateHillMtu(p, hi, h);
    out.force = h.tendonForce;
    out.dForce[kNormTendonForce] = h.dTendonForce_dNormTendonForce;
    out.residual[0] = h.residual;
    for (int c = 0; c < static_cast<int>(h.dResidual.size()); ++c) out.dResidual(0, c) = h.dResidual[c];
  } else {
    muscle::RigidTendonMtuOutput r;
    muscle::evaluateRigidTendonMtu(p, in[kMtuLength], in[kMtuLengtheningSpeed], in[kMtuActivation], r);
    out.force = r.force;
    out.dForce[kMtuLength] = r.dForce_dLength;
    out.dForce[kMtuLengtheningSpeed] = r.dForce_dLengtheningSpeed;
    out.dForce[kMtuActivation] = r.dForce_dActivation;
  }
}

std::vector<MtuOutput> HillMtuModel::outputs() const {
  return {{"normalized_tendon_forces", "_normalized_tendon_force"}};
}

void HillMtuModel::evaluateOutputs(int mtu, const double* in, const MtuEvaluation& e, double* values) const {
  values[0] = compliant(mtu) ? in[kNormTendonForce] : e.force / parameters_[mtu].maxIsometricForce;
}

}  // namespace predgait::gait
