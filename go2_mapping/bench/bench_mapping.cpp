// bench_mapping: scan insertion of go2_mapping (FastScanInserter + 2-D layers)
// against plain OcTree::insertPointCloud on the same scans in the same process.
// Writes $GO2_BENCH_DIR/mapping.json (default build/bench).
//   bench_mapping [--scans N] [--step M] [--seed S] [--waypoints K] [--scenario YAML]
//                 [--scans-file F] [--write-scans F]
// Input: S2 scans recorded from the simulator itself (s2_recording.h:
// go2_sim_bullet's scenario loader on go2_rescue/scenarios/s2.yaml, a seeded
// free-space walk of the Go2, its LidarModel cast with Embree, depth frames of its
// CameraModel), or a recorded file (--scans-file). --write-scans saves the scans as
// such a file (binary: "GO2SCANS1\n", then per scan float32 origin[3], uint32 n,
// float32 xyz[n][3], map frame, misses included).
#include <sys/stat.h>
#include <time.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "go2_mapping/occupancy_mapper.h"
#include "go2_mapping/tree_comparison.h"
#include "s2_recording.h"

namespace {

using go2_mapping_bench::BenchDepthFrame;
using Scan = go2_mapping_bench::BenchScan;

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

bool writeScans(const std::string& path, const std::vector<Scan>& scans) {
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
  f.close();
  return !f.fail();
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

// One input: scans (and optional depth frames) inserted into a plain OcTree and
// into OccupancyMapper, alternating per scan.
struct Input {
  std::vector<Scan> scans;
  std::vector<BenchDepthFrame> frames;
  go2_mapping::PinholeIntrinsics cam;
};

void run(const Input& in, const std::string& label, std::map<std::string, double>* out) {
  go2_mapping::MapperConfig cfg;  // defaults: 0.1 m, max range 12 m (= the node's)
  cfg.occupancy.max_range_m = 12.0;
  octomap::OcTree plain(cfg.occupancy.resolution_m);
  plain.setProbHit(cfg.occupancy.prob_hit);
  plain.setProbMiss(cfg.occupancy.prob_miss);
  plain.setClampingThresMin(cfg.occupancy.clamp_min);
  plain.setClampingThresMax(cfg.occupancy.clamp_max);
  go2_mapping::OccupancyMapper mapper(cfg);
  double t_plain = 0, t_ours = 0, t_2d = 0, t_2d_max = 0, w_plain = 0, w_ours = 0;
  size_t points = 0, beyond = 0;
  const double max_range = cfg.occupancy.max_range_m;
  for (const Scan& s : in.scans) {
    octomap::Pointcloud pc;
    pc.reserve(s.points.size());
    for (const auto& p : s.points) {
      pc.push_back(p);
      beyond += (p - s.origin).norm() > max_range ? 1 : 0;
    }
    points += s.points.size();
    const auto t0 = now();
    plain.insertPointCloud(pc, s.origin, max_range);
    const auto t1 = now();
    go2_mapping::ScanUpdate u;
    u.insert = mapper.insertVoxels(s.origin, s.points, nullptr);  // as OctomapServer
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
  for (const BenchDepthFrame& f : in.frames) {
    const auto t0 = now();
    mapper.integrateDepth(f.depth.data(), in.cam.width, in.cam, f.T_map_optical);
    t_cov += ms(t0, now());
  }
  const double n = double(in.scans.size());
  const go2_mapping::TreeComparison cmp = go2_mapping::compareTrees(plain, mapper.tree());
  auto key = [&](const char* k) -> double& { return (*out)[k]; };
  key("scans") = n;
  key("points_per_scan") = double(points) / n;
  key("beyond_max_range_per_scan") = double(beyond) / n;
  key("ms_per_scan_ours") = t_ours / n;
  key("ms_per_scan_octomap") = t_plain / n;
  key("speedup") = t_plain / t_ours;
  key("speedup_wall") = w_plain / w_ours;
  key("agreement") = cmp.agreement();
  key("voxels_with_different_logodds") = double(cmp.different_value);
  key("known_voxels") = double(cmp.known_either);
  key("ms_2d_update") = t_2d / n;
  key("ms_2d_update_max") = t_2d_max;
  key("tree_nodes") = double(mapper.tree().size());
  if (!in.frames.empty()) {
    key("ms_coverage_frame") = t_cov / double(in.frames.size());
    key("coverage_frames") = double(in.frames.size());
  }
  std::printf(
      "bench_mapping: %s (%zu scans, %.0f points/scan, %.0f beyond max range)\n"
      "  ms_per_scan_ours     %.3f  (thread CPU time)\n  ms_per_scan_octomap  %.3f\n"
      "  speedup              %.2f  (wall clock %.2f)\n"
      "  agreement            %.6f  (voxels with different log-odds: %llu of %llu known)\n"
      "  ms_2d_update         %.3f  (max %.3f)\n",
      label.c_str(), in.scans.size(), double(points) / n, double(beyond) / n, t_ours / n,
      t_plain / n, t_plain / t_ours, w_plain / w_ours, cmp.agreement(),
      static_cast<unsigned long long>(cmp.different_value),
      static_cast<unsigned long long>(cmp.known_either), t_2d / n, t_2d_max);
  if (!in.frames.empty())
    std::printf("  ms_coverage_frame    %.3f  (%zu depth frames %dx%d, pixel stride %d)\n",
                t_cov / double(in.frames.size()), in.frames.size(), in.cam.width, in.cam.height,
                cfg.coverage.pixel_stride);
}

}  // namespace

int main(int argc, char** argv) {
  go2_mapping_bench::WalkOptions walk;           // 600 poses 0.1 m apart, 12 waypoints, seed 11
  std::string scenario, scans_file, write_file;  // scenario: go2_rescue's s2.yaml
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scans" && i + 1 < argc) {
      walk.poses = std::atoi(argv[++i]);
    } else if (a == "--step" && i + 1 < argc) {
      walk.step_m = std::atof(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      walk.seed = uint32_t(std::strtoul(argv[++i], nullptr, 10));
    } else if (a == "--waypoints" && i + 1 < argc) {
      walk.waypoints = std::atoi(argv[++i]);
    } else if (a == "--scenario" && i + 1 < argc) {
      scenario = argv[++i];
    } else if (a == "--scans-file" && i + 1 < argc) {
      scans_file = argv[++i];
    } else if (a == "--write-scans" && i + 1 < argc) {
      write_file = argv[++i];
    } else {
      std::cerr << "usage: bench_mapping [--scans N] [--step M] [--seed S] [--scenario YAML] "
                   "[--waypoints K] [--scans-file F] [--write-scans F]\n";
      return 2;
    }
  }
  if (walk.poses < 1 || !(walk.step_m > 0)) {
    std::cerr << "bench_mapping: --scans must be >= 1, --step > 0\n";
    return 2;
  }

  std::map<std::string, double> out;
  Input main_in;
  std::string label;
  if (!scans_file.empty()) {
    if (!readScans(scans_file, &main_in.scans))
      return 1;
    label = "recorded file " + scans_file;
    out["input_is_s2_sim"] = 0;
  } else {
    go2_mapping_bench::S2Recording rec;
    try {
      if (scenario.empty())
        scenario = go2_mapping_bench::defaultS2ScenarioPath();
      rec = go2_mapping_bench::recordS2(scenario, walk, 3);
    } catch (const std::exception& e) {
      std::cerr << "bench_mapping: cannot record S2 scans from " << scenario << ": " << e.what()
                << "\n";
      return 1;
    }
    if (rec.scans.empty()) {
      std::cerr << "bench_mapping: " << scenario << ": the free-space walk has no pose\n";
      return 1;
    }
    main_in.scans = std::move(rec.scans);
    main_in.frames = std::move(rec.depth);
    main_in.cam = rec.camera;
    const double beams = double(rec.hits + rec.misses + rec.too_close);
    out["input_is_s2_sim"] = 1;
    out["s2_walk_length_m"] = rec.walk_info.length_m;
    out["s2_walk_waypoints"] = rec.walk_info.waypoints_visited;
    out["s2_lidar_height_m"] = rec.lidar_height_m;
    out["s2_hit_fraction"] = double(rec.hits) / beams;
    out["s2_miss_fraction"] = double(rec.misses) / beams;
    label = "S2 scans of go2_sim_bullet's lidar on " + scenario + " (" +
            std::to_string(main_in.scans.size()) + " poses, walk " +
            std::to_string(rec.walk_info.length_m).substr(0, 5) + " m, " +
            std::to_string(rec.walk_info.waypoints_visited) + " waypoints)";
    std::printf(
        "S2 walk: %zu poses from (%.2f, %.2f) to (%.2f, %.2f); %d free / %d reachable cells\n",
        rec.walk.size(), rec.walk.front().x_m, rec.walk.front().y_m, rec.walk.back().x_m,
        rec.walk.back().y_m, rec.walk_info.free_cells, rec.walk_info.reachable_cells);
  }
  if (!write_file.empty()) {
    if (!writeScans(write_file, main_in.scans)) {
      std::cerr << "bench_mapping: cannot write " << write_file << "\n";
      return 1;
    }
    std::printf("wrote %zu scans to %s\n", main_in.scans.size(), write_file.c_str());
  }
  run(main_in, label, &out);

  const char* env = std::getenv("GO2_BENCH_DIR");
  const std::string dir = env && *env ? env : "build/bench";
  ::mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/mapping.json";
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    std::cerr << "bench_mapping: cannot write " << path << "\n";
    return 1;
  }
  std::fprintf(f, "{\n");
  // The strict tree comparison first (the table reports keys in file order); the
  // volume-weighted class agreement is the lenient one.
  const char* first[] = {"voxels_with_different_logodds", "known_voxels", "agreement"};
  for (const char* k : first) {
    if (out.count(k))
      std::fprintf(f, "  \"%s\": %.10g,\n", k, out.at(k));
  }
  for (const auto& [k, v] : out) {
    if (std::find(std::begin(first), std::end(first), k) == std::end(first))
      std::fprintf(f, "  \"%s\": %.10g,\n", k.c_str(), v);
  }
  std::fprintf(f,
               "  \"targets\": {\"speedup\": \">= 5\", \"agreement\": \">= 0.995\", "
               "\"ms_2d_update\": \"<= 2\"}\n}\n");
  const bool ok = std::fclose(f) == 0;
  std::printf("  -> %s\n", path.c_str());
  return ok ? 0 : 1;
}
