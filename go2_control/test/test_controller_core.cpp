// The controller core on a kinematic robot (the commanded twist integrated exactly):
// lookahead, speed regulation, collision stop, terrain, stuck detection, the recovery
// ladder, every state transition, plan ids, bad inputs, determinism.
#include "go2_control/controller.h"
#include "go2_control/path_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>

using namespace go2_control;

namespace {

constexpr double kDt = 0.02;

std::shared_ptr<Plan> straightPlan(double x0, double y0, double x1, double y1,
                                   std::int64_t stamp_ns, double spacing = 0.1) {
  auto p = std::make_shared<Plan>();
  p->stamp_ns = stamp_ns;
  p->seq = static_cast<std::uint32_t>(stamp_ns / 1000);
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
  for (int i = 0; i <= n; ++i) {
    p->poses.push_back(
        {x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n, std::atan2(y1 - y0, x1 - x0)});
  }
  return p;
}

// A kinematic Go2: follows the command exactly; obstacles are map points seen by a
// perfect 360-degree "lidar" at base height, one scan every 0.1 s.
struct Harness {
  explicit Harness(const ControllerConfig& c = ControllerConfig()) : ctl(c) {}

  ControllerOutput step() {
    ControllerInput in;
    in.time_s = t;
    in.pose = pose;
    in.velocity = vel;
    if (std::llround(t / kDt) % 5 == 0) {
      auto s = std::make_shared<ObstacleScan>();
      s->stamp_ns = std::llround(t * 1e9);
      s->base_pose = pose;
      const double c = std::cos(pose.yaw_rad), sn = std::sin(pose.yaw_rad);
      for (const auto& w : world) {
        const double dx = w.x() - pose.x_m, dy = w.y() - pose.y_m;
        s->points.push_back({static_cast<float>(c * dx + sn * dy),
                             static_cast<float>(-sn * dx + c * dy), 0.0f, 0.8f});
      }
      scan = s;
    }
    in.scan = scan;
    in.plan = plan;
    in.terrain = terrain;
    in.occupancy = occupancy;
    const ControllerOutput out = ctl.update(in);
    // Integrate the command in the base frame.
    const Twist2D& u = out.cmd;
    const double c = std::cos(pose.yaw_rad), sn = std::sin(pose.yaw_rad);
    pose.x_m += (c * u.vx_mps - sn * u.vy_mps) * kDt;
    pose.y_m += (sn * u.vx_mps + c * u.vy_mps) * kDt;
    pose.yaw_rad = std::remainder(pose.yaw_rad + u.wz_radps * kDt, 2.0 * M_PI);
    vel = u;
    t += kDt;
    last = out;
    return out;
  }
  // Steps until `done` or `max_s`; returns true if done.
  bool runUntil(const std::function<bool(const ControllerOutput&)>& done, double max_s) {
    const double end = t + max_s;
    while (t < end) {
      if (done(step())) {
        return true;
      }
    }
    return false;
  }
  void addWall(double x0, double y0, double x1, double y1, double spacing = 0.03) {
    const double len = std::hypot(x1 - x0, y1 - y0);
    const int n = std::max(1, static_cast<int>(len / spacing));
    for (int i = 0; i <= n; ++i) {
      world.emplace_back(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n);
    }
  }

  Controller ctl;
  double t = 0.0;
  Pose2D pose;
  Twist2D vel;
  std::vector<Eigen::Vector2d> world;
  std::shared_ptr<const ObstacleScan> scan;
  std::shared_ptr<const Plan> plan;
  std::shared_ptr<const Grid2D> terrain, occupancy;
  ControllerOutput last;
};

bool stateIs(const ControllerOutput& o, ControllerState s) {
  return o.status.state == s;
}

// One update from rest at `pose` with `plan` (+ optional obstacle points): the
// regulated command before the acceleration limits.
ControllerOutput firstUpdate(const std::shared_ptr<Plan>& plan, const Pose2D& pose,
                             const std::vector<Eigen::Vector2d>& obstacles = {},
                             std::shared_ptr<Grid2D> terrain = nullptr,
                             const ControllerConfig& c = ControllerConfig(), double speed = 0.5) {
  Controller ctl(c);
  ControllerInput in;
  in.pose = pose;
  in.velocity.vx_mps = speed;
  in.plan = plan;
  in.terrain = terrain;
  auto s = std::make_shared<ObstacleScan>();
  s->base_pose = pose;
  for (const auto& w : obstacles) {
    const double cy = std::cos(pose.yaw_rad), sy = std::sin(pose.yaw_rad);
    const double dx = w.x() - pose.x_m, dy = w.y() - pose.y_m;
    s->points.push_back({static_cast<float>(cy * dx + sy * dy),
                         static_cast<float>(-sy * dx + cy * dy), 0.0f, 1.0f});
  }
  in.scan = s;
  return ctl.update(in);
}

// A free grid of width x height cells of 0.1 m with its origin at (x0, y0).
std::shared_ptr<Grid2D> freeGrid(double x0, double y0, int width, int height) {
  auto grid = std::make_shared<Grid2D>();
  grid->origin_x_m = x0;
  grid->origin_y_m = y0;
  grid->resolution_m = 0.1;
  grid->width = width;
  grid->height = height;
  grid->data.assign(std::size_t(width) * std::size_t(height), 0);
  return grid;
}

// Every cell of column `x` of the grid set to `value`.
void setColumn(Grid2D& grid, int x, int value) {
  for (int iy = 0; iy < grid.height; ++iy)
    grid.data[std::size_t(iy * grid.width + x)] = static_cast<std::int8_t>(value);
}

}  // namespace

// ---------------------------------------------------------------- path geometry
TEST(PathGeometry, LookaheadPointIsOnThePathAtTheLookaheadDistance) {
  PathGeometry g({{0, 0}, {1, 0}, {2, 0}, {2, 2}});
  const Eigen::Vector2d robot(0.5, 0.1);
  const PathProjection pr = g.project(robot, 0, -1.0);
  EXPECT_NEAR(pr.arc_m, 0.5, 1e-9);
  EXPECT_NEAR(pr.cross_track_m, 0.1, 1e-9);  // left of the path
  const Eigen::Vector2d la = g.lookahead(robot, pr, 1.0);
  EXPECT_NEAR((la - robot).norm(), 1.0, 1e-9);
  EXPECT_NEAR(la.y(), 0.0, 1e-9);
  EXPECT_GT(la.x(), 1.4);
  // Around the corner: on the second leg.
  const Eigen::Vector2d la2 =
      g.lookahead(Eigen::Vector2d(1.8, 0.0), g.project({1.8, 0.0}, 0, -1), 1.0);
  EXPECT_NEAR(la2.x(), 2.0, 1e-9);
  EXPECT_NEAR((la2 - Eigen::Vector2d(1.8, 0)).norm(), 1.0, 1e-9);
  // Near the end: the goal.
  const Eigen::Vector2d la3 =
      g.lookahead(Eigen::Vector2d(2.0, 1.5), g.project({2.0, 1.5}, 0, -1), 1.0);
  EXPECT_NEAR((la3 - Eigen::Vector2d(2, 2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(g.length(), 4.0, 1e-12);
}

TEST(PathGeometry, LookaheadIsFiniteWhenTheProjectionIsACornerFarFromTheRobot) {
  // S2 nf spawn 1: a back-off left the robot 0.65 m off the path outside a corner; its
  // projection was the corner itself (the end of the first leg, as near as the start of
  // the second), the corner farther than the lookahead distance, and the circle equation
  // of the zero-length rest of the first leg gave 0 / 0: a NaN lookahead point, a NaN turn
  // rate, kept by the rate limiter for the remaining 400 s of the mission.
  PathGeometry g({{0, 0}, {1, 0}, {1, 1}});
  const Eigen::Vector2d robot(1.6, -0.6);  // outside the corner, 0.85 m from it
  const PathProjection pr = g.project(robot, 0, -1.0);
  ASSERT_EQ(pr.segment, 0);
  ASSERT_NEAR((pr.point - Eigen::Vector2d(1, 0)).norm(), 0.0, 1e-12);
  const Eigen::Vector2d la = g.lookahead(robot, pr, 0.5);
  ASSERT_TRUE(la.allFinite()) << la.transpose();
  EXPECT_NEAR(la.x(), 1.0, 1e-9);  // on the second leg (its end: the circle misses the path)
}

TEST(PathGeometry, ProjectionSearchesForwardSoALoopIsFollowedInOrder) {
  // Out along y = 0 and back along y = 0.2: at (0.5, 0.1) the forward search from the
  // first segment stays on the outbound leg even though the return leg is as close.
  PathGeometry g({{0, 0}, {2, 0}, {2, 0.2}, {0, 0.2}});
  const PathProjection a = g.project({0.5, 0.09}, 0, 1.0);
  EXPECT_EQ(a.segment, 0);
  EXPECT_NEAR(a.arc_m, 0.5, 1e-9);
  const PathProjection b = g.project({0.5, 0.11}, 2, 3.0);
  EXPECT_EQ(b.segment, 2);
}

// ---------------------------------------------------------------- speed regulation
TEST(ControllerSpeed, MonotoneInCurvature) {
  ControllerConfig c;
  c.min_speed_mps = 0.0;  // the regulation itself (the floor: the test below)
  double last_v = 1e9;
  for (double radius : {10.0, 2.0, 1.0, 0.7, 0.5, 0.4}) {
    // An arc of this radius starting at the robot, heading +x, turning left.
    auto plan = std::make_shared<Plan>();
    plan->stamp_ns = 1;
    for (int i = 0; i <= 40; ++i) {
      const double a = 0.03 * i;
      plan->poses.push_back({radius * std::sin(a), radius * (1 - std::cos(a)), a});
    }
    const ControllerOutput o = firstUpdate(plan, Pose2D(), {}, nullptr, c);
    ASSERT_EQ(o.status.state, ControllerState::Active);
    ASSERT_FALSE(o.diag.rotating_to_heading) << radius;
    EXPECT_LE(o.diag.desired.vx_mps, last_v + 1e-12) << "radius " << radius;
    EXPECT_GT(o.diag.desired.wz_radps, 0.0);
    last_v = o.diag.desired.vx_mps;
  }
  EXPECT_LT(last_v, 0.5 * 0.5);  // r 0.4 < regulated_min_radius 0.9
}

TEST(ControllerSpeed, TheFloorHoldsTheRegulationTerrainAndApproachCapIt) {
  // A wall 0.1 m ahead of the footprint: proximity factor 1/6, 0.08 m/s without a floor.
  auto plan = straightPlan(0, 0, 6, 0, 1);
  const std::vector<Eigen::Vector2d> wall{{0.45, 0.1}, {0.45, 0.0}, {0.45, -0.1}};
  ControllerConfig c;
  c.stop_distance_m = 0.0;  // the speed before the collision check scales it
  c.collision_lookahead_s = 0.05;
  const ControllerOutput floored = firstUpdate(plan, Pose2D(), wall, nullptr, c);
  ASSERT_EQ(floored.status.state, ControllerState::Active);
  ASSERT_LT(floored.diag.proximity_factor, 0.2);
  EXPECT_NEAR(floored.diag.desired.vx_mps, c.min_speed_mps, 1e-9);
  // Difficult terrain caps the floored speed: difficulty 100 -> 0.4 x 0.5 m/s.
  auto grid = freeGrid(-1, -2, 80, 40);
  setColumn(*grid, 20, 100);
  const ControllerOutput rubble = firstUpdate(plan, Pose2D(), wall, grid, c);
  ASSERT_NEAR(rubble.diag.terrain_factor, 0.4, 1e-9);
  EXPECT_NEAR(rubble.diag.desired.vx_mps, 0.2, 1e-9);
  // The goal approach too (below the floor, down to its own): 0.28 m to go -> 0.28 / 0.6 x 0.5.
  const ControllerOutput near_goal =
      firstUpdate(straightPlan(0, 0, 0.28, 0, 1), Pose2D(), {}, nullptr, c);
  ASSERT_EQ(near_goal.status.state, ControllerState::Active);
  EXPECT_NEAR(near_goal.diag.desired.vx_mps, 0.28 / 0.6 * 0.5, 1e-9);
  c.min_speed_mps = 0.05;
  EXPECT_NEAR(firstUpdate(plan, Pose2D(), wall, nullptr, c).diag.desired.vx_mps,
              std::max(0.5 * floored.diag.proximity_factor, 0.05), 1e-9);
}

TEST(ControllerSpeed, MonotoneInObstacleDistanceAndCappedByTheMissionSpeed) {
  auto plan = straightPlan(0, 0, 6, 0, 1);
  double last_v = -1.0;
  for (double d : {0.45, 0.55, 0.7, 0.9, 1.2, 1.6, 2.5}) {
    const ControllerOutput o = firstUpdate(plan, Pose2D(), {{d, 0.3}, {d, 0.0}, {d, -0.3}});
    EXPECT_GE(o.diag.desired.vx_mps, last_v - 1e-12) << "obstacle at " << d;
    last_v = o.diag.desired.vx_mps;
  }
  EXPECT_NEAR(last_v, 0.5, 1e-9);  // nothing near: the mission cap
  const ControllerOutput near = firstUpdate(plan, Pose2D(), {{0.45, 0.0}});
  EXPECT_NEAR(near.diag.desired.vx_mps, 0.0, 1e-9);  // inside the stop margin
}

TEST(ControllerSpeed, TerrainDifficultyUnderThePathScalesTheSpeed) {
  auto plan = straightPlan(0, 0, 6, 0, 1);
  auto grid = freeGrid(-1, -2, 80, 40);
  const double v_flat = firstUpdate(plan, Pose2D(), {}, grid).diag.desired.vx_mps;
  EXPECT_NEAR(v_flat, 0.5, 1e-9);
  // Difficulty 100 at x = 1.0 (within terrain_lookahead_m): v *= 1 - 0.6.
  setColumn(*grid, 20, 100);
  const ControllerOutput hard = firstUpdate(plan, Pose2D(), {}, grid);
  EXPECT_NEAR(hard.diag.terrain_factor, 0.4, 1e-9);
  EXPECT_NEAR(hard.diag.desired.vx_mps, 0.2, 1e-9);
  // Difficulty 60: half way between free (20) and 100.
  setColumn(*grid, 20, 60);
  EXPECT_NEAR(firstUpdate(plan, Pose2D(), {}, grid).diag.terrain_factor, 0.7, 1e-9);
  // Beyond the lookahead (x = 3): no effect.
  setColumn(*grid, 20, 0);
  setColumn(*grid, 40, 100);
  EXPECT_NEAR(firstUpdate(plan, Pose2D(), {}, grid).diag.terrain_factor, 1.0, 1e-9);
}

TEST(ControllerSpeed, FactorsCombineAsTheirProductOrTheirLowest) {
  // Difficult terrain under the path (factor 0.4) and a wall ahead within the
  // proximity distance: two limits at once.
  auto plan = straightPlan(0, 0, 6, 0, 1);
  auto grid = freeGrid(-1, -2, 80, 40);
  setColumn(*grid, 20, 100);
  const std::vector<Eigen::Vector2d> wall{{0.9, 0.1}, {0.9, 0.0}, {0.9, -0.1}};
  ControllerConfig c;
  c.min_speed_mps = 0.0;  // the combination itself (the floor: the test above)
  const ControllerOutput prod = firstUpdate(plan, Pose2D(), wall, grid, c);
  c.regulate_by_lowest_factor = true;
  const ControllerOutput low = firstUpdate(plan, Pose2D(), wall, grid, c);
  for (const ControllerOutput* o : {&prod, &low}) {
    ASSERT_EQ(o->status.state, ControllerState::Active);
    ASSERT_NEAR(o->diag.terrain_factor, 0.4, 1e-9);
    ASSERT_LT(o->diag.proximity_factor, 0.99);
    ASSERT_GT(o->diag.proximity_factor, 0.41);  // so the terrain is the lowest
    ASSERT_GE(o->diag.collision_factor, 1.0);
  }
  const ControllerDiagnostics& d = prod.diag;
  EXPECT_NEAR(d.desired.vx_mps,
              0.5 * d.curvature_factor * d.proximity_factor * d.terrain_factor * d.approach_factor,
              1e-9);
  EXPECT_NEAR(low.diag.desired.vx_mps, 0.5 * 0.4, 1e-9);
  EXPECT_GT(low.diag.desired.vx_mps, prod.diag.desired.vx_mps + 0.01);
  c.lowest_factor_keeps_proximity = true;
  const ControllerOutput lowp = firstUpdate(plan, Pose2D(), wall, grid, c);
  ASSERT_EQ(lowp.status.state, ControllerState::Active);
  EXPECT_NEAR(lowp.diag.desired.vx_mps, 0.5 * 0.4 * lowp.diag.proximity_factor, 1e-9);
  EXPECT_LT(lowp.diag.desired.vx_mps, low.diag.desired.vx_mps);
}

TEST(ControllerTracking, RotatesInPlaceWhenThePathTurnsBehind) {
  ControllerConfig c;
  c.turn_walk_speed_mps = 0.0;  // turning in place (the default walks too: the test below)
  const ControllerOutput o = firstUpdate(straightPlan(0, 0, -3, 0, 1), Pose2D(), {}, nullptr, c);
  EXPECT_TRUE(o.diag.rotating_to_heading);
  EXPECT_DOUBLE_EQ(o.diag.desired.vx_mps, 0.0);
  EXPECT_NEAR(std::abs(o.diag.desired.wz_radps), 1.2, 1e-9);
}

TEST(ControllerTracking, WalksTowardThePathWhileTurningWhenThatIsFree) {
  // Path to the left (lookahead 90 deg off): turn and walk sideways toward it at once.
  ControllerConfig c;
  c.turn_walk_speed_mps = 0.2;
  const auto left = straightPlan(0, 0, 0, 3, 1);
  const ControllerOutput o = firstUpdate(left, Pose2D(), {}, nullptr, c);
  EXPECT_TRUE(o.diag.rotating_to_heading);
  EXPECT_TRUE(o.diag.turn_walking);
  EXPECT_NEAR(o.diag.desired.vy_mps, 0.2, 1e-6);  // toward (0, 1) in the base frame
  EXPECT_NEAR(o.diag.desired.vx_mps, 0.0, 1e-6);
  EXPECT_GT(o.diag.desired.wz_radps, 0.5);
  // Behind the robot: backwards while turning.
  const ControllerOutput b = firstUpdate(straightPlan(0, 0, -3, 0, 1), Pose2D(), {}, nullptr, c);
  EXPECT_TRUE(b.diag.turn_walking);
  EXPECT_LT(b.diag.desired.vx_mps, -0.19);
  // A wall on that side, clear of the turn but not of the walk: it turns in place.
  std::vector<Eigen::Vector2d> wall;
  for (double x = -0.6; x <= 0.6; x += 0.02)
    wall.emplace_back(x, 0.5);  // clear of the turn (half-diagonal 0.39 + padding)
  const ControllerOutput w = firstUpdate(left, Pose2D(), wall, nullptr, c);
  EXPECT_TRUE(w.diag.rotating_to_heading);
  EXPECT_FALSE(w.diag.turn_walking);
  EXPECT_DOUBLE_EQ(w.diag.desired.vy_mps, 0.0);
  EXPECT_DOUBLE_EQ(w.diag.collision_factor, 1.0);  // the turn itself is free
  EXPECT_NEAR(w.diag.desired.wz_radps, 1.2, 1e-9);
  // Off: the turn in place of RotatesInPlaceWhenThePathTurnsBehind.
  c.turn_walk_speed_mps = 0.0;
  const ControllerOutput off = firstUpdate(left, Pose2D(), {}, nullptr, c);
  EXPECT_FALSE(off.diag.turn_walking);
  EXPECT_DOUBLE_EQ(off.diag.desired.vy_mps, 0.0);
}

TEST(ControllerTracking, LateralCorrectionTowardsThePath) {
  // Robot 0.1 m left of the path: vy < 0 (towards it), within lateral_max_speed_mps.
  const ControllerOutput o = firstUpdate(straightPlan(0, 0, 5, 0, 1), Pose2D{0.5, 0.1, 0.0});
  EXPECT_LT(o.diag.desired.vy_mps, 0.0);
  EXPECT_GE(o.diag.desired.vy_mps, -0.15);
  // Large error: no lateral command (pure pursuit only; here the lookahead is 53 deg off,
  // a turn toward it, so walking while turning is off to see the lateral term alone).
  ControllerConfig c;
  c.turn_walk_speed_mps = 0.0;
  const ControllerOutput far =
      firstUpdate(straightPlan(0, 0, 5, 0, 1), Pose2D{0.5, 0.6, 0.0}, {}, nullptr, c);
  EXPECT_DOUBLE_EQ(far.diag.desired.vy_mps, 0.0);
}

TEST(ControllerTracking, FollowsALShapedPathAndReachesTheGoal) {
  Harness h;
  auto plan = std::make_shared<Plan>();
  plan->stamp_ns = 5;
  for (int i = 0; i <= 30; ++i)
    plan->poses.push_back({0.1 * i, 0.0, 0.0});
  for (int i = 1; i <= 30; ++i)
    plan->poses.push_back({3.0, 0.1 * i, M_PI / 2});
  h.plan = plan;
  double max_cte = 0.0;
  ASSERT_TRUE(h.runUntil(
      [&](const ControllerOutput& o) {
        max_cte = std::max(max_cte, std::abs(o.diag.cross_track_m));
        EXPECT_LE(std::abs(o.cmd.vx_mps), 0.5 + 1e-9);
        return stateIs(o, ControllerState::Reached);
      },
      30.0));
  EXPECT_LT(std::hypot(h.pose.x_m - 3.0, h.pose.y_m - 3.0), 0.25 + 1e-9);
  EXPECT_LT(max_cte, 0.3);
  EXPECT_NEAR(h.last.status.path_length_m, 6.0, 0.6);  // the odometer
  EXPECT_LT(h.t, 20.0);
  // After REACHED: commands decay to zero and the state stays.
  h.runUntil([](const ControllerOutput&) { return false; }, 1.0);
  EXPECT_EQ(h.last.status.state, ControllerState::Reached);
  EXPECT_DOUBLE_EQ(h.last.cmd.vx_mps, 0.0);
}

TEST(ControllerTracking, OdometerIgnoresJitter) {
  Controller ctl{ControllerConfig()};
  ControllerInput in;
  in.scan = std::make_shared<ObstacleScan>();
  for (int i = 0; i < 500; ++i) {  // standing, 2 mm of jitter
    in.time_s = i * kDt;
    in.pose.x_m = (i % 2) * 0.002;
    ctl.update(in);
  }
  EXPECT_DOUBLE_EQ(ctl.update(in).status.path_length_m, 0.0);
  for (int i = 0; i <= 100; ++i) {  // then 1 m in 1 cm steps
    in.time_s += kDt;
    in.pose.x_m = 0.01 * i;
    ctl.update(in);
  }
  EXPECT_NEAR(ctl.update(in).status.path_length_m, 1.0, 0.011);
}

TEST(ControllerTracking, AccelerationLimits) {
  Harness h;
  h.plan = straightPlan(0, 0, 5, 0, 1);
  const ControllerOutput o = h.step();
  EXPECT_NEAR(o.cmd.vx_mps, 1.5 * kDt, 1e-12);
  double prev = o.cmd.vx_mps;
  for (int i = 0; i < 50; ++i) {
    const ControllerOutput s = h.step();
    EXPECT_LE(s.cmd.vx_mps - prev, 1.5 * kDt + 1e-12);
    prev = s.cmd.vx_mps;
  }
}

TEST(ControllerTracking, AccelerationLimitsKeepTheCommandsDirection) {
  // From rest onto a path curving left: every step's change is within each limit, and the
  // command is a fraction of the desired twist (the arc the collision check passed), not a
  // per-component blend that turns tighter (hard world 21: a reverse arc checked free,
  // blended into a tighter one the final check refused; the robot never moved again).
  Harness h;
  h.plan = straightPlan(0, 0, 3, 1.2, 1);
  Twist2D prev;
  for (int i = 0; i < 20; ++i) {
    const ControllerOutput o = h.step();
    const Twist2D& c = o.cmd;
    const Twist2D& d = o.diag.desired;
    EXPECT_LE(std::abs(c.vx_mps - prev.vx_mps), 1.5 * kDt + 1e-12);
    EXPECT_LE(std::abs(c.vy_mps - prev.vy_mps), 1.5 * kDt + 1e-12);
    EXPECT_LE(std::abs(c.wz_radps - prev.wz_radps), 4.0 * kDt + 1e-12);
    if (i == 0) {
      ASSERT_GT(std::abs(d.wz_radps), 0.1);  // a real turn, limited by the accelerations
      ASSERT_GT(d.vx_mps, 0.1);
      const double k = c.vx_mps / d.vx_mps;
      EXPECT_LT(k, 1.0);
      EXPECT_NEAR(c.vy_mps, k * d.vy_mps, 1e-9);
      EXPECT_NEAR(c.wz_radps, k * d.wz_radps, 1e-9);
    }
    prev = c;
  }
}

// ---------------------------------------------------------------- collision stop
TEST(ControllerCollision, StopsShortOfAnObstacleInTheSweptFootprint) {
  ControllerConfig c;
  c.blocked_timeout_s = 0.0;  // stands before the wall until the progress timeout
  Harness h(c);
  h.plan = straightPlan(0, 0, 4, 0, 1);  // straight through a wall at x = 2
  h.addWall(2.0, -1.0, 2.0, 1.0);
  h.runUntil([](const ControllerOutput&) { return false; }, 8.0);
  const double front = h.pose.x_m + 0.35;
  EXPECT_LT(front, 2.0 - 0.05);  // never inside the padding
  EXPECT_GT(front, 2.0 - 0.4);   // but came close
  EXPECT_NEAR(h.last.cmd.vx_mps, 0.0, 1e-3);
  EXPECT_EQ(h.last.status.state, ControllerState::Active);  // not yet stuck (6 s)
}

TEST(ControllerCollision, CreepsThroughAGapNarrowerThanThePaddedFootprint) {
  // A 1 m long slot 0.44 m wide: wider than the footprint with the slow moves' side
  // padding (0.36 + 2 x 0.03 = 0.42 m), narrower than with the tracking padding (0.46 m).
  auto run = [](double narrow_speed, double* max_x, double* max_speed_in_slot,
                double* min_side_gap) {
    ControllerConfig c;
    c.narrow_speed_mps = narrow_speed;
    Harness h(c);
    h.plan = straightPlan(0, 0, 4, 0, 1);
    h.addWall(1.5, 0.22, 2.5, 0.22, 0.02);
    h.addWall(1.5, -0.22, 2.5, -0.22, 0.02);
    *max_x = -1.0;
    *max_speed_in_slot = 0.0;
    *min_side_gap = 1.0;
    const bool reached = h.runUntil(
        [&](const ControllerOutput& o) {
          *max_x = std::max(*max_x, h.pose.x_m);
          if (h.pose.x_m + 0.35 > 1.5 && h.pose.x_m - 0.35 < 2.5) {
            *max_speed_in_slot =
                std::max(*max_speed_in_slot, std::hypot(o.cmd.vx_mps, o.cmd.vy_mps));
            *min_side_gap = std::min(*min_side_gap, 0.22 - 0.18 - std::abs(h.pose.y_m));
          }
          return stateIs(o, ControllerState::Reached);
        },
        60.0);
    return reached;
  };
  double max_x = 0, v_slot = 0, gap = 0;
  EXPECT_FALSE(run(0.0, &max_x, &v_slot, &gap));  // the full padding alone: stuck at the entry
  EXPECT_LT(max_x + 0.35, 1.5);
  ASSERT_TRUE(run(ControllerConfig().narrow_speed_mps, &max_x, &v_slot, &gap));
  EXPECT_GT(gap, 0.0);  // never touching a side
}

// ---------------------------------------------------------------- stuck and recovery
TEST(ControllerRecovery, StuckIsDetectedOnSimTimeAfterTheProgressTimeout) {
  ControllerConfig c;
  c.blocked_timeout_s = 0.0;  // the progress timeout alone (the blocked trigger: below)
  Harness h(c);
  h.plan = straightPlan(0, 0, 4, 0, 1);
  h.addWall(1.5, -1.0, 1.5, 1.0);
  // Progress = the remaining path distance to the goal falling by progress_distance_m.
  double last_progress_t = 0.0, best = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(h.runUntil(
      [&](const ControllerOutput& o) {
        if (o.status.state == ControllerState::Active &&
            (std::isinf(best) || o.status.distance_to_goal_m < best - c.progress_distance_m)) {
          best = o.status.distance_to_goal_m;
          last_progress_t = h.t - kDt;
        }
        return stateIs(o, ControllerState::Recovering);
      },
      30.0));
  const double detected = h.t - kDt;
  EXPECT_GE(detected - last_progress_t, c.progress_timeout_s - 1e-9);
  EXPECT_LE(detected - last_progress_t, c.progress_timeout_s + 2 * kDt);
}

// The collision check holds the command at zero before a wall across the path: stuck
// blocked_timeout_s after the command fell below blocked_speed_mps, long before the
// progress timeout (before, the robot stood there until it: 4-5 s per box corner in the
// generated hard worlds). A command the check only slows is not blocked.
TEST(ControllerRecovery, ABlockedCommandStartsTheLadderBeforeTheProgressTimeout) {
  ControllerConfig c;
  Harness h(c);
  h.plan = straightPlan(0, 0, 4, 0, 1);
  h.addWall(1.5, -1.0, 1.5, 1.0);
  double blocked_t = -1.0, last_progress_t = 0.0, best = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(h.runUntil(
      [&](const ControllerOutput& o) {
        if (o.status.state == ControllerState::Active) {
          if (std::isinf(best) || o.status.distance_to_goal_m < best - c.progress_distance_m) {
            best = o.status.distance_to_goal_m;
            last_progress_t = h.t - kDt;
          }
          const bool cut =
              o.diag.collision_factor < 1.0 &&
              std::hypot(o.diag.desired.vx_mps, o.diag.desired.vy_mps) < c.blocked_speed_mps;
          if (!cut) {
            blocked_t = -1.0;
          } else if (blocked_t < 0.0) {
            blocked_t = h.t - kDt;
          }
        }
        return stateIs(o, ControllerState::Recovering);
      },
      30.0));
  ASSERT_GE(blocked_t, 0.0);
  const double detected = h.t - kDt;
  EXPECT_NEAR(detected - blocked_t, c.blocked_timeout_s, 2 * kDt);
  EXPECT_LT(detected - last_progress_t, c.progress_timeout_s - 1.0);
  EXPECT_LT(h.pose.x_m + 0.35, 1.5);  // stopped short of the wall

  // Off: the progress timeout decides (StuckIsDetectedOnSimTimeAfterTheProgressTimeout).
  ControllerConfig off = c;
  off.blocked_timeout_s = 0.0;
  Harness h2(off);
  h2.plan = straightPlan(0, 0, 4, 0, 1);
  h2.addWall(1.5, -1.0, 1.5, 1.0);
  ASSERT_TRUE(h2.runUntil(
      [&](const ControllerOutput& o) { return stateIs(o, ControllerState::Recovering); }, 30.0));
  EXPECT_GT(h2.t, h.t + 2.0);
}

TEST(ControllerRecovery, LadderBacksOffTurnsReapproachesInOrderWithinBoundsThenAborts) {
  ControllerConfig c;
  // Turning in place: walking while turning lets the first re-approach gain the 0.2 m of
  // progress that ends a ladder (4 ladders then; WalledOffGoalAbortsWhenWalkingWhileTurning).
  c.turn_walk_speed_mps = 0.0;
  Harness h(c);
  h.plan = straightPlan(0, 0, 4, 0, 1);
  h.addWall(1.5, -1.5, 1.5, 1.5);  // a wall across the path: the goal is walled off
  std::vector<std::pair<std::string, double>> steps;  // (step, start time)
  double stuck_t = -1.0;
  ASSERT_TRUE(h.runUntil(
      [&](const ControllerOutput& o) {
        if (stuck_t < 0 && o.status.state == ControllerState::Recovering)
          stuck_t = h.t;
        const std::string& s = o.diag.recovery_step;
        if (!s.empty() && (steps.empty() || steps.back().first != s))
          steps.emplace_back(s, h.t);
        return stateIs(o, ControllerState::Aborted);
      },
      120.0));
  ASSERT_EQ(steps.size(), 9u);  // 3 ladders x (back_off, turn, reapproach)
  for (int l = 0; l < 3; ++l) {
    EXPECT_EQ(steps[3 * l].first, "back_off");
    EXPECT_EQ(steps[3 * l + 1].first, "turn");
    EXPECT_EQ(steps[3 * l + 2].first, "reapproach");
    EXPECT_LE(steps[3 * l + 1].second - steps[3 * l].second, c.backoff_timeout_s + 2 * kDt);
    EXPECT_LE(steps[3 * l + 2].second - steps[3 * l + 1].second, c.turn_timeout_s + 2 * kDt);
    if (l < 2) {  // the re-approach into the wall is blocked, and still keeps its full time
      EXPECT_GE(steps[3 * l + 3].second - steps[3 * l + 2].second,
                c.reapproach_timeout_s - 2 * kDt);
    }
  }
  const double bound =
      c.max_recoveries * (c.backoff_timeout_s + c.turn_timeout_s + c.reapproach_timeout_s);
  EXPECT_LE(h.t - stuck_t, bound + 0.1);
  EXPECT_NE(h.last.status.message.find("stuck"), std::string::npos) << h.last.status.message;
  EXPECT_NE(h.last.status.message.find("3 recovery ladders"), std::string::npos);
  EXPECT_EQ(h.last.status.failed_recoveries, 3);
  // It never drove into the wall.
  EXPECT_LT(h.pose.x_m + 0.35, 1.5);
}

TEST(ControllerRecovery, WalledOffGoalAbortsWhenWalkingWhileTurning) {
  ControllerConfig c;  // the default: turn_walk_speed_mps > 0
  ASSERT_GT(c.turn_walk_speed_mps, 0.0);
  Harness h(c);
  h.plan = straightPlan(0, 0, 4, 0, 1);
  h.addWall(1.5, -1.5, 1.5, 1.5);
  double max_front = -1e9;
  ASSERT_TRUE(h.runUntil(
      [&](const ControllerOutput& o) {
        max_front = std::max(max_front, h.pose.x_m + 0.35);
        return stateIs(o, ControllerState::Aborted);
      },
      120.0));
  EXPECT_NE(h.last.status.message.find("stuck"), std::string::npos) << h.last.status.message;
  EXPECT_EQ(h.last.status.failed_recoveries, 3);
  EXPECT_LT(max_front, 1.5);  // never into the wall
}

TEST(ControllerRecovery, BackOffIsSkippedWhenNotFreeBehind) {
  ControllerConfig c;
  c.progress_timeout_s = 1.0;
  Harness h(c);
  h.plan = straightPlan(0, 0, 4, 0, 1);
  h.addWall(0.45, -1.0, 0.45, 1.0);    // in front (inside the stop margin)
  h.addWall(-0.42, -1.0, -0.42, 1.0);  // right behind
  std::string first_step;
  h.runUntil(
      [&](const ControllerOutput& o) {
        if (!o.diag.recovery_step.empty() && first_step.empty())
          first_step = o.diag.recovery_step;
        return !first_step.empty();
      },
      5.0);
  EXPECT_EQ(first_step, "turn");
}

TEST(ControllerRecovery, BacksOffStraightBackWhenTheWayItCameIsAhead) {
  // Study trial s1.sa.r14: the robot came into a room through its door, turned round to
  // leave by it and stopped with its nose at the jamb. The back-off follows the trail (the
  // way it came), which now lay ahead: the back-off was skipped, and turn + re-approach
  // with the nose at the jamb failed three ladders in a row, three times (100 s). With
  // the way it came ahead it backs off straight back.
  ControllerConfig c;
  Harness h(c);
  h.pose = Pose2D{-1.5, 0.0, 0.0};
  h.plan = straightPlan(-1.5, 0, 0, 0, 1);  // in through the door, eastward
  ASSERT_TRUE(h.runUntil(
      [](const ControllerOutput& o) { return stateIs(o, ControllerState::Reached); }, 30.0));
  // Back west: a wall 0.7 m from the base, room to turn round (0.444 m) but not to walk.
  h.addWall(-0.75, -1.0, -0.75, 1.0);
  h.plan = straightPlan(h.pose.x_m, h.pose.y_m, -3.0, 0, 2);
  std::string first_step;
  ASSERT_TRUE(h.runUntil(
      [&](const ControllerOutput& o) {
        if (!o.diag.recovery_step.empty() && first_step.empty())
          first_step = o.diag.recovery_step;
        return !first_step.empty();
      },
      30.0));
  EXPECT_GT(std::abs(h.pose.yaw_rad), 2.5);  // it had turned round, facing west
  EXPECT_EQ(first_step, "back_off");
  const double x0 = h.pose.x_m;
  h.runUntil([](const ControllerOutput& o) { return o.diag.recovery_step != "back_off"; }, 10.0);
  EXPECT_GT(h.pose.x_m, x0 + 0.5 * c.backoff_distance_m);  // backed off east, away from the wall
}

TEST(ControllerRecovery, EscapesADeadEndWithTheGoalBehind) {
  // A dead-end corridor 0.9 m wide, the robot at its end facing the end wall; the goal
  // is 3 m behind. Turning in place is blocked by the side walls near the nose.
  ControllerConfig c;
  Harness h(c);
  h.pose = Pose2D{0.0, 0.0, 0.0};
  h.addWall(0.45, -0.45, 0.45, 0.45);  // end wall just ahead of the nose
  h.addWall(-3.0, 0.45, 0.45, 0.45);   // sides
  h.addWall(-3.0, -0.45, 0.45, -0.45);
  h.plan = straightPlan(0, 0, -3.0, 0, 1);
  ASSERT_TRUE(h.runUntil(
      [](const ControllerOutput& o) { return stateIs(o, ControllerState::Reached); }, 60.0))
      << h.last.status.message;
}

TEST(ControllerRecovery, ShiftsOutOfAWedgeToTurn) {
  // Generated hard world 21 (seed 21), the rubble room: the robot stopped between two
  // boxes, a box face 0.02-0.08 m behind its rear, another box's corner 0.15 m ahead; the
  // path leaves to its left. Turning in place needs the half-diagonal (0.39 m) plus the
  // padding: both ways round sweep the rear corners into the face behind. Box corners in
  // the base frame, as they were.
  std::string log;
  auto run = [&log](double shift_m, double* min_gap) {
    ControllerConfig c;
    c.shift_distance_m = shift_m;
    Harness h(c);
    const std::vector<std::vector<Eigen::Vector2d>> boxes = {
        {{-0.43, -0.64}, {-0.37, 0.62}, {-1.44, 0.67}, {-1.5, -0.59}},
        {{1.13, -0.47}, {1.0, 0.15}, {0.5, 0.04}, {0.63, -0.57}},
        {{0.47, -2.3}, {0.8, -1.13}, {-0.09, -0.88}, {-0.41, -2.06}}};
    for (const auto& b : boxes)
      for (std::size_t i = 0; i < b.size(); ++i)
        h.addWall(b[i].x(), b[i].y(), b[(i + 1) % b.size()].x(), b[(i + 1) % b.size()].y(), 0.02);
    h.plan = straightPlan(0, 0, 0, 2.0, 1);
    Footprint fp;
    *min_gap = 1.0;
    return h.runUntil(
               [&](const ControllerOutput& o) {
                 const double c = std::cos(h.pose.yaw_rad), s = std::sin(h.pose.yaw_rad);
                 for (const auto& w : h.world) {
                   const double dx = w.x() - h.pose.x_m, dy = w.y() - h.pose.y_m;
                   *min_gap =
                       std::min(*min_gap, fp.signedDistance(c * dx + s * dy, -s * dx + c * dy));
                 }
                 const std::string line = std::string(toString(o.status.state)) + " " +
                                          o.diag.recovery_step + " " + o.status.message + "\n";
                 if (log.size() < line.size() ||
                     log.compare(log.size() - line.size(), line.size(), line) != 0)
                   log += std::to_string(h.t) + " " + line;
                 return stateIs(o, ControllerState::Reached) ||
                        stateIs(o, ControllerState::Aborted);
               },
               90.0) &&
           stateIs(h.last, ControllerState::Reached);
  };
  double gap = 0.0;
  EXPECT_FALSE(run(0.0, &gap));  // without the shift: stuck until the ladder aborts
  log.clear();
  ASSERT_TRUE(run(ControllerConfig().shift_distance_m, &gap)) << log;
  EXPECT_GT(gap, 0.0);  // never touching a box
  EXPECT_NE(log.find("RECOVERING shift"), std::string::npos) << log;
}

// ---------------------------------------------------------------- states and plans
TEST(ControllerStates, IdleWithoutAPlanAndPlanIdsAreCopied) {
  Harness h;
  EXPECT_EQ(h.step().status.state, ControllerState::Idle);
  auto p = straightPlan(0, 0, 3, 0, 123456789012);
  p->seq = 77;
  h.plan = p;
  const ControllerOutput o = h.step();
  EXPECT_EQ(o.status.state, ControllerState::Active);
  EXPECT_EQ(o.status.plan_stamp_ns, 123456789012);
  EXPECT_EQ(o.status.plan_seq, 77u);
  EXPECT_DOUBLE_EQ(o.status.goal.x_m, 3.0);
  EXPECT_NEAR(o.status.distance_to_goal_m, 3.0, 1e-9);
  EXPECT_FALSE(o.has_preempted);
}

TEST(ControllerStates, NewGoalPreemptsTheCurrentPlan) {
  Harness h;
  h.plan = straightPlan(0, 0, 3, 0, 1000);
  h.runUntil([](const ControllerOutput&) { return false; }, 1.0);
  h.plan = straightPlan(h.pose.x_m, 0, h.pose.x_m, 3, 2000);
  const ControllerOutput o = h.step();
  ASSERT_TRUE(o.has_preempted);
  EXPECT_EQ(o.preempted.state, ControllerState::Preempted);
  EXPECT_EQ(o.preempted.plan_stamp_ns, 1000);
  EXPECT_EQ(o.status.state, ControllerState::Active);
  EXPECT_EQ(o.status.plan_stamp_ns, 2000);
  // Only once.
  EXPECT_FALSE(h.step().has_preempted);
}

TEST(ControllerStates, ANewPlanToTheSameGoalContinuesIt) {
  Harness h;
  h.plan = straightPlan(0, 0, 3, 0, 1000);
  h.runUntil([](const ControllerOutput&) { return false; }, 1.0);
  auto replan = straightPlan(h.pose.x_m, h.pose.y_m, 3.1, 0.1, 2000);
  h.plan = replan;
  const ControllerOutput o = h.step();
  EXPECT_FALSE(o.has_preempted);
  EXPECT_EQ(o.status.state, ControllerState::Active);
  EXPECT_EQ(o.status.plan_stamp_ns, 2000);
  ASSERT_TRUE(h.runUntil(
      [](const ControllerOutput& s) { return stateIs(s, ControllerState::Reached); }, 20.0));
  EXPECT_EQ(h.last.status.plan_stamp_ns, 2000);
}

TEST(ControllerRecovery, ReSendingTheSamePlanThroughAWallStillAborts) {
  // A planner that re-sends its (walled-off) plan every second with a new stamp: the
  // goal is continued, progress is the remaining distance, so the ladders still fail.
  Harness h;
  h.addWall(1.5, -1.5, 1.5, 1.5);
  std::int64_t stamp = 1;
  double next_plan_t = 0.0;
  bool aborted = false;
  while (h.t < 120.0 && !aborted) {
    if (h.t >= next_plan_t) {
      h.plan = straightPlan(h.pose.x_m, h.pose.y_m, 4.0, 0.0, stamp++);
      next_plan_t += 1.0;
    }
    aborted = h.step().status.state == ControllerState::Aborted;
    EXPECT_FALSE(h.last.has_preempted);
  }
  EXPECT_TRUE(aborted);
  EXPECT_NE(h.last.status.message.find("3 recovery ladders"), std::string::npos)
      << h.last.status.message;
}

TEST(ControllerRecovery, ADetourToTheSameGoalIsProgress) {
  // Stuck at a wall, then the planner sends a detour around it: no ABORTED, REACHED.
  Harness h;
  h.addWall(1.5, -0.8, 1.5, 0.8);
  h.plan = straightPlan(0, 0, 3.0, 0, 1);
  h.runUntil([](const ControllerOutput& o) { return stateIs(o, ControllerState::Recovering); }, 30);
  auto detour = std::make_shared<Plan>();
  detour->stamp_ns = 2;
  for (const auto& q :
       std::vector<Eigen::Vector2d>{{h.pose.x_m, h.pose.y_m}, {0.6, 1.5}, {2.4, 1.5}, {3.0, 0.0}}) {
    detour->poses.push_back({q.x(), q.y(), 0.0});
  }
  h.plan = detour;
  ASSERT_TRUE(h.runUntil(
      [](const ControllerOutput& o) {
        return stateIs(o, ControllerState::Reached) || stateIs(o, ControllerState::Aborted);
      },
      90.0));
  EXPECT_EQ(h.last.status.state, ControllerState::Reached) << h.last.status.message;
}

TEST(ControllerStates, EmptyPlanCancelsToIdle) {
  Harness h;
  h.plan = straightPlan(0, 0, 3, 0, 1000);
  h.runUntil([](const ControllerOutput&) { return false; }, 1.0);
  auto empty = std::make_shared<Plan>();
  empty->stamp_ns = 3000;
  h.plan = empty;
  const ControllerOutput o = h.step();
  ASSERT_TRUE(o.has_preempted);
  EXPECT_EQ(o.preempted.plan_stamp_ns, 1000);
  EXPECT_EQ(o.status.state, ControllerState::Idle);
  EXPECT_EQ(o.status.plan_stamp_ns, 3000);
  h.runUntil([](const ControllerOutput&) { return false; }, 1.0);
  EXPECT_DOUBLE_EQ(h.last.cmd.vx_mps, 0.0);
}

TEST(ControllerStates, BadPlansAreAbortedAtOnceWithTheReason) {
  {  // another frame
    auto p = straightPlan(0, 0, 3, 0, 1);
    p->frame_id = "odom";
    const ControllerOutput o = firstUpdate(p, Pose2D());
    EXPECT_EQ(o.status.state, ControllerState::Aborted);
    EXPECT_NE(o.status.message.find("frame 'odom'"), std::string::npos) << o.status.message;
    EXPECT_EQ(o.status.plan_stamp_ns, 1);
  }
  {  // NaN pose
    auto p = straightPlan(0, 0, 3, 0, 1);
    p->poses[4].y_m = NAN;
    const ControllerOutput o = firstUpdate(p, Pose2D());
    EXPECT_EQ(o.status.state, ControllerState::Aborted);
    EXPECT_NE(o.status.message.find("pose 4"), std::string::npos) << o.status.message;
  }
  {  // goal inside an obstacle seen by the lidar
    const ControllerOutput o = firstUpdate(straightPlan(0, 0, 2, 0, 1), Pose2D(),
                                           {{2.0, 0.0}, {2.02, 0.03}, {1.98, -0.02}});
    EXPECT_EQ(o.status.state, ControllerState::Aborted);
    EXPECT_NE(o.status.message.find("inside an obstacle"), std::string::npos) << o.status.message;
  }
  {  // goal inside an obstacle of projected_map
    Harness h;
    auto grid = freeGrid(0, -1, 40, 20);
    grid->data[10 * 40 + 20] = 100;  // cell containing (2.05, 0.05)
    h.occupancy = grid;
    h.plan = straightPlan(0, 0, 2.05, 0.05, 1);
    const ControllerOutput o = h.step();
    EXPECT_EQ(o.status.state, ControllerState::Aborted);
    EXPECT_NE(o.status.message.find("projected_map"), std::string::npos) << o.status.message;
    EXPECT_DOUBLE_EQ(o.cmd.vx_mps, 0.0);
  }
}

TEST(ControllerStates, GoalInsideAnObstacleOfANewProjectedMapAborts) {
  Harness h;
  h.plan = straightPlan(0, 0, 3, 0, 1);
  h.runUntil([](const ControllerOutput&) { return false; }, 0.5);
  auto grid = freeGrid(0, -1, 40, 20);
  h.occupancy = grid;
  h.step();
  EXPECT_EQ(h.last.status.state, ControllerState::Active);  // free goal cell
  auto grid2 = std::make_shared<Grid2D>(*grid);
  grid2->data[10 * 40 + 30] = 100;  // (3.0, 0.0)
  h.occupancy = grid2;
  h.step();
  EXPECT_EQ(h.last.status.state, ControllerState::Aborted);
  EXPECT_NE(h.last.status.message.find("projected_map"), std::string::npos);
}

TEST(ControllerStates, GoalSeenInsideAnObstacleWhileDrivingAborts) {
  Harness h;
  h.plan = straightPlan(0, 0, 3, 0, 1);
  h.runUntil([](const ControllerOutput&) { return false; }, 0.5);
  EXPECT_EQ(h.last.status.state, ControllerState::Active);
  h.world = {{3.0, 0.0}, {3.03, 0.02}, {2.97, -0.01}};  // appears (a box seen late)
  ASSERT_TRUE(h.runUntil(
      [](const ControllerOutput& o) { return stateIs(o, ControllerState::Aborted); }, 0.3));
  EXPECT_NE(h.last.status.message.find("inside an obstacle"), std::string::npos);
}

TEST(ControllerStates, HoldsStillUntilTheFirstScan) {
  Controller ctl{ControllerConfig()};
  ControllerInput in;
  in.plan = straightPlan(0, 0, 3, 0, 1);
  for (int i = 0; i < 10; ++i) {
    in.time_s = i * kDt;
    const ControllerOutput o = ctl.update(in);
    EXPECT_EQ(o.status.state, ControllerState::Active);
    EXPECT_DOUBLE_EQ(o.cmd.vx_mps, 0.0);
    EXPECT_EQ(o.status.message, "waiting for the first lidar scan");
  }
  in.scan = std::make_shared<ObstacleScan>();  // an empty scan: nothing around
  in.time_s = 10 * kDt;
  EXPECT_GT(ctl.update(in).cmd.vx_mps, 0.0);
}

// ---------------------------------------------------------------- bad input, determinism
TEST(ControllerInputs, NonFinitePoseIsCountedAndStops) {
  Harness h;
  h.plan = straightPlan(0, 0, 3, 0, 1);
  h.runUntil([](const ControllerOutput&) { return false; }, 1.0);
  ControllerInput in;
  in.time_s = h.t;
  in.pose = Pose2D{NAN, 0, 0};
  in.plan = h.plan;
  const ControllerOutput o = h.ctl.update(in);
  EXPECT_EQ(h.ctl.stats().non_finite_pose, 1u);
  EXPECT_DOUBLE_EQ(o.cmd.vx_mps, 0.0);
  EXPECT_EQ(o.status.state, ControllerState::Active);
}

TEST(ControllerInputs, SameInputsGiveTheSameOutputs) {
  auto run = [] {
    Harness h;
    h.addWall(1.6, -1, 1.6, 1);
    h.plan = straightPlan(0, 0, 4, 0, 1);
    std::vector<double> trace;
    h.runUntil(
        [&](const ControllerOutput& o) {
          trace.push_back(o.cmd.vx_mps);
          trace.push_back(o.cmd.wz_radps);
          return stateIs(o, ControllerState::Aborted);
        },
        80.0);
    return trace;
  };
  EXPECT_EQ(run(), run());
}
