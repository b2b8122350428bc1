// The left-right check (model/mirror_differences.hpp): the shipped models are
// mirror images and give no difference; each kind of difference put into one
// side is named, with both members of the pair and both values.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "predgait/model/mirror_differences.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/model_parser.hpp"

namespace {

predgait::ModelSpec biped() { return predgait::parseModelFile(predgait::findModelFile("biped3d/biped3d.urdf")); }

bool mentions(const std::vector<std::string>& lines, const std::vector<std::string>& fragments) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
    return std::all_of(fragments.begin(), fragments.end(),
                       [&](const std::string& f) { return l.find(f) != std::string::npos; });
  });
}

template <class T>
T& named(std::vector<T>& items, const std::string& name) {
  for (T& t : items)
    if (t.name == name) return t;
  throw std::runtime_error("no " + name);
}

TEST(MirrorDifferences, ShippedModelsAreMirrorImages) {
  for (const char* file : {"biped3d/biped3d.urdf", "tinamou/tinamou.urdf", "planar_walker/planar_walker.urdf"}) {
    const predgait::Model model = predgait::Model::fromFile(predgait::findModelFile(file));
    const std::vector<std::string> d = predgait::mirrorDifferences(model);
    EXPECT_TRUE(d.empty()) << file << ": " << (d.empty() ? "" : d.front());
  }
}

TEST(MirrorDifferences, EachDifferenceIsNamed) {
  predgait::ModelSpec spec = biped();
  named(spec.coordinates, "knee_angle_l").lower -= 0.5;
  named(spec.links, "femur_l").mass *= 1.1;
  named(spec.links, "tibia_l").centerOfMass.z() += 0.01;
  ASSERT_FALSE(spec.muscles.empty());
  predgait::MuscleSpec& left = *std::find_if(spec.muscles.begin(), spec.muscles.end(), [](const predgait::MuscleSpec& m) {
    return m.name.size() > 2 && m.name.compare(m.name.size() - 2, 2, "_l") == 0;
  });
  const std::string muscle = left.name;
  left.maxIsometricForce *= 2.0;
  left.path.front().location.x() += 0.01;
  const std::vector<std::string> d = predgait::mirrorDifferences(predgait::Model(spec));
  EXPECT_TRUE(mentions(d, {"knee_angle_r / knee_angle_l", "range"})) << d.size();
  EXPECT_TRUE(mentions(d, {"femur_r / femur_l", "mass"}));
  EXPECT_TRUE(mentions(d, {"tibia_r / tibia_l", "centre of mass"}));
  const std::string right = muscle.substr(0, muscle.size() - 2) + "_r";
  EXPECT_TRUE(mentions(d, {right + " / " + muscle, "F_max"}));
  EXPECT_TRUE(mentions(d, {right + " / " + muscle, "path point 1 location"}));
  EXPECT_EQ(d.size(), 5u);
  for (const std::string& line : d) EXPECT_EQ(line.find('\n'), std::string::npos) << line;
}

}  // namespace
