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
    const std::string partner = s.mirror ? *s.mirror : mirroredName(s.name);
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
  const double bodyWeight = model.totalMass() * spec.gravity.norm();
  const std::vector<int> muscleMirror = mirrorPartners(spec.muscles, "predgait:muscle");
  for (size_t m = 0; m < spec.muscles.size(); ++m) {
    const MuscleSpec& ms = spec.muscles[m];
    const geometry::MuscleGeometry& g = geometry.muscles[m];
    if (g.name != ms.name) throw Error("MusculoskeletalDynamics: geometry of " + g.name + " given for " + ms.name);
    Muscle mu;
    mu.name = ms.name;
    mu.coordinates = g.coordinates;
    mu.polynomial = g.fit.polynomial;
    mu.hill = hillMtuParameters(ms);
    // The seed study's rest length: every spanned coordinate mid-range.
    Eigen::VectorXd mid(mu.coordinates.size());
    for (size_t j = 0; j < mu.coordinates.size(); ++j) {
      const Coordinate& c = model.coordinate(mu.coordinates[j]);
      mid[j] = 0.5 * (c.lower + c.upper);
    }
    mu.simple = simpleMtuParameters(ms, mu.polynomial.value(mid), settings.simplePassiveStiffness);
    if (settings.simpleMaxForceBodyWeights > 0.0)
      mu.simple.maxIsometricForce = ms.maxForceScale * settings.simpleMaxForceBodyWeights * bodyWeight;
    mu.timeConstants.activation = ms.activationTimeConstant;
    mu.timeConstants.deactivation = ms.deactivationTimeConstant;
    mu.mirror = muscleMirror[m];
    muscles_.push_back(std::move(mu));
    const MtuKind k = settings.model == MuscleModel::Simple ? MtuKind::Simple
                      : (settings.rigidTendons || ms.rigidTendon) ? MtuKind::Rigid
                                                                   : MtuKind::Compliant;
    kind_.push_back(k);
    tendonSlot_.push_back(k == MtuKind::Compliant ? numTendonStates_++ : -1);
  }
  for (size_t m = 0; m < muscles_.size(); ++m)
    if (kind_[m] != kind_[muscles_[m].mirror])
      throw InputError(spec.muscles[m].where, "predgait:muscle name=\"" + muscles_[m].name + "\"",
                       "its tendon is rigid on one side and compliant on the other (mirror \"" +
                           muscles_[muscles_[m].mirror].name + "\")");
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
  hill.resize(m);
  rigid.resize(m);
  simple.resize(m);
  muscleForce.setZero(m);
  contact.resize(d.numContacts());
  passive.resize(n);
  muscleTorque.setZero(n);
  passiveTorque.setZero(n);
  motorTorque.setZero(n);
  skeletalResidual.setZero(n);
  tendonResidual.setZero(m);
  dR_dq.setZero(n, n);
  dR_dqdot.setZero(n, n);
  dR_dqddot.setZero(n, n);
  dR_dActivation.setZero(n, m);
  dR_dNormTendonForce.setZero(n, m);
  dR_dMotorActivation.setZero(n, k);
  dT_dq.setZero(m, n);
  dT_dqdot.setZero(m, n);
  dT_dActivation.setZero(m);
  dT_dNormTendonForce.setZero(m);
  dT_dNormTendonForceRate.setZero(m);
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
    if (kind_[i] == MtuKind::Compliant) {
      muscle::HillMtuInput hi;
      hi.length = g.length;
      hi.lengtheningSpeed = g.lengtheningSpeed;
      hi.activation = activation[i];
      hi.normTendonForce = input.normTendonForce[tendonSlot_[i]];
      hi.normTendonForceRate = input.normTendonForceRate[tendonSlot_[i]];
      muscle::evaluateHillMtu(mu.hill, hi, d.hill[i]);
      d.muscleForce[i] = d.hill[i].tendonForce;
      d.tendonResidual[i] = d.hill[i].residual;
    } else if (kind_[i] == MtuKind::Rigid) {
      muscle::evaluateRigidTendonMtu(mu.hill, g.length, g.lengtheningSpeed, activation[i], d.rigid[i]);
      d.muscleForce[i] = d.rigid[i].force;
      d.tendonResidual[i] = 0.0;
    } else {
      muscle::evaluateSimpleMtu(mu.simple, g.length, activation[i], d.simple[i]);
      d.muscleForce[i] = d.simple[i].force;
    }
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
  // Muscles: tau_j = r_j(q) F, F from F~_T (Hill) or from (l(q), a) (simple).
  d.dR_dActivation.setZero();
  d.dR_dNormTendonForce.setZero();
  d.dT_dq.setZero();
  d.dT_dqdot.setZero();
  for (int i = 0; i < m; ++i) {
    const Muscle& mu = muscles_[i];
    const muscle::MtuGeometry& g = d.geometry[i];
    const int k = static_cast<int>(mu.coordinates.size());
    for (int a = 0; a < k; ++a) {
      const int ja = mu.coordinates[a];
      for (int b = 0; b < k; ++b) d.dR_dq(ja, mu.coordinates[b]) -= g.dMomentArms_dq(a, b) * d.muscleForce[i];
    }
    if (kind_[i] == MtuKind::Compliant) {
      const muscle::HillMtuOutput& h = d.hill[i];
      const double dF = h.dTendonForce_dNormTendonForce;
      for (int a = 0; a < k; ++a) d.dR_dNormTendonForce(mu.coordinates[a], i) = -g.momentArms[a] * dF;
      const double dTdl = h.dResidual[muscle::kHillLength], dTdv = h.dResidual[muscle::kHillLengtheningSpeed];
      for (int b = 0; b < k; ++b) {
        // l = l(q): dl/dq = -r; v = -r . qdot: dv/dq = dSpeed_dq, dv/dqdot = -r.
        d.dT_dq(i, mu.coordinates[b]) = -dTdl * g.momentArms[b] + dTdv * g.dSpeed_dq[b];
        d.dT_dqdot(i, mu.coordinates[b]) = -dTdv * g.momentArms[b];
      }
      d.dT_dActivation[i] = h.dResidual[muscle::kHillActivation];
      d.dT_dNormTendonForce[i] = h.dResidual[muscle::kHillNormTendonForce];
      d.dT_dNormTendonForceRate[i] = h.dResidual[muscle::kHillNormTendonForceRate];
    } else if (kind_[i] == MtuKind::Rigid) {
      // F(l(q), v(q, qdot), a): dF/dq_b = -dF/dl r_b + dF/dv dSpeed_dq_b,
      // dF/dqdot_b = -dF/dv r_b.
      const muscle::RigidTendonMtuOutput& rt = d.rigid[i];
      for (int a = 0; a < k; ++a) {
        const int ja = mu.coordinates[a];
        d.dR_dActivation(ja, i) = -g.momentArms[a] * rt.dForce_dActivation;
        for (int b = 0; b < k; ++b) {
          const int jb = mu.coordinates[b];
          d.dR_dq(ja, jb) -= g.momentArms[a] * (-rt.dForce_dLength * g.momentArms[b] +
                                                rt.dForce_dLengtheningSpeed * g.dSpeed_dq[b]);
          d.dR_dqdot(ja, jb) += g.momentArms[a] * rt.dForce_dLengtheningSpeed * g.momentArms[b];
        }
      }
    } else {
      const muscle::SimpleMtuOutput& sm = d.simple[i];
      for (int a = 0; a < k; ++a) {
        const int ja = mu.coordinates[a];
        d.dR_dActivation(ja, i) = -g.momentArms[a] * sm.dForce_dActivation;
        // dF/dq_b = dF/dl * dl/dq_b = -dF/dl r_b.
        for (int b = 0; b < k; ++b)
          d.dR_dq(ja, mu.coordinates[b]) += g.momentArms[a] * sm.dForce_dLength * g.momentArms[b];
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
