#include "predgait/gait/gait_solution.hpp"

#include <cmath>
#include <limits>

#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/gait/goals/metabolic_energy_goal.hpp"
#include "predgait/gait/mtu_models/hill_mtu_model.hpp"
#include "predgait/multibody/centroidal_momentum.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"
#include "predgait/muscle/activation_dynamics.hpp"

namespace predgait::gait {

namespace {

TimeSeriesTable makeTable(const std::string& name, std::vector<std::string> columns, const Eigen::VectorXd& time) {
  TimeSeriesTable t;
  t.name = name;
  t.columns = std::move(columns);
  t.time = time;
  t.values = Eigen::MatrixXd::Zero(time.size(), static_cast<Eigen::Index>(t.columns.size()));
  return t;
}

// Trapezoidal integral of y over t.
double integrate(const Eigen::VectorXd& t, const Eigen::VectorXd& y) {
  double s = 0.0;
  for (Eigen::Index i = 0; i + 1 < t.size(); ++i) s += 0.5 * (t[i + 1] - t[i]) * (y[i] + y[i + 1]);
  return s;
}

// The segments carrying mass: tree nodes with mass, named after their link.
struct Segment {
  int node;
  std::string name;
};
std::vector<Segment> massSegments(const Model& model) {
  std::vector<Segment> out;
  for (int i = 0; i < model.tree().size(); ++i) {
    if (model.tree().node(i).mass <= 0.0) continue;
    std::string name = model.tree().node(i).name;
    for (const Body& b : model.bodies())
      if (b.node == i && b.mass > 0.0) {
        name = b.name;
        break;
      }
    out.push_back({i, name});
  }
  return out;
}

}  // namespace

GaitSolution buildGaitSolution(const GaitProblem& problem, const ocp::Trajectory& half, const Eigen::VectorXd& integrals,
                               const SolveSummary& solve) {
  const Model& model = problem.model();
  const MusculoskeletalDynamics& dyn = problem.dynamics();
  const int n = model.numCoordinates(), m = dyn.numMuscles(), k = dyn.numMotors(), nc = dyn.numContacts();
  const int N = half.numNodes();
  if (N < 2) throw Error("buildGaitSolution: the half cycle has fewer than two nodes");
  const double T = half.finalTime();
  const int fwd = problem.qState(problem.forwardCoordinate());
  const double distance = half.states(N - 1, fwd) - half.states(0, fwd);

  // ---- The full cycle: the half cycle, then its mirror shifted by T, then
  // the first node again one stride on, so the cycle is closed (0-100 %).
  // The mirror's last node would fall at 2T too, where the closing row is:
  // it is left out, so time strictly increases (every .sto reader,
  // predgait's own included, rejects a repeated time).
  const int rows = 2 * N - 1;
  Eigen::VectorXd time(rows);
  Eigen::MatrixXd X(rows, problem.numStates()), U(rows, problem.numControls());
  for (int r = 0; r < N; ++r) {
    time[r] = half.time[r];
    X.row(r) = half.states.row(r);
    U.row(r) = half.controls.row(r);
  }
  for (int r = 1; r < N - 1; ++r) {
    time[N - 1 + r] = T + half.time[r];
    for (int i = 0; i < problem.numStates(); ++i)
      X(N - 1 + r, i) = problem.stateMirrorSign()[i] * half.states(r, problem.stateMirror()[i]);
    X(N - 1 + r, fwd) = half.states(r, fwd) + distance;
    for (int j = 0; j < problem.numControls(); ++j)
      U(N - 1 + r, j) = problem.controlMirrorSign()[j] * half.controls(r, problem.controlMirror()[j]);
  }
  time[rows - 1] = 2.0 * T;
  X.row(rows - 1) = half.states.row(0);
  X(rows - 1, fwd) = half.states(0, fwd) + 2.0 * distance;
  U.row(rows - 1) = half.controls.row(0);

  GaitSolution s;
  s.solve = solve;
  s.targetSpeed = problem.settings().targetSpeed;
  s.halfCycleDuration = T;
  s.halfCycle = half;

  std::vector<std::string> qNames, speedNames, accNames, muscleNames, motorNames;
  for (const Coordinate& c : model.coordinates()) {
    qNames.push_back(c.name);
    speedNames.push_back(c.name + "_speed");
    accNames.push_back(c.name + "_acceleration");
  }
  for (const auto& mu : dyn.muscles()) muscleNames.push_back(mu.name);
  for (const auto& mo : dyn.motors()) motorNames.push_back(mo.name);
  s.coordinates = makeTable("coordinates", qNames, time);
  s.speeds = makeTable("speeds", speedNames, time);
  s.accelerations = makeTable("accelerations", accNames, time);
  s.activations = makeTable("activations", muscleNames, time);
  s.excitations = makeTable("excitations", muscleNames, time);
  const MtuModel& mtu = dyn.mtuModel();
  const std::vector<MtuOutput> mtuOutputs = mtu.outputs();
  for (const MtuOutput& o : mtuOutputs) s.mtuOutputs.push_back(makeTable(o.table, muscleNames, time));
  std::vector<double> outputValues(mtuOutputs.size());
  s.muscleForces = makeTable("muscle_forces", muscleNames, time);
  s.motorActivations = makeTable("motor_activations", motorNames, time);
  s.motorTorques = makeTable("motor_torques", motorNames, time);
  std::vector<std::string> contactColumns;
  for (const auto& c : dyn.contacts())
    for (const char* col : {"_fx", "_fy", "_fz", "_copx", "_copy", "_copz"}) contactColumns.push_back(c.name + col);
  s.contactForces = makeTable("contact_forces", contactColumns, time);
  std::vector<std::string> sideColumns;
  for (const char* side : {"r", "l"})
    for (const char* col : {"_fx", "_fy", "_fz", "_copx", "_copy", "_copz", "_free_moment"})
      sideColumns.push_back(std::string("ground_") + side + col);
  s.sideGroundReactions = makeTable("ground_reactions", sideColumns, time);
  s.centerOfMass = makeTable("center_of_mass", {"com_x", "com_y", "com_z", "com_vx", "com_vy", "com_vz"}, time);
  const std::vector<Segment> segments = massSegments(model);
  std::vector<std::string> hColumns{"total_x", "total_y", "total_z"};
  for (const Segment& seg : segments)
    for (const char* axis : {"_x", "_y", "_z"}) hColumns.push_back(seg.name + axis);
  s.angularMomentum = makeTable("angular_momentum", hColumns, time);

  // ---- Per row: the node dynamics (forces), kinematics (COM, momentum).
  MusculoskeletalDynamics::Data d(dyn);
  multibody::TreeData kin(model.tree());
  multibody::CentroidalMomentum momentum;
  const double mass = model.tree().totalMass();
  const double weight = model.totalMass() * model.spec().gravity.norm();
  const double height = model.spec().groundPlane.height;
  Eigen::VectorXd actuatorPower(rows), kineticRate(rows), potentialRate(rows), rightFy(rows);
  // The MTP reserve criterion: a motor on the right MTP, and the right
  // foot's contacts distal to that joint.
  const int mtp = model.findCoordinate("mtp_angle_r");
  int mtpMotor = -1;
  for (int q = 0; q < k && mtp >= 0; ++q)
    if (dyn.motors()[q].coordinate == mtp) mtpMotor = q;
  std::vector<int> mtpContacts;
  if (mtpMotor >= 0) {
    const int joint = model.tree().coordinateNode(mtp);
    for (int c = 0; c < nc; ++c)
      for (int node = dyn.contacts()[c].center.node; node >= 0; node = model.tree().node(node).parent)
        if (node == joint) mtpContacts.push_back(c);
  }
  Eigen::VectorXd mtpExternal = Eigen::VectorXd::Zero(rows);
  // The metabolic rate: the objective's metabolic_energy goal (its
  // parameters), or PredSim's defaults where the MTUs are Hill-type.
  const MetabolicEnergyGoal* metabolic = nullptr;
  for (int k = 0; k < problem.numGoals() && !metabolic; ++k)
    metabolic = dynamic_cast<const MetabolicEnergyGoal*>(&problem.goal(k));
  MetabolicEnergyGoal defaultMetabolic;
  if (!metabolic && m > 0 && dynamic_cast<const HillMtuModel*>(&mtu)) {
    defaultMetabolic.bind(problem);
    metabolic = &defaultMetabolic;
  }
  Eigen::VectorXd metabolicRate = Eigen::VectorXd::Zero(rows);

  for (int r = 0; r < rows; ++r) {
    Eigen::VectorXd xr = X.row(r).transpose(), ur = U.row(r).transpose();
    MusculoskeletalDynamics::Input in;
    in.q = xr.data() + problem.qState(0);
    in.qdot = xr.data() + problem.qdotState(0);
    in.qddot = ur.data() + problem.qddotControl(0);
    in.activation = xr.data() + problem.activationState(0);
    in.mtuStates = xr.data() + problem.mtuStateOfSlot(0);  // by slot
    in.mtuStateRates = ur.data() + problem.mtuRateControlOfSlot(0);
    in.motorActivation = xr.data() + problem.motorState(0);
    dyn.evaluate(in, d, false);
    if (metabolic) metabolicRate[r] = metabolic->totalRate(GaitNode{problem, xr.data(), ur.data(), d});
    for (int j = 0; j < n; ++j) {
      s.coordinates.values(r, j) = in.q[j];
      s.speeds.values(r, j) = in.qdot[j];
      s.accelerations.values(r, j) = in.qddot[j];
    }
    for (int i = 0; i < m; ++i) {
      const double a = in.activation[i];
      const double adot = ur[problem.activationRateControl(i)];
      s.activations.values(r, i) = a;
      s.excitations.values(r, i) = muscle::excitationFromActivation(dyn.muscles()[i].timeConstants, a, adot).excitation;
      mtu.evaluateOutputs(i, d.mtuInputs[i].data(), d.mtu[i], outputValues.data());
      for (size_t o = 0; o < outputValues.size(); ++o) s.mtuOutputs[o].values(r, i) = outputValues[o];
      s.muscleForces.values(r, i) = d.muscleForce[i];
    }
    for (int q = 0; q < k; ++q) {
      s.motorActivations.values(r, q) = in.motorActivation[q];
      s.motorTorques.values(r, q) = dyn.motors()[q].optimalTorque * in.motorActivation[q];
    }
    // Ground reactions per contact and per side.
    std::vector<Eigen::Vector3d> forces[2], points[2];
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (int c = 0; c < nc; ++c) {
      const auto& co = d.contact[c];
      s.contactForces.values.block<1, 3>(r, 6 * c) = co.force.transpose();
      s.contactForces.values.block<1, 3>(r, 6 * c + 3) = co.centerOfPressure.transpose();
      total += co.force;
      const std::string& name = dyn.contacts()[c].name;
      const int side = text::endsWith(name, "_r") ? 0 : text::endsWith(name, "_l") ? 1 : -1;
      if (side >= 0) {
        forces[side].push_back(co.force);
        points[side].push_back(co.point);
      }
    }
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      for (const auto& fi : forces[side]) f += fi;
      Eigen::Vector3d cop = Eigen::Vector3d::Zero();
      double free = 0.0;
      if (!contact::combinedCenterOfPressure(forces[side], points[side], height, cop, free, 1e-6 * weight)) {
        cop.setConstant(std::numeric_limits<double>::quiet_NaN());  // an unloaded foot has none (not the origin)
        free = 0.0;
      }
      s.sideGroundReactions.values.block<1, 3>(r, 7 * side) = f.transpose();
      s.sideGroundReactions.values.block<1, 3>(r, 7 * side + 3) = cop.transpose();
      s.sideGroundReactions.values(r, 7 * side + 6) = free;
    }
    rightFy[r] = s.sideGroundReactions.values(r, 1);

    // COM and angular momentum about it.
    const Eigen::Map<const Eigen::VectorXd> q(in.q, n), qdot(in.qdot, n);
    multibody::forwardKinematics(model.tree(), kin, q, qdot);
    multibody::centroidalMomentum(model.tree(), kin, momentum);
    s.centerOfMass.values.block<1, 3>(r, 0) = momentum.centerOfMass.transpose();
    s.centerOfMass.values.block<1, 3>(r, 3) = momentum.comVelocity.transpose();
    for (size_t i = 0; i < segments.size(); ++i)
      s.angularMomentum.values.block<1, 3>(r, 3 + 3 * i) = momentum.node[segments[i].node].transpose();
    s.angularMomentum.values.block<1, 3>(r, 0) = momentum.total.transpose();
    const Eigen::Vector3d& vcom = momentum.comVelocity;
    if (mtpMotor >= 0) {
      // Moment of the contact forces about the MTP axis, through its centre.
      const int joint = model.tree().coordinateNode(mtp);
      const Eigen::Vector3d axis = kin.rotation[joint] * model.tree().node(joint).axis;
      for (const int c : mtpContacts)
        mtpExternal[r] += ((d.contact[c].point - kin.position[joint]).cross(d.contact[c].force)).dot(axis);
    }

    // Energy rates of the COM: M a_com = sum of ground forces + M g.
    const Eigen::Vector3d g = model.spec().gravity;
    const Eigen::Vector3d acom = total / mass + g;
    kineticRate[r] = mass * vcom.dot(acom);
    potentialRate[r] = -mass * g.dot(vcom);
    actuatorPower[r] = 0.0;
    for (int j = 0; j < n; ++j) {
      const double p = (d.muscleTorque[j] + d.motorTorque[j]) * qdot[j];
      actuatorPower[r] += std::max(0.0, p);
    }
  }

  // ---- Objective terms over the half cycle.
  const auto& names = problem.integralNames();
  for (int i = 0; i < problem.numIntegrals(); ++i)
    s.objectiveTerms.push_back({names[i], problem.objectiveTerm(i, integrals[i], distance, T)});

  // ---- Metrics.
  GaitMetrics& mt = s.metrics;
  mt.strideDuration = 2.0 * T;
  mt.strideLength = 2.0 * distance;
  mt.speed = distance / T;
  mt.strideFrequency = 1.0 / mt.strideDuration;
  mt.hipHeight = problem.hipHeight();
  mt.froude = mt.speed * mt.speed / (model.spec().gravity.norm() * mt.hipHeight);
  mt.alexanderStrideLength = 2.3 * mt.hipHeight * std::pow(mt.froude, 0.3);
  // Stance of the right foot: vertical force above 1 % of body weight.
  const double threshold = 0.01 * weight;
  Eigen::VectorXd inStance(rows);
  for (int r = 0; r < rows; ++r) inStance[r] = rightFy[r] > threshold ? 1.0 : 0.0;
  mt.stanceDuration = integrate(time, inStance);
  mt.dutyFactor = mt.stanceDuration / mt.strideDuration;
  mt.peakVerticalGrfBw = rightFy.maxCoeff() / weight;
  // Step width: mean lateral COP of each foot in its stance.
  double zr = 0.0, zl = 0.0, wr = 0.0, wl = 0.0;
  for (int r = 0; r < rows; ++r) {
    if (s.sideGroundReactions.values(r, 1) > threshold) {
      zr += s.sideGroundReactions.values(r, 5);
      wr += 1.0;
    }
    if (s.sideGroundReactions.values(r, 8) > threshold) {
      zl += s.sideGroundReactions.values(r, 12);
      wl += 1.0;
    }
  }
  mt.stepWidth = (wr > 0 && wl > 0) ? zr / wr - zl / wl : 0.0;
  mt.stepWidthHipHeights = mt.stepWidth / mt.hipHeight;
  if (mtpMotor >= 0) {
    std::vector<bool> stance(rows);
    for (int r = 0; r < rows; ++r) stance[r] = inStance[r] > 0.5;
    const double tm = midStanceTime(time, stance);
    if (std::isfinite(tm)) {
      int nearest = 0;
      for (int r = 1; r < rows; ++r)
        if (std::abs(time[r] - tm) < std::abs(time[nearest] - tm)) nearest = r;
      GaitMetrics::MotorShare share;
      share.time = time[nearest];
      share.externalMoment = mtpExternal[nearest];
      share.motorTorque = s.motorTorques.values(nearest, mtpMotor);
      share.share = -share.motorTorque / share.externalMoment;
      mt.mtpMotorMidstance = share;
    }
  }
  mt.mechanicalCostOfTransport = integrate(time, actuatorPower) / (weight * mt.strideLength);
  if (metabolic) mt.metabolicCostOfTransport = integrate(time, metabolicRate) / (model.totalMass() * mt.strideLength);
  mt.percentCongruity = percentCongruity(time, kineticRate, potentialRate);
  return s;
}

}  // namespace predgait::gait
