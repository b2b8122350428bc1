#include "predgait/ocp/transcription.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "predgait/core/error.hpp"
#include "predgait/core/thread_pool.hpp"
#include "transcription_impl.hpp"

namespace predgait::ocp {

namespace {

double scaleFromBounds(std::initializer_list<Bounds> bounds) {
  double s = 0.0;
  for (const Bounds& b : bounds) {
    s = std::max(s, b.largestMagnitude());
  }
  return s > 0.0 ? s : 1.0;
}

}  // namespace

// ====================================================================== set-up

void Transcription::Impl::build() {
  P.validate();
  nx = P.numStates();
  nu = P.numControls();
  np = P.numParameters();
  ng = P.numPathConstraints();
  nI = P.numIntegrals();
  nb = P.numBoundaryConstraints();
  nEnd = P.numEndpointColumns();
  nPf = P.dynamicsSparsity().size();
  nPg = P.pathSparsity().size();
  nPL = P.integrandSparsity().size();
  nPb = P.boundarySparsity().size();
  nNodes = S.numNodes();
  nEq = static_cast<int>(S.equations().size());
  timeFree = P.finalTimeFree();
  fixedT = P.finalTimeBounds().upper;
  for (int n = 0; n < nNodes; ++n)
    if (S.isCollocationNode(n)) collocationNodes.push_back(n);

  buildScales();
  buildLayout();
  buildPattern();

  const int nodes = nNodes;
  fV.assign(static_cast<std::size_t>(nodes) * nx, 0.0);
  gV.assign(static_cast<std::size_t>(nodes) * ng, 0.0);
  LV.assign(static_cast<std::size_t>(nodes) * nI, 0.0);
  fJ.assign(static_cast<std::size_t>(nodes) * nPf, 0.0);
  gJ.assign(static_cast<std::size_t>(nodes) * nPg, 0.0);
  LJ.assign(static_cast<std::size_t>(nodes) * nPL, 0.0);
  weightedL.assign(nI, 0.0);
  I.assign(nI, 0.0);
  phiGrad.assign(nEnd, 0.0);
  bV.assign(nb, 0.0);
  bJ.assign(nPb, 0.0);
  pPhys.assign(np, 0.0);
  x0.assign(nx, 0.0);
  xf.assign(nx, 0.0);
  for (int w = 0; w < pool.size(); ++w) {
    workspaces.push_back(P.createWorkspace());
    xBuf.emplace_back(nx, 0.0);
    uBuf.emplace_back(std::max(nu, 1), 0.0);
  }
}

void Transcription::Impl::buildScales() {
  const bool fromBounds = opt.scaling == ScalingMode::FromBounds;
  auto pick = [&](const std::optional<double>& override, double fromB) {
    if (!fromBounds) return 1.0;
    return override ? *override : fromB;
  };
  sx.resize(nx);
  for (int i = 0; i < nx; ++i)
    sx[i] = pick(P.stateScale(i),
                 scaleFromBounds({P.stateBounds(i), P.initialStateBounds(i), P.finalStateBounds(i)}));
  su.resize(nu);
  for (int j = 0; j < nu; ++j) su[j] = pick(P.controlScale(j), scaleFromBounds({P.controlBounds(j)}));
  sp.resize(np);
  for (int k = 0; k < np; ++k) sp[k] = pick(P.parameterScale(k), scaleFromBounds({P.parameterBounds(k)}));
  sT = pick(P.finalTimeScale(), scaleFromBounds({P.finalTimeBounds()}));
  sg.resize(ng);
  for (int r = 0; r < ng; ++r) sg[r] = pick(P.pathConstraintScale(r), 1.0);
  sb.resize(nb);
  for (int r = 0; r < nb; ++r) sb[r] = pick(P.boundaryConstraintScale(r), 1.0);
  sObj = fromBounds ? P.objectiveScale() : 1.0;
}

void Transcription::Impl::buildLayout() {
  xOff.assign(nNodes, -1);
  uOff.assign(nNodes, -1);
  int v = 0;
  if (opt.ordering == VariableOrdering::NodeMajor) {
    for (int n = 0; n < nNodes; ++n) {
      xOff[n] = v;
      v += nx;
      if (S.isCollocationNode(n)) {
        uOff[n] = v;
        v += nu;
      }
    }
  } else {
    for (int n = 0; n < nNodes; ++n) {
      xOff[n] = v;
      v += nx;
    }
    for (int n : collocationNodes) {
      uOff[n] = v;
      v += nu;
    }
  }
  pOff = v;
  v += np;
  tIdx = timeFree ? v++ : -1;
  nVar = v;

  varKind.resize(nVar);
  varNode.resize(nVar);
  varIdx.resize(nVar);
  for (int n = 0; n < nNodes; ++n) {
    for (int i = 0; i < nx; ++i) {
      varKind[xOff[n] + i] = kState;
      varNode[xOff[n] + i] = n;
      varIdx[xOff[n] + i] = i;
    }
    if (uOff[n] >= 0)
      for (int j = 0; j < nu; ++j) {
        varKind[uOff[n] + j] = kControl;
        varNode[uOff[n] + j] = n;
        varIdx[uOff[n] + j] = j;
      }
  }
  for (int k = 0; k < np; ++k) {
    varKind[pOff + k] = kParameter;
    varNode[pOff + k] = -1;
    varIdx[pOff + k] = k;
  }
  if (tIdx >= 0) {
    varKind[tIdx] = kTime;
    varNode[tIdx] = -1;
    varIdx[tIdx] = 0;
  }

  // Each equation's rows are assembled by its last node.
  ownedEquations.assign(nNodes, {});
  for (int e = 0; e < nEq; ++e) {
    int owner = 0;
    for (const auto& term : S.equations()[e].stateTerms) owner = std::max(owner, term.first);
    ownedEquations[owner].push_back(e);
  }
  eqRow.assign(nEq, -1);
  pathRow0.assign(nNodes, -1);
  int r = 0;
  if (opt.ordering == VariableOrdering::NodeMajor) {
    for (int n = 0; n < nNodes; ++n) {
      if (S.isCollocationNode(n) && ng > 0) {
        pathRow0[n] = r;
        r += ng;
      }
      for (int e : ownedEquations[n]) {
        eqRow[e] = r;
        r += nx;
      }
    }
  } else {
    for (int e = 0; e < nEq; ++e) {
      eqRow[e] = r;
      r += nx;
    }
    if (ng > 0)
      for (int n : collocationNodes) {
        pathRow0[n] = r;
        r += ng;
      }
  }
  bRow0 = r;
  r += nb;
  nCon = r;

  rowKind.resize(nCon);
  rowA.resize(nCon);
  rowB.resize(nCon);
  for (int e = 0; e < nEq; ++e)
    for (int i = 0; i < nx; ++i) {
      rowKind[eqRow[e] + i] = kDefect;
      rowA[eqRow[e] + i] = e;
      rowB[eqRow[e] + i] = i;
    }
  for (int n : collocationNodes)
    for (int q = 0; q < ng; ++q) {
      rowKind[pathRow0[n] + q] = kPath;
      rowA[pathRow0[n] + q] = n;
      rowB[pathRow0[n] + q] = q;
    }
  for (int q = 0; q < nb; ++q) {
    rowKind[bRow0 + q] = kBoundary;
    rowA[bRow0 + q] = q;
    rowB[bRow0 + q] = q;
  }

  zScale.resize(nVar);
  for (int j = 0; j < nVar; ++j) {
    switch (varKind[j]) {
      case kState: zScale[j] = sx[varIdx[j]]; break;
      case kControl: zScale[j] = su[varIdx[j]]; break;
      case kParameter: zScale[j] = sp[varIdx[j]]; break;
      default: zScale[j] = sT;
    }
  }
  gScale.resize(nCon);
  for (int q = 0; q < nCon; ++q) {
    switch (rowKind[q]) {
      case kDefect: gScale[q] = sx[rowB[q]]; break;
      case kPath: gScale[q] = sg[rowB[q]]; break;
      default: gScale[q] = sb[rowB[q]];
    }
  }
}

void Transcription::Impl::buildPattern() {
  const Sparsity& Pf = P.dynamicsSparsity();
  const Sparsity& Pg = P.pathSparsity();
  const Sparsity& Pb = P.boundarySparsity();
  std::vector<std::vector<int>> fByRow(nx), gByRow(ng), bByRow(nb);
  for (int k = 0; k < nPf; ++k) fByRow[Pf.rows()[k]].push_back(k);
  for (int k = 0; k < nPg; ++k) gByRow[Pg.rows()[k]].push_back(k);
  for (int k = 0; k < nPb; ++k) bByRow[Pb.rows()[k]].push_back(k);

  // Columns of every row, then sorted and deduplicated (a defect's own
  // state can appear both as a state term and in ∂f/∂x).
  rowStart.assign(nCon + 1, 0);
  std::vector<int> cols;
  for (int r = 0; r < nCon; ++r) {
    cols.clear();
    if (rowKind[r] == kDefect) {
      const CollocationEquation& eq = S.equations()[rowA[r]];
      const int i = rowB[r];
      for (const auto& term : eq.stateTerms) cols.push_back(xOff[term.first] + i);
      for (const auto& term : eq.dynamicsTerms)
        for (int k : fByRow[i]) {
          const int v = nodeColumnVariable(term.first, Pf.cols()[k]);
          if (v >= 0) cols.push_back(v);
        }
      if (tIdx >= 0) cols.push_back(tIdx);
    } else if (rowKind[r] == kPath) {
      for (int k : gByRow[rowB[r]]) {
        const int v = nodeColumnVariable(rowA[r], Pg.cols()[k]);
        if (v >= 0) cols.push_back(v);
      }
    } else {
      for (int k : bByRow[rowB[r]]) {
        const int v = endColumnVariable(Pb.cols()[k]);
        if (v >= 0) cols.push_back(v);
      }
    }
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    for (int c : cols) {
      jr.push_back(r);
      jc.push_back(c);
    }
    rowStart[r + 1] = static_cast<int>(jc.size());
  }

  eqAOff.resize(nEq);
  eqBOff.resize(nEq);
  posTdef.assign(static_cast<std::size_t>(nEq) * nx, -1);
  for (int e = 0; e < nEq; ++e) {
    const CollocationEquation& eq = S.equations()[e];
    eqAOff[e] = static_cast<int>(posA.size());
    for (const auto& term : eq.stateTerms)
      for (int i = 0; i < nx; ++i) posA.push_back(position(eqRow[e] + i, xOff[term.first] + i));
    eqBOff[e] = static_cast<int>(posFB.size());
    for (const auto& term : eq.dynamicsTerms)
      for (int k = 0; k < nPf; ++k) {
        const int v = nodeColumnVariable(term.first, Pf.cols()[k]);
        posFB.push_back(v >= 0 ? position(eqRow[e] + Pf.rows()[k], v) : -1);
      }
    if (tIdx >= 0)
      for (int i = 0; i < nx; ++i) posTdef[e * nx + i] = position(eqRow[e] + i, tIdx);
  }
  posG.assign(static_cast<std::size_t>(nNodes) * nPg, -1);
  for (int n : collocationNodes)
    for (int k = 0; k < nPg; ++k) {
      const int v = nodeColumnVariable(n, Pg.cols()[k]);
      if (v >= 0) posG[static_cast<std::size_t>(n) * nPg + k] = position(pathRow0[n] + Pg.rows()[k], v);
    }
  posB.assign(nPb, -1);
  for (int k = 0; k < nPb; ++k) {
    const int v = endColumnVariable(Pb.cols()[k]);
    if (v >= 0) posB[k] = position(bRow0 + Pb.rows()[k], v);
  }
}

// ====================================================================== evaluation

void Transcription::Impl::loadPoint(const double* z) {
  cacheZ.assign(z, z + nVar);
  valuesValid = false;
  derivativesValid = false;
  T = tIdx >= 0 ? z[tIdx] * sT : fixedT;
  for (int k = 0; k < np; ++k) pPhys[k] = z[pOff + k] * sp[k];
  for (int i = 0; i < nx; ++i) {
    x0[i] = z[xOff[0] + i] * sx[i];
    xf[i] = z[xOff[nNodes - 1] + i] * sx[i];
  }
}

void Transcription::Impl::ensureValues(const double* z) {
  if (valuesValid && samePoint(z)) return;
  loadPoint(z);
  evaluateNodes(z, [&](int n, NodeOutput& out) {
    out.f = zeroedBlock(fV, n, nx);  // nx > 0: validate() refuses a problem without states
    out.g = zeroedBlock(gV, n, ng);
    out.L = zeroedBlock(LV, n, nI);
  });
  // Quadrature, serially in node order (bit-identical for any thread count).
  std::fill(weightedL.begin(), weightedL.end(), 0.0);
  for (int n : collocationNodes) {
    const double W = S.quadratureWeight(n);
    for (int m = 0; m < nI; ++m) weightedL[m] += W * LV[static_cast<std::size_t>(n) * nI + m];
  }
  for (int m = 0; m < nI; ++m) I[m] = T * weightedL[m];
  evaluateEndpoint(false);
  valuesValid = true;
}

void Transcription::Impl::ensureDerivatives(const double* z) {
  ensureValues(z);
  if (derivativesValid) return;
  evaluateNodes(z, [&](int n, NodeOutput& out) {
    out.fJac = zeroedBlock(fJ, n, nPf);
    out.gJac = zeroedBlock(gJ, n, nPg);
    out.LJac = zeroedBlock(LJ, n, nPL);
  });
  evaluateEndpoint(true);
  derivativesValid = true;
}

void Transcription::Impl::evaluateEndpoint(bool derivatives) {
  const EndpointInput in = endpointInput(x0, xf, pPhys, T, I);
  EndpointOutput out;
  if (derivatives) {
    std::fill(phiGrad.begin(), phiGrad.end(), 0.0);
    std::fill(bJ.begin(), bJ.end(), 0.0);
    out.objectiveGradient = phiGrad.data();
    out.bJac = nPb ? bJ.data() : nullptr;
  } else {
    phi = 0.0;
    std::fill(bV.begin(), bV.end(), 0.0);
    out.objective = &phi;
    out.b = nb ? bV.data() : nullptr;
  }
  P.evaluateEndpoint(in, out, workspaces[0].get());
}

// ====================================================================== public

Transcription::Transcription(const Problem& problem, TranscriptionOptions options)
    : impl_(std::make_unique<Impl>(problem, std::move(options))) {
  impl_->build();
  impl_->guess = defaultGuess();
}

Transcription::~Transcription() = default;

const Problem& Transcription::problem() const { return impl_->P; }
const CollocationScheme& Transcription::scheme() const { return impl_->S; }
const TranscriptionOptions& Transcription::options() const { return impl_->opt; }
int Transcription::numNodes() const { return impl_->nNodes; }
int Transcription::numThreads() const { return impl_->pool.size(); }
int Transcription::numVariables() const { return impl_->nVar; }
int Transcription::numConstraints() const { return impl_->nCon; }
const std::vector<int>& Transcription::jacobianRows() const { return impl_->jr; }
const std::vector<int>& Transcription::jacobianCols() const { return impl_->jc; }
const Eigen::VectorXd& Transcription::variableScales() const { return impl_->zScale; }
const Eigen::VectorXd& Transcription::constraintScales() const { return impl_->gScale; }
double Transcription::objectiveScale() const { return impl_->sObj; }

int Transcription::stateVariable(int node, int i) const { return impl_->xOff.at(node) + i; }
int Transcription::controlVariable(int node, int j) const {
  const int off = impl_->uOff.at(node);
  return off < 0 ? -1 : off + j;
}
int Transcription::parameterVariable(int k) const { return impl_->pOff + k; }
int Transcription::finalTimeVariable() const { return impl_->tIdx; }
int Transcription::defectRow(int equation, int i) const { return impl_->eqRow.at(equation) + i; }
int Transcription::pathRow(int node, int r) const {
  const int off = impl_->pathRow0.at(node);
  return off < 0 ? -1 : off + r;
}
int Transcription::boundaryRow(int r) const { return impl_->bRow0 + r; }

void Transcription::variableBounds(double* lower, double* upper) const {
  const Impl& m = *impl_;
  const Problem& P = m.P;
  for (int n = 0; n < m.nNodes; ++n)
    for (int i = 0; i < m.nx; ++i) {
      const Bounds b = n == 0 ? P.initialStateBounds(i) : n == m.nNodes - 1 ? P.finalStateBounds(i) : P.stateBounds(i);
      lower[m.xOff[n] + i] = b.lower / m.sx[i];
      upper[m.xOff[n] + i] = b.upper / m.sx[i];
    }
  for (int n : m.collocationNodes)
    for (int j = 0; j < m.nu; ++j) {
      const Bounds b = P.controlBounds(j);
      lower[m.uOff[n] + j] = b.lower / m.su[j];
      upper[m.uOff[n] + j] = b.upper / m.su[j];
    }
  for (int k = 0; k < m.np; ++k) {
    const Bounds b = P.parameterBounds(k);
    lower[m.pOff + k] = b.lower / m.sp[k];
    upper[m.pOff + k] = b.upper / m.sp[k];
  }
  if (m.tIdx >= 0) {
    lower[m.tIdx] = P.finalTimeBounds().lower / m.sT;
    upper[m.tIdx] = P.finalTimeBounds().upper / m.sT;
  }
}

void Transcription::constraintBounds(double* lower, double* upper) const {
  const Impl& m = *impl_;
  for (int e = 0; e < m.nEq; ++e)
    for (int i = 0; i < m.nx; ++i) lower[m.eqRow[e] + i] = upper[m.eqRow[e] + i] = 0.0;
  for (int n : m.collocationNodes)
    for (int r = 0; r < m.ng; ++r) {
      const Bounds b = m.P.pathConstraintBounds(r);
      lower[m.pathRow0[n] + r] = b.lower / m.sg[r];
      upper[m.pathRow0[n] + r] = b.upper / m.sg[r];
    }
  for (int r = 0; r < m.nb; ++r) {
    const Bounds b = m.P.boundaryConstraintBounds(r);
    lower[m.bRow0 + r] = b.lower / m.sb[r];
    upper[m.bRow0 + r] = b.upper / m.sb[r];
  }
}

double Transcription::objective(const double* z) {
  impl_->ensureValues(z);
  return impl_->sObj * impl_->phi;
}

void Transcription::constraints(const double* z, double* g) {
  Impl& m = *impl_;
  m.ensureValues(z);
  const double T = m.T;
  m.pool.parallelFor(m.nNodes, [&](int n, int) {
    for (int e : m.ownedEquations[n]) {
      const CollocationEquation& eq = m.S.equations()[e];
      const double h = T * m.S.intervalWidth(eq.interval);
      for (int i = 0; i < m.nx; ++i) {
        double stateSum = 0.0;
        for (const auto& term : eq.stateTerms) stateSum += term.second * z[m.xOff[term.first] + i];
        double dynSum = 0.0;
        for (const auto& term : eq.dynamicsTerms)
          dynSum += term.second * m.fV[static_cast<std::size_t>(term.first) * m.nx + i];
        g[m.eqRow[e] + i] = stateSum - h * dynSum / m.sx[i];
      }
    }
    if (m.pathRow0[n] >= 0)
      for (int r = 0; r < m.ng; ++r)
        g[m.pathRow0[n] + r] = m.gV[static_cast<std::size_t>(n) * m.ng + r] / m.sg[r];
  });
  for (int r = 0; r < m.nb; ++r) g[m.bRow0 + r] = m.bV[r] / m.sb[r];
}

void Transcription::jacobian(const double* z, double* values) {
  Impl& m = *impl_;
  m.ensureDerivatives(z);
  const double T = m.T;
  const Sparsity& Pf = m.P.dynamicsSparsity();
  const Sparsity& Pg = m.P.pathSparsity();
  const Sparsity& Pb = m.P.boundarySparsity();
  const int timeCol = m.P.nodeTime();
  m.pool.parallelFor(m.nNodes, [&](int n, int) {
    for (int e : m.ownedEquations[n]) {
      const CollocationEquation& eq = m.S.equations()[e];
      const double width = m.S.intervalWidth(eq.interval);
      const double h = T * width;
      std::fill(values + m.rowStart[m.eqRow[e]], values + m.rowStart[m.eqRow[e] + m.nx], 0.0);
      const int* pa = m.posA.data() + m.eqAOff[e];
      for (std::size_t l = 0; l < eq.stateTerms.size(); ++l)
        for (int i = 0; i < m.nx; ++i) values[pa[l * m.nx + i]] += eq.stateTerms[l].second;
      const int* pf = m.posFB.data() + m.eqBOff[e];
      for (std::size_t t = 0; t < eq.dynamicsTerms.size(); ++t) {
        const int node = eq.dynamicsTerms[t].first;
        const double b = eq.dynamicsTerms[t].second;
        const double* fj = m.fJ.data() + static_cast<std::size_t>(node) * m.nPf;
        for (int k = 0; k < m.nPf; ++k) {
          const int pos = pf[t * m.nPf + k];
          if (pos < 0) continue;
          const int c = Pf.cols()[k];
          double coef = -h * b * m.nodeColumnScale(c) / m.sx[Pf.rows()[k]];
          if (c == timeCol) coef *= m.S.nodeTime(node);  // t = σ T
          values[pos] += coef * fj[k];
        }
      }
      if (m.tIdx >= 0)
        for (int i = 0; i < m.nx; ++i) {
          double dynSum = 0.0;
          for (const auto& term : eq.dynamicsTerms)
            dynSum += term.second * m.fV[static_cast<std::size_t>(term.first) * m.nx + i];
          values[m.posTdef[e * m.nx + i]] += -width * m.sT / m.sx[i] * dynSum;
        }
    }
    if (m.pathRow0[n] >= 0) {
      std::fill(values + m.rowStart[m.pathRow0[n]], values + m.rowStart[m.pathRow0[n] + m.ng], 0.0);
      const double* gj = m.gJ.data() + static_cast<std::size_t>(n) * m.nPg;
      const int* pg = m.posG.data() + static_cast<std::size_t>(n) * m.nPg;
      for (int k = 0; k < m.nPg; ++k) {
        if (pg[k] < 0) continue;
        const int c = Pg.cols()[k];
        double coef = m.nodeColumnScale(c) / m.sg[Pg.rows()[k]];
        if (c == timeCol) coef *= m.S.nodeTime(n);
        values[pg[k]] += coef * gj[k];
      }
    }
  });
  if (m.nb > 0) {
    std::fill(values + m.rowStart[m.bRow0], values + m.rowStart[m.bRow0 + m.nb], 0.0);
    for (int k = 0; k < m.nPb; ++k) {
      if (m.posB[k] < 0) continue;
      values[m.posB[k]] += m.endColumnScale(Pb.cols()[k]) / m.sb[Pb.rows()[k]] * m.bJ[k];
    }
  }
}

void Transcription::gradient(const double* z, double* grad) {
  Impl& m = *impl_;
  m.ensureDerivatives(z);
  const double T = m.T;
  const Sparsity& PL = m.P.integrandSparsity();
  const Problem& P = m.P;
  std::fill(grad, grad + m.nVar, 0.0);
  const double* dPhidI = m.phiGrad.data() + P.endI(0);
  // Node-local columns in parallel: each node writes only its own x and u.
  m.pool.parallelFor(static_cast<int>(m.collocationNodes.size()), [&](int idx, int) {
    const int n = m.collocationNodes[idx];
    const double TW = T * m.S.quadratureWeight(n);
    const double* Lj = m.LJ.data() + static_cast<std::size_t>(n) * m.nPL;
    for (int k = 0; k < m.nPL; ++k) {
      const int c = PL.cols()[k];
      if (c >= m.nx + m.nu) continue;
      grad[m.nodeColumnVariable(n, c)] += m.sObj * dPhidI[PL.rows()[k]] * TW * Lj[k] * m.nodeColumnScale(c);
    }
  });
  // Reductions over nodes (parameters, T), serially in node order.
  for (int n : m.collocationNodes) {
    const double W = m.S.quadratureWeight(n);
    const double* Lj = m.LJ.data() + static_cast<std::size_t>(n) * m.nPL;
    for (int k = 0; k < m.nPL; ++k) {
      const int c = PL.cols()[k];
      if (c < m.nx + m.nu) continue;
      const int v = m.nodeColumnVariable(n, c);
      if (v < 0) continue;
      double coef = m.sObj * dPhidI[PL.rows()[k]] * T * W * m.nodeColumnScale(c);
      if (c == P.nodeTime()) coef *= m.S.nodeTime(n);
      grad[v] += coef * Lj[k];
    }
  }
  if (m.tIdx >= 0)
    for (int q = 0; q < m.nI; ++q) grad[m.tIdx] += m.sObj * dPhidI[q] * m.weightedL[q] * m.sT;
  // Direct endpoint dependence.
  for (int c = 0; c < P.endI(0); ++c) {
    const int v = m.endColumnVariable(c);
    if (v >= 0) grad[v] += m.sObj * m.phiGrad[c] * m.endColumnScale(c);
  }
}

void Transcription::objectiveAtPerturbations(const double* z, const int* cols, const double* steps, int count,
                                             double* out) {
  Impl& m = *impl_;
  m.ensureValues(z);
  const std::vector<double> baseL = m.LV, baseWeighted = m.weightedL, baseX0 = m.x0, baseXf = m.xf;
  const double T = m.T;
  // Columns of one node are done one per round; different nodes share a
  // round (one parallel pass over the nodes touched).
  std::vector<std::vector<int>> byNode(m.nNodes);
  std::vector<int> global;
  for (int k = 0; k < count; ++k) {
    const int node = m.varNode.at(cols[k]);
    if (node >= 0)
      byNode[node].push_back(k);
    else
      global.push_back(k);
  }
  std::size_t rounds = 0;
  for (const auto& list : byNode) rounds = std::max(rounds, list.size());
  std::vector<double> zp(z, z + m.nVar);
  std::vector<double> Lnew(static_cast<std::size_t>(m.nNodes) * m.nI, 0.0);
  std::vector<int> active;
  std::vector<double> Ip(m.nI), x0p(m.nx), xfp(m.nx);
  for (std::size_t round = 0; round < rounds; ++round) {
    active.clear();
    for (int n = 0; n < m.nNodes; ++n)
      if (byNode[n].size() > round) {
        const int k = byNode[n][round];
        zp[cols[k]] = z[cols[k]] + steps[k];
        active.push_back(n);
      }
    m.pool.parallelFor(static_cast<int>(active.size()), [&](int idx, int worker) {
      const int n = active[idx];
      if (!m.S.isCollocationNode(n) || m.nI == 0) return;
      NodeInput in;
      m.nodeInputs(zp.data(), n, worker, in);
      double* L = Lnew.data() + static_cast<std::size_t>(n) * m.nI;
      std::fill(L, L + m.nI, 0.0);
      NodeOutput o;
      o.L = L;
      m.P.evaluateNode(in, o, m.workspaces[worker].get());
    });
    for (int n : active) {
      const int k = byNode[n][round];
      const int j = cols[k];
      for (int q = 0; q < m.nI; ++q) {
        double w = baseWeighted[q];
        if (m.S.isCollocationNode(n))
          w += m.S.quadratureWeight(n) * (Lnew[static_cast<std::size_t>(n) * m.nI + q] -
                                          baseL[static_cast<std::size_t>(n) * m.nI + q]);
        Ip[q] = T * w;
      }
      x0p = baseX0;
      xfp = baseXf;
      if (m.varKind[j] == kState) {
        const double v = zp[j] * m.sx[m.varIdx[j]];
        if (n == 0) x0p[m.varIdx[j]] = v;
        if (n == m.nNodes - 1) xfp[m.varIdx[j]] = v;
      }
      EndpointInput in;
      in.x0 = x0p.data();
      in.xf = xfp.data();
      in.p = m.pPhys.data();
      in.finalTime = T;
      in.integrals = Ip.data();
      double phi = 0.0;
      EndpointOutput o;
      o.objective = &phi;
      m.P.evaluateEndpoint(in, o, m.workspaces[0].get());
      out[k] = m.sObj * phi;
      zp[j] = z[j];
    }
  }
  // Parameters and T reach every node: full evaluations.
  for (int k : global) {
    const int j = cols[k];
    zp[j] = z[j] + steps[k];
    out[k] = objective(zp.data());
    zp[j] = z[j];
  }
}

Eigen::VectorXd Transcription::integrals(const double* z) {
  impl_->ensureValues(z);
  return Eigen::Map<const Eigen::VectorXd>(impl_->I.data(), impl_->nI);
}

std::string Transcription::variableName(int j) const {
  const Impl& m = *impl_;
  if (j < 0 || j >= m.nVar) return "z[" + std::to_string(j) + "] (out of range)";
  const int idx = m.varIdx[j];
  switch (m.varKind[j]) {
    case kState: return "x[" + m.P.stateNames()[idx] + "] node " + std::to_string(m.varNode[j]);
    case kControl: return "u[" + m.P.controlNames()[idx] + "] node " + std::to_string(m.varNode[j]);
    case kParameter: return "p[" + m.P.parameterNames()[idx] + "]";
    default: return "T";
  }
}

std::string Transcription::constraintName(int i) const {
  const Impl& m = *impl_;
  if (i < 0 || i >= m.nCon) return "g[" + std::to_string(i) + "] (out of range)";
  switch (m.rowKind[i]) {
    case kDefect: {
      const CollocationEquation& eq = m.S.equations()[m.rowA[i]];
      std::string s = "defect x[" + m.P.stateNames()[m.rowB[i]] + "] interval " + std::to_string(eq.interval);
      if (m.S.kind() == SchemeKind::Radau3) s += " point " + std::to_string(eq.point);
      return s;
    }
    case kPath: return "path g[" + m.P.pathConstraintNames()[m.rowB[i]] + "] node " + std::to_string(m.rowA[i]);
    default: return "boundary b[" + m.P.boundaryConstraintNames()[m.rowB[i]] + "]";
  }
}

}  // namespace predgait::ocp
