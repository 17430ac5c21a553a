#include "s2_sequence_metrics.h"

#include <cmath>
#include <ctime>
#include <deque>

namespace go2_frontier {

namespace {
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

}  // namespace

FrontierPlannerParams legacyParams() {
  FrontierPlannerParams p;
  p.planner.robot_radius_m = 0.3;
  p.planner.circumscribed_radius_m = 0.3;
  p.planner.inflation_radius_m = 0.3;
  p.planner.inflation_cost_weight = 0.0;
  p.unreachable_hold_cycles = 0;
  p.selector.switch_confirm_cycles = 1;
  p.selector.abandoned_memory = 0;
  return p;
}

ReachabilityStability reachabilityOverSequence(
    const std::vector<go2_frontier_test::RecordedMap>& maps, const GridPlannerParams& params,
    const Eigen::Vector2d& origin_m, double spacing_m, double target_clearance_m) {
  ReachabilityStability out;
  if (maps.empty()) {
    return out;
  }
  const OccupancyGrid& last = maps.back().map;
  std::vector<Eigen::Vector2d> targets;
  const Eigen::Vector2d lo = last.origin_m();
  const Eigen::Vector2d hi =
      lo + last.resolution_m() * Eigen::Vector2d(last.width(), last.height());
  for (double y = lo.y() + 0.5 * spacing_m; y < hi.y(); y += spacing_m) {
    for (double x = lo.x() + 0.5 * spacing_m; x < hi.x(); x += spacing_m) {
      targets.emplace_back(x, y);
    }
  }
  const size_t n = targets.size();
  // Per map: -1 target not free/clear, 0 unreachable, 1 reachable; and D.
  std::vector<std::vector<int8_t>> state(maps.size(), std::vector<int8_t>(n, -1));
  std::vector<std::vector<double>> dist(maps.size(), std::vector<double>(n, 0.0));
  GridPlanner planner(params);
  double cpu_ms = 0.0;
  for (size_t k = 0; k < maps.size(); ++k) {
    const OccupancyGrid& map = maps[k].map;
    const double t0 = threadCpuMs();
    planner.setMap(map);
    const bool ok = planner.computeDistancesFrom(origin_m);
    cpu_ms += threadCpuMs() - t0;
    for (size_t i = 0; i < n; ++i) {
      int x = 0;
      int y = 0;
      if (!map.worldToCell(targets[i], x, y)) {
        continue;
      }
      const int c = map.index(x, y);
      if (map[c] < 0 || map[c] >= params.occupied_threshold ||
          !(planner.distanceField().distance_m(c) > target_clearance_m)) {
        continue;
      }
      const double d = ok ? planner.distance_m(c) : INFINITY;
      state[k][i] = std::isfinite(d) ? 1 : 0;
      dist[k][i] = d;
    }
  }
  out.cycle_ms_mean = cpu_ms / maps.size();
  std::vector<int> seen(n, 0);
  const size_t window = 5;  // maps (2.5 m of walking in the recording)
  for (size_t k = 0; k + 1 < maps.size(); ++k) {
    for (size_t i = 0; i < n; ++i) {
      const int a = state[k][i];
      const int b = state[k + 1][i];
      if (a >= 0) {
        seen[i] = 1;
      }
      if (a < 0 || b < 0) {
        continue;
      }
      ++out.observations;
      // A change from map k to k+1 that a later map within `window` undoes.
      auto undone = [&](auto back) {
        for (size_t j = k + 2; j < maps.size() && j <= k + 1 + window; ++j) {
          if (state[j][i] >= 0 && back(j)) {
            return true;
          }
        }
        return false;
      };
      if (a == 1 && b == 0) {
        ++out.lost;
        out.reach_flickers += undone([&](size_t j) { return state[j][i] == 1; }) ? 1 : 0;
      }
      if (a == 1 && b == 1) {
        const double inc = dist[k + 1][i] - dist[k][i];
        out.max_d_increase_m = std::max(out.max_d_increase_m, inc);
        out.d_jumps += inc > 0.5 ? 1 : 0;
        if (std::abs(inc) > 0.5) {
          out.d_flickers += undone([&](size_t j) {
            return state[j][i] == 1 && (inc > 0 ? dist[j][i] < dist[k + 1][i] - 0.5
                                                : dist[j][i] > dist[k + 1][i] + 0.5);
          })
                                ? 1
                                : 0;
        }
      }
    }
  }
  for (int s : seen) {
    out.targets += s;
  }
  return out;
}

GoalStability goalsOverSequence(const std::vector<go2_frontier_test::RecordedMap>& maps,
                                const FrontierPlannerParams& params,
                                std::shared_ptr<const FrontierScorer> scorer) {
  GoalStability out;
  FrontierPlannerCore core(params, std::move(scorer));
  std::deque<Eigen::Vector2d> decisions;  // goals chosen, newest last (at most 5 + current)
  bool has_goal = false;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double cpu_ms = 0.0;
  for (size_t k = 0; k < maps.size(); ++k) {
    CycleInput in;
    in.map = &maps[k].map;
    in.robot_m = maps[k].robot_m;
    in.now_s = 0.5 * static_cast<double>(k);
    const double t0 = threadCpuMs();
    const CycleResult r = core.runCycle(in);
    cpu_ms += threadCpuMs() - t0;
    ++out.cycles;
    if (!r.goal_changed) {
      if (r.selected >= 0) {
        goal = r.candidates[static_cast<size_t>(r.selected)].cluster.goal_m;  // drift
      }
      continue;
    }
    ++out.switches;
    ++out.reasons[toString(r.switch_reason)];
    if (has_goal) {
      decisions.push_back(goal);
      while (decisions.size() > 5) {
        decisions.pop_front();
      }
    }
    has_goal = r.selected >= 0;
    if (!has_goal) {
      continue;
    }
    goal = r.candidates[static_cast<size_t>(r.selected)].cluster.goal_m;
    for (const Eigen::Vector2d& d : decisions) {
      if ((d - goal).norm() <= params.selector.same_goal_radius_m) {
        ++out.flip_flops;
        break;
      }
    }
  }
  out.cycle_ms_mean = cpu_ms / std::max<size_t>(1, maps.size());
  return out;
}

}  // namespace go2_frontier
