#include "exploration_sim.h"

#include <cmath>

namespace go2_frontier {

ExplorationRun simulateExploration(const SyntheticScene& scene, const FrontierPlannerParams& params,
                                   std::shared_ptr<const FrontierScorer> scorer, int max_cycles,
                                   double sensor_range_m) {
  FrontierPlannerCore core(params, std::move(scorer));
  OccupancyGrid map = scene.map;
  OccupancyGrid coverage = scene.coverage;
  OccupancyGrid terrain = scene.terrain;
  Eigen::Vector2d robot = scene.robot_m;
  const double camera_range_m = 3.0;
  OccupancyGrid camera(map.width(), map.height(), map.resolution_m(), map.origin_m(),
                       OccupancyGrid::kUnknown);
  // Reachable free space of the truth, for the known fraction.
  GridPlanner truth_planner(params.planner);
  truth_planner.setMap(scene.truth);
  truth_planner.computeDistancesFrom(robot);
  ExplorationRun out;
  for (out.cycles = 0; out.cycles < max_cycles; ++out.cycles) {
    CycleInput in;
    in.map = &map;
    in.coverage = &coverage;
    in.terrain = &terrain;
    // A cue is known once the mapper has seen its place (a stand-in for the camera).
    for (const VictimCuePoint& cue : scene.cues) {
      if (map.valueAtWorld(cue.position_m) >= 0) {
        in.cues.push_back(cue);
      }
    }
    in.robot_m = robot;
    in.now_s = out.cycles;
    const CycleResult r = core.runCycle(in);
    if (r.status == CycleResult::Status::kNoFrontier) {
      out.finished = true;
      break;
    }
    if (r.status != CycleResult::Status::kGoalSelected || r.plan_m.empty()) {
      break;
    }
    for (size_t k = 0; k < r.plan_m.size(); ++k) {
      if (scene.truth.valueAtWorld(r.plan_m[k]) >= 50) {
        ++out.plans_through_obstacles;
      }
      if (k % 10 == 0 || k + 1 == r.plan_m.size()) {
        revealFrom(scene.truth, r.plan_m[k], sensor_range_m, map);
        revealFrom(scene.truth, r.plan_m[k], camera_range_m, camera);
      }
      if (out.path_to_first_cue_m < 0.0 && !scene.cues.empty() &&
          (r.plan_m[k] - scene.cues.front().position_m).norm() < 2.0) {
        out.path_to_first_cue_m = out.path_m + 0.1 * static_cast<double>(k);  // approx.
      }
    }
    // The mapper's layers: terrain where mapped, camera coverage where the
    // (360 degree, camera_range_m) camera stand-in has looked.
    for (int i = 0; i < map.size(); ++i) {
      if (map[i] >= 0) {
        terrain.data()[i] = scene.terrain_truth[i];
        coverage.data()[i] = camera[i] >= 0 || scene.coverage[i] == 0 ? 0 : 100;
      }
    }
    out.path_m += r.plan_length_m;
    robot = r.plan_m.back();
    core.selector().reportReached();
  }
  int known = 0;
  int reachable = 0;
  for (int i = 0; i < map.size(); ++i) {
    if (std::isfinite(truth_planner.distance_m(i))) {
      ++reachable;
      known += map[i] >= 0;
    }
  }
  out.known_fraction = reachable > 0 ? static_cast<double>(known) / reachable : 0.0;
  return out;
}

}  // namespace go2_frontier
