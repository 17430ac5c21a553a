#pragma once
// Deterministic synthetic worlds of axis-aligned boxes on a floor (z = 0) and
// an analytic 16-ring lidar, for tests and the benchmark (no simulator needed).
#include <cstdint>
#include <vector>

#include <octomap/octomap_types.h>

namespace go2_mapping {

struct WorldBox {
  double min_x, min_y, min_z, max_x, max_y, max_z;
};

struct PlanarPose {
  double x = 0, y = 0, yaw = 0;
};

struct LidarModel {
  int rings = 16;
  double min_elevation_deg = -15.0;
  double max_elevation_deg = 15.0;
  int azimuth_steps = 360;
  double min_range_m = 0.05;
  double max_range_m = 12.0;
  double mount_height_m = 0.45;  // lidar above the floor
  double no_hit_range_m = 13.0;  // beams hitting nothing are published this far (> max range)
};

class SyntheticWorld {
 public:
  void addBox(const WorldBox& b) { boxes_.push_back(b); }
  void setFloor(bool floor) { floor_ = floor; }
  const std::vector<WorldBox>& boxes() const { return boxes_; }
  // Distance along the unit direction to the first surface, or -1 if none within max_range_m.
  double raycast(const octomap::point3d& origin, const octomap::point3d& dir,
                 double max_range_m) const;
  // One scan in the map frame: ring-major order, rings x azimuth_steps points.
  std::vector<octomap::point3d> lidarScan(const PlanarPose& pose, const LidarModel& lidar) const;

  // A ~40 x 30 m building: outer walls, interior walls with door gaps,
  // seeded random boxes and a few low steps.
  static SyntheticWorld building(uint32_t seed);
  // A closed box room [0, size_x] x [0, size_y] with walls of height_m.
  static SyntheticWorld boxRoom(double size_x_m, double size_y_m, double height_m);
  // A robot path through building(): poses spaced step_m apart.
  static std::vector<PlanarPose> buildingPath(int n_poses, double step_m);

 private:
  std::vector<WorldBox> boxes_;
  bool floor_ = true;
};

}  // namespace go2_mapping
