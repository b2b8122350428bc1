#pragma once
// The left-right check: a half-cycle gait problem mirrors one side onto the
// other, which is only the model's motion if the sides are mirror images.
// Field models often are not quite (the Falisse et al. 2022 human has ankle
// ranges of +-60 deg on one side and +-90 deg on the other); this lists each
// difference so that a user sees what the symmetry constraint assumes away.
#include <string>
#include <vector>

#include "predgait/model/model.hpp"

namespace predgait {

/// One line per difference between the mirror pairs of the model (partners
/// by Model's mirror map and the _l/_r names; the mirror image of a link
/// point is (x, y, -z) in the partner link, OpenSim's and predgait's
/// convention): coordinate ranges (a coordinate's partner must span the
/// mirrored range sign * [lower, upper]; an unsided coordinate with sign -1,
/// a range symmetric about 0), damping and limit torques; body masses,
/// centres of mass and inertias; muscle parameters (F_max, l_opt, l_ts,
/// alpha_opt, v_max, time constants, k_T, damping, rigid tendon); path
/// geometry (points, their links, locations, conditions; wraps and wrap
/// surfaces); contact spheres and motors. Each pair is reported once (from
/// its right-hand or first member), naming both and the two values.
/// Relative tolerance 1e-6 (absolute 1e-9 near zero).
std::vector<std::string> mirrorDifferences(const Model& model);

}  // namespace predgait
