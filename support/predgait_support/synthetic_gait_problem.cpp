#include "predgait_support/synthetic_gait_problem.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "predgait/core/error.hpp"

namespace predgait::ocp {

namespace {

struct SyntheticWorkspace : Workspace {
  std::vector<double> sinDiff, cosDiff;  // nq x nq
};

}  // namespace

SyntheticGaitProblem::SyntheticGaitProblem(SyntheticGaitSizes sizes) : sizes_(sizes) {
  const int nq = sizes_.coordinates, nm = sizes_.muscles;
  if (nq < 2) throw Error("synthetic gait problem: need at least 2 coordinates");
  if (nm < 2 || nm % 2) throw Error("synthetic gait problem: the number of muscles must be even and positive");

  // Mirror map: coordinates 1..nq-1 in left/right pairs (an unpaired last
  // one is "lateral" and negated); muscle m <-> m + nm/2.
  std::vector<int> qSrc(nq);
  std::vector<double> qSign(nq, 1.0);
  qSrc[0] = 0;
  for (int i = 1; i < nq; i += 2) {
    if (i + 1 < nq) {
      qSrc[i] = i + 1;
      qSrc[i + 1] = i;
    } else {
      qSrc[i] = i;
      qSign[i] = -1.0;
    }
  }

  // Muscle paths: the left half random, the right half its mirror.
  std::mt19937 rng(sizes_.seed);
  std::uniform_real_distribution<double> arm(0.01, 0.05), unit(0.0, 1.0);
  crossed_.resize(nm);
  momentArm_.resize(nm);
  for (int m = 0; m < nm / 2; ++m) {
    const int count = 1 + static_cast<int>(rng() % 3);
    while (static_cast<int>(crossed_[m].size()) < std::min(count, nq - 1)) {
      const int c = 1 + static_cast<int>(rng() % (nq - 1));
      if (std::find(crossed_[m].begin(), crossed_[m].end(), c) == crossed_[m].end()) {
        crossed_[m].push_back(c);
        momentArm_[m].push_back((unit(rng) < 0.5 ? -1.0 : 1.0) * arm(rng));
      }
    }
    for (std::size_t k = 0; k < crossed_[m].size(); ++k) {
      crossed_[m + nm / 2].push_back(qSrc[crossed_[m][k]]);
      momentArm_[m + nm / 2].push_back(qSign[crossed_[m][k]] * momentArm_[m][k]);
    }
  }
  mass_.resize(nq);
  gravity_.resize(nq);
  coupling_.assign(nq, std::vector<double>(nq, 0.0));
  for (int i = 0; i < nq; ++i) {
    mass_[i] = 0.5 + unit(rng);
    gravity_[i] = i == 0 ? 0.0 : 2.0 * unit(rng);
  }
  for (int i = 0; i < nq; ++i)
    for (int j = i + 1; j < nq; ++j) coupling_[i][j] = coupling_[j][i] = 0.05 * unit(rng);

  // ------------------------------------------------------------ variables
  for (int i = 0; i < nq; ++i) {
    const std::string name = i == 0 ? "q_tx" : "q" + std::to_string(i);
    if (i == 0)
      addState(name, {0.0, 10.0}, Bounds::fixed(0.0), {0.0, 10.0});
    else
      addState(name, {-1.5, 1.5});
  }
  for (int i = 0; i < nq; ++i) addState("qdot" + std::to_string(i), {-20.0, 20.0});
  for (int m = 0; m < nm; ++m) addState("a" + std::to_string(m), {0.01, 1.0});
  for (int m = 0; m < nm; ++m) addState("F" + std::to_string(m), {0.0, 5.0});
  for (int i = 0; i < nq; ++i) addControl("qddot" + std::to_string(i), {-500.0, 500.0});
  for (int m = 0; m < nm; ++m) addControl("dadt" + std::to_string(m), {-100.0, 100.0});
  for (int m = 0; m < nm; ++m) addControl("dFdt" + std::to_string(m), {-100.0, 100.0});
  setFinalTimeBounds({0.2, 2.0});

  // ------------------------------------------------------------ dynamics
  for (int i = 0; i < nq; ++i) {
    dynamicsSparsity().add(q(i), nodeX(qd(i)));
    dynamicsSparsity().add(qd(i), nodeU(qdd(i)));
  }
  for (int m = 0; m < nm; ++m) {
    dynamicsSparsity().add(a(m), nodeU(dadt(m)));
    dynamicsSparsity().add(F(m), nodeU(dF(m)));
  }

  // ------------------------------------------------------------ path
  Sparsity& G = pathSparsity();
  idQ_.resize(nq * nq);
  idQd_.resize(nq * nq);
  idQdd_.resize(nq * nq);
  idFOf_.assign(nq, {});
  for (int m = 0; m < nm; ++m)
    for (int c : crossed_[m]) idFOf_[c].push_back(m);
  idF_.assign(nq, {});
  for (int i = 0; i < nq; ++i) {
    addPathConstraint("id" + std::to_string(i), Bounds::fixed(0.0));
    for (int k = 0; k < nq; ++k) idQ_[i * nq + k] = G.add(i, nodeX(q(k)));
    for (int k = 0; k < nq; ++k) idQd_[i * nq + k] = G.add(i, nodeX(qd(k)));
    for (int k = 0; k < nq; ++k) idQdd_[i * nq + k] = G.add(i, nodeU(qdd(k)));
    for (int m : idFOf_[i]) idF_[i].push_back(G.add(i, nodeX(F(m))));
  }
  tA_.resize(nm);
  tF_.resize(nm);
  tdF_.resize(nm);
  tQ_.assign(nm, {});
  tQd_.assign(nm, {});
  for (int m = 0; m < nm; ++m) {
    const int row = addPathConstraint("tendon" + std::to_string(m), Bounds::fixed(0.0));
    tA_[m] = G.add(row, nodeX(a(m)));
    tF_[m] = G.add(row, nodeX(F(m)));
    tdF_[m] = G.add(row, nodeU(dF(m)));
    for (int c : crossed_[m]) tQ_[m].push_back(G.add(row, nodeX(q(c))));
    for (int c : crossed_[m]) tQd_[m].push_back(G.add(row, nodeX(qd(c))));
  }
  actLoA_.resize(nm);
  actLoU_.resize(nm);
  actHiA_.resize(nm);
  actHiU_.resize(nm);
  for (int m = 0; m < nm; ++m) {
    const int row = addPathConstraint("act_lo" + std::to_string(m), {0.0, kInfinity});
    actLoA_[m] = G.add(row, nodeX(a(m)));
    actLoU_[m] = G.add(row, nodeU(dadt(m)));
  }
  for (int m = 0; m < nm; ++m) {
    const int row = addPathConstraint("act_hi" + std::to_string(m), {-kInfinity, 0.0});
    actHiA_[m] = G.add(row, nodeX(a(m)));
    actHiU_[m] = G.add(row, nodeU(dadt(m)));
  }

  // ------------------------------------------------------------ integrands
  addIntegral("activation");
  addIntegral("acceleration");
  addIntegral("activation_rate");
  addIntegral("force_rate");
  for (int m = 0; m < nm; ++m) Lrow_[0].push_back(integrandSparsity().add(0, nodeX(a(m))));
  for (int i = 0; i < nq; ++i) Lrow_[1].push_back(integrandSparsity().add(1, nodeU(qdd(i))));
  for (int m = 0; m < nm; ++m) Lrow_[2].push_back(integrandSparsity().add(2, nodeU(dadt(m))));
  for (int m = 0; m < nm; ++m) Lrow_[3].push_back(integrandSparsity().add(3, nodeU(dF(m))));

  // ------------------------------------------------------------ boundary
  const int nx = numStates();
  mirrorSource_.resize(nx);
  mirrorSign_.assign(nx, 1.0);
  for (int i = 0; i < nq; ++i) {
    mirrorSource_[q(i)] = q(qSrc[i]);
    mirrorSign_[q(i)] = qSign[i];
    mirrorSource_[qd(i)] = qd(qSrc[i]);
    mirrorSign_[qd(i)] = qSign[i];
  }
  for (int m = 0; m < nm; ++m) {
    const int mm = (m + nm / 2) % nm;
    mirrorSource_[a(m)] = a(mm);
    mirrorSource_[F(m)] = F(mm);
  }
  for (int i = 1; i < nx; ++i) {
    const int row = addBoundaryConstraint("mirror_" + stateNames()[i], Bounds::fixed(0.0));
    bMirrorF_.push_back(boundarySparsity().add(row, endXf(i)));
    bMirror0_.push_back(boundarySparsity().add(row, endX0(mirrorSource_[i])));
  }
  const int speedRow = addBoundaryConstraint("speed", Bounds::fixed(sizes_.speed));
  bSpeedX0_ = boundarySparsity().add(speedRow, endX0(0));
  bSpeedXf_ = boundarySparsity().add(speedRow, endXf(0));
  bSpeedT_ = boundarySparsity().add(speedRow, endT());
}

std::unique_ptr<Workspace> SyntheticGaitProblem::createWorkspace() const {
  auto ws = std::make_unique<SyntheticWorkspace>();
  const int nq = sizes_.coordinates;
  ws->sinDiff.assign(nq * nq, 0.0);
  ws->cosDiff.assign(nq * nq, 0.0);
  return ws;
}

void SyntheticGaitProblem::evaluateNode(const NodeInput& in, NodeOutput& out, Workspace* wsBase) const {
  auto& ws = *static_cast<SyntheticWorkspace*>(wsBase);
  const int nq = sizes_.coordinates, nm = sizes_.muscles;
  const double* x = in.x;
  const double* u = in.u;
  const bool needG = out.g || out.gJac;
  if (out.f) {
    for (int i = 0; i < nq; ++i) {
      out.f[q(i)] = x[qd(i)];
      out.f[qd(i)] = u[qdd(i)];
    }
    for (int m = 0; m < nm; ++m) {
      out.f[a(m)] = u[dadt(m)];
      out.f[F(m)] = u[dF(m)];
    }
  }
  if (out.fJac)
    for (int k = 0; k < dynamicsSparsity().size(); ++k) out.fJac[k] = 1.0;

  if (needG) {
    for (int i = 0; i < nq; ++i)
      for (int j = 0; j < nq; ++j) {
        const double d = x[q(i)] - x[q(j)];
        ws.sinDiff[i * nq + j] = std::sin(d);
        ws.cosDiff[i * nq + j] = std::cos(d);
      }
    double speedSum = 0.0;
    for (int i = 0; i < nq; ++i) speedSum += x[qd(i)];
    const double damping = 0.01;
    for (int i = 0; i < nq; ++i) {
      if (out.g) {
        double r = gravity_[i] * std::sin(x[q(i)]) + damping * x[qd(i)] * speedSum;
        for (int j = 0; j < nq; ++j)
          r += (i == j ? mass_[i] : coupling_[i][j] * ws.cosDiff[i * nq + j]) * u[qdd(j)];
        for (std::size_t k = 0; k < idFOf_[i].size(); ++k) {
          const int m = idFOf_[i][k];
          const auto it = std::find(crossed_[m].begin(), crossed_[m].end(), i);
          r -= momentArm_[m][it - crossed_[m].begin()] * fmax_ * x[F(m)];
        }
        out.g[i] = r;
      }
      if (out.gJac) {
        double dqi = gravity_[i] * std::cos(x[q(i)]);
        for (int j = 0; j < nq; ++j) {
          if (j == i) continue;
          const double term = coupling_[i][j] * ws.sinDiff[i * nq + j] * u[qdd(j)];
          dqi -= term;
          out.gJac[idQ_[i * nq + j]] = term;
        }
        out.gJac[idQ_[i * nq + i]] = dqi;
        for (int k = 0; k < nq; ++k)
          out.gJac[idQd_[i * nq + k]] = damping * x[qd(i)] + (k == i ? damping * speedSum : 0.0);
        for (int j = 0; j < nq; ++j)
          out.gJac[idQdd_[i * nq + j]] = i == j ? mass_[i] : coupling_[i][j] * ws.cosDiff[i * nq + j];
        for (std::size_t k = 0; k < idFOf_[i].size(); ++k) {
          const int m = idFOf_[i][k];
          const auto it = std::find(crossed_[m].begin(), crossed_[m].end(), i);
          out.gJac[idF_[i][k]] = -momentArm_[m][it - crossed_[m].begin()] * fmax_;
        }
      }
    }
    for (int m = 0; m < nm; ++m) {
      const int row = nq + m;
      double ell = 0.0, vel = 0.0;
      for (std::size_t k = 0; k < crossed_[m].size(); ++k) {
        ell += 10.0 * momentArm_[m][k] * x[q(crossed_[m][k])];
        vel += momentArm_[m][k] * x[qd(crossed_[m][k])];
      }
      const double act = x[a(m)];
      if (out.g) out.g[row] = x[F(m)] - act * (1.0 + 0.2 * std::sin(ell)) - 0.05 * u[dF(m)] - 0.01 * vel;
      if (out.gJac) {
        out.gJac[tF_[m]] = 1.0;
        out.gJac[tA_[m]] = -(1.0 + 0.2 * std::sin(ell));
        out.gJac[tdF_[m]] = -0.05;
        for (std::size_t k = 0; k < crossed_[m].size(); ++k) {
          out.gJac[tQ_[m][k]] = -act * 0.2 * std::cos(ell) * 10.0 * momentArm_[m][k];
          out.gJac[tQd_[m][k]] = -0.01 * momentArm_[m][k];
        }
      }
    }
    for (int m = 0; m < nm; ++m) {
      if (out.g) {
        out.g[nq + nm + m] = u[dadt(m)] + x[a(m)] / tauDeact_;
        out.g[nq + 2 * nm + m] = u[dadt(m)] - (1.0 - x[a(m)]) / tauAct_;
      }
      if (out.gJac) {
        out.gJac[actLoA_[m]] = 1.0 / tauDeact_;
        out.gJac[actLoU_[m]] = 1.0;
        out.gJac[actHiA_[m]] = 1.0 / tauAct_;
        out.gJac[actHiU_[m]] = 1.0;
      }
    }
  }

  if (out.L) {
    double s[4] = {0, 0, 0, 0};
    for (int m = 0; m < nm; ++m) {
      s[0] += x[a(m)] * x[a(m)];
      s[2] += u[dadt(m)] * u[dadt(m)];
      s[3] += u[dF(m)] * u[dF(m)];
    }
    for (int i = 0; i < nq; ++i) s[1] += u[qdd(i)] * u[qdd(i)];
    out.L[0] = s[0] / nm;
    out.L[1] = s[1] / nq;
    out.L[2] = s[2] / nm;
    out.L[3] = s[3] / nm;
  }
  if (out.LJac) {
    for (int m = 0; m < nm; ++m) {
      out.LJac[Lrow_[0][m]] = 2.0 * x[a(m)] / nm;
      out.LJac[Lrow_[2][m]] = 2.0 * u[dadt(m)] / nm;
      out.LJac[Lrow_[3][m]] = 2.0 * u[dF(m)] / nm;
    }
    for (int i = 0; i < nq; ++i) out.LJac[Lrow_[1][i]] = 2.0 * u[qdd(i)] / nq;
  }
}

void SyntheticGaitProblem::evaluateEndpoint(const EndpointInput& in, EndpointOutput& out, Workspace*) const {
  const int nx = numStates();
  const double distance = in.xf[0] - in.x0[0];
  double effort = 0.0;
  for (int k = 0; k < 4; ++k) effort += weights_[k] * in.integrals[k];
  if (out.objective) *out.objective = effort / distance;
  if (out.objectiveGradient) {
    for (int k = 0; k < 4; ++k) out.objectiveGradient[endI(k)] = weights_[k] / distance;
    out.objectiveGradient[endX0(0)] = effort / (distance * distance);
    out.objectiveGradient[endXf(0)] = -effort / (distance * distance);
  }
  if (out.b) {
    for (int i = 1; i < nx; ++i) out.b[i - 1] = in.xf[i] - mirrorSign_[i] * in.x0[mirrorSource_[i]];
    out.b[nx - 1] = distance / in.finalTime;
  }
  if (out.bJac) {
    for (int i = 1; i < nx; ++i) {
      out.bJac[bMirrorF_[i - 1]] = 1.0;
      out.bJac[bMirror0_[i - 1]] = -mirrorSign_[i];
    }
    out.bJac[bSpeedX0_] = -1.0 / in.finalTime;
    out.bJac[bSpeedXf_] = 1.0 / in.finalTime;
    out.bJac[bSpeedT_] = -distance / (in.finalTime * in.finalTime);
  }
}

}  // namespace predgait::ocp
