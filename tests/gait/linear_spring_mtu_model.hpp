#pragma once
// A toy MTU model, added from outside the library to show what a new model
// takes (tests/gait/test_mtu_model.cpp registers and tests it): this file
// and one registration line, nothing else. A linear spring and damper beside
// the activation,
//
//   F = F_max (a + k (l_MT / l_rest - 1) + c v_MT / l_rest),
//
// F_max the file's max_isometric_force, l_rest the file's rest_length or
// else l_opt + l_ts (the MTU's length with fibre and tendon at rest),
// k = 0.5 and c = 0.05 s. No own state, no residual row; its output is the
// spring strain l_MT / l_rest - 1.
#include <vector>

#include "predgait/gait/mtu_model.hpp"
#include "predgait/model/model_spec.hpp"

namespace predgait::testing {

class LinearSpringMtuModel final : public gait::MtuModel {
public:
  static constexpr const char* kName = "linear_spring";
  static constexpr double kStiffness = 0.5;
  static constexpr double kDamping = 0.05;  ///< s

  explicit LinearSpringMtuModel(const gait::MtuModelSetup& setup) {
    for (const MuscleSpec& ms : setup.model.spec().muscles) {
      maxForce_.push_back(ms.maxIsometricForce);
      restLength_.push_back(ms.restLength.value_or(ms.optimalFiberLength + ms.tendonSlackLength));
    }
  }
  std::string name() const override { return kName; }

  std::vector<int> forceInputs(int) const override {
    return {gait::kMtuLength, gait::kMtuLengtheningSpeed, gait::kMtuActivation};
  }
  void evaluate(int mtu, const double* in, gait::MtuEvaluation& out) const override {
    const double Fmax = maxForce_[mtu], l0 = restLength_[mtu];
    const double strain = in[gait::kMtuLength] / l0 - 1.0;
    out.force = Fmax * (in[gait::kMtuActivation] + kStiffness * strain + kDamping * in[gait::kMtuLengtheningSpeed] / l0);
    out.dForce[gait::kMtuLength] = Fmax * kStiffness / l0;
    out.dForce[gait::kMtuLengtheningSpeed] = Fmax * kDamping / l0;
    out.dForce[gait::kMtuActivation] = Fmax;
  }

  std::vector<gait::MtuOutput> outputs() const override { return {{"spring_strains", "_spring_strain"}}; }
  void evaluateOutputs(int mtu, const double* in, const gait::MtuEvaluation&, double* values) const override {
    values[0] = in[gait::kMtuLength] / restLength_[mtu] - 1.0;
  }

private:
  std::vector<double> maxForce_, restLength_;
};

}  // namespace predgait::testing
