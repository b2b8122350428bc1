#include "goal_support.hpp"

#include <nlohmann/json.hpp>

#include "predgait/gait/gait_problem.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::gait::goal_support {

std::string jsonString(const std::string& s) {
  // Invalid UTF-8 (a name from a Latin-1 file) becomes U+FFFD rather than an exception.
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string jsonStrings(const std::vector<std::string>& names) {
  std::string list = "[";
  for (const std::string& name : names) list += (list.size() > 1 ? ", " : "") + jsonString(name);
  return list + "]";
}

std::string bodyPointJson(const BodyPoint& p) {
  return "{\"link\": " + jsonString(p.link) + ", \"point\": [" + text::formatNumber(p.point.x()) + ", " +
         text::formatNumber(p.point.y()) + ", " + text::formatNumber(p.point.z()) + "]}";
}

multibody::Station station(const GaitProblem& problem, const BodyPoint& p, const std::string& owner) {
  if (problem.model().findBody(p.link) < 0)
    throw Error("gait problem: " + owner + " names link " + text::inQuotes(p.link) + ", which model " +
                problem.model().name() + " does not have");
  return problem.model().station(p.link, p.point);
}

std::vector<int> coordinatesMoving(const GaitProblem& problem, const std::vector<multibody::Station>& stations,
                                   bool withBase) {
  const auto& tree = problem.model().tree();
  std::vector<int> out;
  for (int c = 0; c < problem.model().numCoordinates(); ++c) {
    bool moves = withBase && tree.coordinateMovesNode(c, problem.baseNode());
    for (const auto& s : stations) moves = moves || tree.coordinateMovesNode(c, s.node);
    if (moves) out.push_back(c);
  }
  return out;
}

void requireFloatingBase(const GaitProblem& problem, const std::string& owner) {
  if (problem.baseNode() < 0)
    throw Error("gait problem: " + owner + " needs a floating base, and model " + problem.model().name() +
                " has none");
}

double lateralOffset(const GaitProblem& problem, const multibody::TreeData& data, const multibody::Station& s,
                     Eigen::VectorXd* grad) {
  const int base = problem.baseNode();
  const Eigen::Vector3d p = multibody::stationPosition(data, s);
  const Eigen::Vector3d o = data.position[base];
  const Eigen::Vector3d e = data.rotation[base].col(2);
  const double d = (p - o).dot(e);
  if (grad) {
    const auto& tree = problem.model().tree();
    const int n = problem.model().numCoordinates();
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jp(3, n), Jo(3, n);
    multibody::stationJacobian(tree, data, s, Jp);
    multibody::stationJacobian(tree, data, multibody::Station{base, Eigen::Vector3d::Zero()}, Jo);
    *grad = (Jp - Jo).transpose() * e;
    // The axis turns with the base: de/dq_k = omega_k x e.
    for (int k = base; k >= 0; k = tree.node(k).parent)
      (*grad)[tree.nodeCoordinate(k)] += data.couplingSlope[k] * (p - o).dot(data.subspace[k].head<3>().cross(e));
  }
  return d;
}

}  // namespace predgait::gait::goal_support
