#include "predgait/solver/symmetric_factorization.hpp"

#include <string>

#include <dmumps_c.h>

#include "predgait/core/error.hpp"

namespace predgait::solver {

namespace {
// MUMPS's own constants (its documentation, section "Calling sequence").
constexpr int kUseCommWorld = -987654;
constexpr int kInitialize = -1, kTerminate = -2, kAnalyseAndFactorize = 4, kSolve = 3;
constexpr int kSymmetricIndefinite = 2;
constexpr int kMaximumRelaxation = 6400;  // percent
constexpr double kPivotTolerance = 1e-6;
// Fortran's 1-based ICNTL(i), INFOG(i).
int& icntl(DMUMPS_STRUC_C& id, int i) { return id.icntl[i - 1]; }
int infog(const DMUMPS_STRUC_C& id, int i) { return id.infog[i - 1]; }
}  // namespace

struct SymmetricFactorization::Impl {
  DMUMPS_STRUC_C id{};
  bool initialized = false;
  bool factorized = false;
  std::vector<int> irn, jcn;
  std::vector<double> a;

  Impl() {
    id.comm_fortran = kUseCommWorld;
    id.par = 1;
    id.sym = kSymmetricIndefinite;
    id.job = kInitialize;
    dmumps_c(&id);
    if (infog(id, 1) < 0) throw Error("MUMPS could not start (INFOG(1) = " + std::to_string(infog(id, 1)) + ")");
    initialized = true;
    quiet();
  }
  ~Impl() {
    if (!initialized) return;
    id.job = kTerminate;
    dmumps_c(&id);
  }
  void quiet() {
    icntl(id, 1) = -1;  // error messages
    icntl(id, 2) = -1;  // diagnostics
    icntl(id, 3) = -1;  // global information
    icntl(id, 4) = 0;   // verbosity
  }
  void check(const char* phase) const {
    if (infog(id, 1) < 0)
      throw Error(std::string("MUMPS ") + phase + " failed: INFOG(1) = " + std::to_string(infog(id, 1)) +
                  ", INFOG(2) = " + std::to_string(infog(id, 2)));
  }
};

SymmetricFactorization::SymmetricFactorization() : impl_(std::make_unique<Impl>()) {}
SymmetricFactorization::~SymmetricFactorization() = default;

void SymmetricFactorization::factorize(int n, const std::vector<int>& rows, const std::vector<int>& cols,
                                       const std::vector<double>& values) {
  if (rows.size() != cols.size() || rows.size() != values.size())
    throw Error("SymmetricFactorization: rows, columns and values differ in length");
  Impl& m = *impl_;
  m.irn.resize(rows.size());
  m.jcn.resize(cols.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] < 0 || rows[k] >= n || cols[k] < 0 || cols[k] >= n)
      throw Error("SymmetricFactorization: entry outside the matrix");
    m.irn[k] = rows[k] + 1;
    m.jcn[k] = cols[k] + 1;
  }
  m.a = values;
  m.id.n = n;
  m.id.nnz = static_cast<MUMPS_INT8>(values.size());
  m.id.irn = m.irn.data();
  m.id.jcn = m.jcn.data();
  m.id.a = m.a.data();
  m.quiet();
  icntl(m.id, 24) = 1;  // detect null pivots, so that a singular matrix shows in the inertia
  // Ipopt's pivot tolerance (its mumps_pivtol): MUMPS's default for
  // indefinite matrices, 0.01, delays so many pivots on a gait KKT matrix
  // that the factorisation took 7x longer (33 s against 4.5 s on the
  // 10-interval tinamou run: docs/performance.md,
  // "Sensitivities"); the solve's refinement and residual check stay.
  m.id.cntl[0] = kPivotTolerance;
  // Workspace relaxation (percent over the analysis's estimate): pivoting
  // on an indefinite matrix can need more, which MUMPS says with INFOG(1)
  // -8 or -9; then again with twice as much, as Ipopt does.
  for (int relaxation = 100;; relaxation *= 2) {
    icntl(m.id, 14) = relaxation;
    m.id.job = kAnalyseAndFactorize;
    dmumps_c(&m.id);
    const bool shortOfMemory = infog(m.id, 1) == -8 || infog(m.id, 1) == -9;
    if (!shortOfMemory || relaxation >= kMaximumRelaxation) break;
  }
  m.check("factorisation");
  m.factorized = true;
}

int SymmetricFactorization::size() const { return impl_->id.n; }

Inertia SymmetricFactorization::inertia() const {
  if (!impl_->factorized) throw Error("SymmetricFactorization: inertia before factorize");
  Inertia in;
  in.negative = infog(impl_->id, 12);
  in.zero = infog(impl_->id, 28);
  in.positive = impl_->id.n - in.negative - in.zero;
  return in;
}

void SymmetricFactorization::solve(Eigen::MatrixXd& b) const {
  Impl& m = *impl_;
  if (!m.factorized) throw Error("SymmetricFactorization: solve before factorize");
  if (b.rows() != m.id.n) throw Error("SymmetricFactorization: right-hand side of the wrong size");
  if (b.cols() == 0) return;
  m.id.rhs = b.data();
  m.id.nrhs = static_cast<int>(b.cols());
  m.id.lrhs = m.id.n;
  icntl(m.id, 10) = 3;  // up to three steps of iterative refinement
  m.id.job = kSolve;
  dmumps_c(&m.id);
  m.check("solve");
}

}  // namespace predgait::solver
