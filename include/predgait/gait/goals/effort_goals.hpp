#pragma once
// The effort goals together, for code that composes an objective of them
// (each kind has its own header): the power means of activations and
// excitations, joint accelerations, slack controls and passive torques.
#include "predgait/gait/goals/joint_acceleration_goal.hpp"
#include "predgait/gait/goals/motor_activation_goal.hpp"
#include "predgait/gait/goals/motor_excitation_goal.hpp"
#include "predgait/gait/goals/muscle_activation_goal.hpp"
#include "predgait/gait/goals/muscle_excitation_goal.hpp"
#include "predgait/gait/goals/passive_torque_goal.hpp"
#include "predgait/gait/goals/slack_control_goal.hpp"
