#pragma once
// Gait measures of a full-cycle trajectory, as the seed study and the
// literature it compares with define them (docs/gait-problem.md):
//  * stance: the foot's summed vertical GRF above 1 % of body weight;
//    duty factor = stance duration / stride duration;
//  * stride length and frequency; step width (lateral distance between the
//    feet's mean centres of pressure in stance);
//  * peak vertical GRF in body weights; Froude number v^2 / (g h);
//  * mechanical cost of transport: positive work of the joint actuators
//    (muscle and motor torques times joint speeds) per body weight and
//    distance;
//  * percent congruity (Ahn, Furrow & Biewener 2004): the share of the
//    stride in which the COM's kinetic and gravitational potential energy
//    change in the same direction.
#include <Eigen/Core>

namespace predgait::gait {

struct GaitMetrics {
  double speed = 0.0;               ///< average forward speed, m/s
  double strideLength = 0.0;        ///< m
  double strideFrequency = 0.0;     ///< 1/s
  double strideDuration = 0.0;      ///< s
  double stanceDuration = 0.0;      ///< s (right foot)
  double dutyFactor = 0.0;
  double stepWidth = 0.0;           ///< m
  double peakVerticalGrfBw = 0.0;   ///< body weights (right foot)
  double froude = 0.0;
  double hipHeight = 0.0;           ///< h used for the Froude number, m
  double mechanicalCostOfTransport = 0.0;
  double percentCongruity = 0.0;    ///< %
  /// Alexander's dynamic-similarity stride: lambda = 2.3 h Fr^0.3.
  double alexanderStrideLength = 0.0;
};

/// Percent congruity of two rate signals sampled at `time` (trapezoidal
/// weights): the share of the time where they have the same sign.
double percentCongruity(const Eigen::VectorXd& time, const Eigen::VectorXd& kineticRate,
                        const Eigen::VectorXd& potentialRate);

}  // namespace predgait::gait
