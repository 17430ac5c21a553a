#pragma once
// Benchmark input recorded from the simulator itself (bench only: the go2_mapping
// core and nodelet do not depend on go2_sim_bullet): the real S2 scenario loaded
// by go2_sim_bullet's ScenarioLoader, a seeded walk of the Go2 base through its
// free space, and at every pose one scan of go2_sim_bullet's LidarModel (default
// 16 x 360 beams, 0.05-12 m, 0.01 m noise, misses at 13 m with intensity 0) cast
// with the default RayCaster (Embree), plus depth frames of its CameraModel.
#include <cstdint>
#include <string>
#include <vector>

#include <go2_params/pinhole_intrinsics.h>
#include <octomap/octomap_types.h>
#include <Eigen/Geometry>

namespace go2_sim_bullet {
struct World;
}

namespace go2_mapping_bench {

struct BenchScan {
  octomap::point3d origin;               // lidar origin in map [m]
  std::vector<octomap::point3d> points;  // map frame, misses included (beyond max range)
};

struct BenchDepthFrame {
  std::vector<float> depth;  // row-major z-depth [m]; +inf no return, -inf too close
  Eigen::Isometry3d T_map_optical = Eigen::Isometry3d::Identity();
};

struct BasePose {
  double x_m = 0, y_m = 0, yaw_rad = 0;
};

struct WalkOptions {
  int poses = 600;
  double step_m = 0.1;        // 1 m/s at the 10 Hz lidar rate
  double clearance_m = 0.35;  // base centre to any object footprint (the spawn check's)
  double grid_m = 0.1;        // planning grid
  double max_turn_rad = 0.2;  // heading change per pose (2 rad/s at 10 Hz)
  int waypoints = 12;         // seeded free-space candidates (freeSensorPoses)
  uint32_t seed = 11;
};

struct WalkInfo {
  double length_m = 0;
  int waypoints_visited = 0;
  int free_cells = 0, reachable_cells = 0;
};

// A plausible exploration walk: from `start`, repeatedly to the nearest (by path
// length on an 8-connected grid of cells at least clearance_m from every object
// footprint) not yet visited seeded free-space waypoint, shortcut by line of
// sight, resampled every step_m; the heading follows the path, rate-limited.
// Deterministic. Fewer than opt.poses poses if the waypoints run out.
std::vector<BasePose> freeSpaceWalk(const go2_sim_bullet::World& world, const BasePose& start,
                                    const WalkOptions& opt, WalkInfo* info);

struct S2Recording {
  std::string scenario;
  std::vector<BasePose> walk;
  WalkInfo walk_info;
  std::vector<BenchScan> scans;
  std::vector<BenchDepthFrame> depth;    // every `depth_every`-th pose
  go2_params::PinholeIntrinsics camera;  // of the depth frames
  uint64_t hits = 0, misses = 0, too_close = 0;
  float miss_range_m = 0;
  double lidar_height_m = 0;
};

// The shipped files, found through the package path (devel or install space):
// go2_rescue's scenarios/s2.yaml and go2_sim_bullet's urdf/go2.urdf. Throw
// std::runtime_error naming the package when it is not found.
std::string defaultS2ScenarioPath();
std::string defaultUrdfPath();

// Loads `scenario_path`, walks from its seeded (perturbed) spawn and records
// scans (and depth frames every depth_every poses; 0 = none). The lidar and the
// camera sit where the URDF `urdf_path` puts lidar_link and camera_optical_frame on
// the base, the base at TrotParams::body_height_m. Throws on a bad file.
S2Recording recordS2(const std::string& scenario_path, const WalkOptions& opt, int depth_every,
                     const std::string& urdf_path = defaultUrdfPath());

}  // namespace go2_mapping_bench
