#pragma once
// KinematicTree: predgait's own description of the skeleton for the
// algorithms that need exact derivatives (kinematics, inverse dynamics,
// station Jacobians). Every node is an elementary rotation about, or
// translation along, a fixed axis. Every generalized coordinate drives
// exactly one node directly (its displacement is the coordinate), so that
// qdot = u holds by construction; it may also drive further nodes through a
// function of one variable, s = f(q) (OpenSim's CustomJoint axes that follow
// a spline of a coordinate, e.g. the knee's translations). The algorithms
// take and return coordinate-space vectors and apply the chain rule inside
// (docs/multibody.md, "Coupled nodes"); trees without coupled nodes, where
// node i is coordinate i, skip it. A multi-axis joint is a chain of nodes of
// which only the last carries the link's mass; links welded to a node merge
// their mass into it. Nodes are stored in depth-first preorder, so node i's
// subtree is the index range [i, subtreeEnd[i]) and k is an ancestor of j
// exactly when k <= j < subtreeEnd[k].
//
// The tree is immutable once built; algorithms keep their results in a
// separate TreeData (model/data split, as Pinocchio and Crocoddyl do).
#include <memory>
#include <string>
#include <vector>

#include "predgait/multibody/coordinate_function.hpp"
#include "predgait/multibody/spatial.hpp"

namespace predgait::multibody {

enum class NodeKind { Revolute, Prismatic };

struct TreeNode {
  std::string name;    ///< the coordinate's name (or the coupled axis's)
  int parent = -1;     ///< parent node, -1 for the ground
  NodeKind kind = NodeKind::Revolute;
  /// Placement of the joint frame in the parent node's frame (at q = 0).
  Matrix3 placementRotation = Matrix3::Identity();
  Vector3 placementTranslation = Vector3::Zero();
  Vector3 axis = Vector3::UnitZ();  ///< unit, in the joint frame
  // Mass properties carried by the node's frame (zero for massless links).
  double mass = 0.0;
  Vector3 centerOfMass = Vector3::Zero();    ///< node frame
  Matrix3 inertiaAboutCom = Matrix3::Zero();  ///< node-frame axes
  /// The coordinate that drives the node; -1 on every node means node i is
  /// coordinate i.
  int coordinate = -1;
  /// Null: the node's displacement is the coordinate. Otherwise it is
  /// coupling(q_coordinate), and the coordinate's own node is elsewhere.
  std::shared_ptr<const CoordinateFunction> coupling;
};

class KinematicTree {
public:
  KinematicTree() = default;
  /// Nodes must be in depth-first preorder (every parent before its children,
  /// each subtree contiguous), and every coordinate must drive exactly one
  /// node directly; throws predgait::Error otherwise.
  KinematicTree(std::vector<TreeNode> nodes, const Vector3& gravity);

  /// The number of nodes (elementary axes).
  int size() const { return static_cast<int>(nodes_.size()); }
  /// The number of generalized coordinates: size() less the coupled nodes.
  int numCoordinates() const { return static_cast<int>(coordinateNode_.size()); }
  /// True if some node is coupled (node and coordinate indices differ).
  bool hasCoupledNodes() const { return coupled_; }
  /// The node coordinate c drives directly.
  int coordinateNode(int c) const { return coordinateNode_[c]; }
  /// The nodes coordinate c drives: its direct node first, then its coupled
  /// nodes in tree order.
  const std::vector<int>& coordinateNodes(int c) const { return nodesOfCoordinate_[c]; }
  /// The coordinate that drives node i (directly or through its coupling).
  int nodeCoordinate(int i) const { return nodes_[i].coordinate; }
  /// True if moving coordinate c moves node n (c drives n or an ancestor).
  bool coordinateMovesNode(int c, int n) const;
  /// True if coordinates j and k can couple in the dynamics (some node of
  /// one is an ancestor of, or is, some node of the other).
  bool coordinatesOnSameBranch(int j, int k) const;
  const TreeNode& node(int i) const { return nodes_[i]; }
  const std::vector<TreeNode>& nodes() const { return nodes_; }
  const Vector3& gravity() const { return gravity_; }
  /// One past the last node of node i's subtree.
  int subtreeEnd(int i) const { return subtreeEnd_[i]; }
  /// True if k is j or one of j's ancestors.
  bool isAncestorOrSelf(int k, int j) const { return k <= j && j < subtreeEnd_[k]; }
  /// True if q_j and q_k can couple in the dynamics (same branch).
  bool onSameBranch(int j, int k) const { return isAncestorOrSelf(j, k) || isAncestorOrSelf(k, j); }
  double totalMass() const;

private:
  void buildCoordinateMap();

  std::vector<TreeNode> nodes_;
  std::vector<int> subtreeEnd_;
  std::vector<int> coordinateNode_;
  std::vector<std::vector<int>> nodesOfCoordinate_;  // direct node first
  bool coupled_ = false;
  Vector3 gravity_ = Vector3(0.0, -9.80665, 0.0);
};

/// A point fixed in a node's frame (node -1: the ground).
struct Station {
  int node = -1;
  Vector3 point = Vector3::Zero();  ///< in the node frame (ground frame for node -1)
};

}  // namespace predgait::multibody
