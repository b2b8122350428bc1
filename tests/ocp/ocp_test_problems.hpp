#pragma once
// Small optimal control problems with known answers, shared by the ocp tests.
#include <cmath>

#include "predgait/ocp/problem.hpp"
#include "predgait/ocp/transcription.hpp"

namespace predgait::ocp::testing {

/// A Radau-3 mesh of `intervals` evaluated on one thread (the solver tests').
inline TranscriptionOptions oneThreadMesh(int intervals) {
  TranscriptionOptions o;
  o.intervals = intervals;
  o.threads = 1;
  return o;
}

/// Rest-to-rest double integrator, x'' = u on [0, 1], x: 0 -> 1, minimum
/// ∫ u² dt. Optimum u = 6 - 12 t, x = 3t² - 2t³, cost 12. In the implicit
/// form the acceleration is a slack control w with dv/dt = w and the path
/// constraint w - u = 0 (the gait problem's pattern).
class DoubleIntegratorEffort : public Problem {
public:
  explicit DoubleIntegratorEffort(bool implicit = false) : implicit_(implicit) {
    addState("x", {-10, 10}, Bounds::fixed(0), Bounds::fixed(1));
    addState("v", {-10, 10}, Bounds::fixed(0), Bounds::fixed(0));
    addControl("u", {-50, 50});
    if (implicit_) addControl("w", {-50, 50});
    addIntegral("effort");
    setFinalTimeBounds(Bounds::fixed(1.0));
    dynamicsSparsity().add(0, nodeX(1));
    dynamicsSparsity().add(1, nodeU(implicit_ ? 1 : 0));
    if (implicit_) {
      addPathConstraint("accel", Bounds::fixed(0));
      pathSparsity().add(0, nodeU(0));
      pathSparsity().add(0, nodeU(1));
    }
    integrandSparsity().add(0, nodeU(0));
  }
  void evaluateNode(const NodeInput& in, NodeOutput& out, Workspace*) const override {
    if (out.f) {
      out.f[0] = in.x[1];
      out.f[1] = implicit_ ? in.u[1] : in.u[0];
    }
    if (out.fJac) out.fJac[0] = out.fJac[1] = 1.0;
    if (out.g) out.g[0] = in.u[1] - in.u[0];
    if (out.gJac) {
      out.gJac[0] = -1.0;
      out.gJac[1] = 1.0;
    }
    if (out.L) out.L[0] = in.u[0] * in.u[0];
    if (out.LJac) out.LJac[0] = 2.0 * in.u[0];
  }
  void evaluateEndpoint(const EndpointInput& in, EndpointOutput& out, Workspace*) const override {
    if (out.objective) *out.objective = in.integrals[0];
    if (out.objectiveGradient) out.objectiveGradient[endI(0)] = 1.0;
  }

private:
  bool implicit_;
};

/// Minimum time for x'' = u, |u| <= 1, from rest at 0 to rest at 1:
/// bang-bang, switch at T/2, T* = 2.
class MinimumTimeDoubleIntegrator : public Problem {
public:
  MinimumTimeDoubleIntegrator() {
    addState("x", {-5, 5}, Bounds::fixed(0), Bounds::fixed(1));
    addState("v", {-5, 5}, Bounds::fixed(0), Bounds::fixed(0));
    addControl("u", {-1, 1});
    setFinalTimeBounds({0.5, 5.0});
    dynamicsSparsity().add(0, nodeX(1));
    dynamicsSparsity().add(1, nodeU(0));
  }
  void evaluateNode(const NodeInput& in, NodeOutput& out, Workspace*) const override {
    if (out.f) {
      out.f[0] = in.x[1];
      out.f[1] = in.u[0];
    }
    if (out.fJac) out.fJac[0] = out.fJac[1] = 1.0;
  }
  void evaluateEndpoint(const EndpointInput& in, EndpointOutput& out, Workspace*) const override {
    if (out.objective) *out.objective = in.finalTime;
    if (out.objectiveGradient) out.objectiveGradient[endT()] = 1.0;
  }
};

/// A half-period problem with a mirrored boundary mapping, like the gait's:
/// states x1, x2 ("left", "right"), z ("lateral", negated by the mirror)
/// and y ("forward translation", excepted from the mirror, constrained by
/// an average speed). Minimise ∫ x1² + u1² + x2² + u2² + (z - 1)² + u3² + w²
/// on [0, 1] with x' = u, y' = w, x1(0) = 1, y(0) = 0 and
///   x1(1) = x2(0), x2(1) = x1(0), z(1) = -z(0), (y(1) - y(0)) / T = v.
/// Euler-Lagrange: x2(0) = 1/cosh 1, z = 1 - cosh(t - 1/2)/cosh(1/2),
/// w = v; optimal cost 2 tanh 1 + 2 tanh(1/2) + v².
class MirroredPeriodic : public Problem {
public:
  explicit MirroredPeriodic(double speed = 0.5) : speed_(speed) {
    addState("x1", {-4, 4}, Bounds::fixed(1.0), {-4, 4});
    addState("x2", {-4, 4});
    addState("z", {-4, 4});
    addState("y", {-4, 4}, Bounds::fixed(0.0), {-4, 4});
    for (const char* n : {"u1", "u2", "u3", "w"}) addControl(n, {-10, 10});
    addIntegral("cost");
    setFinalTimeBounds(Bounds::fixed(1.0));
    for (int i = 0; i < 4; ++i) dynamicsSparsity().add(i, nodeU(i));
    for (int i = 0; i < 3; ++i) integrandSparsity().add(0, nodeX(i));
    for (int j = 0; j < 4; ++j) integrandSparsity().add(0, nodeU(j));
    // x_f = M x_0 for the mirrored states; the speed for y.
    const int src[3] = {1, 0, 2};
    const double sign[3] = {1, 1, -1};
    for (int i = 0; i < 3; ++i) {
      const int r = addBoundaryConstraint(std::string("mirror_") + stateNames()[i], Bounds::fixed(0));
      boundarySparsity().add(r, endXf(i));
      boundarySparsity().add(r, endX0(src[i]));
      src_[i] = src[i];
      sign_[i] = sign[i];
    }
    const int r = addBoundaryConstraint("speed", Bounds::fixed(speed_));
    boundarySparsity().add(r, endX0(3));
    boundarySparsity().add(r, endXf(3));
    boundarySparsity().add(r, endT());
  }
  double speed() const { return speed_; }
  static double optimalCost(double v) { return 2 * std::tanh(1.0) + 2 * std::tanh(0.5) + v * v; }

  void evaluateNode(const NodeInput& in, NodeOutput& out, Workspace*) const override {
    if (out.f)
      for (int i = 0; i < 4; ++i) out.f[i] = in.u[i];
    if (out.fJac)
      for (int i = 0; i < 4; ++i) out.fJac[i] = 1.0;
    const double x1 = in.x[0], x2 = in.x[1], z = in.x[2];
    if (out.L) {
      double s = x1 * x1 + x2 * x2 + (z - 1) * (z - 1);
      for (int j = 0; j < 4; ++j) s += in.u[j] * in.u[j];
      out.L[0] = s;
    }
    if (out.LJac) {
      out.LJac[0] = 2 * x1;
      out.LJac[1] = 2 * x2;
      out.LJac[2] = 2 * (z - 1);
      for (int j = 0; j < 4; ++j) out.LJac[3 + j] = 2 * in.u[j];
    }
  }
  void evaluateEndpoint(const EndpointInput& in, EndpointOutput& out, Workspace*) const override {
    if (out.objective) *out.objective = in.integrals[0];
    if (out.objectiveGradient) out.objectiveGradient[endI(0)] = 1.0;
    if (out.b) {
      for (int i = 0; i < 3; ++i) out.b[i] = in.xf[i] - sign_[i] * in.x0[src_[i]];
      out.b[3] = (in.xf[3] - in.x0[3]) / in.finalTime;
    }
    if (out.bJac) {
      for (int i = 0; i < 3; ++i) {
        out.bJac[2 * i] = 1.0;
        out.bJac[2 * i + 1] = -sign_[i];
      }
      out.bJac[6] = -1.0 / in.finalTime;
      out.bJac[7] = 1.0 / in.finalTime;
      out.bJac[8] = -(in.xf[3] - in.x0[3]) / (in.finalTime * in.finalTime);
    }
  }

private:
  double speed_;
  int src_[3];
  double sign_[3];
};

/// Minimise ∫ x² + u² on [0, 1], x' = u, x(0) = 1, x(1) = 0: the optimum
/// is x = sinh(1 - t) / sinh(1). For convergence orders.
class ExponentialLq : public Problem {
public:
  ExponentialLq() {
    addState("x", {-2, 2}, Bounds::fixed(1.0), Bounds::fixed(0.0));
    addControl("u", {-10, 10});
    addIntegral("cost");
    setFinalTimeBounds(Bounds::fixed(1.0));
    dynamicsSparsity().add(0, nodeU(0));
    integrandSparsity().add(0, nodeX(0));
    integrandSparsity().add(0, nodeU(0));
  }
  static double exact(double t) { return std::sinh(1.0 - t) / std::sinh(1.0); }
  void evaluateNode(const NodeInput& in, NodeOutput& out, Workspace*) const override {
    if (out.f) out.f[0] = in.u[0];
    if (out.fJac) out.fJac[0] = 1.0;
    if (out.L) out.L[0] = in.x[0] * in.x[0] + in.u[0] * in.u[0];
    if (out.LJac) {
      out.LJac[0] = 2 * in.x[0];
      out.LJac[1] = 2 * in.u[0];
    }
  }
  void evaluateEndpoint(const EndpointInput& in, EndpointOutput& out, Workspace*) const override {
    if (out.objective) *out.objective = in.integrals[0];
    if (out.objectiveGradient) out.objectiveGradient[endI(0)] = 1.0;
  }
};

/// A problem touching every feature the transcription differentiates:
/// free final time, a static parameter, explicit time dependence, path and
/// boundary constraints, two integrals and an endpoint objective mixing
/// everything. Its derivatives can be sabotaged for the checker tests.
class FeatureProblem : public Problem {
public:
  enum class Sabotage { None, WrongDynamicsEntry, WrongPathEntry, MissingPathEntry, WrongIntegrand, WrongEndpoint };

  explicit FeatureProblem(Sabotage s = Sabotage::None, bool freeTime = true) : sabotage_(s) {
    addState("pos", {-3, 3}, Bounds::fixed(0.2), {-3, 3});
    addState("vel", {-4, 4});
    addControl("force", {-20, 20});
    addControl("slack", {-5, 5});
    addParameter("gain", {0.5, 2.0});
    addPathConstraint("mixed", {-10, 10});
    addPathConstraint("slackdef", Bounds::fixed(0));
    addIntegral("effort");
    addIntegral("shape");
    addBoundaryConstraint("return", Bounds::fixed(0));
    addBoundaryConstraint("pace", {0.1, 5});
    setFinalTimeBounds(freeTime ? Bounds{0.5, 3.0} : Bounds::fixed(1.3));
    // f0 = vel, f1 = gain*force - sin(pos) + 0.1 t
    dynamicsSparsity().add(0, nodeX(1));
    dynamicsSparsity().add(1, nodeU(0));
    dynamicsSparsity().add(1, nodeP(0));
    dynamicsSparsity().add(1, nodeX(0));
    dynamicsSparsity().add(1, nodeTime());
    // g0 = pos² + force*gain - t ;  g1 = slack - vel*pos
    pathSparsity().add(0, nodeX(0));
    pathSparsity().add(0, nodeU(0));
    pathSparsity().add(0, nodeP(0));
    if (s != Sabotage::MissingPathEntry) pathSparsity().add(0, nodeTime());
    pathSparsity().add(1, nodeU(1));
    pathSparsity().add(1, nodeX(1));
    pathSparsity().add(1, nodeX(0));
    // L0 = force² + slack² ; L1 = gain*pos² + t*vel
    integrandSparsity().add(0, nodeU(0));
    integrandSparsity().add(0, nodeU(1));
    integrandSparsity().add(1, nodeX(0));
    integrandSparsity().add(1, nodeX(1));
    integrandSparsity().add(1, nodeP(0));
    integrandSparsity().add(1, nodeTime());
    // b0 = xf_pos - gain * x0_pos ; b1 = (xf_vel - x0_vel + 1) / T
    boundarySparsity().add(0, endXf(0));
    boundarySparsity().add(0, endX0(0));
    boundarySparsity().add(0, endP(0));
    boundarySparsity().add(1, endXf(1));
    boundarySparsity().add(1, endX0(1));
    boundarySparsity().add(1, endT());
  }

  void evaluateNode(const NodeInput& in, NodeOutput& out, Workspace*) const override {
    const double pos = in.x[0], vel = in.x[1], force = in.u[0], slack = in.u[1], gain = in.p[0], t = in.t;
    if (out.f) {
      out.f[0] = vel;
      out.f[1] = gain * force - std::sin(pos) + 0.1 * t;
    }
    if (out.fJac) {
      out.fJac[0] = 1.0;
      out.fJac[1] = gain;
      out.fJac[2] = force;
      out.fJac[3] = -std::cos(pos) * (sabotage_ == Sabotage::WrongDynamicsEntry ? 1.5 : 1.0);
      out.fJac[4] = 0.1;
    }
    if (out.g) {
      out.g[0] = pos * pos + force * gain - t;
      out.g[1] = slack - vel * pos;
    }
    if (out.gJac) {
      int k = 0;
      out.gJac[k++] = 2 * pos;
      out.gJac[k++] = gain * (sabotage_ == Sabotage::WrongPathEntry ? 1.01 : 1.0);
      out.gJac[k++] = force;
      if (sabotage_ != Sabotage::MissingPathEntry) out.gJac[k++] = -1.0;
      out.gJac[k++] = 1.0;
      out.gJac[k++] = -pos;
      out.gJac[k++] = -vel;
    }
    if (out.L) {
      out.L[0] = force * force + slack * slack;
      out.L[1] = gain * pos * pos + t * vel;
    }
    if (out.LJac) {
      out.LJac[0] = 2 * force;
      out.LJac[1] = 2 * slack * (sabotage_ == Sabotage::WrongIntegrand ? 0.9 : 1.0);
      out.LJac[2] = 2 * gain * pos;
      out.LJac[3] = t;
      out.LJac[4] = pos * pos;
      out.LJac[5] = vel;
    }
  }

  void evaluateEndpoint(const EndpointInput& in, EndpointOutput& out, Workspace*) const override {
    const double T = in.finalTime, gain = in.p[0];
    const double* I = in.integrals;
    // Φ = I0 + 0.5 I1² + T + gain² + x0_pos * xf_vel
    if (out.objective) *out.objective = I[0] + 0.5 * I[1] * I[1] + T + gain * gain + in.x0[0] * in.xf[1];
    if (out.objectiveGradient) {
      out.objectiveGradient[endI(0)] = 1.0;
      out.objectiveGradient[endI(1)] = I[1];
      out.objectiveGradient[endT()] = 1.0;
      out.objectiveGradient[endP(0)] = 2 * gain * (sabotage_ == Sabotage::WrongEndpoint ? 1.2 : 1.0);
      out.objectiveGradient[endX0(0)] = in.xf[1];
      out.objectiveGradient[endXf(1)] = in.x0[0];
    }
    if (out.b) {
      out.b[0] = in.xf[0] - gain * in.x0[0];
      out.b[1] = (in.xf[1] - in.x0[1] + 1.0) / T;
    }
    if (out.bJac) {
      out.bJac[0] = 1.0;
      out.bJac[1] = -gain;
      out.bJac[2] = -in.x0[0];
      out.bJac[3] = 1.0 / T;
      out.bJac[4] = -1.0 / T;
      out.bJac[5] = -(in.xf[1] - in.x0[1] + 1.0) / (T * T);
    }
  }

private:
  Sabotage sabotage_;
};

}  // namespace predgait::ocp::testing
