#include "predgait/solver/nlp.hpp"

#include <vector>

#include "predgait/core/error.hpp"

namespace predgait::solver {

const std::vector<int>& Nlp::hessianRows() const {
  static const std::vector<int> none;
  return none;
}

const std::vector<int>& Nlp::hessianCols() const { return hessianRows(); }

void Nlp::hessian(const double*, double, const double*, double*) {
  throw Error("this NLP provides no Hessian of the Lagrangian");
}

std::string Nlp::variableName(int j) const { return "z[" + std::to_string(j) + "]"; }

std::string Nlp::constraintName(int i) const { return "g[" + std::to_string(i) + "]"; }

void Nlp::objectiveAtPerturbations(const double* z, const int* cols, const double* steps, int count,
                                   double* out) {
  std::vector<double> zp(z, z + numVariables());
  for (int k = 0; k < count; ++k) {
    const int j = cols[k];
    zp[j] = z[j] + steps[k];
    out[k] = objective(zp.data());
    zp[j] = z[j];
  }
}

void addJacobianTransposeTimes(const Nlp& nlp, const double* values, const double* v, double* out) {
  const std::vector<int>& rows = nlp.jacobianRows();
  const std::vector<int>& cols = nlp.jacobianCols();
  for (std::size_t k = 0; k < rows.size(); ++k) out[cols[k]] += values[k] * v[rows[k]];
}

void addJacobianTimes(const Nlp& nlp, const double* values, const double* v, double* out) {
  const std::vector<int>& rows = nlp.jacobianRows();
  const std::vector<int>& cols = nlp.jacobianCols();
  for (std::size_t k = 0; k < rows.size(); ++k) out[rows[k]] += values[k] * v[cols[k]];
}

}  // namespace predgait::solver
