// bench_frontier: one full planning cycle (inflation + distance field, Dijkstra,
// extraction, goals, features, normalisation, scoring, goal choice, A*) on a
// seeded synthetic building (40 x 30 m at 0.1 m, deterministic; not S2), plus a
// per-stage breakdown and, as the in-process baseline, D computed by one A* per
// candidate instead of one Dijkstra; full rebuild vs incremental extraction on
// a moving robot; a closed-loop exploration per method; the footprint-aware
// cost grid against the landed binary planner (legacyParams(): clearance > 0.3 m,
// no cost, no holds) in the same process, interleaved, on the synthetic building
// (cycle time) and on the recorded S2 map sequence (test/data/s2_map_sequence.bin:
// cycle time, reachability / D flickers, goal switches and flip-flops). Writes
// $GO2_BENCH_DIR/frontier.json.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "exploration_sim.h"
#include "go2_frontier/frontier_planner_core.h"
#include "go2_frontier/information_gain_scorer.h"
#include "go2_frontier/nearest_frontier_scorer.h"
#include "go2_frontier/risk_aware_scorer.h"
#include "go2_frontier/situation_aware_scorer.h"
#include "s2_sequence_metrics.h"
#include "synthetic_building.h"

using Clock = std::chrono::steady_clock;
using go2_frontier::FrontierPlannerCore;

namespace {

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// CPU time of this thread [ms]: unlike wall time, not inflated when the
// machine is shared (the core is single-threaded).
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Stats {
  double mean = 0, median = 0, p95 = 0;
};

Stats stats(std::vector<double> v) {
  Stats s;
  std::sort(v.begin(), v.end());
  for (double x : v) {
    s.mean += x / v.size();
  }
  s.median = v[v.size() / 2];
  s.p95 = v[std::min(v.size() - 1, static_cast<size_t>(0.95 * v.size()))];
  return s;
}

}  // namespace

int main() {
  const int kRuns = 50;
  const go2_frontier::SyntheticScene scene =
      go2_frontier::makeSyntheticBuilding(40.0, 30.0, 0.1, 42u, 0.5);
  go2_frontier::FrontierPlannerParams params;  // the node's defaults
  // cycle_ms: every stage recomputed from the whole grid (worst case).
  params.incremental_extraction = false;
  auto scorer = std::make_shared<go2_frontier::SituationAwareScorer>();
  scorer->initialize("SituationAwareScorer", go2_frontier::ScorerParams("SituationAwareScorer"));
  FrontierPlannerCore core(params, scorer);
  go2_frontier::FrontierPlannerParams legacy = go2_frontier::legacyParams();
  legacy.incremental_extraction = false;
  FrontierPlannerCore legacy_core(legacy, scorer);
  go2_frontier::CycleInput in;
  in.map = &scene.map;
  in.coverage = &scene.coverage;
  in.terrain = &scene.terrain;
  in.cues = scene.cues;
  in.robot_m = scene.robot_m;

  std::vector<double> cycle, cycle_cpu, legacy_cycle, legacy_cpu;
  go2_frontier::CycleResult last;
  for (int i = 0; i < kRuns + 3; ++i) {  // new and landed planner back to back
    in.now_s = i;
    auto t0 = Clock::now();
    double c0 = threadCpuMs();
    last = core.runCycle(in);
    const double cpu = threadCpuMs() - c0;
    const double ms = msSince(t0);
    t0 = Clock::now();
    c0 = threadCpuMs();
    legacy_core.runCycle(in);
    const double lcpu = threadCpuMs() - c0;
    const double lms = msSince(t0);
    if (i >= 3) {
      cycle.push_back(ms);
      cycle_cpu.push_back(cpu);
      legacy_cycle.push_back(lms);
      legacy_cpu.push_back(lcpu);
    }
  }
  if (last.status != go2_frontier::CycleResult::Status::kGoalSelected) {
    std::fprintf(stderr, "bench_frontier: the synthetic scene produced no goal\n");
    return 1;
  }

  // Stage breakdown with the same components.
  go2_frontier::GridPlanner planner(params.planner);
  go2_frontier::FrontierExtractor extractor(params.extractor);
  go2_frontier::FeatureComputer features(params.features);
  std::vector<double> t_inflate, t_dijkstra, t_extract, t_goals, t_features, t_astar_each;
  for (int i = 0; i < kRuns; ++i) {
    auto t0 = Clock::now();
    planner.setMap(scene.map);
    t_inflate.push_back(msSince(t0));
    t0 = Clock::now();
    planner.computeDistancesFrom(scene.robot_m);
    t_dijkstra.push_back(msSince(t0));
    t0 = Clock::now();
    auto clusters = extractor.extract(scene.map);
    t_extract.push_back(msSince(t0));
    t0 = Clock::now();
    extractor.assignGoals(planner, scene.robot_m, clusters);
    t_goals.push_back(msSince(t0));
    t0 = Clock::now();
    for (const auto& c : clusters) {
      const auto path = planner.treePath(c.goal_cell);
      features.compute(scene.map, &scene.coverage, &scene.terrain, planner.distanceField(),
                       scene.cues, c, path, planner.distance_m(c.goal_cell));
    }
    t_features.push_back(msSince(t0));
    if (i < 10) {  // baseline: D by one A* per candidate
      t0 = Clock::now();
      for (const auto& c : clusters) {
        double len = 0.0;
        planner.planAStar(planner.startCell(), c.goal_cell, &len);
      }
      t_astar_each.push_back(msSince(t0));
    }
  }

  const Stats c = stats(cycle);
  std::map<std::string, double> out;
  out["cycle_ms"] = c.median;  // median: robust to load spikes on a shared machine
  out["cycle_ms_mean"] = c.mean;
  out["cycle_ms_p95"] = c.p95;
  out["cycle_cpu_ms_median"] = stats(cycle_cpu).median;
  out["cycle_ms_legacy_grid"] = stats(legacy_cycle).median;
  out["cycle_cpu_ms_legacy_grid_median"] = stats(legacy_cpu).median;
  out["candidates"] = static_cast<double>(last.candidates.size());
  out["map_cells"] = static_cast<double>(scene.map.size());
  out["stage_inflate_edt_ms"] = stats(t_inflate).mean;
  out["stage_dijkstra_ms"] = stats(t_dijkstra).mean;
  out["stage_extract_ms"] = stats(t_extract).mean;
  out["stage_goals_ms"] = stats(t_goals).mean;
  out["stage_features_ms"] = stats(t_features).mean;
  out["baseline_d_astar_per_candidate_ms"] = stats(t_astar_each).mean;
  out["d_speedup_dijkstra_vs_astar_each"] =
      stats(t_astar_each).mean / std::max(1e-9, stats(t_dijkstra).mean);

  // Full rebuild vs incremental extraction on a moving robot: 40 maps, each
  // revealing 6 m around the next point 0.5 m further along the corridor.
  {
    std::vector<go2_frontier::OccupancyGrid> maps;
    std::vector<Eigen::Vector2d> poses;
    go2_frontier::OccupancyGrid m = scene.map;
    for (int i = 0; i < 41; ++i) {
      const Eigen::Vector2d p = scene.robot_m + Eigen::Vector2d(0.5 * i, 0.0);
      go2_frontier::revealFrom(scene.truth, p, 6.0, m);
      maps.push_back(m);
      poses.push_back(p);
    }
    // Both variants on each map back to back, so load changes hit both alike.
    go2_frontier::FrontierPlannerParams pf = params;
    pf.incremental_extraction = false;
    go2_frontier::FrontierPlannerParams pi = params;
    pi.incremental_extraction = true;
    FrontierPlannerCore c_full(pf, scorer);
    FrontierPlannerCore c_inc(pi, scorer);
    std::vector<double> t_full, t_inc, cpu_full, cpu_inc;
    for (size_t i = 0; i < maps.size(); ++i) {
      go2_frontier::CycleInput ci = in;
      ci.map = &maps[i];
      ci.robot_m = poses[i];
      ci.now_s = static_cast<double>(i);
      auto t0 = Clock::now();
      double c0 = threadCpuMs();
      c_full.runCycle(ci);
      const double cpu_f = threadCpuMs() - c0;
      const double ms_full = msSince(t0);
      t0 = Clock::now();
      c0 = threadCpuMs();
      c_inc.runCycle(ci);
      const double cpu_i = threadCpuMs() - c0;
      const double ms_inc = msSince(t0);
      if (i > 0) {  // the first incremental call is a full rebuild
        t_full.push_back(ms_full);
        t_inc.push_back(ms_inc);
        cpu_full.push_back(cpu_f);
        cpu_inc.push_back(cpu_i);
      }
    }
    out["cycle_ms_full_rebuild"] = stats(t_full).median;
    out["cycle_ms_incremental"] = stats(t_inc).median;
    out["cycle_cpu_ms_full_rebuild"] = stats(cpu_full).median;
    out["cycle_cpu_ms_incremental"] = stats(cpu_inc).median;
    // Extraction alone, same sequence.
    for (bool incremental : {false, true}) {
      go2_frontier::FrontierExtractor ex(params.extractor);
      std::vector<double> t;
      for (size_t i = 0; i < maps.size(); ++i) {
        const auto t0 = Clock::now();
        if (incremental) {
          ex.extractIncremental(maps[i]);
        } else {
          ex.extract(maps[i]);
        }
        if (i > 0) {
          t.push_back(msSince(t0));
        }
      }
      out[incremental ? "extract_ms_incremental" : "extract_ms_full_rebuild"] = stats(t).median;
    }
  }

  // Closed-loop exploration of the same building from a nearly unexplored start,
  // per method (kinematic, see exploration_sim.h): walked path to explore it all
  // and to first come within 2 m of the strong cue.
  const go2_frontier::SyntheticScene start =
      go2_frontier::makeSyntheticBuilding(40.0, 30.0, 0.1, 42u, 0.1);
  auto run = [&](const char* key, std::shared_ptr<go2_frontier::FrontierScorer> s) {
    s->initialize(key, go2_frontier::ScorerParams(key));
    const go2_frontier::ExplorationRun r =
        go2_frontier::simulateExploration(start, params, s, 600, 6.0);
    const std::string k(key);
    out["explore_" + k + "_path_m"] = r.path_m;
    out["explore_" + k + "_cycles"] = r.cycles;
    out["explore_" + k + "_path_to_cue_m"] = r.path_to_first_cue_m;
    out["explore_" + k + "_known_fraction"] = r.known_fraction;
    out["explore_" + k + "_finished"] = r.finished ? 1.0 : 0.0;
  };
  run("nf", std::make_shared<go2_frontier::NearestFrontierScorer>());
  run("ig", std::make_shared<go2_frontier::InformationGainScorer>());
  run("ra", std::make_shared<go2_frontier::RiskAwareScorer>());
  run("sa", std::make_shared<go2_frontier::SituationAwareScorer>());

  // The recorded S2 map sequence: new cost grid + goal stability vs the landed planner.
  std::vector<go2_frontier_test::RecordedMap> seq;
  const char* const candidates[] = {std::getenv("GO2_FRONTIER_S2_SEQUENCE"),
                                    GO2_FRONTIER_DATA_INSTALL, GO2_FRONTIER_DATA_SOURCE};
  for (const char* candidate : candidates) {
    if (candidate && *candidate && std::filesystem::exists(candidate)) {
      seq = go2_frontier_test::readMapSequence(candidate);
      break;
    }
  }
  if (seq.empty()) {
    std::fprintf(stderr, "bench_frontier: s2_map_sequence.bin not found: no S2 sequence keys\n");
  } else {
    const Eigen::Vector2d origin(1.2, 10.0);
    out["s2seq_maps"] = static_cast<double>(seq.size());
    for (bool is_new : {true, false}) {
      const go2_frontier::FrontierPlannerParams p =
          is_new ? go2_frontier::FrontierPlannerParams() : go2_frontier::legacyParams();
      const std::string tag = is_new ? "" : "_legacy";
      const go2_frontier::ReachabilityStability r =
          go2_frontier::reachabilityOverSequence(seq, p.planner, origin, 0.5, 0.3);
      out["s2seq_reach_lost" + tag] = r.lost;
      out["s2seq_reach_flickers" + tag] = r.reach_flickers;
      out["s2seq_d_flickers" + tag] = r.d_flickers;
      out["s2seq_d_jumps" + tag] = r.d_jumps;
      out["s2seq_grid_dijkstra_cpu_ms" + tag] = r.cycle_ms_mean;
      const go2_frontier::GoalStability g = go2_frontier::goalsOverSequence(seq, p, scorer);
      out["s2seq_goal_switches" + tag] = g.switches;
      out["s2seq_flip_flops" + tag] = g.flip_flops;
      out["s2seq_cycle_cpu_ms" + tag] = g.cycle_ms_mean;
      for (const auto& kv : g.reasons) {
        out["s2seq_switch_" + kv.first + tag] = kv.second;
      }
    }
  }

  const char* env = std::getenv("GO2_BENCH_DIR");
  const std::filesystem::path dir = env && *env ? env : "build/bench";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "frontier.json";
  std::ofstream json(file);
  json << "{\n";
  for (const auto& kv : out) {
    json << "  \"" << kv.first << "\": " << kv.second << ",\n";
    std::printf("%-36s %10.3f\n", kv.first.c_str(), kv.second);
  }
  json << "  \"targets\": {\"cycle_ms\": \"<= 10\", \"s2seq_flip_flops\": \"<= 0\", "
          "\"s2seq_reach_flickers\": \"<= 0\", \"s2seq_d_flickers\": \"<= 0\"}\n}\n";
  std::printf("wrote %s\n", file.c_str());
  return json ? 0 : 1;
}
