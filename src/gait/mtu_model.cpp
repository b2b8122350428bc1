#include "predgait/gait/mtu_model.hpp"

#include "predgait/core/error.hpp"

namespace predgait::gait {

// The interface's defaults: a model without own states or residual rows
// needs none of these.
bool MtuModel::hasState(int, int) const { return true; }

MtuState MtuModel::state(int, int kind, const GaitProblemSettings&) const {
  throw Error("MTU model " + name() + " declares no state of kind " + std::to_string(kind));
}

void MtuModel::coldStart(int, double, double, const GaitProblemSettings&, double*) const {}

std::vector<int> MtuModel::residualInputs(int, int row) const {
  throw Error("MTU model " + name() + " declares no residual row " + std::to_string(row));
}

}  // namespace predgait::gait
