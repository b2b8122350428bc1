// The skeletal residual r = ID(q, qdot, qddot; loads) - tau and its full
// exact Jacobian (dr/dq, dr/dqdot, dr/dqddot and dr/dloads = -J^T at every
// contact sphere) on the shipped 3D test biped, and on the same biped with
// knee centres that slide with the knee angle (four coupled axes: the chain
// rule's cost). Prints the ratio Jacobian time / residual time (target <= 8,
// foundation issue).
//   build/bench/bench_skeletal_dynamics [--benchmark_min_time=0.5]
#include <iostream>
#include <random>

#include "coupled_knees.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/simbody_model.hpp"
#include "predgait/multibody/inverse_dynamics_derivatives.hpp"
#include "predgait/multibody/stations.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "ratio_reporter.hpp"

namespace mb = predgait::multibody;
using Eigen::VectorXd;

namespace {

predgait::ModelSpec bipedSpec(bool coupledKnees) {
  predgait::ModelSpec spec = predgait::parseModelFile(predgait::findModelFile("biped3d/biped3d.urdf"));
  return coupledKnees ? predgait::testing::withCoupledKnees(spec) : spec;
}

struct Setup {
  predgait::Model model;
  VectorXd q, v, a, tau;
  mb::ExternalLoads loads;
  explicit Setup(bool coupledKnees) : model(bipedSpec(coupledKnees)) {
    std::mt19937 rng(1);
    const int n = model.numCoordinates();
    q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
    v = predgait::numdiff::randomUniform(VectorXd::Constant(n, -2), VectorXd::Constant(n, 2), rng);
    a = predgait::numdiff::randomUniform(VectorXd::Constant(n, -5), VectorXd::Constant(n, 5), rng);
    tau = VectorXd::Zero(n);
    for (const auto& c : model.spec().contacts) {
      mb::StationForce f;
      f.station = model.station(c.link, c.center);
      f.force = Eigen::Vector3d(20.0, 150.0, -5.0);
      loads.forces.push_back(f);
    }
  }
};

Setup& setup(bool coupledKnees = false) {
  static Setup plain(false), coupled(true);
  return coupledKnees ? coupled : plain;
}

void Residual(benchmark::State& state) {
  Setup& s = setup(state.range(0) != 0);
  mb::TreeData data(s.model.tree());
  for (auto _ : state) {
    VectorXd r = mb::inverseDynamics(s.model.tree(), data, s.q, s.v, s.a, s.loads) - s.tau;
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(Residual)->Arg(0)->Arg(1);

void ResidualAndFullJacobian(benchmark::State& state) {
  Setup& s = setup(state.range(0) != 0);
  mb::TreeData data(s.model.tree());
  const int n = s.model.numCoordinates();
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n);
  Eigen::MatrixXd drdf(n, 3 * s.loads.forces.size());
  for (auto _ : state) {
    mb::computeInverseDynamicsDerivatives(s.model.tree(), data, s.q, s.v, s.a, s.loads);
    for (size_t e = 0; e < s.loads.forces.size(); ++e) {
      mb::stationJacobian(s.model.tree(), data, s.loads.forces[e].station, J);
      drdf.middleCols(3 * e, 3) = -J.transpose();
    }
    benchmark::DoNotOptimize(data.dtau_dq.data());
    benchmark::DoNotOptimize(drdf.data());
  }
}
BENCHMARK(ResidualAndFullJacobian)->Arg(0)->Arg(1);

void SimbodyInverseDynamics(benchmark::State& state) {
  Setup& s = setup();
  for (auto _ : state) {
    VectorXd r = s.model.simbody().inverseDynamics(s.q, s.v, s.a, s.loads);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(SimbodyInverseDynamics);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  predgait::bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  for (int coupled : {0, 1}) {
    const std::string arg = "/" + std::to_string(coupled);
    const double r = reporter.seconds("Residual" + arg), j = reporter.seconds("ResidualAndFullJacobian" + arg);
    if (r > 0 && j > 0) {
      std::cout << (coupled ? "biped3d with coupled knee axes (" : "biped3d (") << setup(coupled).model.numCoordinates()
                << " coordinates, " << setup(coupled).model.tree().size() << " nodes, "
                << setup(coupled).loads.forces.size() << " contact loads): Jacobian / residual time = " << j / r
                << " (target <= 8)\n";
    }
  }
  benchmark::Shutdown();
  return 0;
}
