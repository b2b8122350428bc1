#pragma once
// A synthetic optimal control problem with the block structure of the
// implicit-dynamics gait problem (docs/architecture.md, "Where the time goes"):
// per node coordinates q, speeds qdot, activations a and normalised tendon
// forces F (states) and accelerations qddot, da/dt and dF/dt (slack
// controls); trivial explicit dynamics; path constraints = inverse-dynamics
// residuals dense in the node's q, qdot, qddot plus muscle terms, one
// tendon-equilibrium row per muscle touching its own states and the 1-3
// coordinates it crosses, and two activation-dynamics inequalities per
// muscle; objective = weighted integrals / distance travelled; boundary =
// left-right mirror of the initial state (forward translation excepted) and
// the average speed. The functions are made up but smooth, with exact
// derivatives, so timings and Ipopt's behaviour are those of a real solve
// of this size. Used by bench/bench_collocation.cpp and by the tests.
#include <memory>
#include <vector>

#include "predgait/ocp/problem.hpp"

namespace predgait::ocp {

struct SyntheticGaitSizes {
  int coordinates = 18;   ///< q[0] is the forward translation
  int muscles = 72;       ///< even: the second half mirrors the first
  unsigned seed = 1;      ///< muscle paths and moment arms
  double speed = 1.0;     ///< average forward speed, m/s
};

class SyntheticGaitProblem : public Problem {
public:
  explicit SyntheticGaitProblem(SyntheticGaitSizes sizes = {});

  std::unique_ptr<Workspace> createWorkspace() const override;
  void evaluateNode(const NodeInput& in, NodeOutput& out, Workspace* ws) const override;
  void evaluateEndpoint(const EndpointInput& in, EndpointOutput& out, Workspace* ws) const override;

  const SyntheticGaitSizes& sizes() const { return sizes_; }
  /// The mirror map: x_f[i] = sign[i] * x_0[source[i]] (i != forward translation).
  const std::vector<int>& mirrorSource() const { return mirrorSource_; }
  const std::vector<double>& mirrorSign() const { return mirrorSign_; }

private:
  int q(int i) const { return i; }
  int qd(int i) const { return sizes_.coordinates + i; }
  int a(int m) const { return 2 * sizes_.coordinates + m; }
  int F(int m) const { return 2 * sizes_.coordinates + sizes_.muscles + m; }
  int qdd(int i) const { return i; }
  int dadt(int m) const { return sizes_.coordinates + m; }
  int dF(int m) const { return sizes_.coordinates + sizes_.muscles + m; }

  SyntheticGaitSizes sizes_;
  std::vector<std::vector<int>> crossed_;       // per muscle: coordinates it crosses
  std::vector<std::vector<double>> momentArm_;  // per muscle, per crossed coordinate
  std::vector<double> mass_, gravity_;
  std::vector<std::vector<double>> coupling_;
  std::vector<int> mirrorSource_;
  std::vector<double> mirrorSign_;
  double weights_[4] = {1.0, 1e-4, 1e-4, 1e-4};
  double fmax_ = 100.0, tauAct_ = 0.015, tauDeact_ = 0.06;
  // Entry indices of the declared patterns, filled in the constructor.
  std::vector<int> idQ_, idQd_, idQdd_;          // [row * nq + col]
  std::vector<std::vector<int>> idF_;            // per coordinate row: per muscle crossing it
  std::vector<std::vector<int>> idFOf_;          // muscles crossing each coordinate
  std::vector<int> tA_, tF_, tdF_;               // tendon rows
  std::vector<std::vector<int>> tQ_, tQd_;
  std::vector<int> actLoA_, actLoU_, actHiA_, actHiU_;
  std::vector<int> Lrow_[4];
  std::vector<int> bMirror0_, bMirrorF_;
  int bSpeedX0_ = -1, bSpeedXf_ = -1, bSpeedT_ = -1;
};

}  // namespace predgait::ocp
