#pragma once
// The transcription's private state, shared by transcription.cpp (layout,
// values, first derivatives), transcription_trajectory.cpp (guesses, pack
// and unpack) and transcription_hessian.cpp (the Hessian of the
// Lagrangian). Not installed.
#include <algorithm>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

#include "predgait/core/thread_pool.hpp"
#include "predgait/ocp/transcription.hpp"

namespace predgait::ocp {

enum VarKind { kState = 0, kControl = 1, kParameter = 2, kTime = 3 };
enum RowKind { kDefect = 0, kPath = 1, kBoundary = 2 };

struct TranscriptionHessian;  // transcription_hessian.cpp

struct Transcription::Impl {
  Impl(const Problem& problem, TranscriptionOptions options)
      : P(problem), opt(std::move(options)),
        S(CollocationScheme::make(opt.scheme, opt.mesh.empty() ? uniformMesh(opt.intervals) : opt.mesh)),
        pool(opt.threads) {}

  const Problem& P;
  TranscriptionOptions opt;
  CollocationScheme S;
  ThreadPool pool;
  std::vector<std::unique_ptr<Workspace>> workspaces;

  int nx = 0, nu = 0, np = 0, ng = 0, nI = 0, nb = 0, nNodes = 0, nEq = 0, nEnd = 0;
  int nPf = 0, nPg = 0, nPL = 0, nPb = 0;
  bool timeFree = false;
  double fixedT = 1.0;
  std::vector<int> collocationNodes;  // nodes that carry controls

  // Layout.
  std::vector<int> xOff, uOff;
  int pOff = 0, tIdx = -1, nVar = 0;
  std::vector<int> eqRow, pathRow0;
  int bRow0 = 0, nCon = 0;
  std::vector<std::vector<int>> ownedEquations;  // per node, equations whose rows it assembles

  // Scales.
  std::vector<double> sx, su, sp, sg, sb;
  double sT = 1.0, sObj = 1.0;
  Eigen::VectorXd zScale, gScale;

  // Jacobian pattern (row-major, columns ascending within a row) and the
  // position of every contribution in it.
  std::vector<int> jr, jc, rowStart;
  std::vector<int> eqAOff, posA;    // posA[eqAOff[e] + l*nx + i]
  std::vector<int> eqBOff, posFB;   // posFB[eqBOff[e] + m*nPf + k]
  std::vector<int> posTdef;         // posTdef[e*nx + i]
  std::vector<int> posG;            // posG[n*nPg + k]
  std::vector<int> posB;            // posB[k]

  // Names.
  std::vector<int> varKind, varNode, varIdx;
  std::vector<int> rowKind, rowA, rowB;

  Eigen::VectorXd guess;

  // Caches for the point cacheZ.
  std::vector<double> cacheZ;
  bool valuesValid = false, derivativesValid = false;
  double T = 1.0;
  std::vector<double> pPhys, x0, xf;
  std::vector<double> fV, gV, LV, fJ, gJ, LJ;  // per node
  std::vector<double> weightedL;               // Σ_n W_n L_n (I = T * weightedL)
  std::vector<double> I;
  double phi = 0.0;
  std::vector<double> phiGrad, bV, bJ;
  std::vector<std::vector<double>> xBuf, uBuf;  // per worker

  // ------------------------------------------------------------------ set-up
  void build();
  void buildScales();
  void buildLayout();
  void buildPattern();

  int nodeColumnVariable(int n, int c) const {
    if (c < nx) return xOff[n] + c;
    if (c < nx + nu) return uOff[n] + (c - nx);
    if (c < nx + nu + np) return pOff + (c - nx - nu);
    return tIdx;
  }
  double nodeColumnScale(int c) const {
    if (c < nx) return sx[c];
    if (c < nx + nu) return su[c - nx];
    if (c < nx + nu + np) return sp[c - nx - nu];
    return sT;
  }
  int endColumnVariable(int c) const {
    if (c < nx) return xOff[0] + c;
    if (c < 2 * nx) return xOff[nNodes - 1] + (c - nx);
    if (c < 2 * nx + np) return pOff + (c - 2 * nx);
    return tIdx;
  }
  double endColumnScale(int c) const {
    if (c < 2 * nx) return sx[c % nx];
    if (c < 2 * nx + np) return sp[c - 2 * nx];
    return sT;
  }
  int position(int row, int var) const {
    const auto first = jc.begin() + rowStart[row], last = jc.begin() + rowStart[row + 1];
    const auto it = std::lower_bound(first, last, var);
    return static_cast<int>(it - jc.begin());
  }

  // ------------------------------------------------------------------ evaluation
  bool samePoint(const double* z) const {
    return !cacheZ.empty() && std::memcmp(cacheZ.data(), z, sizeof(double) * nVar) == 0;
  }
  void loadPoint(const double* z);
  void nodeInputs(const double* z, int n, int worker, NodeInput& in) {
    double* x = xBuf[worker].data();
    double* u = uBuf[worker].data();
    for (int i = 0; i < nx; ++i) x[i] = z[xOff[n] + i] * sx[i];
    if (uOff[n] >= 0)
      for (int j = 0; j < nu; ++j) u[j] = z[uOff[n] + j] * su[j];
    in.x = x;
    in.u = u;
    in.p = pPhys.data();
    in.t = S.nodeTime(n) * T;
    in.finalTime = T;
    in.node = n;
  }
  // Evaluates the problem at every collocation node, in parallel; `outputs(n,
  // out)` points out's blocks at node n's zeroed slots of the caches.
  template <class Outputs>
  void evaluateNodes(const double* z, const Outputs& outputs) {
    pool.parallelFor(static_cast<int>(collocationNodes.size()), [&](int idx, int worker) {
      const int n = collocationNodes[idx];
      NodeInput in;
      nodeInputs(z, n, worker, in);
      NodeOutput out;
      outputs(n, out);
      P.evaluateNode(in, out, workspaces[worker].get());
    });
  }
  // The endpoint function's input at (x(0), x(T), p, T, I).
  static EndpointInput endpointInput(const std::vector<double>& x0, const std::vector<double>& xf,
                                     const std::vector<double>& p, double T, const std::vector<double>& I) {
    EndpointInput in;
    in.x0 = x0.data();
    in.xf = xf.data();
    in.p = p.data();
    in.finalTime = T;
    in.integrals = I.data();
    return in;
  }
  // Node n's block of `width` values in `cache`, zeroed; null if width is 0.
  static double* zeroedBlock(std::vector<double>& cache, int n, int width) {
    double* block = cache.data() + static_cast<std::size_t>(n) * width;
    std::fill(block, block + width, 0.0);
    return width ? block : nullptr;
  }
  void ensureValues(const double* z);
  void ensureDerivatives(const double* z);
  void evaluateEndpoint(bool derivatives);

  // Hessian of the Lagrangian: pattern and tables built on first use.
  std::once_flag hessianOnce;
  std::shared_ptr<TranscriptionHessian> hessian;  // shared_ptr: complete only in transcription_hessian.cpp
  TranscriptionHessian& hessianData();
};


}  // namespace predgait::ocp
