// bench_control: the go2_control core in closed loop with the real simulator core
// (go2_sim_bullet Simulator: Bullet multibody, trot gait; its lidar through SensorSuite),
// in process, no ROS. Writes $GO2_BENCH_DIR/control.json (default build/bench).
//   (a) a scripted S2 route: SW room through its door, the E-W corridor, the N-S corridor
//       south past the drum and north to the NE door, back west; legs planned by A* on the
//       known world (bench-only GridPlanner). cross_track_rms_m, collisions,
//       route_mean_speed_mps (odometer / time), cycle_us (wall time per Controller::update).
//   (b) 20 seeded escape trials (S2's N-S corridor dead ends, facing the corner; wedged
//       between boxes; the end of a 0.95-1.15 m dead-end corridor), the goal behind:
//       escape_success_rate (REACHED within 90 s, no fall); 5 walled-off goals (a closed room,
//       straight plan through its wall): abort_correct (ABORTED with a reason within the ladder
//       bound).
//   bench_control [--s2 path] [--trials N] [--quiet]
//   bench_control --dead-end test/dead_end.yaml [--trials N]: only the rostest's dead end with
//       perturbed spawns (prints the outcomes, writes no JSON).
#include <go2_control/controller.h>
#include <go2_params/package_path.h>
#include <go2_sim_bullet/scenario_loader.h>
#include <go2_sim_bullet/sensor_suite.h>
#include <go2_sim_bullet/simulator.h>
#include <sys/stat.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "grid_planner.h"

using go2_control::ControllerState;
namespace sim = go2_sim_bullet;

namespace {

constexpr double kControlDt = 0.02;

const sim::RobotModel& go2() {
  static const sim::RobotModel m =
      sim::RobotModel::fromUrdfFile(go2_params::findPackageFile("go2_sim_bullet", "urdf/go2.urdf"));
  return m;
}

// This thread's CPU time: the cost of a control step without the other processes on
// this shared machine.
double threadCpuNs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e9 + ts.tv_nsec;
}

double yawOf(const Eigen::Isometry3d& p) {
  return std::atan2(p.linear()(1, 0), p.linear()(0, 0));
}

sim::SensorSuiteConfig lidarOnly() {
  sim::SensorSuiteConfig c;
  c.camera_enabled = false;
  c.imu_enabled = false;
  return c;
}

// One robot in one world: simulator + lidar + controller, 50 Hz control.
class ClosedLoop {
 public:
  ClosedLoop(const sim::World& world, double x, double y, double yaw,
             const go2_control::ControllerConfig& cfg)
      : sim_(go2(), world, sim::SimulatorConfig()), sensors_(world, lidarOnly()), ctl_(cfg) {
    sim_.resetRobot(x, y, yaw);
    sim_.stepFor(0.5);  // settle standing
    T_base_lidar_ = sim_.basePose().inverse() * sim_.linkPose("lidar_link");
  }

  void setPlan(const std::vector<Eigen::Vector2d>& pts) {
    auto p = std::make_shared<go2_control::Plan>();
    p->stamp_ns = std::llround(sim_.timeS() * 1e9);
    p->seq = ++plan_seq_;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d d = i + 1 < pts.size() ? Eigen::Vector2d(pts[i + 1] - pts[i])
                                                   : Eigen::Vector2d(pts[i] - pts[i - 1]);
      p->poses.push_back({pts[i].x(), pts[i].y(), std::atan2(d.y(), d.x())});
    }
    plan_ = p;
  }

  const go2_control::ControllerOutput& step() {
    const Eigen::Isometry3d base = sim_.basePose();
    go2_control::ControllerInput in;
    in.time_s = sim_.timeS();
    in.pose = {base.translation().x(), base.translation().y(), yawOf(base)};
    const Eigen::Vector3d v = sim_.baseLinearVelocity(), w = sim_.baseAngularVelocity();
    in.velocity = {v.x(), v.y(), w.z()};
    sim::SensorInputs si;
    si.sim_time_s = sim_.timeS();
    si.T_map_lidar = sim_.linkPose("lidar_link");
    sensors_.step(si, out_);
    if (out_.lidar_ready) {
      auto scan = std::make_shared<go2_control::ObstacleScan>();
      scan->stamp_ns = std::llround(out_.lidar_stamp_s * 1e9);
      scan->base_pose = in.pose;
      scan->points.reserve(out_.scan.points.size());
      for (const sim::LidarPoint& p : out_.scan.points) {
        const Eigen::Vector3d q = T_base_lidar_ * Eigen::Vector3d(p.x, p.y, p.z);
        scan->points.push_back({static_cast<float>(q.x()), static_cast<float>(q.y()),
                                static_cast<float>(q.z()), p.intensity});
      }
      scan_ = scan;
    }
    in.scan = scan_;
    in.plan = plan_;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = threadCpuNs();
    last_ = ctl_.update(in);
    const double c1 = threadCpuNs();
    const auto t1 = std::chrono::steady_clock::now();
    cycle_ns_.push_back(c1 - c0);
    (out_.lidar_ready ? scan_step_ns_ : plain_step_ns_).push_back(c1 - c0);
    cycle_wall_ns_.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    sim_.setCmdVel(last_.cmd.vx_mps, last_.cmd.vy_mps, last_.cmd.wz_radps);
    sim_.stepFor(kControlDt);
    return last_;
  }

  // Steps until the status leaves ACTIVE/RECOVERING or `max_s`; returns the final state.
  ControllerState runPlan(double max_s, double* cte2_sum = nullptr, long* cte_n = nullptr) {
    const double end = sim_.timeS() + max_s;
    while (sim_.timeS() < end) {
      const auto& o = step();
      if (o.status.state == ControllerState::Active && cte2_sum) {
        *cte2_sum += o.diag.cross_track_m * o.diag.cross_track_m;
        ++*cte_n;
      }
      if (o.status.state != ControllerState::Active &&
          o.status.state != ControllerState::Recovering) {
        return o.status.state;
      }
    }
    return last_.status.state;
  }

  sim::Simulator& sim() { return sim_; }
  const go2_control::ControllerOutput& last() const { return last_; }
  const std::vector<double>& cycleNs() const { return cycle_ns_; }
  const std::vector<double>& cycleWallNs() const { return cycle_wall_ns_; }
  const std::vector<double>& scanStepNs() const { return scan_step_ns_; }
  const std::vector<double>& plainStepNs() const { return plain_step_ns_; }
  Eigen::Vector2d position() const { return sim_.basePose().translation().head<2>(); }

 private:
  sim::Simulator sim_;
  sim::SensorSuite sensors_;
  go2_control::Controller ctl_;
  sim::SensorOutputs out_;
  Eigen::Isometry3d T_base_lidar_;
  std::shared_ptr<const go2_control::ObstacleScan> scan_;
  std::shared_ptr<const go2_control::Plan> plan_;
  std::uint32_t plan_seq_ = 0;
  go2_control::ControllerOutput last_;
  std::vector<double> cycle_ns_, cycle_wall_ns_, scan_step_ns_, plain_step_ns_;
};

sim::WorldObject box(sim::ObjectKind kind, double x, double y, double sx, double sy, double sz,
                     double yaw = 0.0) {
  sim::WorldObject o;
  o.kind = kind;
  o.shape = sim::Shape::Box;
  o.centre_m = Eigen::Vector3d(x, y, 0.5 * sz);
  o.size_m = Eigen::Vector3d(sx, sy, sz);
  o.yaw_rad = yaw;
  return o;
}

sim::World openWorld() {
  sim::World w;
  w.min_x_m = -6;
  w.min_y_m = -6;
  w.max_x_m = 10;
  w.max_y_m = 6;
  return w;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

}  // namespace

int main(int argc, char** argv) {
  std::string s2_path;  // --s2, else go2_rescue's S2 (looked up at run time)
  int trials = 20, walled_trials = 5;
  bool quiet = false;
  std::string dead_end;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--s2") && i + 1 < argc) {
      s2_path = argv[++i];
    } else if (!std::strcmp(argv[i], "--trials") && i + 1 < argc) {
      trials = std::atoi(argv[++i]);
      walled_trials = std::max(1, trials / 4);
    } else if (!std::strcmp(argv[i], "--dead-end") && i + 1 < argc) {
      dead_end = argv[++i];
    } else if (!std::strcmp(argv[i], "--quiet")) {
      quiet = true;
    } else {
      std::fprintf(stderr,
                   "usage: bench_control [--s2 path] [--trials N] [--quiet] [--dead-end yaml]\n");
      return 2;
    }
  }
  if (s2_path.empty()) {
    try {
      s2_path = go2_params::findPackageFile("go2_rescue", "scenarios/s2.yaml");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_control: cannot find go2_rescue's scenarios/s2.yaml: %s\n",
                   e.what());
      return 1;
    }
  }
  const go2_control::ControllerConfig cfg;  // the shipped defaults (= config/controller.yaml)
  if (!dead_end.empty()) {  // the rostest's dead end (test/dead_end.yaml), perturbed spawns
    const sim::Scenario de = sim::ScenarioLoader::loadFile(dead_end);
    for (int i = 0; i < trials; ++i) {
      std::mt19937 rng(3000 + i);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      ClosedLoop d(de.world, de.spawn.x_m + 0.03 * u(rng), de.spawn.y_m + 0.05 * u(rng),
                   0.15 * u(rng), cfg);
      std::vector<Eigen::Vector2d> pts;
      for (int k = 0; k <= 45; ++k)
        pts.emplace_back(7.02 - 0.1 * k, 2.0);
      d.setPlan(pts);
      const ControllerState s = d.runPlan(60.0);
      std::printf("dead end %d: %s, collisions %u, %s\n", i, go2_control::toString(s),
                  d.sim().collisionCount(), d.last().status.message.c_str());
    }
    return 0;
  }
  const sim::Scenario s2 = sim::ScenarioLoader::loadFile(s2_path);
  const go2_control_bench::GridPlanner s2_planner(s2.world);
  std::vector<double> all_cycles, all_cycles_wall, scan_cycles, plain_cycles;
  auto addCycles = [&](const ClosedLoop& l) {
    scan_cycles.insert(scan_cycles.end(), l.scanStepNs().begin(), l.scanStepNs().end());
    plain_cycles.insert(plain_cycles.end(), l.plainStepNs().begin(), l.plainStepNs().end());
    all_cycles.insert(all_cycles.end(), l.cycleNs().begin(), l.cycleNs().end());
    all_cycles_wall.insert(all_cycles_wall.end(), l.cycleWallNs().begin(), l.cycleWallNs().end());
  };

  // ---------------------------------------------------------------- (a) S2 route
  const std::vector<Eigen::Vector2d> route{{3.5, 7.0},   {14.0, 10.0}, {14.0, 2.0}, {14.0, 18.5},
                                           {16.5, 16.5}, {14.0, 13.0}, {1.5, 10.0}};
  ClosedLoop a(s2.world, s2.spawn.x_m, s2.spawn.y_m, s2.spawn.yaw_rad, cfg);
  const std::uint32_t coll0 = a.sim().collisionCount();
  const double t_start = a.sim().timeS();
  double cte2 = 0.0, planned_m = 0.0;
  long cte_n = 0;
  int legs_reached = 0;
  for (std::size_t k = 0; k < route.size(); ++k) {
    const auto path = s2_planner.plan(a.position(), route[k]);
    if (path.empty()) {
      std::fprintf(stderr, "bench_control: no path to route point %zu\n", k);
      continue;
    }
    for (std::size_t i = 1; i < path.size(); ++i)
      planned_m += (path[i] - path[i - 1]).norm();
    a.setPlan(path);
    const ControllerState s = a.runPlan(30.0 + 4.0 * (path.size() * 0.1), &cte2, &cte_n);
    legs_reached += s == ControllerState::Reached;
    if (!quiet) {
      std::printf("route leg %zu -> (%.1f, %.1f): %s at t=%.1f s (%s), collisions %u\n", k,
                  route[k].x(), route[k].y(), go2_control::toString(s), a.sim().timeS(),
                  a.last().status.message.c_str(), a.sim().collisionCount() - coll0);
    }
  }
  const double route_time = a.sim().timeS() - t_start;
  const double route_len = a.last().status.path_length_m;
  const double cte_rms = cte_n ? std::sqrt(cte2 / cte_n) : 0.0;
  const std::uint32_t route_collisions = a.sim().collisionCount() - coll0;
  const std::uint32_t route_falls = a.sim().fallCount();
  addCycles(a);

  // ---------------------------------------------------------------- (b) escape trials
  int escaped = 0, escape_collisions = 0;
  double escape_time_sum = 0.0;
  for (int i = 0; i < trials; ++i) {
    std::mt19937 rng(1000 + i);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int type = i % 4;
    sim::World world = s2.world;
    double x, y, yaw;
    Eigen::Vector2d goal;
    if (type == 0) {  // S2's N-S corridor, south dead end: facing its south-west corner
      x = 13.075 + 0.40 + 0.08 * u(rng);
      y = 0.075 + 0.40 + 0.08 * u(rng);
      yaw = -0.75 * M_PI + 0.5 * (u(rng) - 0.5);
      goal = {14.0, 3.0};
    } else if (type == 1) {  // north dead end, facing its north-east corner
      x = 14.925 - 0.40 - 0.08 * u(rng);
      y = 19.925 - 0.40 - 0.08 * u(rng);
      yaw = 0.25 * M_PI + 0.5 * (u(rng) - 0.5);
      goal = {14.0, 17.5};
    } else if (type == 3) {  // the end of a narrow dead-end corridor, facing its end wall
      world = openWorld();
      const double half_in = 0.5 * (0.95 + 0.2 * u(rng)), t = 0.15;  // inner width 0.95-1.15
      world.objects.push_back(box(sim::ObjectKind::Wall, 1.25, half_in + 0.5 * t, 2.8, t, 1.0));
      world.objects.push_back(box(sim::ObjectKind::Wall, 1.25, -half_in - 0.5 * t, 2.8, t, 1.0));
      world.objects.push_back(
          box(sim::ObjectKind::Wall, 2.65 + 0.5 * t, 0.0, t, 2 * half_in + 2 * t, 1.0));
      x = 2.65 - 0.40 - 0.08 * u(rng);
      y = 0.05 * (u(rng) - 0.5);
      yaw = 0.3 * (u(rng) - 0.5);
      goal = {-2.0, 0.0};
    } else {  // wedged between boxes on an open floor: boxes left, right and ahead
      world = openWorld();
      const double gap_side = 0.10 + 0.06 * u(rng), gap_front = 0.08 + 0.08 * u(rng);
      const double half_w = 0.16;  // trunk + hips half-width of the Go2
      world.objects.push_back(
          box(sim::ObjectKind::Box, 0.1, half_w + gap_side + 0.25, 1.2, 0.5, 0.8));
      world.objects.push_back(
          box(sim::ObjectKind::Box, 0.1, -(half_w + gap_side + 0.25), 1.2, 0.5, 0.8));
      world.objects.push_back(
          box(sim::ObjectKind::Box, 0.30 + gap_front + 0.25, 0.0, 0.5, 1.6, 0.8));
      x = 0.0;
      y = 0.0;
      yaw = 0.1 * (u(rng) - 0.5);
      goal = {-3.0, 0.2 * (u(rng) - 0.5)};
    }
    const go2_control_bench::GridPlanner planner(world);
    ClosedLoop b(world, x, y, yaw, cfg);
    const double t0 = b.sim().timeS();
    const std::uint32_t c0 = b.sim().collisionCount();
    const auto path = planner.plan(b.position(), goal, 0.32, 0.6);
    if (path.empty()) {
      std::fprintf(stderr, "bench_control: escape trial %d: no path\n", i);
      continue;
    }
    b.setPlan(path);
    const ControllerState s = b.runPlan(90.0);
    const bool ok = s == ControllerState::Reached && b.sim().fallCount() == 0;
    escaped += ok;
    escape_collisions += static_cast<int>(b.sim().collisionCount() - c0);
    if (ok)
      escape_time_sum += b.sim().timeS() - t0;
    addCycles(b);
    if (!quiet) {
      std::printf("escape %2d (type %d): %s in %.1f s, collisions %u, falls %u (%s)\n", i, type,
                  go2_control::toString(s), b.sim().timeS() - t0, b.sim().collisionCount() - c0,
                  b.sim().fallCount(), b.last().status.message.c_str());
    }
  }

  // ---------------------------------------------------------------- walled-off goals
  int aborted_ok = 0;
  double abort_time_sum = 0.0;
  const double ladder_s = cfg.backoff_timeout_s + cfg.turn_timeout_s + cfg.reapproach_timeout_s;
  double bound_max = 0.0;
  for (int i = 0; i < walled_trials; ++i) {
    std::mt19937 rng(2000 + i);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    sim::World world = openWorld();
    const double cx = 4.0 + u(rng), cy = 0.6 * (u(rng) - 0.5), half = 1.5;
    world.objects.push_back(box(sim::ObjectKind::Wall, cx - half, cy, 0.15, 2 * half + 0.15, 1.0));
    world.objects.push_back(box(sim::ObjectKind::Wall, cx + half, cy, 0.15, 2 * half + 0.15, 1.0));
    world.objects.push_back(box(sim::ObjectKind::Wall, cx, cy - half, 2 * half + 0.15, 0.15, 1.0));
    world.objects.push_back(box(sim::ObjectKind::Wall, cx, cy + half, 2 * half + 0.15, 0.15, 1.0));
    ClosedLoop c(world, 0.0, 0.0, 0.0, cfg);
    const double t0 = c.sim().timeS();
    std::vector<Eigen::Vector2d> line;
    for (int k = 0; k <= 60; ++k)
      line.emplace_back(cx * k / 60.0, cy * k / 60.0);
    c.setPlan(line);  // the planner did not know the room is closed
    const double travel_s = (cx - half) / 0.3;
    const double bound = travel_s + cfg.progress_timeout_s + cfg.max_recoveries * ladder_s + 5.0;
    bound_max = std::max(bound_max, bound);
    const ControllerState s = c.runPlan(bound);
    const bool ok = s == ControllerState::Aborted && !c.last().status.message.empty();
    aborted_ok += ok;
    if (ok)
      abort_time_sum += c.sim().timeS() - t0;
    addCycles(c);
    if (!quiet) {
      std::printf("walled-off %d: %s after %.1f s (bound %.0f s), collisions %u: %s\n", i,
                  go2_control::toString(s), c.sim().timeS() - t0, bound, c.sim().collisionCount(),
                  c.last().status.message.c_str());
    }
  }

  auto meanUs = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v)
      m += x;
    return v.empty() ? 0.0 : m / v.size() * 1e-3;
  };
  const double cycle_mean = meanUs(all_cycles);
  const char* env = std::getenv("GO2_BENCH_DIR");
  const std::string dir = env && *env ? env : "build/bench";
  mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/control.json";
  std::ofstream f(path);
  char buf[4096];
  std::snprintf(
      buf, sizeof(buf),
      "{\n  \"cross_track_rms_m\": %.4f,\n  \"collisions\": %u,\n  \"route_mean_speed_mps\": "
      "%.4f,\n"
      "  \"cycle_us\": %.2f,\n  \"cycle_us_p99\": %.2f,\n  \"cycle_us_max\": %.2f,\n"
      "  \"cycle_us_wall\": %.2f,\n  \"cycle_us_scan_steps\": %.2f,\n"
      "  \"cycle_us_other_steps\": %.2f,\n  \"route_length_m\": %.2f,\n"
      "  \"route_planned_m\": %.2f,\n  \"route_time_s\": %.2f,\n  \"route_legs_reached\": %d,\n"
      "  \"route_legs\": %zu,\n  \"route_falls\": %u,\n"
      "  \"escape_success_rate\": %.4f,\n  \"escape_trials\": %d,\n  \"escape_mean_time_s\": "
      "%.2f,\n"
      "  \"escape_collisions\": %d,\n  \"abort_correct\": %.4f,\n  \"abort_trials\": %d,\n"
      "  \"abort_mean_time_s\": %.2f,\n  \"abort_bound_s\": %.1f,\n"
      "  \"targets\": {\"cross_track_rms_m\": \"<= 0.10\", \"collisions\": \"<= 0\", "
      "\"route_mean_speed_mps\": \">= 0.3\", \"cycle_us\": \"<= 100\", "
      "\"escape_success_rate\": \">= 0.9\", \"abort_correct\": \">= 1.0\"}\n}\n",
      cte_rms, route_collisions, route_time > 0 ? route_len / route_time : 0.0, cycle_mean,
      percentile(all_cycles, 0.99) * 1e-3, percentile(all_cycles, 1.0) * 1e-3,
      meanUs(all_cycles_wall), meanUs(scan_cycles), meanUs(plain_cycles), route_len, planned_m,
      route_time, legs_reached, route.size(), route_falls, trials ? double(escaped) / trials : 0.0,
      trials, escaped ? escape_time_sum / escaped : 0.0, escape_collisions,
      walled_trials ? double(aborted_ok) / walled_trials : 0.0, walled_trials,
      aborted_ok ? abort_time_sum / aborted_ok : 0.0, bound_max);
  f << buf;
  std::printf("%s", buf);
  std::printf("bench_control: wrote %s\n", path.c_str());
  return 0;
}
