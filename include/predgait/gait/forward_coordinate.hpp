#pragma once
// The forward coordinate of a gait problem: the translation of the floating
// base along ground x (the direction of travel), whose displacement over
// the half cycle divided by its duration is the speed.
#include <string>

namespace predgait {
class Model;
}

namespace predgait::gait {

/// The index of coordinate `name` of `model` if it is the x translation of
/// the floating base (a translation of the joint whose parent is the ground,
/// along +x at q = 0); otherwise throws predgait::Error saying what it is
/// instead (a rotation, the vertical translation, ...) and naming the
/// model's x translation where it has one.
int forwardCoordinateIndex(const Model& model, const std::string& name);

}  // namespace predgait::gait
