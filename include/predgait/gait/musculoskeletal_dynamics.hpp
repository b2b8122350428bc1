#pragma once
// The implicit musculoskeletal dynamics of one collocation node, with its
// exact Jacobian: inputs in, residuals and dense partial blocks out, scratch
// in a separate Data (one per thread; the dynamics object is immutable).
//
//   skeletal residual  R = ID(q, qdot, qddot; contact loads(q, qdot))
//                          - sum_m r_m(q) F_m - tau_passive(q, qdot) - tau_motor(a_m)
//   MTU residuals      T = the MTU model's own rows (Hill: De Groote 2016
//                          tendon equilibrium; simple: none)
//
// Muscle geometry (length, lengthening speed, moment arms) comes from the
// fitted polynomials, so its derivatives are those of the polynomials. The
// MTU force F_m and the rows T come from the problem's MTU model
// (gait/mtu_model.hpp), which this chains with the geometry.
// Equations: docs/gait-problem.md.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "predgait/actuator/passive_joint_torque.hpp"
#include "predgait/contact/smooth_sphere_contact.hpp"
#include "predgait/gait/mtu_model.hpp"
#include "predgait/geometry/muscle_geometry.hpp"
#include "predgait/model/model.hpp"
#include "predgait/multibody/inverse_dynamics.hpp"
#include "predgait/multibody/tree_data.hpp"
#include "predgait/muscle/activation_dynamics.hpp"

namespace predgait::gait {

class MusculoskeletalDynamics {
public:
  MusculoskeletalDynamics(const Model& model, const geometry::MuscleGeometrySet& geometry,
                          MuscleModelSettings settings = {});

  const Model& model() const { return *model_; }
  const MuscleModelSettings& settings() const { return settings_; }
  /// The MTU model (settings().model) with every MTU's parameters.
  const MtuModel& mtuModel() const { return *mtuModel_; }
  /// The MTUs' own states (MtuModel::hasState), all MTUs: kind by kind, MTU
  /// by MTU within a kind (the NLP's order).
  int numMtuStates() const { return numMtuStates_; }
  /// The index of MTU `muscle`'s state of kind `kind` among them, -1 if it
  /// has none.
  int mtuStateSlot(int muscle, int kind) const { return mtuStateSlot_[muscle][kind]; }
  /// MTU `muscle`'s own states' slots, in kind order (its inputs
  /// kMtuFirstState + s and their rates follow them).
  const std::vector<int>& mtuStates(int muscle) const { return ownStates_[muscle]; }
  /// The MTU models' residual rows, MTU by MTU; MTU `muscle`'s start at
  /// mtuResidualRow(muscle).
  int numMtuResiduals() const { return numMtuResiduals_; }
  int mtuResidualRow(int muscle) const { return residualRow_[muscle]; }
  const std::vector<MtuResidual>& mtuResiduals(int muscle) const { return residuals_[muscle]; }
  /// The inputs F of MTU `muscle` depends on (MtuModel::forceInputs), and
  /// those of its residual row `row`.
  const std::vector<int>& forceInputs(int muscle) const { return forceInputs_[muscle]; }
  const std::vector<int>& residualInputs(int muscle, int row) const { return residualInputs_[muscle][row]; }
  int numCoordinates() const { return n_; }
  int numMuscles() const { return static_cast<int>(muscles_.size()); }
  int numContacts() const { return static_cast<int>(contacts_.size()); }
  int numMotors() const { return static_cast<int>(motors_.size()); }

  struct Muscle {
    std::string name;
    std::vector<int> coordinates;  ///< spanned coordinates (polynomial variables)
    muscle::MultivariatePolynomial polynomial;
    muscle::ActivationTimeConstants timeConstants;
    int mirror = -1;
  };
  struct Contact {
    std::string name;
    multibody::Station center;
    contact::SmoothSphereContactParameters parameters;
    int mirror = -1;
  };
  struct Motor {
    std::string name;
    int coordinate = -1;
    double optimalTorque = 0.0;
    double timeConstant = 0.035;
    int mirror = -1;
  };
  const std::vector<Muscle>& muscles() const { return muscles_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  const std::vector<Motor>& motors() const { return motors_; }
  const std::vector<actuator::PassiveJointTorqueParameters>& passiveTorques() const { return passive_; }
  /// Coordinates with a limit-torque law (the passive-torque effort term).
  const std::vector<int>& limitTorqueCoordinates() const { return limited_; }

  /// One node's variables (physical units): n coordinates, m muscles, k
  /// motors. The MTU state arrays hold numMtuStates() values, indexed by
  /// mtuStateSlot().
  struct Input {
    const double* q = nullptr;
    const double* qdot = nullptr;
    const double* qddot = nullptr;
    const double* activation = nullptr;
    const double* mtuStates = nullptr;
    const double* mtuStateRates = nullptr;
    const double* motorActivation = nullptr;
  };

  struct Data {
    explicit Data(const MusculoskeletalDynamics& dynamics);
    multibody::TreeData tree;
    multibody::ExternalLoads loads;
    // Per muscle: geometry and force.
    std::vector<muscle::MtuGeometry> geometry;
    std::vector<Eigen::VectorXd> spannedQ, spannedQdot;
    std::vector<Eigen::VectorXd> mtuInputs;  ///< MtuInputIndex order
    std::vector<MtuEvaluation> mtu;
    Eigen::VectorXd muscleForce;  ///< the MTU forces F, N
    // Per contact.
    std::vector<contact::SmoothSphereContactOutput> contact;
    // Per coordinate.
    std::vector<actuator::PassiveJointTorqueOutput> passive;
    Eigen::VectorXd muscleTorque, passiveTorque, motorTorque;

    // ---- results
    Eigen::VectorXd skeletalResidual;  ///< n
    Eigen::VectorXd mtuResidual;       ///< numMtuResiduals()
    // Skeletal residual partials (dense, n rows).
    Eigen::MatrixXd dR_dq, dR_dqdot, dR_dqddot;  ///< n x n
    Eigen::MatrixXd dR_dActivation;              ///< n x m (where F depends on a)
    Eigen::MatrixXd dR_dMtuState;                ///< n x numMtuStates() (where F depends on it)
    Eigen::MatrixXd dR_dMotorActivation;         ///< n x k
    // MTU residual partials through the geometry: spanned coordinates only
    // (dense n); those in the MTU's own variables are mtu[i].dResidual's.
    Eigen::MatrixXd dT_dq, dT_dqdot;  ///< numMtuResiduals() x n

    // Scratch for the contact chain rule.
    Eigen::Matrix<double, 3, Eigen::Dynamic> J, dvdq, Jw, dwdq, dFdq, dFdv, dMdq, dMdv;
  };

  /// Residuals; with `withJacobian`, every partial block as well.
  void evaluate(const Input& in, Data& data, bool withJacobian) const;

  /// Structural sparsity of the skeletal residual's blocks, by construction
  /// (tree branches, muscle spans, contacts, motors): entry (j, k) may be
  /// nonzero. Blocks dR/dq and dR/dqdot share one pattern.
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> skeletalPatternQ() const;
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> skeletalPatternQddot() const;

private:
  const Model* model_;
  MuscleModelSettings settings_;
  int n_ = 0;
  std::vector<Muscle> muscles_;
  std::vector<Contact> contacts_;
  std::vector<Motor> motors_;
  std::vector<actuator::PassiveJointTorqueParameters> passive_;
  std::vector<int> limited_;
  std::shared_ptr<const MtuModel> mtuModel_;
  std::vector<std::vector<int>> mtuStateSlot_, ownStates_;
  int numMtuStates_ = 0;
  std::vector<std::vector<MtuResidual>> residuals_;
  std::vector<int> residualRow_;
  int numMtuResiduals_ = 0;
  std::vector<std::vector<int>> forceInputs_;
  std::vector<std::vector<std::vector<int>>> residualInputs_;
};

}  // namespace predgait::gait
