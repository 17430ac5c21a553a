// Sensor benchmark on the S2-like world (makeS2LikeWorld; swap in the loader's
// S2 world when it exists): lidar rays/s for Bullet rayTest (baseline: primitives
// and triangle mesh) and every
// Embree mode on the same scans, one core; camera ms per frame; writes
// $GO2_BENCH_DIR/sim_sensors.json (default build/bench).
#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/embree_ray_caster.h>
#include <go2_sim_bullet/lidar_model.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/sensor_bench_world.h>

#include <sys/stat.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

using namespace go2_sim_bullet;

namespace {

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best of `repeats` timings of `fn` (seconds); best-of filters out the other
// processes on this shared machine.
double bestOf(int repeats, const std::function<void()>& fn) {
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = nowS();
    fn();
    best = std::min(best, nowS() - t0);
  }
  return best;
}

std::vector<std::vector<Ray>> lidarRays(const LidarModel& lidar,
                                        const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<std::vector<Ray>> scans;
  for (const auto& T : poses) {
    std::vector<Ray> rays(lidar.beamsPerScan());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      rays[i].origin_m = T.translation().cast<float>();
      rays[i].direction = T.linear().cast<float>() * lidar.directions()[i];
    }
    scans.push_back(std::move(rays));
  }
  return scans;
}

}  // namespace

int main() {
  const World world = makeS2LikeWorld();
  const LidarConfig lidar_cfg;  // defaults: 16 x 360, 12 m
  LidarModel lidar(lidar_cfg);
  const auto poses = s2LikeSensorPoses(world, 40, 0.45);
  const auto scans = lidarRays(lidar, poses);
  const double rays_total = static_cast<double>(scans.size() * lidar.beamsPerScan());
  const float max_r = static_cast<float>(lidar_cfg.max_range_m);

  std::map<std::string, double> out;
  out["world_objects"] = static_cast<double>(world.objects.size());
  out["lidar_beams_per_scan"] = static_cast<double>(lidar.beamsPerScan());

  std::vector<std::vector<RayHit>> reference(scans.size());
  auto time_backend = [&](const RayCaster& caster, int repeats, bool keep) {
    std::vector<RayHit> hits;
    const double t = bestOf(repeats, [&] {
      for (std::size_t s = 0; s < scans.size(); ++s) {
        caster.cast(scans[s], 0.f, max_r, hits);
        if (keep)
          reference[s] = hits;
      }
    });
    return rays_total / t / 1e6;
  };

  // Baselines: Bullet rayTest on the physics' primitives and on the triangle mesh.
  RayCasterOptions prim_opt;
  prim_opt.backend = RayBackend::Bullet;
  prim_opt.bullet_triangle_mesh = false;
  double t0 = nowS();
  auto bullet_prim = makeRayCaster(world, prim_opt);
  out["bullet_build_ms"] = 1e3 * (nowS() - t0);
  out["lidar_mrays_per_s_bullet"] = time_backend(*bullet_prim, 2, false);
  RayCasterOptions mesh_opt;
  mesh_opt.backend = RayBackend::Bullet;
  t0 = nowS();
  auto bullet = makeRayCaster(world, mesh_opt);
  out["bullet_mesh_build_ms"] = 1e3 * (nowS() - t0);
  out["lidar_mrays_per_s_bullet_mesh"] = time_backend(*bullet, 2, true);
  const double bullet_best =
      std::max(out["lidar_mrays_per_s_bullet"], out["lidar_mrays_per_s_bullet_mesh"]);

  const std::pair<EmbreeRayMode, const char*> modes[] = {{EmbreeRayMode::Single, "single"},
                                                         {EmbreeRayMode::Packet8, "packet8"},
                                                         {EmbreeRayMode::Packet16, "packet16"},
                                                         {EmbreeRayMode::Stream, "stream"}};
  RayCasterOptions default_opt;  // the default backend and mode
  double agree = 0, compared = 0;
  for (const auto& [mode, label] : modes) {
    RayCasterOptions opt;
    opt.embree_mode = mode;
    t0 = nowS();
    EmbreeRayCaster embree(world, opt);
    const double build_ms = 1e3 * (nowS() - t0);
    const double mrays = time_backend(embree, 5, false);
    out[std::string("lidar_mrays_per_s_embree_") + label] = mrays;
    if (mode == default_opt.embree_mode) {
      out["lidar_mrays_per_s_embree"] = mrays;
      out["embree_build_ms"] = build_ms;
      out["embree_triangles"] = static_cast<double>(embree.triangleCount());
      // Agreement with the Bullet mesh on the same beams (same triangles).
      std::vector<RayHit> hits;
      for (std::size_t s = 0; s < scans.size(); ++s) {
        embree.cast(scans[s], 0.f, max_r, hits);
        for (std::size_t i = 0; i < hits.size(); ++i) {
          const RayHit& a = hits[i];
          const RayHit& b = reference[s][i];
          compared += 1;
          if (a.hit == b.hit && (!a.hit || std::abs(a.range_m - b.range_m) < 0.02f))
            agree += 1;
        }
      }
    }
  }
  out["backend_agreement_fraction"] = agree / compared;
  out["embree_speedup_vs_bullet"] = out["lidar_mrays_per_s_embree"] / bullet_best;

  // Full lidar model (rays + noise + points) with the default backend.
  auto caster = makeRayCaster(world, default_opt);
  LidarScan scan;
  const double t_lidar = bestOf(3, [&] {
    for (const auto& T : poses)
      lidar.scan(*caster, T, scan);
  });
  out["lidar_ms_per_scan"] = 1e3 * t_lidar / poses.size();

  // Camera: default 320 x 240, looking along each pose's heading from 0.35 m.
  CameraModel camera(CameraConfig(), world);
  CameraFrame frame;
  auto render_all = [&](const RayCaster& c, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Isometry3d T = poses[i];
      T.translation().z() = 0.35;
      T.linear() = T.linear() * CameraModel::linkToOptical();
      camera.render(c, T, frame);
    }
  };
  const double t_cam = bestOf(3, [&] { render_all(*caster, poses.size()); });
  out["camera_ms_per_frame"] = 1e3 * t_cam / poses.size();
  out["camera_mrays_per_s"] =
      static_cast<double>(poses.size()) * frame.width * frame.height / t_cam / 1e6;
  for (const auto& [mode, label] : modes) {
    RayCasterOptions opt;
    opt.embree_tile_mode = mode;
    EmbreeRayCaster embree(world, opt);
    const double t = bestOf(3, [&] { render_all(embree, poses.size()); });
    out[std::string("camera_ms_per_frame_embree_") + label] = 1e3 * t / poses.size();
  }
  {
    CameraConfig cfg2;
    cfg2.render_threads = 2;
    CameraModel camera2(cfg2, world);
    const double t2 = bestOf(3, [&] {
      for (const auto& pose : poses) {
        Eigen::Isometry3d T = pose;
        T.translation().z() = 0.35;
        T.linear() = T.linear() * CameraModel::linkToOptical();
        camera2.render(*caster, T, frame);
      }
    });
    out["camera_ms_per_frame_2threads"] = 1e3 * t2 / poses.size();
  }
  const double t_cam_bullet = bestOf(1, [&] { render_all(*bullet, 4); });
  out["camera_ms_per_frame_bullet"] = 1e3 * t_cam_bullet / 4;

  const char* env = std::getenv("GO2_BENCH_DIR");
  const std::string dir = env && *env ? env : "build/bench";
  mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/sim_sensors.json";
  std::ofstream f(path);
  f << "{\n";
  for (const auto& [k, v] : out) {
    f << "  \"" << k << "\": " << v << ",\n";
    std::printf("%-36s %10.3f\n", k.c_str(), v);
  }
  f << "  \"default_backend\": \"" << caster->name() << "\",\n";
  f << "  \"targets\": {\"lidar_mrays_per_s_embree\": \">= 5\", "
       "\"embree_speedup_vs_bullet\": \">= 5\"}\n}\n";
  std::printf("default backend: %s\nwrote %s\n", caster->name().c_str(), path.c_str());
  return f.good() ? 0 : 1;
}
