#pragma once
// The goal and path constraints on points fixed in links together, for
// code that composes a problem of them (each kind has its own header).
#include "predgait/gait/goals/foot_separation_constraint.hpp"
#include "predgait/gait/goals/midline_goal.hpp"
#include "predgait/gait/goals/point_distance_constraint.hpp"
