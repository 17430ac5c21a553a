// bench_sim_physics: speed of the full multibody simulation (physics + gait) on S2 against
// a rigid-trunk baseline in the same world and process, velocity tracking at 0.5 m/s, and
// falls under random command sequences on flat ground and on <= 5 cm rubble.
// Speeds are given twice: from thread CPU time (CLOCK_THREAD_CPUTIME_ID: the cost on one
// core, the number the targets are judged on, robust on a shared machine) and from the
// wall clock (what a run on this machine at this moment gave).
// Writes $GO2_BENCH_DIR/sim_physics.json (default build/bench). Usage:
//   bench_sim_physics [--fall-minutes M] [--fall-seeds N] [--rtf-only] [--rtf-sim-s S]
//   M: simulated minutes per fall test and seed (default 30); N: command seeds per fall
//   test (default 3); --rtf-only: speed only; S: simulated seconds per speed run (40).
#include "go2_params/package_path.h"
#include "go2_sim_bullet/scenario_loader.h"
#include "go2_sim_bullet/simulator.h"

#include <sys/stat.h>
#include <time.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <random>
#include <string>

using namespace go2_sim_bullet;

namespace {

double wallS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU time of this thread: what the simulation costs on one core, unaffected by other
// processes competing for the (shared) machine.
double cpuS() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timing {
  double wall_s = 0.0, cpu_s = 0.0;
};

// A random sport-mode command sequence: segments of 1-4 s, one in five is a stop.
struct RandomCommands {
  explicit RandomCommands(std::uint32_t seed) : rng(seed) {}
  Eigen::Vector3d next() {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (u(rng) < 0.2) {
      return Eigen::Vector3d::Zero();
    }
    return Eigen::Vector3d(-0.3 + 1.1 * u(rng), -0.4 + 0.8 * u(rng), -1.5 + 3.0 * u(rng));
  }
  double duration() { return std::uniform_real_distribution<double>(1.0, 4.0)(rng); }
  std::mt19937 rng;
};

// Runs `sim_s` of random commands; returns wall and CPU seconds. With half > 0 the robot
// is kept inside the box |x - cx|, |y - cy| < half by commands, never by teleporting: when
// it gets within 2 m of the box edge the random command is replaced by walking back
// (0.5 m/s, turning towards the centre) until it is within half / 2 of the centre;
// `*returns` counts these walks back.
Timing runRandom(Simulator& sim, double sim_s, std::uint32_t seed, double cx, double cy,
                 double half, std::uint32_t* returns = nullptr) {
  RandomCommands cmds(seed);
  const double t_end = sim.timeS() + sim_s;
  const double w0 = wallS(), c0 = cpuS();
  bool returning = false;
  while (sim.timeS() < t_end) {
    const Eigen::Vector3d c = cmds.next();
    const double seg_end = std::min(t_end, sim.timeS() + cmds.duration());
    while (sim.timeS() < seg_end) {
      const Eigen::Vector3d p = sim.basePose().translation();
      const double dx = cx - p.x(), dy = cy - p.y();
      if (half > 0.0 && !returning && (std::abs(dx) > half - 2.0 || std::abs(dy) > half - 2.0)) {
        returning = true;
        if (returns)
          ++*returns;
      } else if (returning && std::abs(dx) < 0.5 * half && std::abs(dy) < 0.5 * half) {
        returning = false;
      }
      if (returning) {
        const Eigen::Isometry3d b = sim.basePose();
        const double yaw = std::atan2(b.linear()(1, 0), b.linear()(0, 0));
        const double err = std::remainder(std::atan2(dy, dx) - yaw, 2.0 * M_PI);
        sim.setCmdVel(std::abs(err) < 0.8 ? 0.5 : 0.0, 0.0, std::clamp(2.0 * err, -1.5, 1.5));
      } else {
        sim.setCmdVel(c.x(), c.y(), c.z());
      }
      const auto before = sim.fallCount();
      sim.stepFor(0.1);
      if (sim.fallCount() != before) {
        const auto& q = sim.basePose();
        std::printf("  seed %u: fall at t=%.1f s at (%.2f %.2f) cmd (%.2f %.2f %.2f) z %.2f%s\n",
                    seed, sim.timeS(), q.translation().x(), q.translation().y(), c.x(), c.y(),
                    c.z(), q.translation().z(), returning ? " (walking back)" : "");
      }
    }
  }
  return Timing{wallS() - w0, cpuS() - c0};
}

// Where a speed run walks in S2: the north arm of the north-south corridor (clear), or
// along the rubble patch of the north-east lower room (x 16-27, y 12-14.5, <= 4 cm).
struct RtfRoute {
  double x_m, y_m, yaw_rad;
};
constexpr RtfRoute kCorridor{14.0, 12.0, M_PI / 2};
constexpr RtfRoute kRubblePatch{17.0, 13.25, 0.0};

// rtf of one configuration: S2, walking a fixed pattern (6 m, turn, 6 m back, ...) from
// `route`.
Timing rtfOnS2(const RobotModel& model, const Scenario& s2, bool rigid, double sim_s,
               std::uint64_t* steps, const RtfRoute& route = kCorridor) {
  SimulatorConfig c;
  c.rigid_base = rigid;

  Simulator sim(model, s2.world, c);
  sim.resetRobot(route.x_m, route.y_m, route.yaw_rad);
  const double w0 = wallS(), c0 = cpuS();
  const double t_end = sim.timeS() + sim_s;
  while (sim.timeS() < t_end) {
    // Walk 6 m up the corridor, turn around, walk back; repeat.
    sim.setCmdVel(0.5, 0.0, 0.0);
    sim.stepFor(std::min(6.0, t_end - sim.timeS()));
    sim.stepFor(std::min(6.0, t_end - sim.timeS()));
    sim.setCmdVel(0.0, 0.0, 1.0);
    sim.stepFor(std::max(0.0, std::min(M_PI + 0.4, t_end - sim.timeS())));
  }
  const Timing t{wallS() - w0, cpuS() - c0};
  if (sim.fallCount() != 0) {
    std::printf("  warning: %u falls during the speed run\n", sim.fallCount());
  }
  *steps = sim.stepCount();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  double fall_minutes = 30.0, rtf_sim_s = 40.0;
  int fall_seeds = 3;
  bool rtf_only = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--fall-minutes") == 0 && i + 1 < argc) {
      fall_minutes = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--fall-seeds") == 0 && i + 1 < argc) {
      fall_seeds = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--rtf-sim-s") == 0 && i + 1 < argc) {
      rtf_sim_s = std::max(1.0, std::atof(argv[++i]));
    } else if (std::strcmp(argv[i], "--rtf-only") == 0) {
      rtf_only = true;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--fall-minutes M] [--fall-seeds N] [--rtf-only] [--rtf-sim-s S]\n",
                   argv[0]);
      return 2;
    }
  }
  if (!(fall_minutes > 0.0)) {
    std::fprintf(stderr, "--fall-minutes must be > 0\n");
    return 2;
  }
  // The shipped files through the package path (devel or install space).
  std::string urdf_path, s2_path;
  try {
    urdf_path = go2_params::findPackageFile("go2_sim_bullet", "urdf/go2.urdf");
    s2_path = go2_params::findPackageFile("go2_rescue", "scenarios/s2.yaml");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim_physics: %s\n", e.what());
    return 1;
  }
  const RobotModel model = RobotModel::fromUrdfFile(urdf_path);
  const Scenario s2 = ScenarioLoader::loadFile(s2_path);

  // Best of three runs each (least disturbed), by CPU time and by wall time separately.
  Timing full{1e9, 1e9}, rigid{1e9, 1e9};
  std::uint64_t steps_full = 1, steps_rigid = 1;
  for (int rep = 0; rep < 3; ++rep) {
    const Timing f = rtfOnS2(model, s2, false, rtf_sim_s, &steps_full);
    full = Timing{std::min(full.wall_s, f.wall_s), std::min(full.cpu_s, f.cpu_s)};
    const Timing r = rtfOnS2(model, s2, true, rtf_sim_s, &steps_rigid);
    rigid = Timing{std::min(rigid.wall_s, r.wall_s), std::min(rigid.cpu_s, r.cpu_s)};
  }
  // The same walk on a rubble patch: more contacts per step.
  Timing rubble_t{1e9, 1e9};
  std::uint64_t steps_rubble = 1;
  for (int rep = 0; rep < 3; ++rep) {
    const Timing t = rtfOnS2(model, s2, false, rtf_sim_s, &steps_rubble, kRubblePatch);
    rubble_t = Timing{std::min(rubble_t.wall_s, t.wall_s), std::min(rubble_t.cpu_s, t.cpu_s)};
  }
  const double rtf_rubble = rtf_sim_s / rubble_t.cpu_s;
  const double rtf_rubble_wall = rtf_sim_s / rubble_t.wall_s;
  const double rtf_full = rtf_sim_s / full.cpu_s, rtf_full_wall = rtf_sim_s / full.wall_s;
  const double rtf_rigid = rtf_sim_s / rigid.cpu_s, rtf_rigid_wall = rtf_sim_s / rigid.wall_s;
  const double us_full = full.cpu_s / static_cast<double>(steps_full) * 1e6;
  const double us_rigid = rigid.cpu_s / static_cast<double>(steps_rigid) * 1e6;
  std::printf(
      "S2, best of 3 x %.0f s: full multibody rtf %.1f CPU / %.1f wall (%.1f us/step CPU), rigid "
      "base rtf %.1f CPU / %.1f wall (%.1f us/step CPU)\n",
      rtf_sim_s, rtf_full, rtf_full_wall, us_full, rtf_rigid, rtf_rigid_wall, us_rigid);
  std::printf("S2 rubble patch, best of 3 x %.0f s: full multibody rtf %.1f CPU / %.1f wall\n",
              rtf_sim_s, rtf_rubble, rtf_rubble_wall);
  if (rtf_only) {
    return 0;
  }

  // Velocity tracking at 0.5 m/s on flat ground: error of the gait-cycle mean velocity
  // (0.4 s window) and of the instantaneous velocity, sampled every 10 ms for 20 s.
  double vel_rms = 0.0, vel_rms_inst = 0.0;
  {
    Simulator sim(model, World(), SimulatorConfig());
    sim.setCmdVel(0.5, 0.0, 0.0);
    sim.stepFor(3.0);
    std::deque<Eigen::Vector3d> window;
    const int per_cycle = static_cast<int>(std::lround(sim.config().trot.period_s / 0.01));
    double se = 0.0, se_inst = 0.0;
    int n = 0, n_inst = 0;
    for (int i = 0; i < 2000; ++i) {
      sim.stepFor(0.01);
      const Eigen::Isometry3d p = sim.basePose();
      const double yaw = std::atan2(p.linear()(1, 0), p.linear()(0, 0));
      const Eigen::Vector3d vw = sim.baseLinearVelocityWorld();
      const Eigen::Vector3d v(std::cos(yaw) * vw.x() + std::sin(yaw) * vw.y(),
                              -std::sin(yaw) * vw.x() + std::cos(yaw) * vw.y(), 0.0);
      se_inst += (v - Eigen::Vector3d(0.5, 0, 0)).squaredNorm();
      ++n_inst;
      window.push_back(v);
      if (static_cast<int>(window.size()) > per_cycle) {
        window.pop_front();
      }
      if (static_cast<int>(window.size()) == per_cycle) {
        Eigen::Vector3d m = Eigen::Vector3d::Zero();
        for (const auto& x : window) {
          m += x;
        }
        m /= per_cycle;
        se += (m - Eigen::Vector3d(0.5, 0, 0)).squaredNorm();
        ++n;
      }
    }
    vel_rms = std::sqrt(se / n);
    vel_rms_inst = std::sqrt(se_inst / n_inst);
  }
  std::printf(
      "tracking at 0.5 m/s: rms error %.3f m/s (gait-cycle mean), %.3f m/s (instantaneous)\n",
      vel_rms, vel_rms_inst);

  // Falls under random commands: flat ground, then a 24 x 24 m field of <= 5 cm rubble.
  // Seed k (k = 0..N-1) uses command sequences 101 + k (flat) and 303 + k (rubble).
  const double fall_s = fall_minutes * 60.0;
  std::uint32_t falls_flat = 0, falls_rubble = 0, worst_rubble = 0, rubble_returns = 0;
  Timing t_flat, t_rubble;
  World rubble;
  {
    std::mt19937 rng(202);
    std::uniform_real_distribution<double> ux(-12.0, 12.0), us(0.06, 0.20), uh(0.01, 0.05),
        uyaw(0.0, M_PI);
    for (int i = 0; i < 24 * 24 * 3; ++i) {  // 3 blocks per m^2
      WorldObject o;
      o.kind = ObjectKind::Rubble;
      const double h = uh(rng);
      o.size_m = Eigen::Vector3d(us(rng), us(rng), h);
      o.centre_m = Eigen::Vector3d(ux(rng), ux(rng), 0.5 * h);
      o.yaw_rad = uyaw(rng);
      rubble.objects.push_back(o);
    }
  }
  for (int k = 0; k < fall_seeds; ++k) {
    {
      Simulator sim(model, World(), SimulatorConfig());
      const Timing t = runRandom(sim, fall_s, 101 + k, 0.0, 0.0, 0.0);
      t_flat.wall_s += t.wall_s;
      t_flat.cpu_s += t.cpu_s;
      falls_flat += sim.fallCount();
    }
    {
      Simulator sim(model, rubble, SimulatorConfig());
      const Timing t = runRandom(sim, fall_s, 303 + k, 0.0, 0.0, 10.0, &rubble_returns);
      t_rubble.wall_s += t.wall_s;
      t_rubble.cpu_s += t.cpu_s;
      falls_rubble += sim.fallCount();
      worst_rubble = std::max(worst_rubble, sim.fallCount());
      std::printf("  rubble seed %d: %u falls in %.0f min\n", 303 + k, sim.fallCount(),
                  fall_minutes);
    }
  }
  const double hours = fall_seeds * fall_s / 3600.0;
  const double total_s = fall_seeds * fall_s;
  std::printf(
      "random commands, %d x %.0f simulated min: %u falls on flat (rtf %.1f CPU), %u on rubble "
      "(rtf %.1f CPU, worst seed %u)\n",
      fall_seeds, fall_minutes, falls_flat, total_s / t_flat.cpu_s, falls_rubble,
      total_s / t_rubble.cpu_s, worst_rubble);

  const char* dir_env = std::getenv("GO2_BENCH_DIR");
  const std::string dir = dir_env && *dir_env ? dir_env : "build/bench";
  mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/sim_physics.json";
  std::ofstream out(path);
  out << "{\n"
      << "  \"rtf_physics\": " << rtf_full << ",\n"
      << "  \"rtf_physics_wall\": " << rtf_full_wall << ",\n"
      << "  \"rtf_physics_rubble\": " << rtf_rubble << ",\n"
      << "  \"rtf_physics_rubble_wall\": " << rtf_rubble_wall << ",\n"
      << "  \"rtf_rigid_base\": " << rtf_rigid << ",\n"
      << "  \"rtf_rigid_base_wall\": " << rtf_rigid_wall << ",\n"
      << "  \"us_per_step_physics\": " << us_full << ",\n"
      << "  \"us_per_step_rigid_base\": " << us_rigid << ",\n"
      << "  \"vel_rms_error_mps\": " << vel_rms << ",\n"
      << "  \"vel_rms_error_instant_mps\": " << vel_rms_inst << ",\n"
      << "  \"falls_flat_per_hour\": " << falls_flat / hours << ",\n"
      << "  \"falls_rubble_per_hour\": " << falls_rubble / hours << ",\n"
      << "  \"falls_rubble_worst_seed_per_hour\": " << worst_rubble / (fall_s / 3600.0) << ",\n"
      << "  \"fall_test_sim_minutes\": " << fall_minutes << ",\n"
      << "  \"fall_test_seeds\": " << fall_seeds << ",\n"
      << "  \"rubble_walks_back_per_hour\": " << rubble_returns / hours << ",\n"
      << "  \"rtf_flat_random\": " << total_s / t_flat.cpu_s << ",\n"
      << "  \"rtf_rubble_random\": " << total_s / t_rubble.cpu_s << ",\n"
      << "  \"rtf_flat_random_wall\": " << total_s / t_flat.wall_s << ",\n"
      << "  \"rtf_rubble_random_wall\": " << total_s / t_rubble.wall_s << ",\n"
      << "  \"targets\": {\"rtf_physics\": \">= 50\", \"vel_rms_error_mps\": \"<= 0.1\", "
         "\"falls_flat_per_hour\": \"<= 0\", \"falls_rubble_per_hour\": \"<= 2\"}\n"
      << "}\n";
  std::printf("wrote %s\n", path.c_str());
  return out ? 0 : 1;
}
