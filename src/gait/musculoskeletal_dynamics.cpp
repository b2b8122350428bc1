#include "predgait/gait/musculoskeletal_dynamics.hpp"
#include "predgait/model/force_element_parameters.hpp"

#include "predgait/core/error.hpp"
#include "predgait/multibody/inverse_dynamics_derivatives.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::gait {

namespace {
int findByName(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}
template <class T>
std::vector<std::string> namesOf(const std::vector<T>& items) {
  std::vector<std::string> out;
  for (const T& i : items) out.push_back(i.name);
  return out;
}
// The mirror partner of each named element (explicit, else by _l/_r name);
// throws naming the element when there is none.
template <class Spec>
std::vector<int> mirrorPartners(const std::vector<Spec>& specs, const std::string& element) {
  const std::vector<std::string> names = namesOf(specs);
  std::vector<int> out;
  for (const Spec& s : specs) {
    const std::string partner = partnerName(s);
    const int index = findByName(names, partner);
    if (index < 0)
      throw InputError(s.where, element + " name=\"" + s.name + "\"",
                       "no mirror partner \"" + partner + "\" (symmetric gaits need one)");
    out.push_back(index);
  }
  return out;
}
}  // namespace

MusculoskeletalDynamics::MusculoskeletalDynamics(const Model& model, const geometry::MuscleGeometrySet& geometry,
                                                 MuscleModelSettings settings)
    : model_(&model), settings_(settings), n_(model.numCoordinates()) {
  const ModelSpec& spec = model.spec();
  if (geometry.muscles.size() != spec.muscles.size())
    throw Error("MusculoskeletalDynamics: the muscle geometry has " + std::to_string(geometry.muscles.size()) +
                " MTUs but model " + model.name() + " has " + std::to_string(spec.muscles.size()));
  const std::vector<int> muscleMirror = mirrorPartners(spec.muscles, "predgait:muscle");
  for (size_t m = 0; m < spec.muscles.size(); ++m) {
    const MuscleSpec& ms = spec.muscles[m];
    const geometry::MuscleGeometry& g = geometry.muscles[m];
    if (g.name != ms.name) throw Error("MusculoskeletalDynamics: geometry of " + g.name + " given for " + ms.name);
    Muscle mu;
    mu.name = ms.name;
    mu.coordinates = g.coordinates;
    mu.polynomial = g.fit.polynomial;
    mu.timeConstants.activation = ms.activationTimeConstant;
    mu.timeConstants.deactivation = ms.deactivationTimeConstant;
    mu.mirror = muscleMirror[m];
    muscles_.push_back(std::move(mu));
  }
  // The MTU model, and the layout of its states and rows.
  mtuModel_ = makeMtuModel({model, geometry, settings_});
  const int m = numMuscles(), kinds = mtuModel_->numStateKinds();
  mtuStateSlot_.assign(m, std::vector<int>(kinds, -1));
  ownStates_.assign(m, {});
  for (int k = 0; k < kinds; ++k)
    for (int i = 0; i < m; ++i)
      if (mtuModel_->hasState(i, k)) mtuStateSlot_[i][k] = numMtuStates_++;
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < kinds; ++k)
      if (mtuStateSlot_[i][k] >= 0) ownStates_[i].push_back(mtuStateSlot_[i][k]);
    residuals_.push_back(mtuModel_->residuals(i));
    residualRow_.push_back(numMtuResiduals_);
    numMtuResiduals_ += static_cast<int>(residuals_[i].size());
    forceInputs_.push_back(mtuModel_->forceInputs(i));
    residualInputs_.emplace_back();
    for (int r = 0; r < static_cast<int>(residuals_[i].size()); ++r)
      residualInputs_[i].push_back(mtuModel_->residualInputs(i, r));
    // Inputs: l, v, a, S states, S rates; F depends on no rate.
    const int S = static_cast<int>(ownStates_[i].size());
    auto check = [&](const std::vector<int>& inputs, int end, const std::string& what) {
      for (int c : inputs)
        if (c < 0 || c >= end)
          throw Error("MusculoskeletalDynamics: MTU model " + mtuModel_->name() + " declares input " +
                      std::to_string(c) + " of " + what + " of MTU " + muscles_[i].name + ", which has " +
                      std::to_string(kMtuFirstState + 2 * S) + " inputs (rates excluded from its force)");
    };
    check(forceInputs_[i], kMtuFirstState + S, "the force");
    for (const std::vector<int>& inputs : residualInputs_[i]) check(inputs, kMtuFirstState + 2 * S, "a residual");
  }
  // The half cycle maps each MTU's variables onto its mirror's.
  for (int i = 0; i < m; ++i) {
    const int p = muscles_[i].mirror;
    bool same = residuals_[i].size() == residuals_[p].size();
    for (int k = 0; k < kinds; ++k) same = same && (mtuStateSlot_[i][k] < 0) == (mtuStateSlot_[p][k] < 0);
    if (!same)
      throw InputError(spec.muscles[i].where, "predgait:muscle name=\"" + muscles_[i].name + "\"",
                       "its " + mtuModel_->name() + " MTU has other states than its mirror \"" + muscles_[p].name +
                           "\" (a tendon rigid on one side and compliant on the other?)");
  }
  const std::vector<int> contactMirror = mirrorPartners(spec.contacts, "predgait:contact");
  for (size_t i = 0; i < spec.contacts.size(); ++i) {
    const ContactSpec& cs = spec.contacts[i];
    Contact c;
    c.name = cs.name;
    c.center = model.station(cs.link, cs.center);
    c.parameters = smoothSphereContactParameters(cs, spec.groundPlane);
    c.mirror = contactMirror[i];
    contacts_.push_back(c);
  }
  const std::vector<int> motorMirror = mirrorPartners(spec.motors, "predgait:motor");
  for (size_t i = 0; i < spec.motors.size(); ++i) {
    const MotorSpec& ms = spec.motors[i];
    Motor mo;
    mo.name = ms.name;
    mo.coordinate = model.findCoordinate(ms.coordinate);
    mo.optimalTorque = ms.optimalTorque;
    mo.timeConstant = ms.timeConstant;
    mo.mirror = motorMirror[i];
    motors_.push_back(mo);
  }
  for (int j = 0; j < n_; ++j) {
    passive_.push_back(
        passiveJointTorqueParameters(*spec.findCoordinate(model.coordinate(j).name)));
    if (model.coordinate(j).limitTorque) limited_.push_back(j);
  }
}

MusculoskeletalDynamics::Data::Data(const MusculoskeletalDynamics& d) : tree(d.model().tree()) {
  const int n = d.numCoordinates(), m = d.numMuscles(), k = d.numMotors();
  geometry.resize(m);
  spannedQ.resize(m);
  spannedQdot.resize(m);
  for (int i = 0; i < m; ++i) {
    spannedQ[i].resize(d.muscles()[i].coordinates.size());
    spannedQdot[i].resize(d.muscles()[i].coordinates.size());
  }
  mtuInputs.resize(m);
  mtu.resize(m);
  for (int i = 0; i < m; ++i) {
    const int inputs = kMtuFirstState + 2 * static_cast<int>(d.mtuStates(i).size());
    const int rows = static_cast<int>(d.mtuResiduals(i).size());
    mtuInputs[i].setZero(inputs);
    mtu[i].dForce.setZero(inputs);
    mtu[i].residual.setZero(rows);
    mtu[i].dResidual.setZero(rows, inputs);
  }
  muscleForce.setZero(m);
  contact.resize(d.numContacts());
  passive.resize(n);
  muscleTorque.setZero(n);
  passiveTorque.setZero(n);
  motorTorque.setZero(n);
  skeletalResidual.setZero(n);
  mtuResidual.setZero(d.numMtuResiduals());
  dR_dq.setZero(n, n);
  dR_dqdot.setZero(n, n);
  dR_dqddot.setZero(n, n);
  dR_dActivation.setZero(n, m);
  dR_dMtuState.setZero(n, d.numMtuStates());
  dR_dMotorActivation.setZero(n, k);
  dT_dq.setZero(d.numMtuResiduals(), n);
  dT_dqdot.setZero(d.numMtuResiduals(), n);
  for (auto* M : {&J, &dvdq, &Jw, &dwdq, &dFdq, &dFdv, &dMdq, &dMdv}) M->setZero(3, n);
  loads.forces.resize(d.numContacts());
  loads.couples.resize(d.numContacts());
}

void MusculoskeletalDynamics::evaluate(const Input& input, Data& d, bool withJacobian) const {
  const int m = numMuscles();
  using Map = Eigen::Map<const Eigen::VectorXd>;
  const Map q(input.q, n_), qdot(input.qdot, n_), qddot(input.qddot, n_);
  const Map activation(input.activation, m), motorActivation(input.motorActivation, numMotors());

  // ---- Contacts: sphere state from the skeleton; force and couple at the centre.
  multibody::forwardKinematics(model_->tree(), d.tree, q, qdot);
  for (int c = 0; c < numContacts(); ++c) {
    const Contact& ct = contacts_[c];
    contact::SmoothSphereContactInput ci;
    ci.center = multibody::stationPosition(d.tree, ct.center);
    ci.centerVelocity = multibody::stationVelocity(d.tree, ct.center);
    ci.angularVelocity = multibody::nodeAngularVelocity(d.tree, ct.center.node);
    contact::evaluateSmoothSphereContact(ct.parameters, ci, d.contact[c]);
    d.loads.forces[c] = {ct.center, d.contact[c].force};
    d.loads.couples[c] = {ct.center.node, d.contact[c].moment};
  }

  // ---- Skeleton: inverse dynamics with the contact loads held fixed.
  if (withJacobian) {
    multibody::computeInverseDynamicsDerivatives(model_->tree(), d.tree, q, qdot, qddot, d.loads);
  } else {
    multibody::inverseDynamics(model_->tree(), d.tree, q, qdot, qddot, d.loads);
  }
  d.skeletalResidual = d.tree.tau;

  // ---- Muscles.
  d.muscleTorque.setZero();
  for (int i = 0; i < m; ++i) {
    const Muscle& mu = muscles_[i];
    for (size_t j = 0; j < mu.coordinates.size(); ++j) {
      d.spannedQ[i][j] = q[mu.coordinates[j]];
      d.spannedQdot[i][j] = qdot[mu.coordinates[j]];
    }
    muscle::evaluateMtuGeometry(mu.polynomial, d.spannedQ[i], d.spannedQdot[i], d.geometry[i]);
    const muscle::MtuGeometry& g = d.geometry[i];
    // The MTU's inputs (MtuInputIndex order): l, v, a, its own states, their rates.
    Eigen::VectorXd& x = d.mtuInputs[i];
    x[kMtuLength] = g.length;
    x[kMtuLengtheningSpeed] = g.lengtheningSpeed;
    x[kMtuActivation] = activation[i];
    const std::vector<int>& own = ownStates_[i];
    const int S = static_cast<int>(own.size());
    for (int s = 0; s < S; ++s) {
      x[kMtuFirstState + s] = input.mtuStates[own[s]];
      x[kMtuFirstState + S + s] = input.mtuStateRates[own[s]];
    }
    MtuEvaluation& e = d.mtu[i];
    mtuModel_->evaluate(i, x.data(), e);
    d.muscleForce[i] = e.force;
    d.mtuResidual.segment(residualRow_[i], e.residual.size()) = e.residual;
    for (size_t j = 0; j < mu.coordinates.size(); ++j)
      d.muscleTorque[mu.coordinates[j]] += g.momentArms[j] * d.muscleForce[i];
  }

  // ---- Passive joint torques and motors.
  for (int j = 0; j < n_; ++j) {
    actuator::evaluatePassiveJointTorque(passive_[j], q[j], qdot[j], d.passive[j]);
    d.passiveTorque[j] = d.passive[j].torque;
  }
  d.motorTorque.setZero();
  for (int k = 0; k < numMotors(); ++k)
    d.motorTorque[motors_[k].coordinate] += motors_[k].optimalTorque * motorActivation[k];

  d.skeletalResidual -= d.muscleTorque + d.passiveTorque + d.motorTorque;
  if (!withJacobian) return;

  // ---- Jacobian. The skeleton with the loads fixed ...
  d.dR_dq = d.tree.dtau_dq;
  d.dR_dqdot = d.tree.dtau_dv;
  d.dR_dqddot = d.tree.massMatrix;
  // ... plus the loads' dependence on (q, qdot), through dID/dF = -J^T and
  // dID/dM = -Jw^T (J the centre's Jacobian, Jw the body's rotational one).
  for (int c = 0; c < numContacts(); ++c) {
    const multibody::Station& s = contacts_[c].center;
    multibody::stationJacobian(model_->tree(), d.tree, s, d.J);
    multibody::stationVelocityJacobian(model_->tree(), d.tree, s, d.dvdq);
    multibody::nodeRotationalJacobian(model_->tree(), d.tree, s.node, d.Jw);
    multibody::nodeAngularVelocityJacobian(model_->tree(), d.tree, s.node, d.dwdq);
    const contact::SmoothSphereContactOutput& co = d.contact[c];
    // Columns of dForce: centre (0-2), centre velocity (3-5), omega (6-8).
    d.dFdq.noalias() = co.dForce.leftCols<3>() * d.J + co.dForce.middleCols<3>(3) * d.dvdq;
    d.dFdq.noalias() += co.dForce.rightCols<3>() * d.dwdq;
    d.dFdv.noalias() = co.dForce.middleCols<3>(3) * d.J + co.dForce.rightCols<3>() * d.Jw;
    d.dMdq.noalias() = co.dMoment.leftCols<3>() * d.J + co.dMoment.middleCols<3>(3) * d.dvdq;
    d.dMdq.noalias() += co.dMoment.rightCols<3>() * d.dwdq;
    d.dMdv.noalias() = co.dMoment.middleCols<3>(3) * d.J + co.dMoment.rightCols<3>() * d.Jw;
    d.dR_dq.noalias() -= d.J.transpose() * d.dFdq;
    d.dR_dq.noalias() -= d.Jw.transpose() * d.dMdq;
    d.dR_dqdot.noalias() -= d.J.transpose() * d.dFdv;
    d.dR_dqdot.noalias() -= d.Jw.transpose() * d.dMdv;
  }
  // Muscles: tau_j = r_j(q) F, F = F(l(q), v(q, qdot), a, own states).
  d.dR_dActivation.setZero();
  d.dR_dMtuState.setZero();
  d.dT_dq.setZero();
  d.dT_dqdot.setZero();
  for (int i = 0; i < m; ++i) {
    const Muscle& mu = muscles_[i];
    const muscle::MtuGeometry& g = d.geometry[i];
    const MtuEvaluation& e = d.mtu[i];
    const int k = static_cast<int>(mu.coordinates.size());
    for (int a = 0; a < k; ++a) {
      const int ja = mu.coordinates[a];
      for (int b = 0; b < k; ++b) d.dR_dq(ja, mu.coordinates[b]) -= g.dMomentArms_dq(a, b) * d.muscleForce[i];
    }
    bool onLength = false, onSpeed = false;
    for (int c : forceInputs_[i]) {
      if (c == kMtuLength) onLength = true;
      else if (c == kMtuLengtheningSpeed) onSpeed = true;
      else {
        // dR/dx = -r dF/dx for the MTU's own variables x (a, its states).
        const double dF = e.dForce[c];
        for (int a = 0; a < k; ++a) {
          const double v = -g.momentArms[a] * dF;
          if (c == kMtuActivation) d.dR_dActivation(mu.coordinates[a], i) = v;
          else d.dR_dMtuState(mu.coordinates[a], ownStates_[i][c - kMtuFirstState]) = v;
        }
      }
    }
    // Through the geometry: l = l(q), dl/dq = -r; v = -r . qdot, dv/dq =
    // dSpeed_dq, dv/dqdot = -r. (The length-only form keeps the products in
    // the order they had before the MTU models were one interface, so that
    // the NLP's values are bit for bit those of before.)
    const double dFdl = e.dForce[kMtuLength], dFdv = e.dForce[kMtuLengtheningSpeed];
    for (int a = 0; a < k && (onLength || onSpeed); ++a) {
      const int ja = mu.coordinates[a];
      for (int b = 0; b < k; ++b) {
        const int jb = mu.coordinates[b];
        if (onSpeed) {
          d.dR_dq(ja, jb) -= g.momentArms[a] * (-dFdl * g.momentArms[b] + dFdv * g.dSpeed_dq[b]);
          d.dR_dqdot(ja, jb) += g.momentArms[a] * dFdv * g.momentArms[b];
        } else {
          d.dR_dq(ja, jb) += g.momentArms[a] * dFdl * g.momentArms[b];
        }
      }
    }
    // The residual rows through the geometry; their partials in the MTU's
    // own variables stay in e.dResidual.
    for (int r = 0; r < e.residual.size(); ++r) {
      const int row = residualRow_[i] + r;
      const double dTdl = e.dResidual(r, kMtuLength), dTdv = e.dResidual(r, kMtuLengtheningSpeed);
      for (int b = 0; b < k; ++b) {
        d.dT_dq(row, mu.coordinates[b]) = -dTdl * g.momentArms[b] + dTdv * g.dSpeed_dq[b];
        d.dT_dqdot(row, mu.coordinates[b]) = -dTdv * g.momentArms[b];
      }
    }
  }
  for (int j = 0; j < n_; ++j) {
    d.dR_dq(j, j) -= d.passive[j].dTorque_dq;
    d.dR_dqdot(j, j) -= d.passive[j].dTorque_dqdot;
  }
  d.dR_dMotorActivation.setZero();
  for (int k = 0; k < numMotors(); ++k) d.dR_dMotorActivation(motors_[k].coordinate, k) = -motors_[k].optimalTorque;
}

Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> MusculoskeletalDynamics::skeletalPatternQ() const {
  // Inverse dynamics and the contact chain couple coordinates on one branch
  // (a contact on node b adds rows and columns among b's ancestors); a
  // muscle couples the coordinates it spans.
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> p = skeletalPatternQddot();
  for (const Muscle& mu : muscles_)
    for (int a : mu.coordinates)
      for (int b : mu.coordinates) p(a, b) = true;
  return p;
}

Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> MusculoskeletalDynamics::skeletalPatternQddot() const {
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> p(n_, n_);
  for (int j = 0; j < n_; ++j)
    for (int k = 0; k < n_; ++k) p(j, k) = model_->tree().coordinatesOnSameBranch(j, k);
  return p;
}

}  // namespace predgait::gait
