// scenario_tool FILE [--spawn-seed N]: loads a scenario with the simulator's own loader
// (the same validation and error messages as the sim node) and prints it as one JSON
// object: extent, budget, spawn (nominal, perturbation and the pose drawn with the seed),
// objects, victims. Exit 0 valid, 2 invalid (the loader's file:line: field: reason on
// stderr). Used by check_scenario (summary, PNG) and the evaluator's drawings.
#include <go2_sim_bullet/scenario_loader.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <iostream>
#include <string>

namespace {

const char* kindName(go2_sim_bullet::ObjectKind k) {
  using go2_sim_bullet::ObjectKind;
  switch (k) {
    case ObjectKind::Wall:
      return "wall";
    case ObjectKind::Box:
      return "box";
    case ObjectKind::Cylinder:
      return "cylinder";
    case ObjectKind::Rubble:
      return "rubble";
    case ObjectKind::Victim:
      return "victim";
    case ObjectKind::Distractor:
      return "distractor";
  }
  return "unknown";
}

int usage() {
  std::cerr << "usage: scenario_tool FILE [--spawn-seed N]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2)
    return usage();
  const std::string file = argv[1];
  long spawn_seed = -1;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--spawn-seed" && i + 1 < argc) {
      char* end = nullptr;
      spawn_seed = std::strtol(argv[++i], &end, 10);
      if (!end || *end != '\0' || spawn_seed < -1) {
        std::cerr << "scenario_tool: --spawn-seed must be an integer >= -1\n";
        return 2;
      }
    } else {
      return usage();
    }
  }
  go2_sim_bullet::Scenario s;
  try {
    s = go2_sim_bullet::ScenarioLoader::loadFile(file);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  using nlohmann::json;
  json out;
  out["name"] = s.name;
  out["description"] = s.description;
  out["file"] = s.source;
  out["seed"] = s.seed;
  out["time_budget_s"] = s.time_budget_s;
  out["extent"] = {{"min", {s.world.min_x_m, s.world.min_y_m}},
                   {"max", {s.world.max_x_m, s.world.max_y_m}}};
  const std::uint32_t seed = spawn_seed < 0 ? s.seed : static_cast<std::uint32_t>(spawn_seed);
  const go2_sim_bullet::Pose2D start = go2_sim_bullet::perturbedSpawn(s.spawn, seed);
  out["spawn"] = {{"x", s.spawn.x_m},
                  {"y", s.spawn.y_m},
                  {"yaw", s.spawn.yaw_rad},
                  {"xy_perturbation_m", s.spawn.xy_perturbation_m},
                  {"yaw_perturbation_rad", s.spawn.yaw_perturbation_rad},
                  {"spawn_seed", seed},
                  {"start", {{"x", start.x_m}, {"y", start.y_m}, {"yaw", start.yaw_rad}}}};
  json objects = json::array();
  for (const auto& o : s.world.objects) {
    objects.push_back({{"kind", kindName(o.kind)},
                       {"shape", o.shape == go2_sim_bullet::Shape::Box ? "box" : "cylinder"},
                       {"name", o.name},
                       {"centre", {o.centre_m.x(), o.centre_m.y(), o.centre_m.z()}},
                       {"size", {o.size_m.x(), o.size_m.y(), o.size_m.z()}},
                       {"yaw", o.yaw_rad},
                       {"colour", {o.colour.r, o.colour.g, o.colour.b}}});
  }
  out["objects"] = objects;
  json victims = json::array();
  for (const auto& v : s.victims) {
    victims.push_back({{"id", v.id},
                       {"name", v.name},
                       {"x", v.x_m},
                       {"y", v.y_m},
                       {"yaw", v.yaw_rad},
                       {"posture", go2_sim_bullet::toString(v.posture)}});
  }
  out["victims"] = victims;
  std::cout << out.dump() << "\n";
  return 0;
}
