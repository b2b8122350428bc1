#pragma once
// Gait measures of a full-cycle trajectory, as the seed study and the
// literature it compares with define them (docs/gait-problem.md):
//  * stance: the foot's summed vertical GRF above 1 % of body weight;
//    duty factor = stance duration / stride duration;
//  * stride length and frequency; step width (the right foot's mean lateral
//    centre of pressure in stance minus the left's: negative when the feet
//    cross the midline, as in Triassic theropod trackways);
//  * at the right foot's mid-stance, a reserve motor's share of the
//    external moment about the MTP joint (the maximum-speed criterion of
//    Bishop et al. 2021);
//  * peak vertical GRF in body weights; Froude number v^2 / (g h);
//  * mechanical cost of transport: positive work of the joint actuators
//    (muscle and motor torques times joint speeds) per body weight and
//    distance;
//  * percent congruity (Ahn, Furrow & Biewener 2004): the share of the
//    stride in which the COM's kinetic and gravitational potential energy
//    change in the same direction.
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace predgait::gait {

struct GaitMetrics {
  double speed = 0.0;               ///< average forward speed, m/s
  double strideLength = 0.0;        ///< m
  double strideFrequency = 0.0;     ///< 1/s
  double strideDuration = 0.0;      ///< s
  double stanceDuration = 0.0;      ///< s (right foot)
  double dutyFactor = 0.0;
  double stepWidth = 0.0;           ///< m, signed (right minus left)
  double stepWidthHipHeights = 0.0; ///< stepWidth / hipHeight
  double peakVerticalGrfBw = 0.0;   ///< body weights (right foot)
  double froude = 0.0;
  double hipHeight = 0.0;           ///< h used for the Froude number, m
  double mechanicalCostOfTransport = 0.0;
  /// Hill-type MTUs only: the muscles' metabolic energy over the stride
  /// (Bhargava et al. 2004, smoothed, with the metabolic_energy goal's
  /// parameters, PredSim's defaults without one; basal rate excluded) per
  /// body mass and distance, J kg^-1 m^-1. Absent for the simple MTU model.
  std::optional<double> metabolicCostOfTransport;
  double percentCongruity = 0.0;    ///< %
  /// Alexander's dynamic-similarity stride: lambda = 2.3 h Fr^0.3.
  double alexanderStrideLength = 0.0;
  /// Models with a motor on "mtp_angle_r": at the right foot's mid-stance
  /// (the middle of its longest stance interval), the moment of the right
  /// foot's contact forces about the MTP joint axis (external, N m), the
  /// motor's torque, and the motor's share of the moment it must balance,
  /// -motor / external (0.5: half of it). Absent otherwise.
  struct MotorShare {
    double time = 0.0;
    double externalMoment = 0.0;
    double motorTorque = 0.0;
    double share = 0.0;
  };
  std::optional<MotorShare> mtpMotorMidstance;
};

/// Mid-stance: the middle time of the longest stance interval of a
/// periodic signal sampled at `time` (rows 0..N, row N being row 0 one
/// cycle later, its flag ignored), a stance that runs over the end of the
/// cycle counted as one; in [time[0], time[N]). NaN if never in stance.
double midStanceTime(const Eigen::VectorXd& time, const std::vector<bool>& inStance);

/// Percent congruity of two rate signals sampled at `time` (trapezoidal
/// weights): the share of the time where they have the same sign.
double percentCongruity(const Eigen::VectorXd& time, const Eigen::VectorXd& kineticRate,
                        const Eigen::VectorXd& potentialRate);

}  // namespace predgait::gait
