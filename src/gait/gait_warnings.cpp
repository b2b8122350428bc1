#include "predgait/gait/gait_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "predgait/core/text_numbers.hpp"

namespace predgait::gait {

namespace {

// "12 %" of the cycle at full-cycle row r.
std::string percentOfCycle(const GaitSolution& s, int r) {
  const Eigen::VectorXd& t = s.coordinates.time;
  char text[32];
  std::snprintf(text, sizeof text, "%.0f %%", 100.0 * t[r] / t[t.size() - 1]);
  return text;
}

std::string number(double v, int digits = 3) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

// The side of a contact by its name ("_r", "_l"), or "".
std::string sideOf(const std::string& name) {
  if (text::endsWith(name, "_r")) return "right";
  if (text::endsWith(name, "_l")) return "left";
  return "";
}

// The contacts of the solution, by their columns of contactForces.
std::vector<std::string> contactNames(const GaitSolution& s) {
  std::vector<std::string> names;
  for (size_t c = 0; c + 5 < s.contactForces.columns.size(); c += 6) {
    const std::string& fx = s.contactForces.columns[c];
    names.push_back(fx.substr(0, fx.size() - 3));  // "<contact>_fx"
  }
  return names;
}

void pullingForces(const GaitSolution& s, double weight, const GaitWarningThresholds& w, std::vector<std::string>& out) {
  const Eigen::MatrixXd& f = s.contactForces.values;
  const std::vector<std::string> names = contactNames(s);
  for (size_t c = 0; c < names.size(); ++c) {
    Eigen::Index worst = 0;
    const double least = f.col(static_cast<Eigen::Index>(6 * c + 1)).minCoeff(&worst);
    if (least < -w.pullingForceBodyWeights * weight)
      out.push_back("contact " + names[c] + ": vertical force down to " + number(least) + " N (" +
                    number(least / weight) + " body weights) at " + percentOfCycle(s, static_cast<int>(worst)) +
                    " of the cycle: the ground pulls the foot (more than " + number(w.pullingForceBodyWeights) +
                    " body weights)");
  }
}

void peakForces(const GaitSolution& s, double weight, const GaitWarningThresholds& w, std::vector<std::string>& out) {
  for (int side = 0; side < 2; ++side) {
    Eigen::Index at = 0;
    const double peak = s.sideGroundReactions.values.col(7 * side + 1).maxCoeff(&at);
    if (peak > w.peakVerticalForceBodyWeights * weight)
      out.push_back(std::string(side == 0 ? "right" : "left") + " foot: peak vertical ground reaction " +
                    number(peak / weight) + " body weights at " + percentOfCycle(s, static_cast<int>(at)) +
                    " of the cycle, above " + number(w.peakVerticalForceBodyWeights) + " body weights");
  }
}

// Each side's stances (cyclic runs of loaded rows), by their mesh nodes.
void shortStances(const GaitSolution& s, double weight, const GaitWarningThresholds& w, std::vector<std::string>& out) {
  const int rows = static_cast<int>(s.sideGroundReactions.time.size()) - 1;  // the last row closes the cycle
  if (rows < 2) return;
  // Rows per mesh interval: the half cycle's nodes are intervals x points + 1.
  const int halfNodes = s.halfCycle.numNodes(), intervals = s.solve.meshIntervals;
  const int perInterval = intervals > 0 && (halfNodes - 1) % intervals == 0 ? (halfNodes - 1) / intervals : 1;
  for (int side = 0; side < 2; ++side) {
    auto loaded = [&](int r) {
      return s.sideGroundReactions.values((r % rows + rows) % rows, 7 * side + 1) > w.stanceForceBodyWeights * weight;
    };
    const std::string foot = side == 0 ? "right" : "left";
    int start = -1;  // a row where a swing ends: stances are counted from there
    for (int r = 0; r < rows && start < 0; ++r)
      if (!loaded(r) && loaded(r + 1)) start = r + 1;
    if (start < 0) {
      const std::vector<std::string> names = contactNames(s);
      const bool hasContacts = std::any_of(names.begin(), names.end(), [&](const std::string& n) { return sideOf(n) == foot; });
      if (!loaded(0) && hasContacts)
        out.push_back(foot + " foot: never loaded (vertical force above " + number(w.stanceForceBodyWeights) +
                      " body weights) in the cycle");
      continue;  // always loaded: one stance of the whole cycle
    }
    for (int r = start; r < start + rows;) {
      if (!loaded(r)) {
        ++r;
        continue;
      }
      const int first = r;
      int nodes = 0;
      for (; r < start + rows && loaded(r); ++r)
        if ((r % rows) % perInterval == 0) ++nodes;
      if (nodes < w.minStanceMeshNodes)
        out.push_back(foot + " foot: a stance from " + percentOfCycle(s, first % rows) + " to " +
                      percentOfCycle(s, (r - 1) % rows) + " of the cycle spans " + std::to_string(nodes) +
                      " mesh node(s), fewer than " + std::to_string(w.minStanceMeshNodes) +
                      ": too few to resolve its forces (more mesh intervals)");
    }
  }
}

// A state bound the half cycle as solved reaches.
void activeBounds(const GaitSolution& s, const GaitProblem& problem, const GaitWarningThresholds& w,
                  std::vector<std::string>& out) {
  const Model& model = problem.model();
  const ocp::Trajectory& half = s.halfCycle;
  const GaitProblemSettings& settings = problem.settings();
  for (int j = 0; j < model.numCoordinates(); ++j) {
    const Coordinate& c = model.coordinate(j);
    const bool rotation = c.kind == AxisKind::Rotation;
    const std::string unit = rotation ? " rad" : " m";
    for (int speed = 0; speed < 2; ++speed) {
      // The forward translation travels from its fixed start: not a limit.
      if (!speed && j == problem.forwardCoordinate()) continue;
      const int state = speed ? problem.qdotState(j) : problem.qState(j);
      const std::string& column = problem.stateNames()[static_cast<size_t>(state)];
      const auto it = std::find(half.stateNames.begin(), half.stateNames.end(), column);
      if (it == half.stateNames.end()) continue;
      const Eigen::VectorXd x = half.states.col(it - half.stateNames.begin());
      const ocp::Bounds b = problem.stateBounds(state);
      const double range = b.upper - b.lower;
      if (!std::isfinite(range) || range < w.lockedBandWidth) continue;
      const double tolerance = w.activeBoundFraction * range;
      for (int upper = 0; upper < 2; ++upper) {
        int count = 0, first = -1;
        for (Eigen::Index r = 0; r < x.size(); ++r)
          if (upper ? x[r] >= b.upper - tolerance : x[r] <= b.lower + tolerance) {
            if (first < 0) first = static_cast<int>(r);
            ++count;
          }
        if (count == 0) continue;
        // Where the bound comes from, as the problem file would set it.
        std::string origin;
        if (speed && settings.speedBounds.count(c.name)) origin = "speed_bounds of the problem";
        else if (speed && j == problem.forwardCoordinate()) origin = "the forward speed's bounds, -v to 3 v";
        else if (speed) origin = rotation ? "bounds.max_rotational_speed" : "bounds.max_translational_speed";
        else if (settings.coordinateBounds.count(c.name)) origin = "coordinate_bounds of the problem, or a lock";
        else origin = "its range in the model";
        out.push_back("coordinate " + c.name + (c.floatingBase && rotation ? " (the floating base's orientation)" : "") +
                      (speed ? " speed" : "") + ": at its " + (upper ? "upper" : "lower") + " bound " +
                      number(upper ? b.upper : b.lower, 4) + unit + (speed ? "/s" : "") + " (" + origin + ") at " +
                      std::to_string(count) + " of " + std::to_string(x.size()) + " nodes of the half cycle, from t = " +
                      number(half.time[first]) + " s: the optimum leans on the bound");
      }
    }
  }
}

void slidingContacts(const GaitSolution& s, double weight, const GaitWarningThresholds& w,
                     std::vector<std::string>& out) {
  const Eigen::MatrixXd& f = s.contactForces.values;
  const Eigen::VectorXd& t = s.contactForces.time;
  const std::vector<std::string> names = contactNames(s);
  for (size_t c = 0; c < names.size(); ++c) {
    const Eigen::Index fy = static_cast<Eigen::Index>(6 * c + 1), x = fy + 2, z = fy + 4;
    double fastest = 0.0;
    Eigen::Index at = -1;
    for (Eigen::Index r = 0; r + 1 < t.size(); ++r) {
      if (std::min(f(r, fy), f(r + 1, fy)) <= w.slidingForceBodyWeights * weight) continue;
      const double v = std::hypot(f(r + 1, x) - f(r, x), f(r + 1, z) - f(r, z)) / (t[r + 1] - t[r]);
      if (v > fastest) {
        fastest = v;
        at = r;
      }
    }
    if (fastest > w.slidingSpeed) {
      const std::string side = sideOf(names[c]);
      out.push_back("contact " + names[c] + (side.empty() ? "" : " (" + side + " foot)") + ": slides at " +
                    number(fastest) + " m/s at " + percentOfCycle(s, static_cast<int>(at)) + " of the cycle while carrying " +
                    number(std::min(f(at, fy), f(at + 1, fy)) / weight) + " body weights (faster than " +
                    number(w.slidingSpeed) + " m/s while above " + number(w.slidingForceBodyWeights) + " body weights)");
    }
  }
}

}  // namespace

std::vector<std::string> gaitWarnings(const GaitSolution& s, const GaitProblem& problem,
                                      const GaitWarningThresholds& thresholds) {
  std::vector<std::string> out;
  if (s.contactForces.time.size() < 2) return out;
  const Model& model = problem.model();
  const double weight = model.totalMass() * model.spec().gravity.norm();
  pullingForces(s, weight, thresholds, out);
  peakForces(s, weight, thresholds, out);
  shortStances(s, weight, thresholds, out);
  activeBounds(s, problem, thresholds, out);
  slidingContacts(s, weight, thresholds, out);
  return out;
}

}  // namespace predgait::gait
