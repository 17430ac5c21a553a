// gtest of the in-process mission runner with the real cores: same seed =>
// identical result file (wall_time_s aside), a mission on S1 explores it fully,
// bad input is rejected with the parameter named.
#include <go2_rescue/mission_runner.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include <string>

#ifndef GO2_SOURCE_ROOT
#define GO2_SOURCE_ROOT ""
#endif

using namespace go2_rescue;

namespace {

std::string s1() {
  return std::string(GO2_SOURCE_ROOT) + "/go2_rescue/scenarios/s1.yaml";
}

RunnerOptions options(const std::string& method, double budget_s) {
  RunnerOptions o;
  o.scenario_path = s1();
  o.method = method;
  o.seed = 7;
  o.spawn_seed = 3;
  o.budget_s = budget_s;
  return o;
}

nlohmann::json withoutWallTime(const RunnerResult& r) {
  nlohmann::json j = nlohmann::json::parse(resultJson(r.info, r.metrics, 0.0));
  return j;
}

std::string badInputMessage(const RunnerOptions& o) {
  try {
    MissionRunner r(o);
  } catch (const BadInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MissionRunner, SameSeedGivesTheSameResult) {
  const RunnerResult a = MissionRunner(options("sa", 25.0)).run();
  const RunnerResult b = MissionRunner(options("sa", 25.0)).run();
  EXPECT_EQ(resultJson(a.info, a.metrics, 0.0), resultJson(b.info, b.metrics, 0.0));
  EXPECT_EQ(a.metrics.outcome, Outcome::TimedOut);
  EXPECT_GT(a.metrics.path_length_m, 1.0);  // it moved
  EXPECT_GT(a.metrics.frontier_decisions, 5);
  EXPECT_EQ(a.metrics.trajectory.size(), 26u);
  // Another start seed is another mission.
  RunnerOptions o = options("sa", 25.0);
  o.spawn_seed = 4;
  const RunnerResult c = MissionRunner(o).run();
  EXPECT_NE(c.info.start_x_m, a.info.start_x_m);
  EXPECT_NE(resultJson(a.info, a.metrics, 0.0), resultJson(c.info, c.metrics, 0.0));
}

TEST(MissionRunner, TraceHasEveryPlanningCycleAndChangesNothing) {
  const std::string path = testing::TempDir() + "go2_runner_trace.jsonl";
  RunnerOptions o = options("sa", 25.0);
  o.trace_path = path;
  const RunnerResult traced = MissionRunner(o).run();
  const RunnerResult plain = MissionRunner(options("sa", 25.0)).run();
  EXPECT_EQ(resultJson(traced.info, traced.metrics, 0.0),
            resultJson(plain.info, plain.metrics, 0.0));
  std::ifstream in(path);
  std::string line;
  int cycles = 0, controller = 0, drive = 0;
  std::set<std::string> states;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);  // every line is one JSON object
    ASSERT_TRUE(j.contains("t")) << line;
    if (j.contains("planner")) {
      ++cycles;
      EXPECT_TRUE(j.contains("candidates") && j["candidates"].is_array()) << line;
      EXPECT_TRUE(j.contains("switch") && j.contains("blocked")) << line;
    } else if (j.contains("drive")) {  // each second the controller drives
      ++drive;
      EXPECT_EQ(j["desired"].size(), 3u) << line;
      EXPECT_TRUE(j["factors"].contains("proximity") && j["factors"].contains("collision")) << line;
      EXPECT_EQ(j["pose"].size(), 3u) << line;
    } else if (!j.contains("collision")) {
      ASSERT_TRUE(j.contains("controller")) << line;
      EXPECT_EQ(j["pose"].size(), 3u) << line;
      states.insert(j["controller"].get<std::string>());
      ++controller;
    }
  }
  // One line per planning cycle (at 1 Hz: t = 1 .. 25 s); the supervisor judges each a
  // period late, so the last one is not among its decisions.
  EXPECT_EQ(cycles, 25);
  EXPECT_EQ(cycles, traced.metrics.frontier_decisions + 1);
  EXPECT_GE(controller, 2);
  EXPECT_GE(drive, 10);  // ACTIVE from the first plan (t = 1 s) for most of 25 s
  EXPECT_LE(drive, 25);
  EXPECT_TRUE(states.count("IDLE") && states.count("ACTIVE"));
  std::remove(path.c_str());
  o.trace_path = "/nonexistent/dir/trace.jsonl";
  EXPECT_NE(badInputMessage(o).find("--trace /nonexistent/dir/trace.jsonl"), std::string::npos)
      << badInputMessage(o);
}

TEST(MissionRunner, S1WithItsVictimCompletes) {
  const RunnerResult r = MissionRunner(options("sa", 400.0)).run();
  const auto j = withoutWallTime(r);
  EXPECT_EQ(r.metrics.outcome, Outcome::Completed) << j["reason"];
  EXPECT_EQ(r.metrics.victims_confirmed, 1);
  EXPECT_EQ(r.metrics.false_confirmations, 0);
  ASSERT_EQ(r.metrics.confirmations.size(), 1u);
  EXPECT_EQ(*r.metrics.confirmations[0].victim, "victim_lying_ne");
}

TEST(MissionRunner, S1IsExploredFully) {
  // S1 without its victim, so the mission ends only when the map is closed.
  YAML::Node s = YAML::LoadFile(s1());
  s.remove("victims");
  const std::string path = ::testing::TempDir() + "s1_no_victims.yaml";
  {
    std::ofstream out(path);
    out << s;
  }
  RunnerOptions o = options("nf", 900.0);
  o.scenario_path = path;
  const RunnerResult r = MissionRunner(o).run();
  const auto j = withoutWallTime(r);
  EXPECT_EQ(r.metrics.outcome, Outcome::Explored) << j["reason"];
  // S1 is 18 x 12 m = 216 m^2 inside its outer walls; the projected map knows it all.
  EXPECT_GT(r.explored_m2_final, 0.9 * 216.0);
  EXPECT_EQ(r.metrics.falls, 0);
  EXPECT_GT(r.metrics.path_length_m, 30.0);
}

TEST(MissionRunner, BadInputNamesTheProblem) {
  RunnerOptions o = options("xx", 10.0);
  EXPECT_NE(badInputMessage(o).find("--method 'xx'"), std::string::npos) << badInputMessage(o);
  o = options("go2_frontier/NoSuchScorer", 10.0);
  EXPECT_NE(badInputMessage(o).find("available: "), std::string::npos) << badInputMessage(o);
  o = options("sa", 10.0);
  o.scenario_path = "/nonexistent/s9.yaml";
  EXPECT_NE(badInputMessage(o).find("/nonexistent/s9.yaml"), std::string::npos)
      << badInputMessage(o);
  o = options("sa", 10.0);
  o.overrides = {"mapper/resolution=-1"};
  EXPECT_NE(badInputMessage(o).find("resolution"), std::string::npos) << badInputMessage(o);
  o = options("sa", 10.0);
  o.overrides = {"sim/lidar/rings=0"};
  EXPECT_NE(badInputMessage(o).find("lidar/rings"), std::string::npos) << badInputMessage(o);
  o = options("sa", 10.0);
  o.overrides = {"planner/planner_frequency=0.3"};
  EXPECT_NE(badInputMessage(o).find("planner_frequency"), std::string::npos) << badInputMessage(o);
  o = options("sa", 10.0);
  o.overrides = {"nosection/x=1"};
  EXPECT_NE(badInputMessage(o).find("nosection/x=1"), std::string::npos) << badInputMessage(o);
  o = options("sa", -5.0);
  EXPECT_NE(badInputMessage(o).find("--budget-s"), std::string::npos) << badInputMessage(o);
}

TEST(MissionRunner, ASetThatNoComponentReadsIsNamed) {
  // One real parameter of each section is accepted ...
  RunnerOptions o = options("sa", 10.0);
  o.overrides = {"sim/lidar/rings=16",
                 "mapper/resolution=0.1",
                 "planner/blocked_spot_on_timeout=true",
                 "planner/SituationAwareScorer/w_rescue=1.5",
                 "controller/regulate_by_lowest_factor=true",
                 "victims/tracker/gating_radius_m=1.0",
                 "supervisor/end_when_all_confirmed=false",
                 "runner/lockstep_period_s=0.02"};
  EXPECT_EQ(badInputMessage(o), "");
  // ... a misspelt one, in any section, stops the run before it starts, named (a scorer's
  // weights have the scorer's own check: "parameters not used by ...").
  for (const char* typo :
       {"controller/regulate_by_lowest=true", "planner/blocked_spots_on_timeout=1",
        "supervisor/end_when_all_confirm=false", "sim/lidar/ring=16"}) {
    o.overrides = {typo};
    const std::string msg = badInputMessage(o);
    EXPECT_NE(msg.find(std::string("--set '") + typo + "': no component reads"), std::string::npos)
        << typo << ": " << msg;
  }
}

TEST(MissionRunner, MethodsMapToTheScorerPlugins) {
  EXPECT_EQ(scorerForMethod("sa"), "go2_frontier/SituationAwareScorer");
  EXPECT_EQ(scorerForMethod("ig"), "go2_frontier/InformationGainScorer");
  EXPECT_EQ(scorerForMethod("nf"), "go2_frontier/NearestFrontierScorer");
  EXPECT_EQ(scorerForMethod("ra"), "go2_frontier/RiskAwareScorer");
  EXPECT_EQ(scorerForMethod("my_pkg/MyScorer"), "my_pkg/MyScorer");
  EXPECT_THROW(scorerForMethod("SA"), BadInput);
}

#ifdef GO2_MISSION_RUNNER_EXE
namespace {

int runCli(const std::string& args, std::string* err) {
  const std::string log = ::testing::TempDir() + "mission_runner_cli.log";
  const std::string cmd = std::string(GO2_MISSION_RUNNER_EXE) + " " + args + " 2>" + log;
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::getline(in, *err);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(MissionRunnerCli, ExitCodesAndNothingWrittenOnBadInput) {
  const std::string out = ::testing::TempDir() + "cli_result.json";
  std::remove(out.c_str());
  std::string err;
  EXPECT_EQ(runCli("--scenario " + s1() + " --method zz --out " + out, &err), 2);
  EXPECT_NE(err.find("--method 'zz'"), std::string::npos) << err;
  EXPECT_EQ(
      runCli("--scenario " + s1() + " --out " + out + " --set planner/robot_radius_m=-1", &err), 2);
  EXPECT_NE(err.find("robot_radius_m"), std::string::npos) << err;
  EXPECT_EQ(runCli("--scenario " + s1() + " --out " + out + " --bogus", &err), 2);
  EXPECT_EQ(runCli("--scenario " + s1(), &err), 2);  // no --out
  EXPECT_NE(err.find("--out"), std::string::npos) << err;
  EXPECT_FALSE(std::ifstream(out).good());  // nothing written
  EXPECT_EQ(runCli("--scenario " + s1() +
                       " --method nf --seed 2 --spawn-seed 5 --budget-s 3 --out " + out,
                   &err),
            0)
      << err;
  std::ifstream in(out);
  ASSERT_TRUE(in.good());
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["outcome"], "TIMED_OUT");
  EXPECT_EQ(j["spawn_seed"], 5);
  EXPECT_EQ(j["seed"], 2);
  EXPECT_EQ(j["runner"], "inprocess");
}
#endif
