// Scenario loader: the shipped files load; every kind of bad input is rejected with the
// file, the field and the reason.
#include "go2_sim_bullet/scenario_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "s2_test_world.h"

using namespace go2_sim_bullet;

namespace {

const std::string kValid = R"(
name: t
seed: 3
extent: {min: [0, 0], max: [10, 8]}
spawn: {x: 1.0, y: 1.0, yaw: 0.5, xy_perturbation_m: 0.1, yaw_perturbation_rad: 0.2}
walls:
  - {from: [0, 0], to: [10, 0], thickness: 0.2, height: 2.5}
  - {from: [5, 0], to: [5, 6]}
boxes:
  - {name: crate, centre: [8, 6], size: [1, 0.5, 0.8], yaw: 0.3, colour: [0.1, 0.2, 0.3]}
cylinders:
  - {centre: [8, 2], radius: 0.2, height: 2.0}
rubble:
  - {region: {min: [1, 4], max: [3, 7]}, density_per_m2: 5, max_height_m: 0.05, seed: 9}
victims:
  - {id: 4, position: [7, 7], posture: sitting, appearance: {body: [0.9, 0.4, 0.1], head: [0.5, 0.3, 0.2]}}
  - {id: 5, position: [8, 4], yaw: 1.0, posture: lying, colour: [1, 0, 0]}
distractors:
  - {position: [3, 2], shape: cylinder, size: [0.5, 0.5, 0.9]}
)";

// Replaces the first occurrence of `from` in the valid file by `to`.
std::string edit(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

// Expects a ScenarioError whose field and reason contain the given text.
void expectError(const std::string& text, const std::string& field, const std::string& reason) {
  try {
    ScenarioLoader::parse(text, "bad.yaml");
    ADD_FAILURE() << "accepted a bad file (expected " << field << ": " << reason << ")";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
  }
}

}  // namespace

TEST(ScenarioLoader, ValidFileBuildsTheWorld) {
  const Scenario s = ScenarioLoader::parse(kValid, "ok.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.seed, 3u);
  EXPECT_DOUBLE_EQ(s.time_budget_s, 1000.0);  // default
  EXPECT_DOUBLE_EQ(s.world.max_x_m, 10.0);
  int walls = 0, boxes = 0, cyl = 0, rubble = 0, victims = 0, distractors = 0, heads = 0;
  for (const auto& o : s.world.objects) {
    walls += o.kind == ObjectKind::Wall;
    boxes += o.kind == ObjectKind::Box;
    cyl += o.kind == ObjectKind::Cylinder;
    rubble += o.kind == ObjectKind::Rubble;
    victims += o.kind == ObjectKind::Victim;
    distractors += o.kind == ObjectKind::Distractor;
    heads += o.kind == ObjectKind::VictimHead;
    if (o.kind == ObjectKind::Rubble) {
      EXPECT_LE(o.size_m.z(), 0.05);
      EXPECT_NEAR(o.centre_m.z(), 0.5 * o.size_m.z(), 1e-12);
    }
  }
  EXPECT_EQ(walls, 2);
  EXPECT_EQ(boxes, 1);
  EXPECT_EQ(cyl, 1);
  EXPECT_EQ(rubble, 30);  // 5 per m^2 over 6 m^2
  EXPECT_EQ(victims, 2);
  EXPECT_EQ(distractors, 1);
  EXPECT_EQ(heads, 2);
  // Wall 1: a segment becomes a box along it.
  const WorldObject& w = s.world.objects[1];
  EXPECT_NEAR(w.centre_m.x(), 5.0, 1e-12);
  EXPECT_NEAR(w.centre_m.y(), 3.0, 1e-12);
  EXPECT_NEAR(w.centre_m.z(), 1.0, 1e-12);
  EXPECT_NEAR(w.yaw_rad, M_PI / 2, 1e-12);
  EXPECT_NEAR(w.size_m.x(), 6.15, 1e-12);
  ASSERT_EQ(s.victims.size(), 2u);
  EXPECT_EQ(s.victims[1].id, 5);
  EXPECT_EQ(s.victims[1].posture, Posture::Lying);
  const WorldObject& v = s.world.objects[s.victims[1].object_index];
  EXPECT_EQ(v.kind, ObjectKind::Victim);
  EXPECT_EQ(v.id, 5);
  EXPECT_FLOAT_EQ(v.colour.r, 1.0f);
  EXPECT_FLOAT_EQ(v.colour.g, 0.0f);
  // Heads: skin-coloured boxes on top of the body, at the +x end of a lying one.
  const WorldObject& h5 = s.world.objects[s.victims[1].head_object_index];
  EXPECT_EQ(h5.kind, ObjectKind::VictimHead);
  EXPECT_EQ(h5.id, 5);
  EXPECT_TRUE(h5.size_m.isApprox(Eigen::Vector3d::Constant(kVictimHeadSizeM)));
  EXPECT_NEAR(h5.centre_m.x(), 8 + 0.69 * std::cos(1.0), 1e-9);
  EXPECT_NEAR(h5.centre_m.y(), 4 + 0.69 * std::sin(1.0), 1e-9);
  EXPECT_NEAR(h5.centre_m.z(), 0.25 + 0.11, 1e-9);
  EXPECT_FLOAT_EQ(h5.colour.r, 0.90f);  // the default skin tone
  const WorldObject& b4 = s.world.objects[s.victims[0].object_index];
  const WorldObject& h4 = s.world.objects[s.victims[0].head_object_index];
  EXPECT_NEAR(h4.centre_m.x(), 7.0, 1e-12);
  EXPECT_NEAR(h4.centre_m.z(), 0.90 + 0.11, 1e-9);
  EXPECT_FLOAT_EQ(b4.colour.r, 0.9f);
  EXPECT_FLOAT_EQ(h4.colour.r, 0.5f);
  EXPECT_FLOAT_EQ(s.victims[0].head_colour.g, 0.3f);
  // Ground truth stays the body.
  EXPECT_NEAR(b4.centre_m.z(), 0.45, 1e-12);
  EXPECT_EQ(b4.kind, ObjectKind::Victim);
  // Same seed, same rubble; the spawn perturbation stays in range and is seeded.
  const Scenario s2 = ScenarioLoader::parse(kValid, "ok.yaml");
  EXPECT_TRUE(s2.world.objects[4].centre_m.isApprox(s.world.objects[4].centre_m));
  const Pose2D a = perturbedSpawn(s.spawn, 1), b = perturbedSpawn(s.spawn, 1);
  EXPECT_DOUBLE_EQ(a.x_m, b.x_m);
  EXPECT_LE(std::abs(a.x_m - 1.0), 0.1);
  EXPECT_LE(std::abs(a.yaw_rad - 0.5), 0.2);
}

TEST(ScenarioLoader, ShippedScenariosLoad) {
  for (const char* f : {"s1.yaml", "s2.yaml"}) {
    // go2_rescue's shipped files, through the package path (throws naming the package
    // and the file when it is not found).
    const Scenario s = ScenarioLoader::loadFile(test::rescueFile(std::string("scenarios/") + f));
    EXPECT_FALSE(s.victims.empty()) << f;
    EXPECT_GT(s.world.objects.size(), 10u) << f;
  }
}

TEST(ScenarioLoader, MissingFile) {
  try {
    ScenarioLoader::loadFile("/nonexistent/x.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/x.yaml");
    EXPECT_NE(e.reason().find("cannot open"), std::string::npos);
  }
}

TEST(ScenarioLoader, YamlSyntaxError) {
  try {
    ScenarioLoader::parse("name: [a, b\nseed: 1\n", "bad.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(e.reason().find("YAML syntax"), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0);
  }
}

TEST(ScenarioLoader, MissingRequiredField) {
  expectError(edit("seed: 3\n", ""), "seed", "missing required field");
  expectError(edit("{id: 4, position: [7, 7], posture: sitting,", "{id: 4, position: [7, 7],"),
              "victims[0].posture", "missing required field");
}

TEST(ScenarioLoader, UnknownField) {
  expectError(edit("thickness: 0.2", "thicknes: 0.2"), "walls[0].thicknes", "unknown field");
  expectError(edit("name: t", "name: t\nvictim: 3"), "victim", "unknown field");
}

TEST(ScenarioLoader, WrongType) {
  expectError(edit("height: 2.5", "height: tall"), "walls[0].height", "expected a number");
  expectError(edit("size: [1, 0.5, 0.8]", "size: [1, 0.5]"), "boxes[0].size", "list of 3");
  expectError(edit("seed: 3", "seed: 1.5"), "seed", "expected an integer");
  expectError(edit("walls:\n  - {from: [0, 0], to: [10, 0], thickness: 0.2, height: 2.5}\n  - "
                   "{from: [5, 0], to: [5, 6]}",
                   "walls: 3"),
              "walls", "expected a list");
}

TEST(ScenarioLoader, OutOfRange) {
  expectError(edit("thickness: 0.2", "thickness: -0.2"), "walls[0].thickness", "must be in");
  expectError(edit("max_height_m: 0.05", "max_height_m: 0.3"), "rubble[0].max_height_m",
              "must be in");
  expectError(edit("colour: [0.1, 0.2, 0.3]", "colour: [0.1, 2, 0.3]"), "boxes[0].colour",
              "[0, 1]");
  expectError(edit("seed: 3", "seed: 3\ntime_budget_s: 0"), "time_budget_s", "must be in");
}

TEST(ScenarioLoader, NotFinite) {
  expectError(edit("radius: 0.2", "radius: .nan"), "cylinders[0].radius", "finite");
}

TEST(ScenarioLoader, BadEnum) {
  expectError(edit("posture: sitting", "posture: crouching"), "victims[0].posture",
              "lying, sitting or standing");
  expectError(edit("shape: cylinder", "shape: sphere"), "distractors[0].shape", "box or cylinder");
}

TEST(ScenarioLoader, BadAppearance) {
  expectError(edit("head: [0.5, 0.3, 0.2]", "head: [0.5, 1.3, 0.2]"), "victims[0].appearance.head",
              "[0, 1]");
  expectError(edit("body: [0.9, 0.4, 0.1]", "body: [0.9, 0.4]"), "victims[0].appearance.body",
              "list of 3");
  expectError(edit("head: [0.5, 0.3, 0.2]", "hair: [0.5, 0.3, 0.2]"), "victims[0].appearance.hair",
              "unknown field");
  expectError(edit("posture: sitting,", "posture: sitting, colour: [1, 0, 0],"),
              "victims[0].colour", "not both");
  expectError(
      edit("appearance: {body: [0.9, 0.4, 0.1], head: [0.5, 0.3, 0.2]}", "appearance: [1, 2]"),
      "victims[0].appearance", "mapping");
}

TEST(ScenarioLoader, VictimHeadInsideTheExtent) {
  // Lying at the east edge facing east: the body centre is inside, the head is not.
  expectError(edit("position: [8, 4], yaw: 1.0", "position: [9.9, 4], yaw: 0.0"),
              "victims[1].position (head)", "outside the extent");
}

TEST(ScenarioLoader, DuplicateVictimId) {
  expectError(edit("id: 5", "id: 4"), "victims[1].id", "duplicate victim id");
}

TEST(ScenarioLoader, GeometryErrors) {
  expectError(edit("extent: {min: [0, 0], max: [10, 8]}", "extent: {min: [0, 0], max: [-1, 8]}"),
              "extent", "greater than min");
  expectError(edit("centre: [8, 6]", "centre: [30, 6]"), "boxes[0].centre", "outside the extent");
  expectError(edit("to: [5, 6]", "to: [5, 0]"), "walls[1]", "same point");
}

// Dynamic bodies are not supported (the robot's collision mask and the sensors assume a
// static world): `static: false` is rejected with the reason, `static: true` is accepted.
TEST(ScenarioLoader, DynamicBodiesAreRejected) {
  expectError(edit("colour: [0.1, 0.2, 0.3]}", "colour: [0.1, 0.2, 0.3], static: false}"),
              "boxes[0].static", "not supported");
  expectError(edit("{centre: [8, 2], radius: 0.2, height: 2.0}",
                   "{centre: [8, 2], radius: 0.2, height: 2.0, static: false}"),
              "cylinders[0].static", "not supported");
  const Scenario s = ScenarioLoader::parse(
      edit("colour: [0.1, 0.2, 0.3]}", "colour: [0.1, 0.2, 0.3], static: true}"), "ok.yaml");
  for (const WorldObject& o : s.world.objects)
    EXPECT_TRUE(o.is_static) << o.name;
}

TEST(ScenarioLoader, SpawnInsideAnObstacle) {
  expectError(edit("x: 1.0, y: 1.0", "x: 5.1, y: 1.0"), "spawn", "walls[1]");
  expectError(edit("x: 1.0, y: 1.0", "x: 11.0, y: 1.0"), "spawn.x", "must be in");
}

TEST(ScenarioLoader, GeneratedScenariosLoad) {
  const std::string script = test::rescueFile("scripts/generate_scenario");
  for (const char* d : {"easy", "medium", "hard"}) {
    for (int seed : {1, 2, 3, 17}) {
      const std::string out = ::testing::TempDir() + "gen_" + d + std::to_string(seed) + ".yaml";
      const std::string cmd = "/usr/bin/python3 " + script + " --difficulty " + d + " --seed " +
                              std::to_string(seed) + " -o " + out;
      ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
      const Scenario s = ScenarioLoader::loadFile(out);
      EXPECT_FALSE(s.victims.empty()) << out;
      EXPECT_EQ(s.seed, static_cast<std::uint32_t>(seed));
    }
  }
}
