#include "predgait/ocp/problem.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "predgait/core/error.hpp"

namespace predgait::ocp {

int Sparsity::add(int row, int col) {
  rows_.push_back(row);
  cols_.push_back(col);
  return size() - 1;
}

int Sparsity::addDense(int firstRow, int numRows, int firstCol, int numCols) {
  const int first = size();
  for (int r = 0; r < numRows; ++r)
    for (int c = 0; c < numCols; ++c) add(firstRow + r, firstCol + c);
  return first;
}

int Sparsity::find(int row, int col) const {
  for (int k = 0; k < size(); ++k)
    if (rows_[k] == row && cols_[k] == col) return k;
  return -1;
}

void Sparsity::clear() {
  rows_.clear();
  cols_.clear();
}

namespace {

void checkBounds(const Bounds& b, const std::string& what) {
  if (std::isnan(b.lower) || std::isnan(b.upper) || b.lower > b.upper) {
    std::ostringstream ss;
    ss << what << ": lower bound " << b.lower << " exceeds upper bound " << b.upper;
    throw Error(ss.str());
  }
}

void checkScale(double s, const std::string& what) {
  if (!(s > 0.0) || !std::isfinite(s)) {
    std::ostringstream ss;
    ss << what << ": scale must be positive and finite, got " << s;
    throw Error(ss.str());
  }
}

template <class T>
T& at(std::vector<T>& v, int i, const char* what) {
  if (i < 0 || i >= static_cast<int>(v.size()))
    throw Error(std::string(what) + " index " + std::to_string(i) + " out of range (have " +
                std::to_string(v.size()) + ")");
  return v[i];
}

void checkPattern(const Sparsity& s, int rows, int cols, const std::string& what) {
  std::vector<std::pair<int, int>> entries;
  entries.reserve(s.size());
  for (int k = 0; k < s.size(); ++k) {
    const int r = s.rows()[k], c = s.cols()[k];
    if (r < 0 || r >= rows || c < 0 || c >= cols) {
      std::ostringstream ss;
      ss << what << " sparsity: entry " << k << " (" << r << ", " << c << ") lies outside the " << rows << "x"
         << cols << " block";
      throw Error(ss.str());
    }
    entries.emplace_back(r, c);
  }
  std::sort(entries.begin(), entries.end());
  auto dup = std::adjacent_find(entries.begin(), entries.end());
  if (dup != entries.end())
    throw Error(what + " sparsity: entry (" + std::to_string(dup->first) + ", " + std::to_string(dup->second) +
                ") declared twice");
}

}  // namespace

int Problem::addState(const std::string& name, Bounds path) {
  checkBounds(path, "state " + name);
  stateNames_.push_back(name);
  statePath_.push_back(path);
  stateInitial_.emplace_back();
  stateFinal_.emplace_back();
  stateScale_.emplace_back();
  return numStates() - 1;
}

int Problem::addState(const std::string& name, Bounds path, Bounds initial, Bounds final) {
  const int i = addState(name, path);
  setInitialStateBounds(i, initial);
  setFinalStateBounds(i, final);
  return i;
}

int Problem::addControl(const std::string& name, Bounds bounds) {
  checkBounds(bounds, "control " + name);
  controlNames_.push_back(name);
  controlBounds_.push_back(bounds);
  controlScale_.emplace_back();
  return numControls() - 1;
}

int Problem::addParameter(const std::string& name, Bounds bounds) {
  checkBounds(bounds, "parameter " + name);
  parameterNames_.push_back(name);
  parameterBounds_.push_back(bounds);
  parameterScale_.emplace_back();
  return numParameters() - 1;
}

int Problem::addPathConstraint(const std::string& name, Bounds bounds) {
  checkBounds(bounds, "path constraint " + name);
  pathNames_.push_back(name);
  pathBounds_.push_back(bounds);
  pathScale_.emplace_back();
  return numPathConstraints() - 1;
}

int Problem::addIntegral(const std::string& name) {
  integralNames_.push_back(name);
  return numIntegrals() - 1;
}

int Problem::addBoundaryConstraint(const std::string& name, Bounds bounds) {
  checkBounds(bounds, "boundary constraint " + name);
  boundaryNames_.push_back(name);
  boundaryBounds_.push_back(bounds);
  boundaryScale_.emplace_back();
  return numBoundaryConstraints() - 1;
}

void Problem::setStateBounds(int i, Bounds b) {
  checkBounds(b, "state bounds");
  at(statePath_, i, "state") = b;
}
void Problem::setInitialStateBounds(int i, Bounds b) {
  checkBounds(b, "initial state bounds");
  at(stateInitial_, i, "state") = b;
}
void Problem::setFinalStateBounds(int i, Bounds b) {
  checkBounds(b, "final state bounds");
  at(stateFinal_, i, "state") = b;
}
void Problem::setControlBounds(int j, Bounds b) {
  checkBounds(b, "control bounds");
  at(controlBounds_, j, "control") = b;
}
void Problem::setParameterBounds(int k, Bounds b) {
  checkBounds(b, "parameter bounds");
  at(parameterBounds_, k, "parameter") = b;
}
void Problem::setPathConstraintBounds(int r, Bounds b) {
  checkBounds(b, "path constraint bounds");
  at(pathBounds_, r, "path constraint") = b;
}
void Problem::setBoundaryConstraintBounds(int r, Bounds b) {
  checkBounds(b, "boundary constraint bounds");
  at(boundaryBounds_, r, "boundary constraint") = b;
}
void Problem::setFinalTimeBounds(Bounds b) {
  checkBounds(b, "final time bounds");
  if (!(b.upper > 0.0) || b.lower < 0.0 || !std::isfinite(b.upper))
    throw Error("final time bounds must lie in [0, inf) with a finite, positive upper bound");
  finalTime_ = b;
}

void Problem::setStateScale(int i, double s) {
  checkScale(s, "state scale");
  at(stateScale_, i, "state") = s;
}
void Problem::setControlScale(int j, double s) {
  checkScale(s, "control scale");
  at(controlScale_, j, "control") = s;
}
void Problem::setParameterScale(int k, double s) {
  checkScale(s, "parameter scale");
  at(parameterScale_, k, "parameter") = s;
}
void Problem::setFinalTimeScale(double s) {
  checkScale(s, "final time scale");
  finalTimeScale_ = s;
}
void Problem::setPathConstraintScale(int r, double s) {
  checkScale(s, "path constraint scale");
  at(pathScale_, r, "path constraint") = s;
}
void Problem::setBoundaryConstraintScale(int r, double s) {
  checkScale(s, "boundary constraint scale");
  at(boundaryScale_, r, "boundary constraint") = s;
}
void Problem::setObjectiveScale(double s) {
  checkScale(s, "objective scale");
  objectiveScale_ = s;
}

int Problem::stateIndex(const std::string& name) const {
  auto it = std::find(stateNames_.begin(), stateNames_.end(), name);
  return it == stateNames_.end() ? -1 : static_cast<int>(it - stateNames_.begin());
}

int Problem::controlIndex(const std::string& name) const {
  auto it = std::find(controlNames_.begin(), controlNames_.end(), name);
  return it == controlNames_.end() ? -1 : static_cast<int>(it - controlNames_.begin());
}

void Problem::validate() const {
  if (numStates() == 0) throw Error("optimal control problem: no states declared");
  checkPattern(fSparsity_, numStates(), numNodeColumns(), "dynamics");
  checkPattern(gSparsity_, numPathConstraints(), numNodeColumns(), "path constraint");
  checkPattern(LSparsity_, numIntegrals(), numNodeColumns(), "integrand");
  checkPattern(bSparsity_, numBoundaryConstraints(), endT() + 1, "boundary constraint");
  if (phiHessian_) {
    checkPattern(*phiHessian_, numEndpointColumns(), numEndpointColumns(), "objective Hessian");
    for (int k = 0; k < phiHessian_->size(); ++k)
      if (phiHessian_->rows()[k] < phiHessian_->cols()[k])
        throw Error("objective Hessian sparsity: entry " + std::to_string(k) + " (" +
                    std::to_string(phiHessian_->rows()[k]) + ", " + std::to_string(phiHessian_->cols()[k]) +
                    ") lies above the diagonal (declare the lower triangle, row >= column)");
  }
}

}  // namespace predgait::ocp
