#include "predgait/ocp/problem.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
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

// The checks return what they checked, so a setter is one line.
Bounds checkedBounds(const Bounds& b, const std::string& what) {
  if (std::isnan(b.lower) || std::isnan(b.upper) || b.lower > b.upper) {
    std::ostringstream ss;
    ss << what << ": lower bound " << b.lower << " exceeds upper bound " << b.upper;
    throw Error(ss.str());
  }
  return b;
}

double checkedScale(double s, const std::string& what) {
  if (!(s > 0.0) || !std::isfinite(s)) {
    std::ostringstream ss;
    ss << what << ": scale must be positive and finite, got " << s;
    throw Error(ss.str());
  }
  return s;
}

// Declares one more named variable or constraint row with its bounds and a
// default scale; returns its index.
int appendNamed(std::vector<std::string>& names, std::vector<Bounds>& bounds,
                std::vector<std::optional<double>>& scales,
                const std::string& name, const Bounds& b, const std::string& what) {
  bounds.push_back(checkedBounds(b, what + " " + name));
  names.push_back(name);
  scales.emplace_back();
  return static_cast<int>(names.size()) - 1;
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
  const int i = appendNamed(stateNames_, statePath_, stateScale_, name, path, "state");
  stateInitial_.emplace_back();
  stateFinal_.emplace_back();
  return i;
}

int Problem::addState(const std::string& name, Bounds path, Bounds initial, Bounds final) {
  const int i = addState(name, path);
  setInitialStateBounds(i, initial);
  setFinalStateBounds(i, final);
  return i;
}

int Problem::addControl(const std::string& name, Bounds bounds) {
  return appendNamed(controlNames_, controlBounds_, controlScale_, name, bounds, "control");
}
int Problem::addParameter(const std::string& name, Bounds bounds) {
  return appendNamed(parameterNames_, parameterBounds_, parameterScale_, name, bounds, "parameter");
}
int Problem::addPathConstraint(const std::string& name, Bounds bounds) {
  return appendNamed(pathNames_, pathBounds_, pathScale_, name, bounds, "path constraint");
}
int Problem::addBoundaryConstraint(const std::string& name, Bounds bounds) {
  return appendNamed(boundaryNames_, boundaryBounds_, boundaryScale_, name, bounds, "boundary constraint");
}

int Problem::addIntegral(const std::string& name) {
  integralNames_.push_back(name);
  return numIntegrals() - 1;
}

void Problem::setStateBounds(int i, Bounds b) { at(statePath_, i, "state") = checkedBounds(b, "state bounds"); }
void Problem::setInitialStateBounds(int i, Bounds b) {
  at(stateInitial_, i, "state") = checkedBounds(b, "initial state bounds");
}
void Problem::setFinalStateBounds(int i, Bounds b) {
  at(stateFinal_, i, "state") = checkedBounds(b, "final state bounds");
}
void Problem::setControlBounds(int j, Bounds b) { at(controlBounds_, j, "control") = checkedBounds(b, "control bounds"); }
void Problem::setParameterBounds(int k, Bounds b) {
  at(parameterBounds_, k, "parameter") = checkedBounds(b, "parameter bounds");
}
void Problem::setPathConstraintBounds(int r, Bounds b) {
  at(pathBounds_, r, "path constraint") = checkedBounds(b, "path constraint bounds");
}
void Problem::setBoundaryConstraintBounds(int r, Bounds b) {
  at(boundaryBounds_, r, "boundary constraint") = checkedBounds(b, "boundary constraint bounds");
}
void Problem::setFinalTimeBounds(Bounds b) {
  checkedBounds(b, "final time bounds");
  if (!(b.upper > 0.0) || b.lower < 0.0 || !std::isfinite(b.upper))
    throw Error("final time bounds must lie in [0, inf) with a finite, positive upper bound");
  finalTime_ = b;
}

void Problem::setStateScale(int i, double s) { at(stateScale_, i, "state") = checkedScale(s, "state scale"); }
void Problem::setControlScale(int j, double s) { at(controlScale_, j, "control") = checkedScale(s, "control scale"); }
void Problem::setParameterScale(int k, double s) {
  at(parameterScale_, k, "parameter") = checkedScale(s, "parameter scale");
}
void Problem::setFinalTimeScale(double s) { finalTimeScale_ = checkedScale(s, "final time scale"); }
void Problem::setPathConstraintScale(int r, double s) {
  at(pathScale_, r, "path constraint") = checkedScale(s, "path constraint scale");
}
void Problem::setBoundaryConstraintScale(int r, double s) {
  at(boundaryScale_, r, "boundary constraint") = checkedScale(s, "boundary constraint scale");
}
void Problem::setObjectiveScale(double s) { objectiveScale_ = checkedScale(s, "objective scale"); }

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
