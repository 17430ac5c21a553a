// A rescue scenario: the static World (walls, boxes, cylinders, rubble blocks, victims,
// distractors as primitives) plus what is not geometry (spawn with perturbation, time
// budget, seed, the victims' ground truth). Loaded by ScenarioLoader. ROS-free.
#pragma once

#include "go2_sim_bullet/world.h"

#include <cstdint>
#include <string>
#include <vector>

namespace go2_sim_bullet {

enum class Posture { Lying, Sitting, Standing };
const char* toString(Posture p);

struct VictimSpec {
  int id = 0;
  std::string name;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  Posture posture = Posture::Lying;
  Rgb colour;                  // appearance.body (clothing)
  Rgb head_colour;             // appearance.head (skin)
  int object_index = -1;       // index of its body WorldObject in World::objects (ground truth)
  int head_object_index = -1;  // index of its head (ObjectKind::VictimHead)
};

// Edge of a victim's head box [m]; on top of the body (at its +x end when lying).
constexpr double kVictimHeadSizeM = 0.22;

struct SpawnSpec {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  double xy_perturbation_m = 0.0;     // uniform in [-r, r] on x and y
  double yaw_perturbation_rad = 0.0;  // uniform in [-r, r]
};

struct Pose2D {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  // file the scenario came from
  std::uint32_t seed = 0;
  double time_budget_s = 1000.0;
  SpawnSpec spawn;
  World world;
  std::vector<VictimSpec> victims;
};

// The spawn pose drawn with std::mt19937(seed) inside the perturbation ranges.
Pose2D perturbedSpawn(const SpawnSpec& spawn, std::uint32_t seed);

}  // namespace go2_sim_bullet
