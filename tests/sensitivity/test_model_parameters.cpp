// The sensitivity parameters: their catalog (pairs named once, zeros and
// the other MTU model's numbers left out), how one is applied (to both
// sides, a centre of mass mirrored, a mass with its inertia), patterns,
// groups, and parameter files' errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "predgait/core/error.hpp"
#include "predgait/run/model_file.hpp"
#include "predgait/sensitivity/model_parameters.hpp"
#include "predgait/sensitivity/parameter_file.hpp"

namespace sens = predgait::sensitivity;
using predgait::ModelSpec;

namespace {

ModelSpec walker() {
  return predgait::run::readModelFile(std::string(PREDGAIT_SOURCE_DIR) + "/models/planar_walker/planar_walker.urdf");
}

const sens::ModelParameter& named(const std::vector<sens::ModelParameter>& c, const std::string& name) {
  const auto it = std::find_if(c.begin(), c.end(), [&](const sens::ModelParameter& p) { return p.name == name; });
  if (it == c.end()) throw predgait::Error("no parameter " + name);
  return *it;
}

int linkIndex(const ModelSpec& s, const std::string& name) {
  for (std::size_t i = 0; i < s.links.size(); ++i)
    if (s.links[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST(ModelParameters, CatalogNamesEachPairOnceAndLeavesOutWhatIsNotThere) {
  const ModelSpec spec = walker();
  predgait::gait::GaitProblemSettings hill;  // the Hill model
  const std::vector<sens::ModelParameter> c = sens::parameterCatalog(spec, hill);
  const sens::ModelParameter& femur = named(c, "link.femur_r.mass");
  EXPECT_EQ(femur.alias, "link.femur_l.mass");
  EXPECT_THROW(named(c, "link.femur_l.mass"), predgait::Error);  // the pair is one parameter
  EXPECT_DOUBLE_EQ(femur.nominal[0], 7.0);
  EXPECT_DOUBLE_EQ(femur.scale[0], 7.0);
  EXPECT_NO_THROW(named(c, "muscle.hamstrings_r.tendon_slack_length"));
  EXPECT_NO_THROW(named(c, "problem.speed"));
  // Unsided: no lateral COM coordinate (it would make the model asymmetric).
  EXPECT_THROW(named(c, "link.pelvis.com_z"), predgait::Error);
  // The simple model's numbers are not the Hill model's.
  EXPECT_THROW(named(c, "muscle.hamstrings_r.passive_stiffness"), predgait::Error);
  predgait::gait::GaitProblemSettings simple;
  simple.muscles.model = "simple";
  const std::vector<sens::ModelParameter> cs = sens::parameterCatalog(spec, simple);
  EXPECT_NO_THROW(named(cs, "muscle.hamstrings_r.passive_stiffness"));
  EXPECT_THROW(named(cs, "muscle.hamstrings_r.tendon_slack_length"), predgait::Error);
  for (const sens::ModelParameter& p : c) EXPECT_GT(p.scale[0], 0.0) << p.name;
}

TEST(ModelParameters, ApplyMovesBothSidesMirroredAndScalesInertiaWithMass) {
  const ModelSpec spec = walker();
  predgait::gait::GaitProblemSettings settings;
  const std::vector<sens::ModelParameter> c = sens::parameterCatalog(spec, settings);
  const int r = linkIndex(spec, "femur_r"), l = linkIndex(spec, "femur_l");
  ASSERT_GE(r, 0);
  ASSERT_GE(l, 0);

  ModelSpec s = spec;
  predgait::gait::GaitProblemSettings g = settings;
  sens::applyParameter(named(c, "link.femur_r.mass"), 0.1, s, g);
  EXPECT_DOUBLE_EQ(s.links[r].mass, 7.7);
  EXPECT_DOUBLE_EQ(s.links[l].mass, 7.7);
  EXPECT_TRUE(s.links[r].inertia.isApprox(spec.links[r].inertia * 1.1));
  EXPECT_TRUE(s.links[l].inertia.isApprox(spec.links[l].inertia * 1.1));

  s = spec;
  const sens::ModelParameter& comZ = named(c, "link.femur_r.com_z");
  sens::applyParameter(comZ, 0.5, s, g);
  const double dz = 0.5 * comZ.scale[0];
  EXPECT_DOUBLE_EQ(s.links[r].centerOfMass.z(), spec.links[r].centerOfMass.z() + dz);
  EXPECT_DOUBLE_EQ(s.links[l].centerOfMass.z(), -(spec.links[r].centerOfMass.z() + dz));  // the mirror image

  s = spec;
  sens::applyParameter(named(c, "problem.speed"), -0.25, s, g);
  EXPECT_DOUBLE_EQ(g.targetSpeed, settings.targetSpeed * 0.75);
}

TEST(ModelParameters, PatternsMatchEitherSideAndGroupsRefuseAMemberTwice) {
  const ModelSpec spec = walker();
  const std::vector<sens::ModelParameter> c = sens::parameterCatalog(spec, predgait::gait::GaitProblemSettings());
  EXPECT_EQ(sens::matchParameters(c, "link.femur_l.mass").front()->name, "link.femur_r.mass");
  const auto masses = sens::matchParameters(c, "link.*.mass");
  EXPECT_GE(masses.size(), 4u);
  try {
    sens::matchParameters(c, "link.femur_r.mas");
    FAIL() << "an unknown name was accepted";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter \"link.femur_r.mas\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("link.femur_r.mass"), std::string::npos) << e.what();  // the hint
  }
  const sens::ModelParameter group = sens::groupOf("legs", masses);
  EXPECT_TRUE(group.isGroup);
  EXPECT_EQ(group.targets.size(), masses.size());
  std::vector<const sens::ModelParameter*> twice = {masses[0], masses[0]};
  EXPECT_THROW(sens::groupOf("twice", twice), predgait::Error);
}

TEST(ModelParameters, ParameterFilesNameTheirBadEntryAndLine) {
  const ModelSpec spec = walker();
  const std::vector<sens::ModelParameter> c = sens::parameterCatalog(spec, predgait::gait::GaitProblemSettings());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "predgait_parameter_files";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const sens::ParameterSelection ok = sens::readParameterFile(
      write("ok.json", "{\"parameters\": [\"link.*.mass\", \"problem.speed\"],\n"
                       " \"groups\": [{\"name\": \"legs\", \"parameters\": [\"link.femur_*.mass\", \"link.tibia_*.mass\"]}],\n"
                       " \"metrics\": [\"stride_length\"]}"),
      c);
  EXPECT_EQ(ok.parameters.back().name, "legs");
  EXPECT_EQ(ok.metrics, std::vector<std::string>{"stride_length"});
  auto error = [&](const std::string& text) {
    try {
      sens::readParameterFile(write("bad.json", text), c);
    } catch (const predgait::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("{\"parameters\": [\"link.*.mass\",\n \"link.nose.mass\"]}").find("bad.json:2: <\"parameters[1]\">: unknown parameter"),
            std::string::npos);
  EXPECT_NE(error("{\"parameter\": []}").find("parameter"), std::string::npos);
  EXPECT_NE(error("{\"groups\": [{\"parameters\": [\"problem.speed\"]}]}").find("name"), std::string::npos);
  EXPECT_NE(error("{\"parameters\": []}").find("names no parameters"), std::string::npos);
}
