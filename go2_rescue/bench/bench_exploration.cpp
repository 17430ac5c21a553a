// bench_exploration: closed-loop exploration with the in-process mission runner (real
// simulator physics and sensors, mapper, frontier planner + scorer plugin, controller,
// victim core), each method on S1, S2 and generated worlds from several start seeds.
// Writes $GO2_BENCH_DIR/exploration.json (default build/bench): flip_flops,
// standstill_s, path_to_95pct_explored_m per scenario and method,
// explored_fraction_at_1000s, sim_s_per_wall_s (one mission at a time, pinned to one
// core), CPU seconds per simulated second of each component, and whether the study's
// 160 missions fit in an hour on 2 cores.
//
// The default run is a documented subset (a few minutes); --full runs issue 15's set
// (S1, S2 and 5 generated worlds x 3 start seeds x 4 methods); docs/exploration.md.
//
//   bench_exploration [--full] [--scenarios s1,s2,medium:11,...] [--methods nf,sa,...]
//                     [--spawn-seeds 1,2,3] [--budget-s 1000] [--jobs N] [--keep DIR]
//                     [--set section/key=value ...]   (as mission_runner's, every mission)
//                     [--only-existing]   (aggregate the results already in --keep DIR)
#include <go2_rescue/mission_runner.h>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifndef GO2_SOURCE_ROOT
#define GO2_SOURCE_ROOT ""
#endif

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// The generated worlds of the full run (generate_scenario --difficulty D --seed N).
const char* kGenerated[] = {"medium:11", "medium:12", "medium:13", "hard:21", "hard:22"};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, ',');)
    if (!p.empty())
      out.push_back(p);
  return out;
}

struct Mission {
  std::string scenario;  // s1, s2 or difficulty:seed
  std::string file;
  std::string method;
  int spawn_seed = 1;
  fs::path result, cpu;
  // Filled after the run.
  bool ok = false;
  Json r, c;
};

// Resolves a scenario name to a file (generating it when needed).
std::string scenarioFile(const std::string& name, const fs::path& dir) {
  const std::string src = GO2_SOURCE_ROOT;
  if (name == "s1" || name == "s2")
    return src + "/go2_rescue/scenarios/" + name + ".yaml";
  const auto colon = name.find(':');
  if (colon == std::string::npos)
    return name;  // a file
  const std::string difficulty = name.substr(0, colon), seed = name.substr(colon + 1);
  const fs::path out = dir / ("gen_" + difficulty + "_" + seed + ".yaml");
  const std::string cmd = "/usr/bin/python3 '" + src + "/go2_rescue/scripts/generate_scenario' " +
                          "--difficulty " + difficulty + " --seed " + seed + " -o '" +
                          out.string() + "'";
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error("generate_scenario failed: " + cmd);
  return out.string();
}

// Runs one mission in a child process pinned to `core`; returns its pid.
pid_t start(const Mission& m, double budget_s, const std::vector<std::string>& sets, int core) {
  const pid_t pid = fork();
  if (pid != 0)
    return pid;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(core, &set);
  sched_setaffinity(0, sizeof(set), &set);
  try {
    go2_rescue::RunnerOptions o;
    o.scenario_path = m.file;
    o.method = m.method;
    o.seed = 1;
    o.spawn_seed = m.spawn_seed;
    o.budget_s = budget_s;
    // Exploration, not rescue: the mission goes on after the last victim.
    o.overrides = {"supervisor/end_when_all_confirmed=false"};
    o.overrides.insert(o.overrides.end(), sets.begin(), sets.end());
    go2_rescue::MissionRunner runner(o);
    const go2_rescue::RunnerResult r = runner.run();
    go2_rescue::writeResultJson(m.result.string(), r.info, r.metrics, r.wall_time_s);
    Json c;
    c["cpu_s"] = r.cpu_time_s;
    c["physics"] = r.cpu.physics_s;
    c["sensors"] = r.cpu.sensors_s;
    c["mapper"] = r.cpu.mapper_s;
    c["victims"] = r.cpu.victims_s;
    c["planner"] = r.cpu.planner_s;
    c["controller"] = r.cpu.controller_s;
    c["supervisor"] = r.cpu.supervisor_s;
    std::ofstream(m.cpu) << c.dump() << "\n";
    _exit(0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_exploration: %s %s seed %d: %s\n", m.scenario.c_str(),
                 m.method.c_str(), m.spawn_seed, e.what());
    _exit(1);
  }
}

double mean(const std::vector<double>& v) {
  if (v.empty())
    return std::nan("");
  double s = 0;
  for (double x : v)
    s += x;
  return s / double(v.size());
}

Json numberOrNull(double v) {
  return std::isfinite(v) ? Json(std::round(v * 1e3) / 1e3) : Json(nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenarios = {"s1", "s2"};
  std::vector<std::string> methods = {"nf", "sa"};
  std::vector<int> seeds = {1};
  double budget_s = 1000.0;
  int jobs = 1;
  bool full = false, custom = false, only_existing = false;
  std::string keep;
  std::vector<std::string> sets;  // --set overrides, for every mission
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_exploration: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--full") {
      full = true;
      scenarios = {"s1", "s2"};
      for (const char* g : kGenerated)
        scenarios.push_back(g);
      methods = {"nf", "ig", "ra", "sa"};
      seeds = {1, 2, 3};
    } else if (a == "--scenarios") {
      scenarios = split(value());
      custom = true;
    } else if (a == "--methods") {
      methods = split(value());
      custom = true;
    } else if (a == "--spawn-seeds") {
      seeds.clear();
      for (const std::string& s : split(value()))
        seeds.push_back(std::stoi(s));
      custom = true;
    } else if (a == "--budget-s") {
      budget_s = std::stod(value());
      custom = true;
    } else if (a == "--jobs") {
      jobs = std::max(1, std::stoi(value()));
    } else if (a == "--keep") {
      keep = value();
    } else if (a == "--set") {
      const std::string v = value();
      const auto slash = v.find('/'), eq = v.find('=');
      if (slash == 0 || slash == std::string::npos || eq == std::string::npos || eq < slash + 2) {
        std::fprintf(stderr, "bench_exploration: --set '%s': must be section/key=value\n",
                     v.c_str());
        return 2;
      }
      sets.push_back(v);
      custom = true;
    } else if (a == "--only-existing") {
      only_existing = true;  // aggregate the missions already in --keep DIR, run none
    } else {
      std::fprintf(stderr,
                   "usage: bench_exploration [--full] [--scenarios LIST] [--methods LIST] "
                   "[--spawn-seeds LIST] [--budget-s B] [--jobs N] [--keep DIR] "
                   "[--set section/key=value ...] [--only-existing]\n");
      return 2;
    }
  }
  const char* env = std::getenv("GO2_BENCH_DIR");
  const fs::path bench_dir = env && *env ? env : (std::string(GO2_SOURCE_ROOT) + "/build/bench");
  fs::create_directories(bench_dir);
  const fs::path work = keep.empty() ? fs::temp_directory_path() /
                                           ("go2_bench_exploration_" + std::to_string(getpid()))
                                     : fs::path(keep);
  fs::create_directories(work);

  std::vector<Mission> missions;
  std::map<std::string, std::string> files;
  for (const std::string& s : scenarios) {
    files[s] = scenarioFile(s, work);
    for (const std::string& meth : methods) {
      for (int seed : seeds) {
        Mission m;
        m.scenario = s;
        m.file = files[s];
        m.method = meth;
        m.spawn_seed = seed;
        std::string tag = s + "_" + meth + "_" + std::to_string(seed);
        std::replace(tag.begin(), tag.end(), ':', '_');
        m.result = work / (tag + ".json");
        m.cpu = work / (tag + ".cpu.json");
        missions.push_back(m);
      }
    }
  }

  // Run, at most `jobs` at a time, each pinned to its own core.
  const int ncores = std::max(1, int(sysconf(_SC_NPROCESSORS_ONLN)));
  const auto wall0 = std::chrono::steady_clock::now();
  std::map<pid_t, std::pair<std::size_t, int>> running;  // pid -> (mission, core)
  std::set<int> free_cores;
  for (int c = 0; c < std::min(jobs, ncores); ++c)
    free_cores.insert(ncores - 1 - c);
  std::size_t next = 0;
  if (only_existing) {
    if (keep.empty()) {
      std::fprintf(stderr, "bench_exploration: --only-existing needs --keep DIR\n");
      return 2;
    }
    for (Mission& m : missions) {
      m.ok = fs::exists(m.result) && fs::exists(m.cpu);
      if (m.ok) {
        m.r = Json::parse(std::ifstream(m.result));
        m.c = Json::parse(std::ifstream(m.cpu));
      }
    }
    missions.erase(
        std::remove_if(missions.begin(), missions.end(), [](const Mission& m) { return !m.ok; }),
        missions.end());
    next = missions.size();
  }
  while (next < missions.size() || !running.empty()) {
    while (next < missions.size() && !free_cores.empty()) {
      const int core = *free_cores.begin();
      free_cores.erase(free_cores.begin());
      running[start(missions[next], budget_s, sets, core)] = {next, core};
      ++next;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0)
      break;
    const auto it = running.find(pid);
    if (it == running.end())
      continue;
    Mission& m = missions[it->second.first];
    free_cores.insert(it->second.second);
    running.erase(it);
    m.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (m.ok) {
      m.r = Json::parse(std::ifstream(m.result));
      m.c = Json::parse(std::ifstream(m.cpu));
      std::fprintf(stderr,
                   "bench_exploration: %-10s %-3s seed %d: %s at %.0f s, %.1f m, %.1f s cpu\n",
                   m.scenario.c_str(), m.method.c_str(), m.spawn_seed,
                   m.r["outcome"].get<std::string>().c_str(), m.r["sim_time_s"].get<double>(),
                   m.r["path_length_m"].get<double>(), m.c["cpu_s"].get<double>());
    }
  }
  const double bench_wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // Reference area per scenario: its extent (the area inside the outer walls; the
  // projected map knows walls and boxes as occupied, so a closed map reaches ~99 %).
  // The largest area any run explored is reported beside it.
  std::map<std::string, double> ref_m2, best_m2;
  for (const auto& f : files) {
    const YAML::Node e = YAML::LoadFile(f.second)["extent"];
    ref_m2[f.first] = (e["max"][0].as<double>() - e["min"][0].as<double>()) *
                      (e["max"][1].as<double>() - e["min"][1].as<double>());
  }
  for (const Mission& m : missions) {
    if (!m.ok)
      continue;
    for (double a : m.r["curves"]["explored_m2"])
      best_m2[m.scenario] = std::max(best_m2[m.scenario], a);
  }

  Json runs = Json::array();
  Json per = Json::object();
  std::vector<double> standstill, standstill_active, stalled, fraction_1000;
  int flip_flops = 0, failed = 0;
  double sim_total = 0, wall_total = 0, cpu_total = 0;
  std::map<std::string, double> comp;
  std::map<std::string, std::map<std::string, std::vector<double>>> path95;  // scen -> meth
  std::map<std::string, std::map<std::string, int>> path95_missed;
  for (const Mission& m : missions) {
    if (!m.ok) {
      ++failed;
      continue;
    }
    const Json& c = m.r["curves"];
    const double ref = ref_m2[m.scenario];
    double p95 = std::nan(""), at1000 = 0.0;
    for (std::size_t i = 0; i < c["t"].size(); ++i) {
      const double t = c["t"][i], a = c["explored_m2"][i];
      if (!std::isfinite(p95) && ref > 0 && a >= 0.95 * ref)
        p95 = c["path_m"][i];
      if (t <= 1000.0 + 1e-6)
        at1000 = a;
    }
    const double frac = ref > 0 ? std::min(1.0, at1000 / ref) : 0.0;
    if (std::isfinite(p95))
      path95[m.scenario][m.method].push_back(p95);
    else
      ++path95_missed[m.scenario][m.method];
    flip_flops += m.r["flip_flops"].get<int>();
    standstill.push_back(m.r["standstill_s"]);
    standstill_active.push_back(m.r.value("standstill_active_s", std::nan("")));
    stalled.push_back(m.r.value("stalled_s", std::nan("")));
    fraction_1000.push_back(frac);
    sim_total += m.r["sim_time_s"].get<double>();
    wall_total += m.r["wall_time_s"].get<double>();
    cpu_total += m.c["cpu_s"].get<double>();
    for (const char* k :
         {"physics", "sensors", "mapper", "victims", "planner", "controller", "supervisor"})
      comp[k] += m.c[k].get<double>();
    runs.push_back({{"scenario", m.scenario},
                    {"method", m.method},
                    {"spawn_seed", m.spawn_seed},
                    {"outcome", m.r["outcome"]},
                    {"sim_time_s", m.r["sim_time_s"]},
                    {"path_length_m", m.r["path_length_m"]},
                    {"explored_m2", at1000},
                    {"explored_fraction_at_1000s", numberOrNull(frac)},
                    {"path_to_95pct_explored_m", numberOrNull(p95)},
                    {"flip_flops", m.r["flip_flops"]},
                    {"goal_switches", m.r["goal_switches"]},
                    {"standstill_s", m.r["standstill_s"]},
                    {"standstill_active_s", m.r.value("standstill_active_s", Json())},
                    {"stalled_s", m.r.value("stalled_s", Json())},
                    {"aborted_goals", m.r["aborted_goals"]},
                    {"recoveries", m.r["recoveries"]},
                    {"falls", m.r["falls"]},
                    {"collisions", m.r.value("collisions", Json())},
                    {"victims_confirmed", m.r["victims_confirmed"]},
                    {"victims_total", m.r["victims_total"]},
                    {"false_confirmations", m.r["false_confirmations"]},
                    {"wall_time_s", numberOrNull(m.r["wall_time_s"].get<double>())},
                    {"cpu_s", numberOrNull(m.c["cpu_s"].get<double>())}});
  }
  for (const auto& s : path95) {
    for (const auto& mm : s.second) {
      per[s.first + "/" + mm.first] = {{"path_to_95pct_explored_m", numberOrNull(mean(mm.second))},
                                       {"reached", mm.second.size()},
                                       {"missed", path95_missed[s.first][mm.first]}};
    }
  }
  for (const auto& s : path95_missed) {
    for (const auto& mm : s.second) {
      const std::string key = s.first + "/" + mm.first;
      if (!per.contains(key))
        per[key] = {{"path_to_95pct_explored_m", nullptr}, {"reached", 0}, {"missed", mm.second}};
    }
  }

  Json out;
  out["subset"] = full     ? "full: S1, S2, generated medium 11-13 and hard 21-22, x spawn seeds "
                             "1-3 x nf, ig, ra, sa"
                  : custom ? "custom (see runs)"
                           : "default subset: S1 and S2 x nf and sa x spawn seed 1 (--full: "
                             "issue 15's 7 scenarios x 3 seeds x 4 methods, docs/exploration.md)";
  out["missions"] = int(missions.size()) - failed;
  out["missions_failed_to_run"] = failed;
  out["budget_s"] = budget_s;
  out["overrides"] = sets;
  out["jobs"] = jobs;
  out["flip_flops"] = flip_flops;
  out["standstill_s"] = numberOrNull(mean(standstill));
  // The part of standstill_s with the controller ACTIVE (standstill_s before 2026-12-24,
  // when a robot standing through recovery ladders did not count).
  out["standstill_active_s"] = numberOrNull(mean(standstill_active));
  // The part of standstill_s neither creeping (>= 2 cm/s) nor turning (>= 0.1 rad/s).
  out["stalled_s"] = numberOrNull(mean(stalled));
  out["explored_fraction_at_1000s"] = numberOrNull(mean(fraction_1000));
  if (per.contains("s2/nf"))
    out["path_to_95pct_explored_m_s2_nf"] = per["s2/nf"]["path_to_95pct_explored_m"];
  // Wall-clock rate of one mission on one (pinned) core, and the CPU-bound rate.
  out["sim_s_per_wall_s"] = numberOrNull(sim_total / std::max(wall_total, 1e-9));
  out["sim_s_per_cpu_s"] = numberOrNull(sim_total / std::max(cpu_total, 1e-9));
  const double sim = std::max(sim_total, 1e-9);
  out["cpu_s_per_sim_s"] = numberOrNull(cpu_total / sim);
  for (const auto& kv : comp)
    out["cpu_s_per_sim_s_" + kv.first] = std::round(kv.second / sim * 1e5) / 1e5;
  // The study: 160 missions on 2 cores, one mission per core, at this bench's mean mission
  // (exploration runs to the end: an upper bound for missions that stop at the last
  // victim) and at the worst case (every mission uses its 1000 s budget).
  const int ok_missions = int(missions.size()) - failed;
  const double mean_cpu = ok_missions > 0 ? cpu_total / ok_missions : std::nan("");
  out["study_160_missions_h_on_2_cores"] = numberOrNull(160.0 * mean_cpu / 2.0 / 3600.0);
  out["study_160_missions_h_on_2_cores_worst"] =
      numberOrNull(160.0 * 1000.0 * cpu_total / sim / 2.0 / 3600.0);
  out["bench_wall_s"] = numberOrNull(bench_wall_s);
  out["per_scenario_method"] = per;
  out["reference_area_m2"] = ref_m2;
  out["best_explored_m2"] = best_m2;
  out["runs"] = runs;
  out["targets"] = {{"flip_flops", "<= 0"},
                    {"standstill_s", "<= 10"},
                    {"path_to_95pct_explored_m_s2_nf", "<= 120"},
                    {"sim_s_per_wall_s", ">= 20"},
                    {"study_160_missions_h_on_2_cores", "<= 1"}};
  const fs::path path = bench_dir / "exploration.json";
  std::ofstream(path) << out.dump(1) << "\n";
  std::printf("bench_exploration: %d missions, %s -> %s\n", ok_missions,
              out["subset"].get<std::string>().c_str(), path.string().c_str());
  if (keep.empty())
    fs::remove_all(work);
  return failed == 0 ? 0 : 1;
}
