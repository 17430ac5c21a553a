// mission_runner: one mission in one process, no ROS graph (go2_rescue/README.md).
//   mission_runner --scenario FILE --method sa --seed N --spawn-seed M --out RESULT.json
//                  [--budget-s B] [--set section/key=value ...] [--config-dir DIR]
//                  [--progress] [--cpu]
// Exit 0: result written (any outcome); 2: bad input (one line on stderr, nothing
// written); 1: internal failure.
#include <go2_rescue/mission_runner.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

namespace {

const char* kUsage =
    "usage: mission_runner --scenario FILE --out RESULT.json [--method sa|ig|nf|ra|pkg/Class]\n"
    "       [--seed N] [--spawn-seed M] [--budget-s B] [--set section/key=value ...]\n"
    "       [--config-dir DIR] [--progress] [--cpu] [--trace TRACE.jsonl]\n"
    "       mission_runner --check --scenario FILE [--method M]: validate and exit\n"
    "       mission_runner --version: the code version its results record, and exit\n";

std::int64_t toInt(const std::string& flag, const std::string& v) {
  try {
    std::size_t used = 0;
    const long long x = std::stoll(v, &used);
    if (used == v.size())
      return x;
  } catch (const std::exception&) {
  }
  throw go2_rescue::BadInput(flag + " '" + v + "': must be an integer");
}

double toDouble(const std::string& flag, const std::string& v) {
  try {
    std::size_t used = 0;
    const double x = std::stod(v, &used);
    if (used == v.size())
      return x;
  } catch (const std::exception&) {
  }
  throw go2_rescue::BadInput(flag + " '" + v + "': must be a number");
}

}  // namespace

int main(int argc, char** argv) {
  go2_rescue::RunnerOptions o;
  std::string out;
  bool print_cpu = false;
  bool check_only = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc)
          throw go2_rescue::BadInput(a + ": needs a value");
        return argv[++i];
      };
      if (a == "--scenario")
        o.scenario_path = value();
      else if (a == "--method")
        o.method = value();
      else if (a == "--seed")
        o.seed = toInt(a, value());
      else if (a == "--spawn-seed")
        o.spawn_seed = toInt(a, value());
      else if (a == "--out")
        out = value();
      else if (a == "--budget-s")
        o.budget_s = toDouble(a, value());
      else if (a == "--set")
        o.overrides.push_back(value());
      else if (a == "--config-dir")
        o.config_dir = value();
      else if (a == "--progress")
        o.progress = true;
      else if (a == "--trace")
        o.trace_path = value();
      else if (a == "--check")
        check_only = true;
      else if (a == "--cpu")
        print_cpu = true;
      else if (a == "--version") {
        std::puts(go2_rescue::codeVersion().c_str());
        return 0;
      } else if (a == "-h" || a == "--help") {
        std::fputs(kUsage, stdout);
        return 0;
      } else
        throw go2_rescue::BadInput("unknown option '" + a + "'");
    }
    if (check_only) {
      // Reads and validates the scenario and every component's parameters (the same files
      // mission.launch loads), builds the mission, and stops: check_mission uses it.
      go2_rescue::MissionRunner runner(o);
      std::puts("ok");
      return 0;
    }
    if (out.empty())
      throw go2_rescue::BadInput("--out: required (the result JSON file)");
    {
      const std::string dir = std::filesystem::path(out).parent_path().string();
      if (!dir.empty() && !std::filesystem::is_directory(dir))
        throw go2_rescue::BadInput("--out " + out + ": folder " + dir + " does not exist");
    }
    go2_rescue::MissionRunner runner(o);
    const go2_rescue::RunnerResult r = runner.run();
    go2_rescue::writeResultJson(out, r.info, r.metrics, r.wall_time_s);
    std::fprintf(stderr, "mission_runner: %s (%s) after %.1f s sim, %.1f s wall; result %s\n",
                 go2_rescue::toString(r.metrics.outcome), r.metrics.reason.c_str(),
                 r.metrics.sim_time_s, r.wall_time_s, out.c_str());
    if (print_cpu) {
      const double sim_s = std::max(r.metrics.sim_time_s, 1e-9);
      const go2_rescue::ComponentTimes& c = r.cpu;
      std::fprintf(stderr,
                   "cpu s per sim s: physics %.4f sensors %.4f mapper %.4f victims %.4f "
                   "planner %.4f controller %.4f supervisor %.4f | total %.4f (process %.4f); "
                   "sim_s_per_wall_s %.1f\n",
                   c.physics_s / sim_s, c.sensors_s / sim_s, c.mapper_s / sim_s,
                   c.victims_s / sim_s, c.planner_s / sim_s, c.controller_s / sim_s,
                   c.supervisor_s / sim_s, c.total() / sim_s, r.cpu_time_s / sim_s,
                   r.metrics.sim_time_s / std::max(r.wall_time_s, 1e-9));
    }
    return 0;
  } catch (const go2_rescue::BadInput& e) {
    std::fprintf(stderr, "mission_runner: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mission_runner: internal failure: %s\n", e.what());
    return 1;
  }
}
