#pragma once
// "simple": the seed study's architecture-free MTU (muscle/simple_mtu.hpp),
// F = F_max (a + P(l_MT / l_rest)): no own state, no residual. l_rest is the
// file's rest_length or the MTU length with every spanned coordinate
// mid-range; k_MTU the file's or the problem's; F_max the file's or
// MuscleModelSettings::simpleMaxForceBodyWeights body weights (times the
// MTU's max_force_scale). Output: F / F_max as the normalised tendon force.
#include <vector>

#include "predgait/gait/mtu_model.hpp"
#include "predgait/muscle/simple_mtu.hpp"

namespace predgait::gait {

class SimpleMtuModel final : public MtuModel {
public:
  static constexpr const char* kName = "simple";

  explicit SimpleMtuModel(const MtuModelSetup& setup);
  std::string name() const override { return kName; }

  std::vector<int> forceInputs(int) const override { return {kMtuLength, kMtuActivation}; }
  void evaluate(int mtu, const double* inputs, MtuEvaluation& out) const override;

  std::vector<MtuOutput> outputs() const override;
  void evaluateOutputs(int mtu, const double* inputs, const MtuEvaluation& evaluation, double* values) const override;

  const muscle::SimpleMtuParameters& parameters(int mtu) const { return parameters_[mtu]; }

private:
  std::vector<muscle::SimpleMtuParameters> parameters_;
};

}  // namespace predgait::gait
