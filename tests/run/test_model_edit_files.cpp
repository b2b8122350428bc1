// Model edits in files (docs/model-edits.md): model-variant files and a
// problem file's model_edits, read with their lines, refused with the file,
// line and key, and applied by the gait study (locked coordinates as problem
// bounds, F_max scales in the simple model, edits in summary.json and in the
// MTU-geometry cache's name).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/run/model_variant.hpp"
#include "predgait/gait/mtu_models/simple_mtu_model.hpp"
#include "predgait/model/model_locator.hpp"
#include "study_file_errors.hpp"

namespace {

namespace fs = std::filesystem;
using namespace predgait;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path f = predgait::testing::gaitScratchFolder() / name;
  std::ofstream(f) << text;
  return f;
}

const char* kEveryKind = R"({
  "name": "every-kind",
  "description": "one edit of each kind",
  "model_edits": [
    {"edit": "remove_muscles", "muscles": ["a_r", "b_r"], "both_sides": true},
    {"edit": "set_muscle_parameters", "muscles": "c_r", "passive_stiffness": 0, "max_force_scale": 2},
    {"edit": "add_max_force", "from": "a_r", "to": "c_r"},
    {"edit": "move_path_points", "muscles": "c_r", "point": "insertion", "to_link": "trunk"},
    {"edit": "move_path_points", "muscles": "c_r", "from_link": "tail1", "to_link": "trunk"},
    {"edit": "remove_coordinate_forces", "coordinates": ["tail_lat"], "damping": false},
    {"edit": "scale_link_mass", "links": "tail1", "factor": 0.75},
    {"edit": "shift_center_of_mass", "links": ["trunk", "thorax"], "fraction": -0.5, "direction": [1, 0, 0]},
    {"edit": "lock_coordinates", "coordinates": "back", "value_deg": 10, "half_width_deg": 1},
    {"edit": "remove_links", "links": "tail1", "comment": "the tail"},
    {"edit": "move_joint_axes", "from": "tail_prox", "to": "caudal45"},
    {"edit": "add_contact", "name": "toe_r", "link": "toes_r", "location": [0.1, 0, 0.01], "radius": 0.02,
     "stiffness": 1e6, "dissipation": 2, "friction": 0.9, "both_sides": true},
    {"edit": "add_motor", "coordinate": "arm_r", "optimal_force": 150, "time_constant": 0.035},
    {"edit": "set_passive_torques", "coordinates": "knee_r", "damping": 0.1,
     "limit_torque": {"predsim_k": [-6.09, 33.94, 11.03, -11.33], "predsim_theta": [-2.4, 0.13]}},
    {"edit": "set_passive_torques", "coordinates": "knee_l", "limit_torque": null}
  ]
})";

TEST(ModelEditFiles, VariantFileReadsEveryKindWithItsLine) {
  const run::ModelVariant v = run::readModelVariantFile(write("every.json", kEveryKind).string());
  EXPECT_EQ(v.name, "every-kind");
  EXPECT_EQ(v.description, "one edit of each kind");
  ASSERT_EQ(v.edits.size(), 15u);
  for (size_t i = 0; i < v.edits.size(); ++i) EXPECT_EQ(v.edits[i].where.line, static_cast<int>(i) + 5 + (i > 11 ? 1 : 0) + (i > 13 ? 1 : 0));
  std::vector<std::string> kinds;
  for (const ModelEdit& e : v.edits) kinds.push_back(modelEditKind(e));
  for (const std::string& k : modelEditKinds()) EXPECT_NE(std::find(kinds.begin(), kinds.end(), k), kinds.end()) << k;
  EXPECT_EQ(std::get<MovePathPointsEdit>(v.edits[3].data).point, -1);
  const auto& lock = std::get<LockCoordinatesEdit>(v.edits[8].data);
  EXPECT_DOUBLE_EQ(*lock.value, 10 * M_PI / 180);
  EXPECT_DOUBLE_EQ(lock.halfWidth, M_PI / 180);
  const auto& contact = std::get<AddContactEdit>(v.edits[11].data);
  EXPECT_EQ(contact.contact.staticFriction, 0.9);
  EXPECT_EQ(contact.contact.dynamicFriction, 0.9);
  EXPECT_EQ(contact.contact.viscousFriction, ContactSpec().viscousFriction);
  // PredSim's knee parameters, term by term.
  const LimitTorqueSpec& l = *std::get<SetPassiveTorquesEdit>(v.edits[13].data).limitTorque;
  EXPECT_EQ(l.upperGain, 6.09);
  EXPECT_EQ(l.upperRate, 33.94);
  EXPECT_EQ(l.upperAngle, 0.13);
  EXPECT_EQ(l.lowerGain, 11.03);
  EXPECT_EQ(l.lowerRate, 11.33);
  EXPECT_EQ(l.lowerAngle, -2.4);
  EXPECT_TRUE(std::get<SetPassiveTorquesEdit>(v.edits[14].data).removeLimitTorque);
  EXPECT_EQ(describeModelEdit(v.edits[6]), "scale_link_mass links=[tail1] factor=0.75");
  EXPECT_EQ(describeModelEdit(v.edits[2]), "add_max_force from=a_r to=c_r");
}

void expectVariantError(const std::string& edits, const std::string& fragment, int line) {
  const fs::path f = write("bad_variant.json", "{\n  \"name\": \"bad\",\n  \"model_edits\": [\n" + edits + "\n  ]\n}\n");
  try {
    run::readModelVariantFile(f.string());
    ADD_FAILURE() << "no error for " << edits;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad_variant.json:" + std::to_string(line) + ":"), std::string::npos) << e.what();
  }
}

TEST(ModelEditFiles, BadEntriesAreRefusedNamingFileLineAndKey) {
  expectVariantError(R"(    {"edit": "scale_link_mass", "links": "a", "factor": 2},
    {"edit": "scale_mass", "links": "a"})",
                     "\"model_edits[1].edit\">: unknown edit \"scale_mass\" (known: remove_muscles, ", 5);
  expectVariantError(R"(    {"edit": "scale_link_mass", "links": "a", "factr": 2})", "\"model_edits[0].factr\">: unknown key", 4);
  expectVariantError(R"(    {"edit": "scale_link_mass", "links": "a"})", "\"model_edits[0].factor\">: missing", 4);
  expectVariantError(R"(    {"edit": "remove_muscles", "muscles": [3]})", "must be a list of non-empty strings", 4);
  expectVariantError(R"(    {"edit": "remove_muscles", "muscles": "a", "both_sides": "yes"})", "must be true or false", 4);
  expectVariantError(R"(    {"edit": "move_path_points", "muscles": "a", "to_link": "b"})", "give point", 4);
  expectVariantError(R"(    {"edit": "move_path_points", "muscles": "a", "point": 0, "to_link": "b"})", "must be a point number", 4);
  expectVariantError(R"(    {"edit": "lock_coordinates", "coordinates": "a", "half_width": 1, "half_width_deg": 1})", "not both", 4);
  expectVariantError(R"(    {"edit": "set_passive_torques", "coordinates": "a", "limit_torque": {"predsim_k": [1, 1, 1, -1], "predsim_theta": [0, 1]}})",
                     "PredSim's signs", 4);
  expectVariantError(R"(    {"edit": "add_contact", "name": "c", "link": "l", "radius": 0.02, "stiffness": 1, "dissipation": 1})",
                     "\"model_edits[0].location\">: missing", 4);
  expectVariantError(R"(    "scale")", "must be an object", 4);
  // The file itself.
  const fs::path f = write("nameless.json", R"({"model_edits": []})");
  EXPECT_THROW(run::readModelVariantFile(f.string()), InputError);
  const fs::path g = write("twice.json", R"({"name": "a", "name": "b", "model_edits": []})");
  EXPECT_THROW(run::readModelVariantFile(g.string()), InputError);
}

TEST(ModelEditFiles, ProblemFileEditsNameTheirLine) {
  predgait::testing::expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1,
  "model_edits": [
    {"edit": "lock_coordinates", "coordinates": "pelvis_list", "half_width": -1},
    {"edit": "unknown"}
  ]})",
                                "\"model_edits[1].edit\">: unknown edit \"unknown\"", 4);
}

// The derivative-check problem file with its variant: edits from both, in
// order, and what the gait problem makes of them.
TEST(ModelEditFiles, ProblemFileWithVariantBuildsTheEditedProblem) {
  const std::string file = std::string(PREDGAIT_TEST_DATA_DIR) + "/problems/model_edits_biped3d.json";
  const run::GaitRun study = run::readProblemFile(file);
  EXPECT_EQ(study.modelVariant, "biped3d-heavier-thighs");
  ASSERT_EQ(study.modelEdits.size(), 10u);
  EXPECT_EQ(modelEditKind(study.modelEdits[0]), "scale_link_mass");
  EXPECT_EQ(modelEditKind(study.modelEdits[4]), "remove_coordinate_forces");
  EXPECT_NE(study.modelEdits[0].where.file.find("biped3d_variant.json"), std::string::npos);
  EXPECT_EQ(study.modelEdits[4].where.file, file);
  EXPECT_EQ(study.modelEdits[4].where.line, 6);

  run::GaitRunSetup setup(study);
  const gait::GaitProblem& p = setup.problem();
  const ModelSpec& s = setup.model().spec();
  EXPECT_EQ(s.appliedEdits.size(), 10u);
  const Model nominal = Model::fromFile(findModelFile("biped3d/biped3d.urdf"));
  EXPECT_NEAR(setup.model().totalMass(),
              nominal.totalMass() + 0.2 * (nominal.body(nominal.findBody("femur_r")).mass +
                                           nominal.body(nominal.findBody("femur_l")).mass),
              1e-12);
  // The locked coordinate's state bounds are the band; its model range is not.
  const int list = setup.model().findCoordinate("pelvis_list");
  EXPECT_DOUBLE_EQ(p.stateBounds(p.qState(list)).lower, -M_PI / 180);
  EXPECT_DOUBLE_EQ(p.stateBounds(p.qState(list)).upper, M_PI / 180);
  EXPECT_EQ(setup.model().coordinate(list).lower, nominal.coordinate(list).lower);
  // Motors: the MTP reserves replaced, hip rotation motors added.
  ASSERT_EQ(p.dynamics().numMotors(), 4);
  EXPECT_EQ(p.dynamics().motors()[0].name, "mtp_reserve_r");
  EXPECT_EQ(p.dynamics().motors()[0].optimalTorque, 20.0);
  EXPECT_EQ(p.dynamics().motors()[3].name, "motor_hip_rotation_l");
  EXPECT_EQ(p.dynamics().numContacts(), 8);
  // The simple model's F_max, 2.15 body weights of the edited model, times each MTU's scale.
  const double bw = setup.model().totalMass() * s.gravity.norm();
  const auto& simple = dynamic_cast<const predgait::gait::SimpleMtuModel&>(p.dynamics().mtuModel());
  for (int i = 0; i < p.dynamics().numMuscles(); ++i) {
    const auto& mu = p.dynamics().muscles()[i];
    const double scale = mu.name.rfind("soleus", 0) == 0 ? 1.5 : mu.name.rfind("glut_med", 0) == 0 ? 2.0 : 1.0;
    EXPECT_NEAR(simple.parameters(i).maxIsometricForce, scale * 2.15 * bw, 1e-9) << mu.name;
    if (mu.name.rfind("soleus", 0) == 0) {
      EXPECT_EQ(simple.parameters(i).passiveStiffness, 1.0);
    }
  }
  const CoordinateSpec& hip = *s.findCoordinate("hip_flexion_l");
  EXPECT_EQ(hip.limitTorque->upperGain, 2.44);
  EXPECT_EQ(hip.limitTorque->lowerRate, 21.88);
  EXPECT_FALSE(s.findCoordinate("mtp_angle_l")->limitTorque);
}

// A variant that changes the geometry gets a cache of its own beside the
// model, and its solve writes the edits into summary.json.
TEST(ModelEditFiles, EditedGeometryIsCachedApartAndSummaryListsTheEdits) {
  const fs::path d = predgait::testing::gaitScratchFolder() / "edited_geometry";
  fs::remove_all(d);
  fs::create_directories(d);
  fs::copy_file(findModelFile("biped3d/biped3d.urdf"), d / "biped3d.urdf");
  const fs::path problem = d / "problem.json";
  std::ofstream(problem) << R"({
  "model": "biped3d.urdf",
  "speed": 1.2,
  "mesh": {"intervals": 3},
  "muscle_model": "simple",
  "geometry": {"samples": 400},
  "ipopt": {"max_iter": 2},
  "progress_interval": 0,
  "model_edits": [{"edit": "remove_muscles", "muscles": "add_mag_r", "both_sides": true}]
})";
  std::ostringstream log;
  const gait::GaitSolution s = run::solveGaitRun(run::readProblemFile(problem.string()), (d / "out").string(), log);
  EXPECT_FALSE(fs::exists(d / "biped3d.mtu-polynomials"));
  int edited = 0;
  for (const auto& f : fs::directory_iterator(d))
    if (f.path().filename().string().rfind("biped3d.edited-", 0) == 0) ++edited;
  EXPECT_EQ(edited, 1);
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(fs::path(s.resultsFolder) / "summary.json"));
  ASSERT_TRUE(summary.contains("model_edits")) << summary.dump();
  EXPECT_EQ(summary["model_edits"], nlohmann::json::array({"remove_muscles muscles=[add_mag_r] both_sides=true"}));
  EXPECT_NE(log.str().find("predgait: model edit: remove_muscles"), std::string::npos) << log.str();
  fs::remove_all(d);
}

}  // namespace
