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

}  // namespace predgait::solver
