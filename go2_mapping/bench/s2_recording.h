#pragma once
// Scans of the simulator itself for the benchmark and the gtests (bench/test only:
// the go2_mapping core and nodelet do not depend on go2_sim_bullet): a scenario
// loaded by go2_sim_bullet's ScenarioLoader (the real S2, or a small test file),
// at every sensor pose one scan of go2_sim_bullet's LidarModel (default 16 x 360
// beams, 0.05-12 m, 0.01 m noise, misses at 13 m with intensity 0) cast with the
// default RayCaster (Embree); for S2 a seeded walk of the Go2 base through its free
// space, plus depth frames of its CameraModel.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <go2_params/pinhole_intrinsics.h>
#include <go2_sim_bullet/lidar_model.h>
#include <go2_sim_bullet/ray_caster.h>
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

// The simulator's lidar (go2_sim_bullet::LidarModel with `config`, default: the
// simulator's defaults) over the default ray caster (Embree) of a world. Each scan
// is returned in the map frame exactly as OctomapServer transforms a cloud (float
// R * p + t), misses included (at missRange()); hits / misses / too-close beams are
// counted over all scans. Deterministic: the same poses give the same scans.
class SimLidar {
 public:
  explicit SimLidar(const go2_sim_bullet::World& world,
                    const go2_sim_bullet::LidarConfig& config = go2_sim_bullet::LidarConfig());
  BenchScan scan(const Eigen::Isometry3d& T_map_lidar);
  // A level sensor at (x, y, z) [m] heading yaw [rad].
  BenchScan scan(double x_m, double y_m, double z_m, double yaw_rad);
  const go2_sim_bullet::LidarConfig& config() const { return lidar_.config(); }
  float missRange() const { return lidar_.missRange(); }
  uint64_t hits() const { return hits_; }
  uint64_t misses() const { return misses_; }
  uint64_t tooClose() const { return too_close_; }
  const go2_sim_bullet::RayCaster& caster() const { return *caster_; }

 private:
  std::unique_ptr<go2_sim_bullet::RayCaster> caster_;
  go2_sim_bullet::LidarModel lidar_;
  go2_sim_bullet::LidarScan scratch_;
  uint64_t hits_ = 0, misses_ = 0, too_close_ = 0;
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
