// The Hessian of the Lagrangian of a transcribed problem,
//
//   σ s_obj ∇²Φ(x0, xf, p, T, I(z))  +  Σ_rows λ_r ∇²g_r(z),
//
// generic over ocp::Problem (equations: docs/optimal-control.md, "Hessian of
// the Lagrangian"). What is exact and what is differenced:
// * node functions (f, g, L at one node, contracted with their multipliers
//   and weights into one scalar ψ_n): ∇²ψ_n by central differences of the
//   problem's exact node Jacobians, columns grouped by a Curtis-Powell-Reid
//   colouring of the node's Hessian pattern, then symmetrised;
// * the duration T: the defects and the quadrature are T times node terms,
//   so ∂²/∂T∂v is the node's own first derivative (exact) plus t = σT terms;
// * the endpoint functions (Φ and b, cheap): central differences of their
//   exact gradients, chained through ∂I/∂z (exact) where Φ involves I.
// Threads: the node terms are computed node by node on the pool; every sum
// that several nodes reach (p, T, the endpoint terms) is taken serially in
// node order, so the values are bit-identical for any thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "predgait/core/error.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "transcription_impl.hpp"

namespace predgait::ocp {

namespace {

// Central differences of exact first derivatives, the step relative to the
// scaled variable. Truncation (h²) dominated at the ε^(1/3) ≈ 6e-6 of smooth
// functions: the planar walker's contact made entries err by 3.5e-5 there
// (4e-4 at 2e-5, 3e-6 at 2e-6); at 1e-6 every entry of the walker and the
// tinamou agrees with the checker to its own noise (docs/optimal-control.md).
constexpr double kHessianRelativeStep = numdiff::kDefaultRelativeStep;

std::int64_t key(int row, int col, int n) { return static_cast<std::int64_t>(row) * n + col; }

}  // namespace

struct TranscriptionHessian {
  // The NLP's lower triangle, row-major, columns ascending.
  std::vector<int> hr, hc;
  std::vector<std::int64_t> keys;  // row * nVar + col, while the pattern is built

  // The node Hessian over node columns [x | u | p | t] (t only with a free
  // T): lower-triangle entries (ea >= eb), and the symmetric adjacency
  // colRows[j] = (row i, entry) for every (i, j) of the pattern.
  int ncol = 0;
  std::vector<int> ea, eb;
  std::vector<char> entryShared;  // touches p or t: summed serially over nodes
  std::vector<std::vector<std::pair<int, int>>> colRows;
  std::vector<std::vector<int>> groups;
  std::vector<int> colsA;  // node columns of f or L: the T × node terms
  std::vector<std::vector<std::pair<int, double>>> nodeDyn;  // per node: (equation, b)
  std::vector<int> posNode;  // [n * ne + e]
  std::vector<int> posA;     // [n * colsA.size() + a]
  int posTT = -1;

  // Endpoint: columns perturbed, the lower-triangle entries of its weighted
  // Hessian E, per endpoint column the NLP variables it moves (dE), and the
  // NLP positions of the expansion Σ E_ac dE_a dE_cᵀ, entry by entry.
  int nEnd = 0;
  std::vector<int> endCols;
  std::vector<int> pa, pc;
  std::vector<std::vector<int>> endSupport;  // [endpoint column]: variables
  std::vector<std::vector<int>> termPos;     // [E entry]: positions, loop order
  std::vector<std::vector<int>> bRowsOfCol;  // [endpoint column]: bJac entries of rows containing it

  // Values of the current evaluation.
  std::vector<double> nodeH, nodeA, E, dE;  // dE: [endpoint column * nVar + variable] for I columns
  struct Worker {
    std::vector<double> p, fj, gj, Lj, gp, gm, wf, wg, wL;
  };
  std::vector<Worker> workers;
};

TranscriptionHessian& Transcription::Impl::hessianData() {
  std::call_once(hessianOnce, [this] {
    auto H = std::make_shared<TranscriptionHessian>();
    TranscriptionHessian& h = *H;
    const Sparsity& Pf = P.dynamicsSparsity();
    const Sparsity& Pg = P.pathSparsity();
    const Sparsity& PL = P.integrandSparsity();
    const Sparsity& Pb = P.boundarySparsity();
    const int tCol = P.nodeTime();
    h.ncol = P.numNodeColumns();
    const int nc = h.ncol;
    auto used = [&](int c) { return c != tCol || tIdx >= 0; };

    // ---- node pattern: every pair of columns of one function row.
    std::vector<std::vector<int>> rowCols;
    auto collect = [&](const Sparsity& s, int rows) {
      std::vector<std::vector<int>> byRow(rows);
      for (int k = 0; k < s.size(); ++k)
        if (used(s.cols()[k])) byRow[s.rows()[k]].push_back(s.cols()[k]);
      for (auto& r : byRow) rowCols.push_back(std::move(r));
    };
    collect(Pf, nx);
    collect(Pg, ng);
    collect(PL, nI);
    std::vector<int> entryOf(static_cast<std::size_t>(nc) * nc, -1);
    for (const auto& cols : rowCols)
      for (int a : cols)
        for (int b : cols)
          if (a >= b) entryOf[static_cast<std::size_t>(a) * nc + b] = 0;
    for (int a = 0; a < nc; ++a)
      for (int b = 0; b <= a; ++b)
        if (entryOf[static_cast<std::size_t>(a) * nc + b] == 0) {
          entryOf[static_cast<std::size_t>(a) * nc + b] = static_cast<int>(h.ea.size());
          h.ea.push_back(a);
          h.eb.push_back(b);
          const bool shared = a >= nx + nu || b >= nx + nu;
          h.entryShared.push_back(shared ? 1 : 0);
        }
    const int ne = static_cast<int>(h.ea.size());
    h.colRows.assign(nc, {});
    for (int e = 0; e < ne; ++e) {
      h.colRows[h.eb[e]].emplace_back(h.ea[e], e);
      if (h.ea[e] != h.eb[e]) h.colRows[h.ea[e]].emplace_back(h.eb[e], e);
    }
    // Curtis-Powell-Reid: no two columns of a group share a row.
    std::vector<std::vector<char>> rowTaken;
    for (int j = 0; j < nc; ++j) {
      if (h.colRows[j].empty()) continue;
      std::size_t g = 0;
      for (; g < h.groups.size(); ++g) {
        bool free = true;
        for (const auto& ie : h.colRows[j]) free = free && !rowTaken[g][ie.first];
        if (free) break;
      }
      if (g == h.groups.size()) {
        h.groups.emplace_back();
        rowTaken.emplace_back(nc, 0);
      }
      h.groups[g].push_back(j);
      for (const auto& ie : h.colRows[j]) rowTaken[g][ie.first] = 1;
    }
    {
      std::vector<char> inA(nc, 0);
      for (int k = 0; k < Pf.size(); ++k) inA[Pf.cols()[k]] = 1;
      for (int k = 0; k < PL.size(); ++k) inA[PL.cols()[k]] = 1;
      for (int c = 0; c < nc; ++c)
        if (inA[c] && used(c)) h.colsA.push_back(c);
    }
    h.nodeDyn.assign(nNodes, {});
    for (int e = 0; e < nEq; ++e)
      for (const auto& term : S.equations()[e].dynamicsTerms) h.nodeDyn[term.first].emplace_back(e, term.second);

    // ---- endpoint pattern: Φ's (declared, or every pair) and each b row's pairs.
    h.nEnd = nEnd;
    const int endT = P.endT();
    auto endUsed = [&](int c) { return c != endT || tIdx >= 0; };
    std::vector<char> inE(static_cast<std::size_t>(nEnd) * nEnd, 0), phiDeclared(inE.size(), 0);
    if (P.objectiveHessianSparsity()) {
      const Sparsity& s = *P.objectiveHessianSparsity();
      for (int k = 0; k < s.size(); ++k)
        if (endUsed(s.rows()[k]) && endUsed(s.cols()[k]))
          phiDeclared[static_cast<std::size_t>(s.rows()[k]) * nEnd + s.cols()[k]] = 1;
    } else {
      for (int a = 0; a < nEnd; ++a)
        for (int c = 0; c <= a; ++c)
          if (endUsed(a) && endUsed(c)) phiDeclared[static_cast<std::size_t>(a) * nEnd + c] = 1;
    }
    inE = phiDeclared;
    std::vector<std::vector<int>> bCols(nb);
    for (int k = 0; k < nPb; ++k)
      if (endUsed(Pb.cols()[k])) bCols[Pb.rows()[k]].push_back(Pb.cols()[k]);
    for (const auto& cols : bCols)
      for (int a : cols)
        for (int c : cols)
          if (a >= c) inE[static_cast<std::size_t>(a) * nEnd + c] = 1;
    std::vector<char> perturb(nEnd, 0);
    for (int a = 0; a < nEnd; ++a)
      for (int c = 0; c <= a; ++c)
        if (inE[static_cast<std::size_t>(a) * nEnd + c]) {
          h.pa.push_back(a);
          h.pc.push_back(c);
          perturb[a] = perturb[c] = 1;
        }
    for (int c = 0; c < nEnd; ++c)
      if (perturb[c]) h.endCols.push_back(c);
    h.bRowsOfCol.assign(nEnd, {});
    for (int k = 0; k < nPb; ++k)
      for (int c : bCols[Pb.rows()[k]]) h.bRowsOfCol[c].push_back(k);
    // What each endpoint column moves: one variable, or for I_m every
    // variable of L_m at every node and T.
    h.endSupport.assign(nEnd, {});
    for (int c : h.endCols) {
      std::vector<int>& sup = h.endSupport[c];
      if (c < P.endI(0)) {
        sup.push_back(endColumnVariable(c));
        continue;
      }
      const int m = c - P.endI(0);
      for (int n : collocationNodes)
        for (int k = 0; k < PL.size(); ++k)
          if (PL.rows()[k] == m) {
            const int v = nodeColumnVariable(n, PL.cols()[k]);
            if (v >= 0) sup.push_back(v);
          }
      if (tIdx >= 0) sup.push_back(tIdx);
      std::sort(sup.begin(), sup.end());
      sup.erase(std::unique(sup.begin(), sup.end()), sup.end());
    }

    // ---- the NLP pattern: node entries, T × node terms, endpoint expansion.
    auto nodeVar = [&](int n, int c) { return c == tCol ? tIdx : nodeColumnVariable(n, c); };
    std::vector<std::int64_t>& keys = h.keys;
    auto add = [&](int u, int v) { keys.push_back(key(std::max(u, v), std::min(u, v), nVar)); };
    for (int n : collocationNodes) {
      for (int e = 0; e < ne; ++e) add(nodeVar(n, h.ea[e]), nodeVar(n, h.eb[e]));
      if (tIdx >= 0)
        for (int c : h.colsA) add(tIdx, nodeVar(n, c));
    }
    if (tIdx >= 0) add(tIdx, tIdx);
    auto expand = [&](std::size_t q, auto&& visit) {
      const auto& Sa = h.endSupport[h.pa[q]];
      const auto& Sc = h.endSupport[h.pc[q]];
      if (h.pa[q] != h.pc[q]) {
        for (int u : Sa)
          for (int v : Sc) visit(u, v);
      } else {
        for (int u : Sa)
          for (int v : Sa)
            if (u >= v) visit(u, v);
      }
    };
    for (std::size_t q = 0; q < h.pa.size(); ++q) expand(q, [&](int u, int v) { add(u, v); });
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    h.hr.resize(keys.size());
    h.hc.resize(keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k) {
      h.hr[k] = static_cast<int>(keys[k] / nVar);
      h.hc[k] = static_cast<int>(keys[k] % nVar);
    }
    auto pos = [&](int u, int v) {
      const auto it = std::lower_bound(keys.begin(), keys.end(), key(std::max(u, v), std::min(u, v), nVar));
      return static_cast<int>(it - keys.begin());
    };
    h.posNode.assign(static_cast<std::size_t>(nNodes) * ne, -1);
    h.posA.assign(static_cast<std::size_t>(nNodes) * h.colsA.size(), -1);
    for (int n : collocationNodes) {
      for (int e = 0; e < ne; ++e)
        h.posNode[static_cast<std::size_t>(n) * ne + e] = pos(nodeVar(n, h.ea[e]), nodeVar(n, h.eb[e]));
      if (tIdx >= 0)
        for (std::size_t a = 0; a < h.colsA.size(); ++a)
          h.posA[n * h.colsA.size() + a] = pos(tIdx, nodeVar(n, h.colsA[a]));
    }
    if (tIdx >= 0) h.posTT = pos(tIdx, tIdx);
    h.termPos.assign(h.pa.size(), {});
    for (std::size_t q = 0; q < h.pa.size(); ++q) expand(q, [&](int u, int v) { h.termPos[q].push_back(pos(u, v)); });
    keys.clear();  // set-up only
    keys.shrink_to_fit();

    h.nodeH.assign(static_cast<std::size_t>(nNodes) * ne, 0.0);
    h.nodeA.assign(static_cast<std::size_t>(nNodes) * nc, 0.0);
    h.E.assign(static_cast<std::size_t>(nEnd) * nEnd, 0.0);
    h.dE.assign(static_cast<std::size_t>(nI) * nVar, 0.0);
    h.workers.resize(pool.size());
    for (auto& w : h.workers) {
      w.p.assign(np, 0.0);
      w.fj.assign(nPf, 0.0);
      w.gj.assign(nPg, 0.0);
      w.Lj.assign(nPL, 0.0);
      w.gp.assign(nc, 0.0);
      w.gm.assign(nc, 0.0);
      w.wf.assign(nx, 0.0);
      w.wg.assign(ng, 0.0);
      w.wL.assign(nI, 0.0);
    }
    hessian = std::move(H);
  });
  return *hessian;
}

// ====================================================================== public

const std::vector<int>& Transcription::hessianRows() const { return impl_->hessianData().hr; }
const std::vector<int>& Transcription::hessianCols() const { return impl_->hessianData().hc; }
int Transcription::hessianNodeColumnGroups() const {
  return static_cast<int>(impl_->hessianData().groups.size());
}

void Transcription::hessian(const double* z, double objectiveFactor, const double* lambda, double* values) {
  Impl& m = *impl_;
  TranscriptionHessian& h = m.hessianData();
  m.ensureDerivatives(z);
  const Problem& P = m.P;
  const Sparsity& Pf = P.dynamicsSparsity();
  const Sparsity& Pg = P.pathSparsity();
  const Sparsity& PL = P.integrandSparsity();
  const int nc = h.ncol, ne = static_cast<int>(h.ea.size());
  const int tCol = P.nodeTime();
  const double T = m.T;
  const double objWeight = objectiveFactor * m.sObj;
  const double* dPhidI = m.phiGrad.data() + P.endI(0);

  // ---- node terms: ψ_n = T (Σ α_i f_i + Σ γ_k L_k) + Σ β_r g_r, its
  // Hessian by differences of its exact gradient, and A_c = ∂(Σ α f + Σ γ L)/∂c.
  m.pool.parallelFor(static_cast<int>(m.collocationNodes.size()), [&](int idx, int worker) {
    const int n = m.collocationNodes[idx];
    TranscriptionHessian::Worker& w = h.workers[worker];
    std::fill(w.wf.begin(), w.wf.end(), 0.0);
    for (const auto& [e, b] : h.nodeDyn[n]) {
      const double width = m.S.intervalWidth(m.S.equations()[e].interval);
      for (int i = 0; i < m.nx; ++i) w.wf[i] -= lambda[m.eqRow[e] + i] * width * b / m.sx[i];
    }
    for (int r = 0; r < m.ng; ++r) w.wg[r] = m.pathRow0[n] >= 0 ? lambda[m.pathRow0[n] + r] / m.sg[r] : 0.0;
    for (int k = 0; k < m.nI; ++k) w.wL[k] = objWeight * dPhidI[k] * m.S.quadratureWeight(n);
    // ∇ of Σ α f + Σ γ L (scale 1) and of T (...) + Σ β g (scale T), from given Jacobians.
    auto weightedGradient = [&](const double* fj, const double* gj, const double* Lj, double tFactor, double gFactor,
                                double* out) {
      std::fill(out, out + nc, 0.0);
      for (int k = 0; k < m.nPf; ++k) out[Pf.cols()[k]] += tFactor * w.wf[Pf.rows()[k]] * fj[k];
      for (int k = 0; k < m.nPL; ++k) out[PL.cols()[k]] += tFactor * w.wL[PL.rows()[k]] * Lj[k];
      if (gFactor != 0.0)
        for (int k = 0; k < m.nPg; ++k) out[Pg.cols()[k]] += gFactor * w.wg[Pg.rows()[k]] * gj[k];
    };
    weightedGradient(m.fJ.data() + static_cast<std::size_t>(n) * m.nPf, m.gJ.data() + static_cast<std::size_t>(n) * m.nPg,
                     m.LJ.data() + static_cast<std::size_t>(n) * m.nPL, 1.0, 0.0,
                     h.nodeA.data() + static_cast<std::size_t>(n) * nc);

    NodeInput in;
    m.nodeInputs(z, n, worker, in);
    std::copy(m.pPhys.begin(), m.pPhys.end(), w.p.begin());
    in.p = w.p.data();
    double* x = m.xBuf[worker].data();
    double* u = m.uBuf[worker].data();
    const double t0 = in.t;
    auto input = [&](int c) -> double& {
      if (c < m.nx) return x[c];
      if (c < m.nx + m.nu) return u[c - m.nx];
      if (c < m.nx + m.nu + m.np) return w.p[c - m.nx - m.nu];
      return in.t;
    };
    auto evaluate = [&](double* grad) {
      std::fill(w.fj.begin(), w.fj.end(), 0.0);
      std::fill(w.gj.begin(), w.gj.end(), 0.0);
      std::fill(w.Lj.begin(), w.Lj.end(), 0.0);
      NodeOutput out;
      out.fJac = m.nPf ? w.fj.data() : nullptr;
      out.gJac = m.nPg ? w.gj.data() : nullptr;
      out.LJac = m.nPL ? w.Lj.data() : nullptr;
      P.evaluateNode(in, out, m.workspaces[worker].get());
      weightedGradient(w.fj.data(), w.gj.data(), w.Lj.data(), T, 1.0, grad);
    };
    double* H = h.nodeH.data() + static_cast<std::size_t>(n) * ne;
    std::fill(H, H + ne, 0.0);
    std::vector<double> base(nc), step(nc), denom(nc);
    for (int c = 0; c < nc; ++c) base[c] = input(c);
    for (const std::vector<int>& group : h.groups) {
      for (int j : group) {
        const double s = m.nodeColumnScale(j);
        step[j] = s * numdiff::centralStep(base[j] / s, kHessianRelativeStep);
        input(j) = base[j] + step[j];
      }
      evaluate(w.gp.data());
      for (int j : group) {
        denom[j] = input(j);
        input(j) = base[j] - step[j];
        denom[j] -= input(j);
      }
      evaluate(w.gm.data());
      for (int j : group) {
        input(j) = base[j];
        for (const auto& [i, e] : h.colRows[j])
          H[e] += (i == j ? 1.0 : 0.5) * (w.gp[i] - w.gm[i]) / denom[j];
      }
    }
    in.t = t0;
  });

  // ---- assembly: node-local entries in parallel (each node writes only
  // its own), then everything several nodes or the endpoint reach, serially.
  const int nVar = m.nVar;
  std::fill(values, values + h.hr.size(), 0.0);
  m.pool.parallelFor(static_cast<int>(m.collocationNodes.size()), [&](int idx, int) {
    const int n = m.collocationNodes[idx];
    const double* H = h.nodeH.data() + static_cast<std::size_t>(n) * ne;
    const int* pos = h.posNode.data() + static_cast<std::size_t>(n) * ne;
    for (int e = 0; e < ne; ++e)
      if (!h.entryShared[e]) values[pos[e]] += m.nodeColumnScale(h.ea[e]) * m.nodeColumnScale(h.eb[e]) * H[e];
  });
  for (int n : m.collocationNodes) {
    const double sigma = m.S.nodeTime(n);
    const double* H = h.nodeH.data() + static_cast<std::size_t>(n) * ne;
    const int* pos = h.posNode.data() + static_cast<std::size_t>(n) * ne;
    for (int e = 0; e < ne; ++e) {
      if (!h.entryShared[e]) continue;
      double coef = m.nodeColumnScale(h.ea[e]) * m.nodeColumnScale(h.eb[e]);
      if (h.ea[e] == tCol) coef *= sigma;  // t = σ T
      if (h.eb[e] == tCol) coef *= sigma;
      values[pos[e]] += coef * H[e];
    }
    if (m.tIdx >= 0) {
      const double* A = h.nodeA.data() + static_cast<std::size_t>(n) * nc;
      for (std::size_t a = 0; a < h.colsA.size(); ++a) {
        const int c = h.colsA[a];
        const double coef = c == tCol ? 2.0 * sigma * m.sT : m.nodeColumnScale(c);
        values[h.posA[n * h.colsA.size() + a]] += m.sT * coef * A[c];
      }
    }
  }

  // ---- endpoint: E = σ s_obj ∇²Φ + Σ λ_r/s_r ∇²b_r over endpoint columns,
  // by differences of the exact endpoint gradient and Jacobian.
  if (h.pa.empty()) return;
  const int nEnd = h.nEnd;
  const Sparsity& Pb = P.boundarySparsity();
  std::vector<double> x0 = m.x0, xf = m.xf, p = m.pPhys, I = m.I;
  double Tp = T;
  std::vector<double> gPlus(nEnd), gMinus(nEnd), bPlus(m.nPb), bMinus(m.nPb);
  auto endInput = [&](int c) -> double& {
    if (c < m.nx) return x0[c];
    if (c < 2 * m.nx) return xf[c - m.nx];
    if (c < 2 * m.nx + m.np) return p[c - 2 * m.nx];
    if (c == P.endT()) return Tp;
    return I[c - P.endI(0)];
  };
  auto endEvaluate = [&](std::vector<double>& g, std::vector<double>& bj) {
    std::fill(g.begin(), g.end(), 0.0);
    std::fill(bj.begin(), bj.end(), 0.0);
    const EndpointInput in = Transcription::Impl::endpointInput(x0, xf, p, Tp, I);
    EndpointOutput out;
    out.objectiveGradient = g.data();
    out.bJac = m.nPb ? bj.data() : nullptr;
    P.evaluateEndpoint(in, out, m.workspaces[0].get());
  };
  // E(a, c) (full, unsymmetrised) for the columns of the pattern.
  for (int c : h.endCols) {
    const double base = endInput(c);
    const double s = c < P.endI(0) ? m.endColumnScale(c) : 1.0;
    const double hstep = s * numdiff::centralStep(base / s, kHessianRelativeStep);
    endInput(c) = base + hstep;
    double d = endInput(c);
    endEvaluate(gPlus, bPlus);
    endInput(c) = base - hstep;
    d -= endInput(c);
    endEvaluate(gMinus, bMinus);
    endInput(c) = base;
    double* Ec = h.E.data() + static_cast<std::size_t>(c) * nEnd;  // column c, row a at Ec[a]
    for (int a = 0; a < nEnd; ++a) Ec[a] = objWeight * (gPlus[a] - gMinus[a]) / d;
    for (int k : h.bRowsOfCol[c]) {
      const int r = Pb.rows()[k];
      Ec[Pb.cols()[k]] += lambda[m.bRow0 + r] / m.sb[r] * (bPlus[k] - bMinus[k]) / d;
    }
  }
  // dE of the integrals: ∂I_m/∂z, exact (as in the gradient), node order.
  for (int c : h.endCols) {
    if (c < P.endI(0)) continue;
    const int q = c - P.endI(0);
    double* d = h.dE.data() + static_cast<std::size_t>(q) * nVar;
    for (int v : h.endSupport[c]) d[v] = 0.0;
    for (int n : m.collocationNodes) {
      const double TW = T * m.S.quadratureWeight(n);
      const double* Lj = m.LJ.data() + static_cast<std::size_t>(n) * m.nPL;
      for (int k = 0; k < m.nPL; ++k) {
        if (PL.rows()[k] != q) continue;
        const int col = PL.cols()[k];
        if (col == tCol) {
          if (m.tIdx >= 0) d[m.tIdx] += TW * m.S.nodeTime(n) * Lj[k] * m.sT;
        } else {
          const int v = m.nodeColumnVariable(n, col);
          if (v >= 0) d[v] += TW * Lj[k] * m.nodeColumnScale(col);
        }
      }
    }
    if (m.tIdx >= 0) d[m.tIdx] += m.weightedL[q] * m.sT;
  }
  auto dEof = [&](int c, int v) {
    return c < P.endI(0) ? m.endColumnScale(c) : h.dE[static_cast<std::size_t>(c - P.endI(0)) * nVar + v];
  };
  for (std::size_t q = 0; q < h.pa.size(); ++q) {
    const int a = h.pa[q], c = h.pc[q];
    const double Eac = 0.5 * (h.E[static_cast<std::size_t>(c) * nEnd + a] + h.E[static_cast<std::size_t>(a) * nEnd + c]);
    const int* pos = h.termPos[q].data();
    std::size_t k = 0;
    const auto& Sa = h.endSupport[a];
    const auto& Sc = h.endSupport[c];
    if (a != c) {
      for (int u : Sa)
        for (int v : Sc) values[pos[k++]] += (u == v ? 2.0 : 1.0) * Eac * dEof(a, u) * dEof(c, v);
    } else {
      for (int u : Sa)
        for (int v : Sa)
          if (u >= v) values[pos[k++]] += Eac * dEof(a, u) * dEof(a, v);
    }
  }
}

}  // namespace predgait::ocp
