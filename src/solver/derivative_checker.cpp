#include "predgait/solver/derivative_checker.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <sstream>

#include "predgait/core/error.hpp"

namespace predgait::solver {

namespace {

void sortAndCap(std::vector<DerivativeCheckEntry>& v, int cap) {
  std::stable_sort(v.begin(), v.end(),
                   [](const DerivativeCheckEntry& a, const DerivativeCheckEntry& b) { return a.error > b.error; });
  if (static_cast<int>(v.size()) > cap) v.resize(std::max(0, cap));
}

std::string entryLine(const DerivativeCheckEntry& e) {
  std::ostringstream ss;
  ss.precision(3);
  ss << std::scientific << e.error << "  ";
  if (e.row >= 0) ss << e.rowName << " / ";
  ss << (e.col >= 0 ? e.colName : std::string("(column not isolated)"));
  ss.precision(10);
  ss << std::defaultfloat << ": exact " << e.analytic << ", central difference " << e.numeric;
  return ss.str();
}

// A listing under a heading: "  HEADING:" and one indented line per entry
// (nothing when there are none).
void printEntries(std::ostringstream& ss, const std::string& heading, const std::vector<DerivativeCheckEntry>& entries) {
  if (entries.empty()) return;
  ss << "  " << heading << ":\n";
  for (const auto& e : entries) ss << "    " << entryLine(e) << "\n";
}

// Names the worst entry's row (left as it is where none was found) and
// column (a column group's entries cannot be told apart: "not isolated").
void nameWorst(const numdiff::JacobianComparison& worst, const std::function<std::string(int)>& rowName,
               const Nlp& nlp, std::string& row, std::string& col) {
  if (worst.worstRow >= 0) row = rowName(static_cast<int>(worst.worstRow));
  col = worst.worstCol >= 0 ? nlp.variableName(static_cast<int>(worst.worstCol)) : "(column not isolated)";
}

// Fills `errors` with the declared entries (those `listed`) erring by more
// than the tolerance and `undeclared` with the nonzeros outside the pattern,
// each worst first, capped and named; returns the number of undeclared ones.
int listEntries(const numdiff::SparsePattern& pattern, const std::vector<double>& analytic,
                const numdiff::SparseJacobianCheck& check, const DerivativeCheckOptions& options,
                const std::function<bool(std::size_t)>& listed, const std::function<std::string(int)>& rowName,
                const Nlp& nlp, std::vector<DerivativeCheckEntry>& errors,
                std::vector<DerivativeCheckEntry>& undeclared) {
  for (std::size_t k = 0; k < analytic.size(); ++k) {
    const double err = numdiff::entryError(analytic[k], check.numeric[k], options.floor);
    if (err > options.tolerance && listed(k))
      errors.push_back({pattern.rows[k], pattern.cols[k], analytic[k], check.numeric[k], err, "", ""});
  }
  sortAndCap(errors, options.maxListed);
  for (auto& e : errors) {
    e.rowName = rowName(e.row);
    e.colName = nlp.variableName(e.col);
  }
  for (const auto& u : check.undeclared)
    undeclared.push_back({u.row, u.col, 0.0, u.value, numdiff::entryError(0.0, u.value, options.floor), "", ""});
  sortAndCap(undeclared, options.maxListed);
  for (auto& e : undeclared) {
    e.rowName = rowName(e.row);
    if (e.col >= 0) e.colName = nlp.variableName(e.col);
  }
  return static_cast<int>(check.undeclared.size());
}

}  // namespace

std::string DerivativeCheckReport::describe() const {
  std::ostringstream ss;
  ss.precision(3);
  ss << "derivative check (" << columnGroups << " column groups, " << constraintEvaluations
     << " constraint evaluations, " << std::fixed << seconds << " s)\n" << std::defaultfloat;
  ss << "  jacobian: max error " << std::scientific << jacobian.maxError;
  if (jacobian.worstRow >= 0)
    ss << " at " << jacobianRowName << " / " << jacobianColName << std::defaultfloat << " (exact " << jacobian.analytic
       << ", central difference " << jacobian.numeric << ")";
  ss << "\n  gradient: max error " << std::scientific << gradient.maxError;
  if (gradient.worstCol >= 0)
    ss << " at " << gradientColName << std::defaultfloat << " (exact " << gradient.analytic << ", central difference "
       << gradient.numeric << ")";
  ss << "\n";
  printEntries(ss, std::to_string(undeclaredCount) + " nonzero(s) missing from the declared Jacobian pattern", undeclared);
  printEntries(ss, "jacobian entries above tolerance", jacobianErrors);
  printEntries(ss, "gradient entries above tolerance", gradientErrors);
  return ss.str();
}

DerivativeCheckReport checkDerivatives(Nlp& nlp, const DerivativeCheckOptions& options) {
  Eigen::VectorXd z(nlp.numVariables());
  nlp.initialGuess(z.data());
  return checkDerivatives(nlp, z, options);
}

DerivativeCheckReport checkDerivatives(Nlp& nlp, const Eigen::VectorXd& z, const DerivativeCheckOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  if (z.size() != n)
    throw Error("derivative check: the point has " + std::to_string(z.size()) + " entries, the NLP " +
                std::to_string(n) + " variables");
  DerivativeCheckReport report;

  if (options.checkJacobian && m > 0) {
    numdiff::SparsePattern pattern;
    pattern.numRows = m;
    pattern.numCols = n;
    pattern.rows = nlp.jacobianRows();
    pattern.cols = nlp.jacobianCols();
    std::vector<double> analytic(pattern.rows.size());
    nlp.jacobian(z.data(), analytic.data());
    const numdiff::VectorFunction g = [&](const Eigen::VectorXd& at) {
      Eigen::VectorXd out(m);
      nlp.constraints(at.data(), out.data());
      return out;
    };
    const numdiff::SparseJacobianCheck check =
        numdiff::checkSparseJacobian(g, z, pattern, analytic, options.floor, options.relativeStep, options.tolerance,
                                     options.tolerance);
    report.jacobian = check.worst;
    report.columnGroups = check.groups;
    report.constraintEvaluations = check.evaluations;
    nameWorst(check.worst, [&](int r) { return nlp.constraintName(r); }, nlp, report.jacobianRowName,
              report.jacobianColName);
    report.undeclaredCount = listEntries(
        pattern, analytic, check, options, [](std::size_t) { return true; }, [&](int r) { return nlp.constraintName(r); },
        nlp, report.jacobianErrors, report.undeclared);
  }

  if (options.checkGradient && n > 0) {
    std::vector<double> analytic(n);
    nlp.gradient(z.data(), analytic.data());
    std::vector<int> cols(n);
    std::vector<double> plus(n), minus(n), fPlus(n), fMinus(n), numeric(n);
    for (int j = 0; j < n; ++j) {
      cols[j] = j;
      const double h = numdiff::centralStep(z[j], options.relativeStep);
      plus[j] = h;
      minus[j] = -h;
    }
    nlp.objectiveAtPerturbations(z.data(), cols.data(), plus.data(), n, fPlus.data());
    nlp.objectiveAtPerturbations(z.data(), cols.data(), minus.data(), n, fMinus.data());
    for (int j = 0; j < n; ++j) numeric[j] = (fPlus[j] - fMinus[j]) / ((z[j] + plus[j]) - (z[j] + minus[j]));
    numdiff::SparsePattern row;
    row.numRows = 1;
    row.numCols = n;
    row.rows.assign(n, 0);
    row.cols = cols;
    report.gradient = numdiff::compareSparseJacobians(row, analytic, numeric, options.floor);
    if (report.gradient.worstCol >= 0)
      report.gradientColName = nlp.variableName(static_cast<int>(report.gradient.worstCol));
    for (int j = 0; j < n; ++j) {
      const double err = numdiff::entryError(analytic[j], numeric[j], options.floor);
      if (err > options.tolerance) report.gradientErrors.push_back({-1, j, analytic[j], numeric[j], err, "", ""});
    }
    sortAndCap(report.gradientErrors, options.maxListed);
    for (auto& e : report.gradientErrors) e.colName = nlp.variableName(e.col);
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

std::string HessianCheckReport::describe() const {
  std::ostringstream ss;
  ss.precision(3);
  ss << "hessian check (" << nonzeros << " declared lower-triangle entries, " << columnGroups << " column groups, "
     << gradientEvaluations << " Lagrangian-gradient evaluations, " << std::fixed << seconds << " s)\n"
     << std::defaultfloat;
  ss << "  hessian: max error " << std::scientific << worst.maxError;
  if (worst.worstRow >= 0)
    ss << " at " << worstRowName << " / " << worstColName << std::defaultfloat << " (exact " << worst.analytic
       << ", central difference " << worst.numeric << ")";
  ss << "\n";
  printEntries(ss, std::to_string(undeclaredCount) + " nonzero(s) missing from the declared Hessian pattern", undeclared);
  printEntries(ss, "hessian entries above tolerance", errors);
  return ss.str();
}

HessianCheckReport checkHessian(Nlp& nlp, const Eigen::VectorXd& z, double objectiveFactor,
                                const Eigen::VectorXd& multipliers, const DerivativeCheckOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  if (!nlp.providesHessian()) throw Error("hessian check: this NLP provides no Hessian of the Lagrangian");
  if (z.size() != n || multipliers.size() != m)
    throw Error("hessian check: the point has " + std::to_string(z.size()) + " entries and the multipliers " +
                std::to_string(multipliers.size()) + ", the NLP " + std::to_string(n) + " variables and " +
                std::to_string(m) + " constraints");
  const std::vector<int>& hr = nlp.hessianRows();
  const std::vector<int>& hc = nlp.hessianCols();
  std::vector<double> lower(hr.size());
  nlp.hessian(z.data(), objectiveFactor, multipliers.data(), lower.data());
  // The symmetric pattern: every off-diagonal entry in both triangles.
  numdiff::SparsePattern pattern;
  pattern.numRows = n;
  pattern.numCols = n;
  std::vector<double> analytic;
    for (std::size_t k = 0; k < hr.size(); ++k) {
    pattern.rows.push_back(hr[k]);
    pattern.cols.push_back(hc[k]);
    analytic.push_back(lower[k]);
    if (hr[k] != hc[k]) {
      pattern.rows.push_back(hc[k]);
      pattern.cols.push_back(hr[k]);
      analytic.push_back(lower[k]);
    }
  }
  const std::vector<int>& jr = nlp.jacobianRows();
  const std::vector<int>& jc = nlp.jacobianCols();
  std::vector<double> jac(jr.size());
  const numdiff::VectorFunction gradientOfLagrangian = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd out(n);
    nlp.gradient(at.data(), out.data());
    out *= objectiveFactor;
    nlp.jacobian(at.data(), jac.data());
    for (std::size_t k = 0; k < jr.size(); ++k) out[jc[k]] += jac[k] * multipliers[jr[k]];
    return out;
  };
  const numdiff::SparseJacobianCheck check = numdiff::checkSparseJacobian(
      gradientOfLagrangian, z, pattern, analytic, options.floor, options.relativeStep, options.tolerance,
      options.tolerance);
  HessianCheckReport report;
  report.worst = check.worst;
  report.nonzeros = static_cast<int>(hr.size());
  report.columnGroups = check.groups;
  report.gradientEvaluations = check.evaluations;
  nameWorst(check.worst, [&](int r) { return nlp.variableName(r); }, nlp, report.worstRowName, report.worstColName);
  // Each off-diagonal entry is listed once, from the lower triangle.
  report.undeclaredCount = listEntries(
      pattern, analytic, check, options, [&](std::size_t k) { return pattern.rows[k] >= pattern.cols[k]; },
      [&](int r) { return nlp.variableName(r); }, nlp, report.errors, report.undeclared);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace predgait::solver
