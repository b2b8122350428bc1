#include "predgait/multibody/kinematic_tree.hpp"

#include <algorithm>

#include "predgait/core/error.hpp"

namespace predgait::multibody {

KinematicTree::KinematicTree(std::vector<TreeNode> nodes, const Vector3& gravity)
    : nodes_(std::move(nodes)), gravity_(gravity) {
  const int n = size();
  subtreeEnd_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    if (nodes_[i].parent >= i || nodes_[i].parent < -1)
      throw Error("KinematicTree: node " + nodes_[i].name + " comes before its parent");
    subtreeEnd_[i] = i + 1;
  }
  // Walking backwards, each node's subtree ends where its last descendant's does.
  for (int i = n - 1; i >= 0; --i) {
    const int p = nodes_[i].parent;
    if (p >= 0 && subtreeEnd_[i] > subtreeEnd_[p]) subtreeEnd_[p] = subtreeEnd_[i];
  }
  // Preorder means every subtree is contiguous: each node's parent range
  // must enclose it.
  for (int i = 0; i < n; ++i) {
    const int p = nodes_[i].parent;
    if (p >= 0 && !(p < i && subtreeEnd_[i] <= subtreeEnd_[p]))
      throw Error("KinematicTree: nodes are not in depth-first order at " + nodes_[i].name);
    for (int j = i + 1; j < subtreeEnd_[i]; ++j) {
      int a = nodes_[j].parent;
      while (a > i) a = nodes_[a].parent;
      if (a != i) throw Error("KinematicTree: subtree of " + nodes_[i].name + " is not contiguous");
    }
  }
  buildCoordinateMap();
}

void KinematicTree::buildCoordinateMap() {
  const int n = size();
  const bool unnumbered = std::all_of(nodes_.begin(), nodes_.end(), [](const TreeNode& t) { return t.coordinate < 0; });
  if (unnumbered)
    for (int i = 0; i < n; ++i) {
      if (nodes_[i].coupling) throw Error("KinematicTree: coupled node " + nodes_[i].name + " names no coordinate");
      nodes_[i].coordinate = i;
    }
  int numCoordinates = 0;
  for (const TreeNode& t : nodes_) {
    if (t.coordinate < 0 || t.coordinate >= n)
      throw Error("KinematicTree: node " + t.name + " has coordinate index " + std::to_string(t.coordinate));
    numCoordinates = std::max(numCoordinates, t.coordinate + 1);
  }
  coordinateNode_.assign(numCoordinates, -1);
  nodesOfCoordinate_.assign(numCoordinates, {});
  for (int i = 0; i < n; ++i) {
    const TreeNode& t = nodes_[i];
    if (t.coupling) continue;
    if (coordinateNode_[t.coordinate] >= 0)
      throw Error("KinematicTree: coordinate " + std::to_string(t.coordinate) + " drives two nodes directly (" +
                  nodes_[coordinateNode_[t.coordinate]].name + ", " + t.name + ")");
    coordinateNode_[t.coordinate] = i;
    nodesOfCoordinate_[t.coordinate].push_back(i);
  }
  for (int c = 0; c < numCoordinates; ++c)
    if (coordinateNode_[c] < 0)
      throw Error("KinematicTree: coordinate " + std::to_string(c) + " drives no node directly");
  coupled_ = false;
  for (int i = 0; i < n; ++i) {
    if (nodes_[i].coupling) nodesOfCoordinate_[nodes_[i].coordinate].push_back(i);
    coupled_ = coupled_ || nodes_[i].coupling || nodes_[i].coordinate != i;
  }
}

bool KinematicTree::coordinateMovesNode(int c, int n) const {
  if (n < 0) return false;
  if (!coupled_) return isAncestorOrSelf(c, n);
  for (int k : nodesOfCoordinate_[c])
    if (isAncestorOrSelf(k, n)) return true;
  return false;
}

bool KinematicTree::coordinatesOnSameBranch(int j, int k) const {
  if (!coupled_) return onSameBranch(j, k);
  for (int a : nodesOfCoordinate_[j])
    for (int b : nodesOfCoordinate_[k])
      if (onSameBranch(a, b)) return true;
  return false;
}

double KinematicTree::totalMass() const {
  double m = 0.0;
  for (const TreeNode& node : nodes_) m += node.mass;
  return m;
}

}  // namespace predgait::multibody
