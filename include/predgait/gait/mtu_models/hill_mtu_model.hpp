#pragma once
// "hill": De Groote et al. 2016's Hill-type MTU (muscle/hill_mtu.hpp). A
// compliant tendon has the normalised tendon force F~_T as a state, its rate
// dF~_T/dt as a slack control and the tendon equilibrium as a residual row;
// F = F_max F~_T. A rigid tendon (the file's rigid_tendon, or
// MuscleModelSettings::rigidTendons) has neither: F(l_MT, v_MT, a) is
// explicit. Output: F~_T (F / F_max with a rigid tendon).
#include <vector>

#include "predgait/gait/mtu_model.hpp"
#include "predgait/muscle/hill_mtu.hpp"

namespace predgait::gait {

class HillMtuModel final : public MtuModel {
public:
  static constexpr const char* kName = "hill";
  /// Its one kind of own state.
  static constexpr int kTendonForce = 0;

  explicit HillMtuModel(const MtuModelSetup& setup);
  std::string name() const override { return kName; }

  int numStateKinds() const override { return 1; }
  bool hasState(int mtu, int) const override { return compliant(mtu); }
  MtuState state(int mtu, int kind, const GaitProblemSettings& settings) const override;
  void coldStart(int mtu, double length, double activation, const GaitProblemSettings& settings,
                 double* states) const override;

  std::vector<int> forceInputs(int mtu) const override;
  std::vector<MtuResidual> residuals(int mtu) const override;
  std::vector<int> residualInputs(int mtu, int row) const override;
  void evaluate(int mtu, const double* inputs, MtuEvaluation& out) const override;

  std::vector<MtuOutput> outputs() const override;
  void evaluateOutputs(int mtu, const double* inputs, const MtuEvaluation& evaluation, double* values) const override;

  /// For the terms that need the fibre state (the metabolic energy rate).
  const muscle::HillMtuParameters& parameters(int mtu) const { return parameters_[mtu]; }
  bool compliant(int mtu) const { return compliant_[mtu]; }

private:
  std::vector<muscle::HillMtuParameters> parameters_;
  std::vector<bool> compliant_;
};

}  // namespace predgait::gait
