// bench_mapping: scan insertion of go2_mapping (FastScanInserter + 2-D layers)
// against plain OcTree::insertPointCloud on the same scans in the same process.
// Writes $GO2_BENCH_DIR/mapping.json (default build/bench).
//   bench_mapping [--scans N] [--step M] [--scans-file F] [--write-scans F]
// Scans: a deterministic S2-like sequence (SyntheticWorld::building, 16 x 360
// lidar by analytic ray casting along a loop path) or a recorded file
// (binary: "GO2SCANS1\n", then per scan float32 origin[3], uint32 n, float32 xyz[n][3]).
#include <sys/stat.h>
#include <time.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "go2_mapping/occupancy_mapper.h"
#include "go2_mapping/synthetic_world.h"
#include "go2_mapping/tree_comparison.h"

namespace {

struct Scan {
  octomap::point3d origin;
  std::vector<octomap::point3d> points;
};

const char kMagic[] = "GO2SCANS1\n";

bool readScans(const std::string& path, std::vector<Scan>* scans) {
  std::ifstream f(path, std::ios::binary);
  char magic[sizeof(kMagic) - 1];
  if (!f.read(magic, sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(magic)) != 0) {
    std::cerr << "bench_mapping: " << path << ": not a GO2SCANS1 file\n";
    return false;
  }
  while (true) {
    float o[3];
    uint32_t n;
    if (!f.read(reinterpret_cast<char*>(o), sizeof(o)))
      break;
    if (!f.read(reinterpret_cast<char*>(&n), sizeof(n)) || n > 10000000) {
      std::cerr << "bench_mapping: " << path << ": truncated scan header\n";
      return false;
    }
    Scan s;
    s.origin = octomap::point3d(o[0], o[1], o[2]);
    std::vector<float> xyz(size_t(n) * 3);
    if (!f.read(reinterpret_cast<char*>(xyz.data()), std::streamsize(xyz.size() * 4))) {
      std::cerr << "bench_mapping: " << path << ": truncated scan data\n";
      return false;
    }
    for (uint32_t i = 0; i < n; ++i)
      s.points.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    scans->push_back(std::move(s));
  }
  return !scans->empty();
}

void writeScans(const std::string& path, const std::vector<Scan>& scans) {
  std::ofstream f(path, std::ios::binary);
  f.write(kMagic, sizeof(kMagic) - 1);
  for (const Scan& s : scans) {
    const float o[3] = {s.origin.x(), s.origin.y(), s.origin.z()};
    const uint32_t n = uint32_t(s.points.size());
    f.write(reinterpret_cast<const char*>(o), sizeof(o));
    f.write(reinterpret_cast<const char*>(&n), sizeof(n));
    for (const auto& p : s.points) {
      const float xyz[3] = {p.x(), p.y(), p.z()};
      f.write(reinterpret_cast<const char*>(xyz), sizeof(xyz));
    }
  }
}

// CPU time of this thread [ms]: the machine is shared, so wall time would
// count other processes' time slices; wall-clock speedup is reported too.
struct Stamp {
  double cpu_ms, wall_ms;
};

Stamp now() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
          .count();
  return {double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6, wall};
}

double ms(const Stamp& a, const Stamp& b) {
  return b.cpu_ms - a.cpu_ms;
}
double wallMs(const Stamp& a, const Stamp& b) {
  return b.wall_ms - a.wall_ms;
}

}  // namespace

int main(int argc, char** argv) {
  int n_scans = 200;
  double step_m = 0.1;  // 1 m/s at 10 Hz
  std::string scans_file, write_file;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scans" && i + 1 < argc) {
      n_scans = std::atoi(argv[++i]);
    } else if (a == "--step" && i + 1 < argc) {
      step_m = std::atof(argv[++i]);
    } else if (a == "--scans-file" && i + 1 < argc) {
      scans_file = argv[++i];
    } else if (a == "--write-scans" && i + 1 < argc) {
      write_file = argv[++i];
    } else {
      std::cerr << "usage: bench_mapping [--scans N] [--step M] [--scans-file F] "
                   "[--write-scans F]\n";
      return 2;
    }
  }
  go2_mapping::MapperConfig cfg;  // defaults: 0.1 m, max range 12 m
  go2_mapping::LidarModel lidar;
  cfg.occupancy.max_range_m = lidar.max_range_m;

  std::vector<Scan> scans;
  const char* source = "synthetic S2-like building";
  if (!scans_file.empty()) {
    if (!readScans(scans_file, &scans))
      return 1;
    source = scans_file.c_str();
  } else {
    const auto world = go2_mapping::SyntheticWorld::building(42);
    for (const auto& pose : go2_mapping::SyntheticWorld::buildingPath(n_scans, step_m)) {
      Scan s;
      s.origin = octomap::point3d(float(pose.x), float(pose.y), float(lidar.mount_height_m));
      s.points = world.lidarScan(pose, lidar);
      scans.push_back(std::move(s));
    }
  }
  if (!write_file.empty())
    writeScans(write_file, scans);

  // Depth frames for the coverage layer (synthetic scans only): every 3rd pose,
  // a 640 x 480 camera (86 deg horizontal FOV) 0.35 m above the floor looking
  // along the path; only the pixels the layer samples (pixel_stride) are rendered.
  struct DepthFrame {
    std::vector<float> depth;
    Eigen::Isometry3d pose;
  };
  std::vector<DepthFrame> frames;
  go2_mapping::PinholeIntrinsics cam;
  cam.width = 640;
  cam.height = 480;
  cam.fx = cam.fy = 320.0 / std::tan(43.0 * M_PI / 180.0);
  cam.cx = 319.5;
  cam.cy = 239.5;
  if (scans_file.empty()) {
    const auto world = go2_mapping::SyntheticWorld::building(42);
    const auto path = go2_mapping::SyntheticWorld::buildingPath(n_scans, step_m);
    const int stride = cfg.coverage.pixel_stride;
    for (size_t i = 0; i < path.size(); i += 3) {
      DepthFrame f;
      f.depth.assign(size_t(cam.width) * size_t(cam.height),
                     std::numeric_limits<float>::quiet_NaN());
      Eigen::Matrix3d opt_to_body;  // optical (z fwd, x right, y down) -> body (x fwd, z up)
      opt_to_body << 0, 0, 1, -1, 0, 0, 0, -1, 0;
      f.pose = Eigen::Isometry3d::Identity();
      f.pose.linear() =
          Eigen::AngleAxisd(path[i].yaw, Eigen::Vector3d::UnitZ()).matrix() * opt_to_body;
      f.pose.translation() = Eigen::Vector3d(path[i].x, path[i].y, 0.35);
      const octomap::point3d o(float(path[i].x), float(path[i].y), 0.35f);
      for (int v = stride / 2; v < cam.height; v += stride) {
        for (int u = stride / 2; u < cam.width; u += stride) {
          const Eigen::Vector3d ray_opt((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
          const Eigen::Vector3d d = (f.pose.linear() * ray_opt).normalized();
          const double t =
              world.raycast(o, octomap::point3d(float(d.x()), float(d.y()), float(d.z())), 20.0);
          f.depth[size_t(v) * size_t(cam.width) + size_t(u)] =
              t < 0 ? std::numeric_limits<float>::infinity() : float(t / ray_opt.norm());
        }
      }
      frames.push_back(std::move(f));
    }
  }

  octomap::OcTree plain(cfg.occupancy.resolution_m);
  plain.setProbHit(cfg.occupancy.prob_hit);
  plain.setProbMiss(cfg.occupancy.prob_miss);
  plain.setClampingThresMin(cfg.occupancy.clamp_min);
  plain.setClampingThresMax(cfg.occupancy.clamp_max);
  go2_mapping::OccupancyMapper mapper(cfg);
  double t_plain = 0, t_ours = 0, t_2d = 0, t_2d_max = 0, w_plain = 0, w_ours = 0;
  size_t points = 0;
  for (const Scan& s : scans) {
    octomap::Pointcloud pc;
    pc.reserve(s.points.size());
    for (const auto& p : s.points)
      pc.push_back(p);
    points += s.points.size();
    const auto t0 = now();
    plain.insertPointCloud(pc, s.origin, cfg.occupancy.max_range_m);
    const auto t1 = now();
    go2_mapping::ScanUpdate u;
    u.insert = mapper.insertVoxels(s.origin, s.points, nullptr);
    const auto t2 = now();
    mapper.updateLayers(&u);
    const auto t3 = now();
    t_plain += ms(t0, t1);
    t_ours += ms(t1, t2);
    w_plain += wallMs(t0, t1);
    w_ours += wallMs(t1, t2);
    t_2d += ms(t2, t3);
    t_2d_max = std::max(t_2d_max, ms(t2, t3));
  }
  double t_cov = 0;
  for (const DepthFrame& f : frames) {
    const auto t0 = now();
    mapper.integrateDepth(f.depth.data(), cam.width, cam, f.pose);
    t_cov += ms(t0, now());
  }
  const double ms_coverage = frames.empty() ? 0.0 : t_cov / double(frames.size());
  const double n = double(scans.size());
  const go2_mapping::TreeComparison cmp = go2_mapping::compareTrees(plain, mapper.tree());
  const double speedup = t_plain / t_ours;
  const double speedup_wall = w_plain / w_ours;

  const char* env = std::getenv("GO2_BENCH_DIR");
  const std::string dir = env && *env ? env : "build/bench";
  ::mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/mapping.json";
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    std::cerr << "bench_mapping: cannot write " << path << "\n";
    return 1;
  }
  std::fprintf(f,
               "{\n  \"scans\": %zu,\n  \"points_per_scan\": %.1f,\n"
               "  \"ms_per_scan_ours\": %.3f,\n  \"ms_per_scan_octomap\": %.3f,\n"
               "  \"speedup\": %.3f,\n  \"speedup_wall\": %.3f,\n  \"agreement\": %.6f,\n"
               "  \"voxels_with_different_logodds\": %llu,\n"
               "  \"ms_2d_update\": %.3f,\n  \"ms_2d_update_max\": %.3f,\n"
               "  \"tree_nodes\": %zu,\n  \"ms_coverage_frame\": %.3f,\n"
               "  \"targets\": {\"speedup\": \">= 5\", \"agreement\": \">= 0.995\", "
               "\"ms_2d_update\": \"<= 2\"}\n}\n",
               scans.size(), double(points) / n, t_ours / n, t_plain / n, speedup, speedup_wall,
               cmp.agreement(), static_cast<unsigned long long>(cmp.different_value), t_2d / n,
               t_2d_max, mapper.tree().size(), ms_coverage);
  std::fclose(f);
  std::printf(
      "bench_mapping (%s, %zu scans, %.0f points/scan)\n"
      "  ms_per_scan_ours     %.3f  (thread CPU time)\n  ms_per_scan_octomap  %.3f\n"
      "  speedup              %.2f  (wall clock %.2f)\n"
      "  agreement            %.6f  (voxels with different log-odds: %llu of %llu known)\n"
      "  ms_2d_update         %.3f  (max %.3f)\n"
      "  ms_coverage_frame    %.3f  (%zu depth frames 640x480, pixel stride %d)\n  -> %s\n",
      source, scans.size(), double(points) / n, t_ours / n, t_plain / n, speedup, speedup_wall,
      cmp.agreement(), static_cast<unsigned long long>(cmp.different_value),
      static_cast<unsigned long long>(cmp.known_either), t_2d / n, t_2d_max, ms_coverage,
      frames.size(), cfg.coverage.pixel_stride, path.c_str());
  return 0;
}
