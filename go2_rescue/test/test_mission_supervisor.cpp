// gtest of the ROS-free MissionSupervisor: every outcome rule and its order,
// victim matching, false confirmations, the counters and samples, and the
// atomic result writer.
#include <go2_params/yaml_param_source.h>
#include <go2_rescue/mission_supervisor.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace go2_rescue;

namespace {

// One planning cycle that ends with a goal at (gx, 0).
void plannerCycle(MissionSupervisor& s, double t, double gx, bool changed) {
  PlannerReport p;
  p.has_goal = true;
  p.goal_changed = changed;
  p.goal_x_m = gx;
  s.onPlannerCycle(t, p);
}

constexpr double kDt = 0.02;

std::vector<GroundTruthVictim> twoVictims() {
  return {{"lying_a", 2.0, 3.0}, {"sitting_b", 10.0, -1.0}};
}

// Drives a supervisor with healthy components: every component reports every
// period, the robot walks +x at 0.5 m/s.
struct Harness {
  explicit Harness(SupervisorConfig c = SupervisorConfig(),
                   std::vector<GroundTruthVictim> v = twoVictims())
      : sup(c, std::move(v)) {}

  // Runs periods k0..k1-1 (t = k * dt); returns true if the mission ended.
  bool run(int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      const double t = k * kDt;
      last_t = t;
      if (planner_alive && k % 50 == 0) {
        PlannerReport p;
        p.exploration_finished = exploration_finished;
        p.has_goal = !exploration_finished;
        p.goal_x_m = 5.0;
        sup.onPlannerCycle(t, p);
      }
      if (controller_alive)
        sup.onControllerStatus(t, controller);
      if (victims_alive && k % 5 == 0)
        sup.onVictimTracks(t, tracks);
      sup.onSimStatus(t, sim);
      sup.onMapAreas(t, 10.0 + t, 2.0 + 0.5 * t);
      if (sup.step(t, x0 + speed * t, 0.0, 0.0))
        return true;
    }
    return false;
  }

  MissionSupervisor sup;
  double last_t = 0.0;
  double x0 = 0.0, speed = 0.5;
  bool planner_alive = true, controller_alive = true, victims_alive = true;
  bool exploration_finished = false;
  ControllerReport controller{ControllerState::Active, 1};
  std::vector<TrackReport> tracks;
  SimReport sim;
};

int periods(double s) {
  return int(std::lround(s / kDt));
}

}  // namespace

TEST(MissionSupervisor, CompletedWhenEveryVictimConfirmedWithinOneMetre) {
  Harness h;
  EXPECT_FALSE(h.run(0, periods(20)));
  h.tracks = {{7, TrackState::Confirmed, 2.5, 3.5}};  // 0.71 m from lying_a
  EXPECT_FALSE(h.run(periods(20), periods(30)));
  EXPECT_EQ(h.sup.status().victims_confirmed, 1);
  h.tracks.push_back({9, TrackState::Tentative, 10.0, -1.0});
  EXPECT_FALSE(h.run(periods(30), periods(40)));
  h.tracks.back().state = TrackState::Confirmed;
  EXPECT_TRUE(h.run(periods(40), periods(60)));
  const MissionMetrics m = h.sup.metrics();
  EXPECT_EQ(m.outcome, Outcome::Completed);
  EXPECT_EQ(m.reason, "all 2 victims confirmed");
  EXPECT_EQ(m.victims_confirmed, 2);
  EXPECT_EQ(m.false_confirmations, 0);
  ASSERT_TRUE(m.first_victim_time_s.has_value());
  EXPECT_NEAR(*m.first_victim_time_s, 20.0, 1e-9);
  EXPECT_NEAR(m.mission_time_s, 40.0, 1e-9);  // the last needed confirmation
  ASSERT_EQ(m.confirmations.size(), 2u);
  EXPECT_EQ(m.confirmations[0].track_id, 7);
  EXPECT_EQ(*m.confirmations[0].victim, "lying_a");
  EXPECT_EQ(*m.confirmations[1].victim, "sitting_b");
}

TEST(MissionSupervisor, AllConfirmedNeedNotEndTheMission) {
  SupervisorConfig c;
  c.end_when_all_confirmed = false;
  c.budget_s = 20.0;
  Harness h(c);
  h.tracks = {{1, TrackState::Confirmed, 2, 3}, {2, TrackState::Confirmed, 10, -1}};
  EXPECT_FALSE(h.run(0, periods(19)));
  EXPECT_EQ(h.sup.metrics().victims_confirmed, 2);
  EXPECT_TRUE(h.run(periods(19), periods(21)));
  EXPECT_EQ(h.sup.metrics().outcome, Outcome::TimedOut);
}

TEST(MissionSupervisor, TrackFartherThanOneMetreIsAFalseConfirmation) {
  Harness h;
  h.tracks = {{1, TrackState::Confirmed, 3.1, 3.0},    // 1.1 m from lying_a
              {2, TrackState::Confirmed, 50.0, 50.0},  // nowhere near
              {3, TrackState::Rejected, 2.0, 3.0}};    // rejected: not a confirmation
  EXPECT_FALSE(h.run(0, periods(30)));
  MissionMetrics m = h.sup.metrics();
  EXPECT_EQ(m.victims_confirmed, 0);
  EXPECT_EQ(m.false_confirmations, 2);
  ASSERT_EQ(m.confirmations.size(), 2u);
  EXPECT_FALSE(m.confirmations[0].victim.has_value());
  EXPECT_FALSE(m.first_victim_time_s.has_value());
  // A track reported CONFIRMED again is not counted twice.
  EXPECT_FALSE(h.run(periods(30), periods(40)));
  EXPECT_EQ(h.sup.metrics().false_confirmations, 2);
}

TEST(MissionSupervisor, TwoTracksOnOneVictimCountOnceAndAreNotFalse) {
  Harness h;
  h.tracks = {{4, TrackState::Confirmed, 2.2, 3.0}, {5, TrackState::Confirmed, 1.8, 3.1}};
  EXPECT_FALSE(h.run(0, periods(5)));
  const MissionMetrics m = h.sup.metrics();
  EXPECT_EQ(m.victims_confirmed, 1);
  EXPECT_EQ(m.false_confirmations, 0);
  EXPECT_EQ(m.confirmations.size(), 2u);
}

TEST(MissionSupervisor, TrackMatchesTheNearestVictim) {
  Harness h(SupervisorConfig(), {{"a", 0.0, 0.0}, {"b", 1.2, 0.0}});
  h.tracks = {{1, TrackState::Confirmed, 0.8, 0.0}};  // within 1 m of both, nearer to b
  h.run(0, periods(2));
  const MissionMetrics m = h.sup.metrics();
  ASSERT_EQ(m.confirmations.size(), 1u);
  EXPECT_EQ(*m.confirmations[0].victim, "b");
  EXPECT_EQ(m.victims_confirmed, 1);
}

TEST(MissionSupervisor, TimedOutAtTheBudget) {
  SupervisorConfig c;
  c.budget_s = 30.0;
  Harness h(c);
  EXPECT_FALSE(h.run(0, periods(30)));
  EXPECT_TRUE(h.run(periods(30), periods(31)));
  const MissionMetrics m = h.sup.metrics();
  EXPECT_EQ(m.outcome, Outcome::TimedOut);
  EXPECT_EQ(m.reason, "budget 30 s used up");
  EXPECT_NEAR(m.mission_time_s, 30.0, 1e-9);
}

TEST(MissionSupervisor, ExploredAfterFinishedForConfirmTime) {
  Harness h;
  EXPECT_FALSE(h.run(0, periods(10)));
  h.exploration_finished = true;
  EXPECT_FALSE(h.run(periods(10), periods(14.9)));
  EXPECT_TRUE(h.run(periods(14.9), periods(20)));
  const MissionMetrics m = h.sup.metrics();
  EXPECT_EQ(m.outcome, Outcome::Explored);
  EXPECT_NEAR(m.mission_time_s, 15.0, 1e-9);
  EXPECT_EQ(m.reason, "exploration finished with 0 of 2 victims confirmed");
}

TEST(MissionSupervisor, ExplorationFinishedThatFlickersDoesNotEnd) {
  Harness h;
  for (int i = 0; i < 10; ++i) {
    h.exploration_finished = (i % 2) == 0;
    EXPECT_FALSE(h.run(periods(4 * i), periods(4 * i + 4)));
  }
}

TEST(MissionSupervisor, SilentPlannerFailsAndIsNamed) {
  Harness h;
  EXPECT_FALSE(h.run(0, periods(5)));
  h.planner_alive = false;  // last cycle at t = 4
  EXPECT_FALSE(h.run(periods(5), periods(13.9)));
  EXPECT_TRUE(h.run(periods(13.9), periods(20)));
  const MissionMetrics m = h.sup.metrics();
  EXPECT_EQ(m.outcome, Outcome::Failed);
  EXPECT_EQ(m.reason, "planner silent for 10 s");
  EXPECT_NEAR(m.mission_time_s, 14.0, 1e-9);
}

TEST(MissionSupervisor, ComponentThatNeverSpeaksFailsFromTheStart) {
  Harness h;
  h.victims_alive = false;
  EXPECT_TRUE(h.run(0, periods(11)));
  EXPECT_EQ(h.sup.metrics().reason, "victims silent for 10 s");
  EXPECT_NEAR(h.sup.metrics().mission_time_s, 10.0, 1e-9);
}

TEST(MissionSupervisor, UnwatchedComponentMaySleep) {
  SupervisorConfig c;
  c.watched = {"planner", "controller"};
  Harness h(c);
  h.victims_alive = false;
  EXPECT_FALSE(h.run(0, periods(30)));
}

TEST(MissionSupervisor, FallWithoutRecoveryFails) {
  Harness h;
  EXPECT_FALSE(h.run(0, periods(3)));
  h.sim.fallen = true;
  h.sim.fall_count = 1;
  h.sim.fallen_without_recovery = true;
  EXPECT_TRUE(h.run(periods(3), periods(4)));
  EXPECT_EQ(h.sup.metrics().outcome, Outcome::Failed);
  EXPECT_EQ(h.sup.metrics().reason, "fell without recovery");
  EXPECT_EQ(h.sup.metrics().falls, 1);
}

TEST(MissionSupervisor, FallRecoveredInTimeIsOnlyCounted) {
  Harness h;
  h.sim.fallen = true;
  h.sim.fall_count = 1;
  EXPECT_FALSE(h.run(0, periods(5)));
  h.sim.fallen = false;
  EXPECT_FALSE(h.run(periods(5), periods(30)));
  EXPECT_EQ(h.sup.metrics().falls, 1);
  // Fallen for longer than fall_timeout_s counts as no recovery.
  h.sim.fallen = true;
  h.sim.fall_count = 2;
  EXPECT_FALSE(h.run(periods(30), periods(39.9)));
  EXPECT_TRUE(h.run(periods(39.9), periods(41)));
  EXPECT_EQ(h.sup.metrics().reason, "fallen for 10 s without recovery");
  EXPECT_EQ(h.sup.metrics().falls, 2);
}

TEST(MissionSupervisor, LockstepErrorFails) {
  Harness h;
  h.sim.lockstep_error = "consumer 'mapper' did not ack step 12";
  EXPECT_TRUE(h.run(0, 1));
  EXPECT_EQ(h.sup.metrics().reason, "lockstep error: consumer 'mapper' did not ack step 12");
}

TEST(MissionSupervisor, RuleOrderCompletedBeforeFailedBeforeExploredBeforeTimedOut) {
  SupervisorConfig c;
  c.budget_s = 10.0;
  c.explored_confirm_s = 1.0;
  {  // everything at once: COMPLETED wins
    Harness h(c);
    h.exploration_finished = true;
    h.sim.fallen = h.sim.fallen_without_recovery = true;
    h.tracks = {{1, TrackState::Confirmed, 2, 3}, {2, TrackState::Confirmed, 10, -1}};
    EXPECT_TRUE(h.run(0, periods(20)));
    EXPECT_EQ(h.sup.metrics().outcome, Outcome::Completed);
  }
  {  // failed before explored: both apply at t = 1
    Harness h(c);
    h.exploration_finished = true;
    EXPECT_FALSE(h.run(0, periods(1)));
    h.sim.fallen = h.sim.fallen_without_recovery = true;
    EXPECT_TRUE(h.run(periods(1), periods(20)));
    EXPECT_EQ(h.sup.metrics().outcome, Outcome::Failed);
    EXPECT_NEAR(h.sup.metrics().mission_time_s, 1.0, 1e-9);
  }
  {  // explored and the budget on the same period: EXPLORED
    Harness h(c);
    EXPECT_FALSE(h.run(0, periods(9)));
    h.exploration_finished = true;  // cycle at t = 9, confirmed at t = 10 = budget
    EXPECT_TRUE(h.run(periods(9), periods(20)));
    EXPECT_EQ(h.sup.metrics().outcome, Outcome::Explored);
    EXPECT_NEAR(h.sup.metrics().mission_time_s, 10.0, 1e-9);
  }
  {  // a silent planner and the budget on the same period: FAILED
    SupervisorConfig c2 = c;
    c2.silence_timeout_s = 10.0;
    Harness h(c2);
    h.planner_alive = false;
    EXPECT_TRUE(h.run(0, periods(20)));
    EXPECT_EQ(h.sup.metrics().outcome, Outcome::Failed);
  }
}

TEST(MissionSupervisor, EndedMissionIgnoresLaterReports) {
  SupervisorConfig c;
  c.budget_s = 2.0;
  Harness h(c);
  EXPECT_TRUE(h.run(0, periods(3)));
  const MissionMetrics before = h.sup.metrics();
  h.tracks = {{1, TrackState::Confirmed, 2, 3}};
  h.run(periods(3), periods(4));
  EXPECT_EQ(h.sup.metrics().victims_confirmed, 0);
  EXPECT_EQ(h.sup.metrics().trajectory.size(), before.trajectory.size());
  EXPECT_EQ(h.sup.metrics().outcome, Outcome::TimedOut);
}

TEST(MissionSupervisor, TrajectoryCurvesAndPathLengthAtOneHertz) {
  SupervisorConfig c;
  c.budget_s = 10.0;
  Harness h(c);
  h.tracks = {{1, TrackState::Confirmed, 2, 3}};
  EXPECT_TRUE(h.run(0, periods(11)));
  const MissionMetrics m = h.sup.metrics();
  ASSERT_EQ(m.trajectory.size(), 11u);  // t = 0, 1, ..., 10
  for (std::size_t i = 0; i < m.trajectory.size(); ++i) {
    EXPECT_NEAR(m.trajectory[i][0], double(i), 1e-6);
    EXPECT_NEAR(m.trajectory[i][1], 0.5 * double(i), 1e-4);
  }
  EXPECT_NEAR(m.path_length_m, 5.0, 1e-9);
  ASSERT_EQ(m.curves.t_s.size(), 11u);
  EXPECT_NEAR(m.curves.path_m.back(), 5.0, 1e-4);
  EXPECT_NEAR(m.curves.explored_m2[3], 13.0, 1e-4);
  EXPECT_NEAR(m.curves.covered_m2[4], 4.0, 1e-4);
  EXPECT_EQ(m.curves.victims.front(), 1.0);  // confirmed in the report of t = 0
  for (std::size_t i = 1; i < m.curves.path_m.size(); ++i) {
    EXPECT_GE(m.curves.path_m[i], m.curves.path_m[i - 1]);
    EXPECT_GE(m.curves.victims[i], m.curves.victims[i - 1]);
  }
}

TEST(MissionSupervisor, ControllerAbortsRecoveriesAndStandstill) {
  Harness h;
  h.speed = 0.0;  // standing still with an ACTIVE goal
  EXPECT_FALSE(h.run(0, periods(5.02)));
  EXPECT_NEAR(h.sup.metrics().standstill_s, 5.0, 1e-9);
  EXPECT_NEAR(h.sup.metrics().stalled_s, 5.0, 1e-9);
  h.controller = {ControllerState::Aborted, 1};
  h.run(periods(5.02), periods(6));
  h.controller = {ControllerState::Aborted, 2};  // a second plan aborted
  h.run(periods(6), periods(7));
  h.controller = {ControllerState::Recovering, 3};
  h.run(periods(7), periods(8));
  h.controller = {ControllerState::Active, 3};
  h.run(periods(8), periods(9));
  h.controller = {ControllerState::Recovering, 3};
  h.run(periods(9), periods(10));
  const MissionMetrics m = h.sup.metrics();
  EXPECT_EQ(m.aborted_goals, 2);
  EXPECT_EQ(m.recoveries, 2);
  // A goal in force (ACTIVE or RECOVERING) from 7 s on: the samples 7-8 (RECOVERING, then
  // ACTIVE) and 8-9 s count (the run ends before the one at 10 s); the aborted seconds 5-7
  // do not. Only the first 5 s were ACTIVE throughout.
  EXPECT_NEAR(m.standstill_s, 7.0, 1e-9);
  EXPECT_NEAR(m.standstill_active_s, 5.0, 1e-9);
  EXPECT_NEAR(m.stalled_s, 7.0, 1e-9);
}

TEST(MissionSupervisor, CreepingAndTurningInPlaceAreStandstillButNotStalled) {
  Harness h;
  h.speed = 0.05;  // creeping: < 0.1 m per second, > 0.02 m
  EXPECT_FALSE(h.run(0, periods(4.02)));
  EXPECT_NEAR(h.sup.metrics().standstill_s, 4.0, 1e-9);
  EXPECT_NEAR(h.sup.metrics().stalled_s, 0.0, 1e-9);
  // Turning in place at 0.5 rad/s.
  MissionSupervisor s(SupervisorConfig(), {});
  for (int k = 0; k <= periods(3.0); ++k) {
    const double t = k * kDt;
    s.onControllerStatus(t, {ControllerState::Active, 1});
    s.step(t, 1.0, 2.0, std::remainder(0.5 * t + 3.0, 2.0 * M_PI));  // across +-pi too
  }
  EXPECT_NEAR(s.metrics().standstill_s, 3.0, 1e-9);
  EXPECT_NEAR(s.metrics().stalled_s, 0.0, 1e-9);
}

TEST(MissionSupervisor, GoalSwitchesAndFlipFlops) {
  MissionSupervisor s(SupervisorConfig(), {});
  auto cycle = [&](double t, double gx, bool changed) { plannerCycle(s, t, gx, changed); };
  cycle(0, 1.0, true);   // first goal: a decision, not a switch
  cycle(1, 1.0, false);  // kept
  cycle(2, 5.0, true);   // switch A -> B
  cycle(3, 1.05, true);  // back to A within 5 decisions: flip-flop
  cycle(4, 5.0, true);   // back to B: flip-flop
  for (int i = 5; i < 12; ++i)
    cycle(i, 9.0, i == 5);  // switch to C, then kept for 6 decisions
  cycle(12, 5.0, true);     // B was abandoned 7 decisions ago: not a flip-flop
  const MissionMetrics m = s.metrics();
  EXPECT_EQ(m.frontier_decisions, 13);
  EXPECT_EQ(m.goal_switches, 5);
  EXPECT_EQ(m.flip_flops, 2);
}

TEST(MissionSupervisor, AGoalThatMovesFarWithoutAReportedSwitchIsASwitch) {
  // hard:21 nf (2026-12-23): a neighbour frontier 0.76 m away took the goal without the
  // planner reporting a switch, and lost it 2 s later: an A-B-A-B by position.
  MissionSupervisor s(SupervisorConfig(), {});
  auto cycle = [&](double t, double gx, bool changed) { plannerCycle(s, t, gx, changed); };
  cycle(0, 1.0, true);
  cycle(1, 1.3, false);   // within same_goal_radius_m (0.5): the same goal
  cycle(2, 2.06, false);  // 0.76 m: a switch, unreported
  cycle(3, 1.3, false);   // back: a flip-flop
  cycle(4, 2.06, false);  // and again
  const MissionMetrics m = s.metrics();
  EXPECT_EQ(m.goal_switches, 3);
  EXPECT_EQ(m.flip_flops, 2);
}

TEST(MissionSupervisor, BadConfigNamesTheField) {
  SupervisorConfig c;
  c.silence_timeout_s = -1.0;
  try {
    MissionSupervisor s(c, {});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("silence_timeout_s"), std::string::npos) << e.what();
  }
  c = SupervisorConfig();
  c.watched = {"planer"};
  EXPECT_THROW(MissionSupervisor(c, {}), std::invalid_argument);
}

TEST(MissionSupervisor, ReadsItsConfigFromYaml) {
  go2_params::YamlParamSource y(
      YAML::Load("supervisor: {silence_timeout_s: 4.5, explored_confirm_s: 2}"), "mission.yaml");
  const SupervisorConfig c = readSupervisorConfig(y);
  EXPECT_DOUBLE_EQ(c.silence_timeout_s, 4.5);
  EXPECT_DOUBLE_EQ(c.explored_confirm_s, 2.0);
  go2_params::YamlParamSource bad(YAML::Load("supervisor: {match_radius_m: 0}"), "mission.yaml");
  try {
    readSupervisorConfig(bad);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("supervisor/match_radius_m"), std::string::npos)
        << e.what();
  }
}

// ---------------------------------------------------------------- result file

namespace {

MissionInfo sampleInfo() {
  MissionInfo i;
  i.scenario = "s1";
  i.scenario_file = "/tmp/s1.yaml";
  i.scenario_sha1 = sha1Hex("abc");
  i.method = "sa";
  i.scorer = "go2_frontier/SituationAwareScorer";
  i.seed = 3;
  i.spawn_seed = 4;
  i.start_x_m = 1.5;
  i.budget_s = 30.0;
  i.scorer_weights = {{"w_info", 1.0}, {"w_rescue", 2.0}};
  i.overrides = {"planner/planner_frequency=2"};
  return i;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(ResultFile, Sha1KnownVectors) {
  EXPECT_EQ(sha1Hex(""), "da39a3ee5e6b4b0d3255bfef95601890afd80709");
  EXPECT_EQ(sha1Hex("abc"), "a9993e364706816aba3e25717850c26c9cd0d89d");
  EXPECT_EQ(sha1Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "84983e441c3bd26ebaae4aa1f95129e5e54670f1");
  EXPECT_EQ(sha1Hex(std::string(1000000, 'a')), "34aa973cd4c4daa4f61eeb2bdbad27316534016f");
}

TEST(ResultFile, HoldsEveryKeyOfTheFormat) {
  SupervisorConfig c;
  c.budget_s = 30.0;
  Harness h(c);
  h.tracks = {{1, TrackState::Confirmed, 2, 3}, {2, TrackState::Confirmed, 40, 40}};
  EXPECT_TRUE(h.run(0, periods(31)));
  const auto j = nlohmann::json::parse(resultJson(sampleInfo(), h.sup.metrics(), 1.25));
  for (const char* key : {"schema",
                          "complete",
                          "scenario",
                          "scenario_file",
                          "scenario_sha1",
                          "method",
                          "scorer",
                          "seed",
                          "spawn_seed",
                          "start_pose",
                          "runner",
                          "outcome",
                          "reason",
                          "budget_s",
                          "victims_total",
                          "victims_confirmed",
                          "false_confirmations",
                          "first_victim_time_s",
                          "mission_time_s",
                          "path_length_m",
                          "falls",
                          "collisions",
                          "recoveries",
                          "aborted_goals",
                          "frontier_decisions",
                          "goal_switches",
                          "flip_flops",
                          "standstill_s",
                          "standstill_active_s",
                          "stalled_s",
                          "trajectory",
                          "confirmations",
                          "curves",
                          "sim_time_s",
                          "wall_time_s",
                          "sim_mode",
                          "study_valid",
                          "version",
                          "host",
                          "params"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["schema"], "go2_rescue/mission_result/1");
  EXPECT_EQ(j["outcome"], "TIMED_OUT");
  EXPECT_EQ(j["victims_confirmed"], 1);
  EXPECT_EQ(j["false_confirmations"], 1);
  EXPECT_EQ(j["confirmations"][1]["victim"], nullptr);
  EXPECT_EQ(j["confirmations"][0]["victim"], "lying_a");
  EXPECT_EQ(j["trajectory"].size(), 31u);
  EXPECT_EQ(j["curves"]["explored_m2"].size(), 31u);
  EXPECT_EQ(j["study_valid"], true);
  EXPECT_EQ(j["params"]["weights"]["w_rescue"], 2.0);
  EXPECT_EQ(j["start_pose"]["x"], 1.5);
  EXPECT_EQ(j["wall_time_s"], 1.25);
}

TEST(ResultFile, NoVictimYetWritesNull) {
  MissionSupervisor s(SupervisorConfig(), twoVictims());
  const auto j = nlohmann::json::parse(resultJson(sampleInfo(), s.metrics(), 0.0));
  EXPECT_TRUE(j["first_victim_time_s"].is_null());
}

TEST(ResultFile, StudyInvalidWithRigidBaseOrFaults) {
  MissionInfo i = sampleInfo();
  i.sim_mode.rigid_base = true;
  auto j = nlohmann::json::parse(resultJson(i, MissionMetrics(), 0.0));
  EXPECT_EQ(j["study_valid"], false);
  i = sampleInfo();
  i.sim_mode.faults = true;
  j = nlohmann::json::parse(resultJson(i, MissionMetrics(), 0.0));
  EXPECT_EQ(j["study_valid"], false);
}

TEST(ResultFile, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("go2_result_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "result.json").string();
  {
    std::ofstream old(path);
    old << "{\"old\": true}";
  }
  MissionSupervisor s(SupervisorConfig(), twoVictims());
  writeResultJson(path, sampleInfo(), s.metrics(), 2.0);
  EXPECT_EQ(readAll(path), resultJson(sampleInfo(), s.metrics(), 2.0));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);  // no temporary left behind
  // A folder that does not exist: an error naming the path, nothing written.
  const std::string bad = (dir / "missing" / "r.json").string();
  try {
    writeResultJson(bad, sampleInfo(), s.metrics(), 2.0);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(bad));
  fs::remove_all(dir);
}

TEST(ResultFile, SameMetricsSameBytes) {
  Harness a, b;
  a.tracks = b.tracks = {{1, TrackState::Confirmed, 2, 3}};
  a.run(0, periods(12));
  b.run(0, periods(12));
  EXPECT_EQ(resultJson(sampleInfo(), a.sup.metrics(), 0.0),
            resultJson(sampleInfo(), b.sup.metrics(), 0.0));
}

TEST(ResultFile, Areas) {
  const std::vector<std::int8_t> grid = {-1, 0, 100, 50, -1, 0};
  EXPECT_NEAR(knownAreaM2(grid.data(), grid.size(), 0.1), 0.04, 1e-12);
  EXPECT_NEAR(cameraCoveredAreaM2(grid.data(), grid.size(), 0.1), 0.03, 1e-12);
}

TEST(ResultFile, VersionIsSomething) {
  EXPECT_FALSE(codeVersion().empty());
}
