#include "predgait/simulation/forward_simulation.hpp"
#include "predgait/model/force_element_parameters.hpp"

#include <vector>

#include "predgait/contact/smooth_sphere_contact.hpp"
#include "predgait/core/error.hpp"
#include "predgait/model/simbody_model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::simulation {

ForwardSimulationResult simulateForward(const Model& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& qdot0,
                                        const ForwardSimulationSettings& settings) {
  const int n = model.numCoordinates();
  if (q0.size() != n || qdot0.size() != n) throw Error("simulateForward: q0 and qdot0 need one entry per coordinate");
  const SimbodyModel& sb = model.simbody();
  SimTK::State state = sb.makeState(q0, qdot0);
  SimTK::RungeKuttaMersonIntegrator integrator(sb.system());
  integrator.setAccuracy(settings.accuracy);
  SimTK::TimeStepper stepper(sb.system(), integrator);
  stepper.initialize(state);

  const int rows = static_cast<int>(settings.duration / settings.reportInterval + 0.5) + 1;
  ForwardSimulationResult out;
  std::vector<std::string> names;
  for (const Coordinate& c : model.coordinates()) names.push_back(c.name);
  out.coordinates.name = model.name() + "_coordinates";
  out.coordinates.columns = names;
  out.speeds.name = model.name() + "_speeds";
  for (const std::string& c : names) out.speeds.columns.push_back(c + "_speed");
  out.contactForces.name = model.name() + "_contact_forces";
  const auto& contacts = model.spec().contacts;
  for (const ContactSpec& c : contacts)
    for (const char* axis : {"_fx", "_fy", "_fz"}) out.contactForces.columns.push_back(c.name + axis);
  for (TimeSeriesTable* t : {&out.coordinates, &out.speeds, &out.contactForces}) {
    t->time.resize(rows);
    t->values.resize(rows, static_cast<Eigen::Index>(t->columns.size()));
  }

  std::vector<contact::SmoothSphereContactParameters> params;
  std::vector<multibody::Station> centers;
  for (const ContactSpec& c : contacts) {
    params.push_back(smoothSphereContactParameters(c, model.spec().groundPlane));
    centers.push_back(model.station(c.link, c.center));
  }
  multibody::TreeData data(model.tree());
  Eigen::VectorXd q(n), v(n);
  for (int r = 0; r < rows; ++r) {
    if (r > 0) stepper.stepTo(r * settings.reportInterval);
    const SimTK::State& s = integrator.getState();
    for (int i = 0; i < n; ++i) {
      q[i] = sb.coordinateBody(i).getOneQ(s, 0);
      v[i] = sb.coordinateBody(i).getOneU(s, 0);
    }
    out.coordinates.time[r] = out.speeds.time[r] = out.contactForces.time[r] = s.getTime();
    out.coordinates.values.row(r) = q.transpose();
    out.speeds.values.row(r) = v.transpose();
    multibody::forwardKinematics(model.tree(), data, q, v);
    for (size_t c = 0; c < contacts.size(); ++c) {
      contact::SmoothSphereContactInput in;
      in.center = multibody::stationPosition(data, centers[c]);
      in.centerVelocity = multibody::stationVelocity(data, centers[c]);
      in.angularVelocity = multibody::nodeAngularVelocity(data, centers[c].node);
      contact::SmoothSphereContactOutput f;
      contact::evaluateSmoothSphereContact(params[c], in, f);
      out.contactForces.values.block<1, 3>(r, 3 * c) = f.force.transpose();
    }
  }
  out.integratorSteps = integrator.getNumStepsTaken();
  return out;
}

}  // namespace predgait::simulation
