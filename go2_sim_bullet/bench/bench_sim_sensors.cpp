// Sensor benchmark: lidar rays/s for Bullet rayTest (baselines: the physics'
// primitives and the triangle mesh) and every Embree mode on the same scans,
// one core; camera ms per frame. Main world: the real S2 scenario through the
// scenario loader (go2_rescue/scenarios/s2.yaml, found through the package path).
// Lidar rays are cast as the LidarModel does (castFan, one fan per scan).
// Times are the benchmark thread's CPU time, best of 2-5 runs (wall clock only
// for the 2-thread camera). Writes $GO2_BENCH_DIR/sim_sensors.json (default build/bench).
#include <go2_params/package_path.h>
#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/embree_ray_caster.h>
#include <go2_sim_bullet/lidar_model.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/scenario_loader.h>
#include <go2_sim_bullet/sensor_bench_world.h>
#include <go2_sim_bullet/sensor_sim_inputs.h>
#include <go2_sim_bullet/sensor_suite.h>
#include <go2_sim_bullet/simulator.h>
#include <sched.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace go2_sim_bullet;

namespace {

constexpr double kLidarHeightM = 0.45, kCameraHeightM = 0.35;

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU time of the calling thread: single-thread numbers do not count the time
// this process is descheduled by the other processes on this shared machine.
double threadCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Best of `repeats` runs of `fn`: thread CPU seconds, or wall seconds if `wall`.
double bestOf(int repeats, const std::function<void()>& fn, bool wall = false) {
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = wall ? nowS() : threadCpuS();
    fn();
    best = std::min(best, (wall ? nowS() : threadCpuS()) - t0);
  }
  return best;
}

const std::pair<EmbreeRayMode, const char*> kModes[] = {{EmbreeRayMode::Single, "single"},
                                                        {EmbreeRayMode::Packet8, "packet8"},
                                                        {EmbreeRayMode::Packet16, "packet16"},
                                                        {EmbreeRayMode::Stream, "stream"}};

// Measures `world`; keys are prefixed with `prefix`. `full` adds the per-mode
// and threading variants.
void benchWorld(const World& world, const std::string& prefix, bool full,
                std::map<std::string, double>& out) {
  auto key = [&](const std::string& k) -> double& { return out[prefix + k]; };
  LidarModel lidar{LidarConfig()};  // defaults: 16 x 360, 12 m
  const auto poses = freeSensorPoses(world, 40, kLidarHeightM);
  std::vector<std::vector<Ray>> scans;
  for (const auto& T : poses) {
    std::vector<Ray> rays(lidar.beamsPerScan());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      rays[i].origin_m = T.translation().cast<float>();
      rays[i].direction = T.linear().cast<float>() * lidar.directions()[i];
    }
    scans.push_back(std::move(rays));
  }
  const double rays_total = static_cast<double>(scans.size() * lidar.beamsPerScan());
  key("world_objects") = static_cast<double>(world.objects.size());
  key("bench_poses") = static_cast<double>(poses.size());

  // What ships: LidarModel::scan casts its beams as one RayFan per scan (castFan,
  // sensor-frame directions rotated by the caster); cast() on per-ray Ray structs is
  // timed only as lidar_mrays_per_s_embree_cast, for comparison.
  std::vector<float> dir_x, dir_y, dir_z;
  for (const Eigen::Vector3f& d : lidar.directions()) {
    dir_x.push_back(d.x());
    dir_y.push_back(d.y());
    dir_z.push_back(d.z());
  }
  std::vector<RayFan> fans;
  for (const auto& T : poses) {
    RayFan fan;
    fan.origin_m = T.translation().cast<float>();
    fan.rotation = T.linear().cast<float>();
    fan.dir_x = dir_x.data();
    fan.dir_y = dir_y.data();
    fan.dir_z = dir_z.data();
    fan.count = dir_x.size();
    fans.push_back(fan);
  }
  const std::size_t n_beams = dir_x.size();
  std::vector<float> range(n_beams), abs_cos(n_beams);
  std::vector<std::int32_t> object(n_beams);
  const FanHits fan_hits{range.data(), object.data(), abs_cos.data()};
  std::vector<std::vector<float>> reference(scans.size());  // ranges (+inf: miss)
  std::vector<std::vector<float>> embree_ranges(scans.size());
  auto time_backend = [&](const RayCaster& caster, int repeats,
                          std::vector<std::vector<float>>* keep) {
    const double t = bestOf(repeats, [&] {
      for (std::size_t s = 0; s < fans.size(); ++s) {
        caster.castFan(fans[s], 0.f, 12.f, fan_hits, RayPattern::Scan);
        if (keep)
          (*keep)[s] = range;
      }
    });
    return rays_total / t / 1e6;
  };

  RayCasterOptions prim_opt;
  prim_opt.backend = RayBackend::Bullet;
  prim_opt.bullet_triangle_mesh = false;
  double t0 = nowS();
  auto bullet_prim = makeRayCaster(world, prim_opt);
  key("bullet_build_ms") = 1e3 * (nowS() - t0);
  key("lidar_mrays_per_s_bullet") = time_backend(*bullet_prim, 2, nullptr);
  RayCasterOptions mesh_opt;
  mesh_opt.backend = RayBackend::Bullet;
  auto bullet = makeRayCaster(world, mesh_opt);
  key("lidar_mrays_per_s_bullet_mesh") = time_backend(*bullet, 2, &reference);
  const double bullet_best =
      std::max(key("lidar_mrays_per_s_bullet"), key("lidar_mrays_per_s_bullet_mesh"));

  const RayCasterOptions default_opt;
  for (const auto& [mode, label] : kModes) {
    if (!full && mode != default_opt.embree_mode)
      continue;
    RayCasterOptions opt;
    opt.embree_mode = mode;
    t0 = nowS();
    EmbreeRayCaster embree(world, opt);
    const double build_ms = 1e3 * (nowS() - t0);
    const double mrays = time_backend(embree, 5, nullptr);
    if (full)
      key(std::string("lidar_mrays_per_s_embree_") + label) = mrays;
    if (mode != default_opt.embree_mode)
      continue;
    key("lidar_mrays_per_s_embree") = mrays;
    key("lidar_mrays_per_s_embree_cast") = rays_total /
                                           bestOf(5,
                                                  [&] {
                                                    std::vector<RayHit> h;
                                                    for (const auto& scan : scans)
                                                      embree.cast(scan, 0.f, 12.f, h);
                                                  }) /
                                           1e6;
    const double wall_s = bestOf(
        5,
        [&] {
          for (const RayFan& fan : fans)
            embree.castFan(fan, 0.f, 12.f, fan_hits, RayPattern::Scan);
        },
        true);
    key("lidar_mrays_per_s_embree_wall") = rays_total / wall_s / 1e6;
    key("embree_build_ms") = build_ms;
    key("embree_triangles") = static_cast<double>(embree.triangleCount());
    // Agreement with the Bullet mesh on the same beams (same triangles).
    time_backend(embree, 1, &embree_ranges);
    double agree = 0, compared = 0;
    for (std::size_t s = 0; s < fans.size(); ++s) {
      for (std::size_t i = 0; i < n_beams; ++i) {
        const float a = embree_ranges[s][i], b = reference[s][i];
        compared += 1;
        if (std::isfinite(a) == std::isfinite(b) && (!std::isfinite(a) || std::abs(a - b) < 0.02f))
          agree += 1;
      }
    }
    key("backend_agreement_fraction") = agree / compared;
  }
  key("embree_speedup_vs_bullet") = key("lidar_mrays_per_s_embree") / bullet_best;

  // Full lidar model (rays + noise + points) with the default backend.
  auto caster = makeRayCaster(world, default_opt);
  LidarScan scan;
  const double t_lidar = bestOf(3, [&] {
    for (const auto& T : poses)
      lidar.scan(*caster, T, scan);
  });
  key("lidar_ms_per_scan") = 1e3 * t_lidar / poses.size();

  // Camera: default 320 x 240, along each pose's heading.
  auto render_all = [&](const CameraModel& camera, const RayCaster& c, std::size_t n) {
    CameraFrame frame;
    for (std::size_t i = 0; i < std::min(n, poses.size()); ++i) {
      Eigen::Isometry3d T = poses[i];
      T.translation().z() = kCameraHeightM;
      T.linear() = T.linear() * CameraModel::linkToOptical();
      camera.render(c, T, frame);
    }
  };
  const CameraConfig cam_cfg;
  const CameraModel camera(cam_cfg, world);
  const double t_cam = bestOf(3, [&] { render_all(camera, *caster, poses.size()); });
  key("camera_ms_per_frame") = 1e3 * t_cam / poses.size();
  key("camera_ms_per_frame_wall") =
      1e3 *
      bestOf(
          3, [&] { render_all(camera, *caster, poses.size()); }, true) /
      poses.size();
  key("camera_mrays_per_s") =
      static_cast<double>(poses.size()) * cam_cfg.width * cam_cfg.height / t_cam / 1e6;
  if (!full)
    return;

  // All sensors at default rates (lidar 10 Hz, camera 10 Hz, IMU 200 Hz) driven
  // by a 1 kHz step loop for 10 s of sim time along the poses: the CPU the
  // sensors need per sim second on the simulation thread bounds rtf_full from
  // above (physics excluded). "_async": camera 50 ms latency, rendered on a
  // second thread (only the simulation thread's CPU is counted).
  auto run_suite = [&](const SensorSuiteConfig& cfg) {
    const int steps = 10000;
    SensorOutputs so;
    const double t = bestOf(2, [&] {
      SensorSuite suite(world, cfg);
      for (int k = 0; k < steps; ++k) {
        SensorInputs in;
        in.sim_time_s = 0.001 * k;
        const Eigen::Isometry3d& T = poses[static_cast<std::size_t>(k / 250) % poses.size()];
        in.T_map_lidar = T;
        in.T_map_camera_optical = T;
        in.T_map_camera_optical.translation().z() = kCameraHeightM;
        in.T_map_camera_optical.linear() = T.linear() * CameraModel::linkToOptical();
        suite.step(in, so);
      }
    });
    return t / (0.001 * steps);
  };
  SensorSuiteConfig sync_suite;  // synchronous camera, no latency
  sync_suite.camera_async = false;
  sync_suite.camera_latency_s = 0.0;
  key("sensors_cpu_s_per_sim_s") = run_suite(sync_suite);
  key("rtf_sensors_only") = 1.0 / key("sensors_cpu_s_per_sim_s");
  SensorSuiteConfig async_cfg;
  async_cfg.camera_latency_s = 0.05;
  async_cfg.camera_async = true;
  key("sensors_cpu_s_per_sim_s_async") = run_suite(async_cfg);
  key("rtf_sensors_only_async") = 1.0 / key("sensors_cpu_s_per_sim_s_async");
  for (const auto& [mode, label] : kModes) {
    RayCasterOptions opt;
    opt.embree_tile_mode = mode;
    EmbreeRayCaster embree(world, opt);
    const double t = bestOf(3, [&] { render_all(camera, embree, poses.size()); });
    key(std::string("camera_ms_per_frame_embree_") + label) = 1e3 * t / poses.size();
  }
  // The kernels' ISA: the pinned default (avx2) against Embree's own pick (native, the
  // baseline) and the others this CPU runs (docs/sim_sensors.md, "Kernel ISA").
  for (const char* isa : {"native", "avx2", "avx512", "sse4.2"}) {
    if (!cpuSupportsEmbreeIsa(isa))
      continue;
    RayCasterOptions opt;
    opt.embree_isa = isa;
    EmbreeRayCaster embree(world, opt);
    const double t = bestOf(3, [&] { render_all(camera, embree, poses.size()); });
    key(std::string("camera_ms_per_frame_isa_") + isa) = 1e3 * t / poses.size();
  }
  if (cpuSupportsEmbreeIsa("avx2")) {  // native always runs
    key("camera_isa_avx2_over_native") =
        key("camera_ms_per_frame_isa_avx2") / key("camera_ms_per_frame_isa_native");
  }
  CameraConfig cfg2;
  cfg2.render_threads = 2;
  const CameraModel camera2(cfg2, world);
  const double t2 = bestOf(
      3, [&] { render_all(camera2, *caster, poses.size()); }, true);
  key("camera_ms_per_frame_2threads") = 1e3 * t2 / poses.size();
  const double t_cam_bullet = bestOf(1, [&] { render_all(camera, *bullet, 4); });
  key("camera_ms_per_frame_bullet_mesh") = 1e3 * t_cam_bullet / 4;
  const double t_cam_prim = bestOf(1, [&] { render_all(camera, *bullet_prim, 4); });
  key("camera_ms_per_frame_bullet") = 1e3 * t_cam_prim / 4;
}

double processCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct FullTiming {
  double thread_cpu_s = 0, process_cpu_s = 0, wall_s = 0, sim_s = 0;
  std::uint32_t falls = 0;
  std::uint64_t scans = 0, frames = 0, imus = 0;
};

// The simulation loop of the SimNodelet without ROS: physics + gait (multibody, 1 kHz,
// gait 500 Hz) on S2 walking up and down the north-south corridor, and (if `cfg`) the
// SensorSuite after every step at its rates, as the SensorPublisherHook runs it.
FullTiming runFull(const RobotModel& model, const World& world, const SensorSuiteConfig* cfg,
                   double sim_s) {
  Simulator sim(model, world, SimulatorConfig());
  sim.resetRobot(14.0, 12.0, M_PI / 2);
  std::unique_ptr<SensorSuite> suite;
  if (cfg)
    suite = std::make_unique<SensorSuite>(world, *cfg);
  SimSensorInputs inputs;
  SensorOutputs out;
  FullTiming r;
  const double w0 = nowS(), c0 = threadCpuS(), p0 = processCpuS();
  const double t0 = sim.timeS(), t_end = t0 + sim_s;
  while (sim.timeS() < t_end) {
    const double phase = std::fmod(sim.timeS() - t0, 12.0 + M_PI + 0.4);
    if (phase < 12.0) {
      sim.setCmdVel(0.5, 0.0, 0.0);
    } else {
      sim.setCmdVel(0.0, 0.0, 1.0);
    }
    sim.step();
    if (suite) {
      suite->step(inputs.update(sim), out);
      r.scans += out.lidar_ready;
      r.frames += out.camera_ready;
      r.imus += out.imu_ready;
    }
  }
  r.thread_cpu_s = threadCpuS() - c0;
  r.process_cpu_s = processCpuS() - p0;
  r.wall_s = nowS() - w0;
  r.sim_s = sim.timeS() - t0;
  r.falls = sim.fallCount();
  return r;
}

// rtf_full: physics + gait + all sensors at their default rates on S2, one simulation
// thread. Reported from thread CPU time (the machine is shared; the cost on one core),
// the process CPU time (includes the async camera worker: the one-core cost) and wall.
void benchFull(const World& world, std::map<std::string, double>& out) {
  const RobotModel model =
      RobotModel::fromUrdfFile(go2_params::findPackageFile("go2_sim_bullet", "urdf/go2.urdf"));
  const double sim_s = 20.0;
  auto best = [&](const SensorSuiteConfig* cfg) {
    FullTiming b;
    for (int i = 0; i < 2; ++i) {
      const FullTiming t = runFull(model, world, cfg, sim_s);
      if (i == 0 || t.thread_cpu_s < b.thread_cpu_s)
        b = t;
    }
    return b;
  };
  const FullTiming phys = best(nullptr);
  out["rtf_physics_only"] = phys.sim_s / phys.thread_cpu_s;
  SensorSuiteConfig sync_cfg;
  sync_cfg.camera_async = false;
  sync_cfg.camera_latency_s = 0.0;
  const FullTiming sync = best(&sync_cfg);
  out["rtf_full_sync"] = sync.sim_s / sync.thread_cpu_s;
  out["rtf_full_sync_wall"] = sync.sim_s / sync.wall_s;
  SensorSuiteConfig async_cfg;
  async_cfg.camera_async = true;
  async_cfg.camera_latency_s = 0.08;
  const FullTiming async = best(&async_cfg);
  out["rtf_full_async"] = async.sim_s / async.thread_cpu_s;
  out["rtf_full_async_process_cpu"] = async.sim_s / async.process_cpu_s;
  out["rtf_full_async_wall"] = async.sim_s / async.wall_s;
  SensorSuiteConfig nocam_cfg;
  nocam_cfg.camera_enabled = false;
  const FullTiming nocam = best(&nocam_cfg);
  out["rtf_full_no_camera"] = nocam.sim_s / nocam.thread_cpu_s;
  const SensorSuiteConfig def_cfg;  // the shipped defaults
  const FullTiming def = def_cfg.camera_async ? async : best(&def_cfg);
  out["rtf_full"] = def.sim_s / def.thread_cpu_s;
  out["rtf_full_one_core"] = def.sim_s / def.process_cpu_s;
  out["rtf_full_falls"] = static_cast<double>(def.falls);
  out["rtf_full_scans_per_sim_s"] = static_cast<double>(def.scans) / def.sim_s;
  out["rtf_full_frames_per_sim_s"] = static_cast<double>(def.frames) / def.sim_s;
  out["rtf_full_imu_per_sim_s"] = static_cast<double>(def.imus) / def.sim_s;
  out["rtf_full_wall"] = def.sim_s / def.wall_s;
  // The default configuration pinned to ONE cpu (the camera worker inherits the
  // mask): its wall clock is the real one-core speed, including the other
  // processes of this shared machine; process CPU as above.
  cpu_set_t saved, one;
  if (sched_getaffinity(0, sizeof(saved), &saved) == 0) {
    CPU_ZERO(&one);
    CPU_SET(sched_getcpu(), &one);
    if (sched_setaffinity(0, sizeof(one), &one) == 0) {
      const FullTiming pinned = best(&def_cfg);
      out["rtf_full_pinned_one_core_wall"] = pinned.sim_s / pinned.wall_s;
      out["rtf_full_pinned_one_core_process_cpu"] = pinned.sim_s / pinned.process_cpu_s;
      sched_setaffinity(0, sizeof(saved), &saved);
    }
  }
}

// Quick camera/lidar timing only (--camera-only): the default camera and every tile
// mode, and the default lidar, on `world`; for profiling, writes no JSON.
void benchCameraQuick(const World& world, int repeats, bool modes,
                      std::map<std::string, double>& out) {
  const auto poses = freeSensorPoses(world, 40, kLidarHeightM);
  LidarModel lidar{LidarConfig()};
  auto caster = makeRayCaster(world);
  LidarScan scan;
  const double t_lidar = bestOf(repeats, [&] {
    for (const auto& T : poses)
      lidar.scan(*caster, T, scan);
  });
  out["lidar_ms_per_scan"] = 1e3 * t_lidar / poses.size();
  auto render_all = [&](const CameraModel& camera, const RayCaster& c) {
    CameraFrame frame;
    for (const auto& pose : poses) {
      Eigen::Isometry3d T = pose;
      T.translation().z() = kCameraHeightM;
      T.linear() = T.linear() * CameraModel::linkToOptical();
      camera.render(c, T, frame);
    }
  };
  const CameraModel camera(CameraConfig(), world);
  out["camera_ms_per_frame"] =
      1e3 * bestOf(repeats, [&] { render_all(camera, *caster); }) / poses.size();
  for (int i = 0; i < repeats; ++i) {  // robust vs not, interleaved (load changes)
    for (const bool robust : {true, false}) {
      RayCasterOptions opt;
      opt.embree_robust = robust;
      EmbreeRayCaster embree(world, opt);
      double& best = out[robust ? "camera_ms_per_frame_robust" : "camera_ms_per_frame_not_robust"];
      const double t = 1e3 * bestOf(1, [&] { render_all(camera, embree); }) / poses.size();
      best = i == 0 ? t : std::min(best, t);
    }
  }
  for (const auto& [mode, label] : kModes) {
    if (!modes)
      break;
    RayCasterOptions opt;
    opt.embree_tile_mode = mode;
    EmbreeRayCaster embree(world, opt);
    out[std::string("camera_ms_per_frame_embree_") + label] =
        1e3 * bestOf(repeats, [&] { render_all(camera, embree); }) / poses.size();
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string s2_path = argc > 1 ? argv[1] : "";
  std::map<std::string, double> out;
  World s2;
  try {
    if (s2_path.empty())  // the shipped S2 through the package path
      s2_path = go2_params::findPackageFile("go2_rescue", "scenarios/s2.yaml");
    s2 = ScenarioLoader::loadFile(s2_path).world;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim_sensors: cannot load the S2 scenario %s: %s\n", s2_path.c_str(),
                 e.what());
    return 1;
  }
  if (argc > 2 && std::string(argv[2]) == "--camera-only") {
    benchCameraQuick(s2, argc > 3 ? std::atoi(argv[3]) : 5,
                     argc > 4 && std::string(argv[4]) == "modes", out);
    for (const auto& [k, v] : out)
      std::printf("%-40s %10.3f\n", k.c_str(), v);
    return 0;
  }
  benchFull(s2, out);
  if (argc > 2 && std::string(argv[2]) == "--full-only") {
    for (const auto& [k, v] : out)
      std::printf("%-40s %10.3f\n", k.c_str(), v);
    return 0;
  }
  benchWorld(s2, "", true, out);

  const char* env = std::getenv("GO2_BENCH_DIR");
  const std::string dir = env && *env ? env : "build/bench";
  mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/sim_sensors.json";
  std::ofstream f(path);
  f << "{\n";
  for (const auto& [k, v] : out) {
    f << "  \"" << k << "\": " << v << ",\n";
    std::printf("%-40s %10.3f\n", k.c_str(), v);
  }
  const std::string backend = makeRayCaster(World())->name();
  f << "  \"default_backend\": \"" << backend << "\",\n";
  f << "  \"targets\": {\"lidar_mrays_per_s_embree\": \">= 5\", "
       "\"embree_speedup_vs_bullet\": \">= 5\", \"rtf_full\": \">= 30\", \"rtf_full_one_core\": "
       "\">= 30\"}\n}\n";
  std::printf("default backend: %s\nwrote %s\n", backend.c_str(), path.c_str());
  return f.good() ? 0 : 1;
}
