// The obstacles the controller avoids: lidar points of the last few scans kept fixed in
// map (so they stay right while the robot moves between scans), filtered to the height
// band that the Go2 can hit, de-duplicated on a 2-D cell, and seen from the current base
// pose for the checks: first contact of the padded footprint along a twist (the swept
// footprint), the free distance ahead in the footprint's corridor, the most open
// direction, points near a map position. ROS-free.
#pragma once

#include "go2_control/controller_config.h"
#include "go2_control/controller_types.h"

#include <Eigen/Core>

#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

namespace go2_control {

// Rectangle footprint in the base frame: centre (offset_x, 0), half extents.
struct Footprint {
  double offset_x_m = 0.0;
  double half_length_m = 0.35, half_width_m = 0.18;
  // Signed distance of a base-frame point to the rectangle (< 0 inside).
  double signedDistance(double x, double y) const;
};

class ObstacleField {
 public:
  explicit ObstacleField(const ControllerConfig& config);

  // Adds a scan (misses and non-finite points dropped and counted in `stats`), drops the
  // oldest beyond obstacle_memory_scans (its points within obstacle_near_memory_m of the
  // base stay, one per cell, until the base is farther from them).
  void addScan(const ObstacleScan& scan, ControllerStats* stats);
  void clear();
  // Re-expresses the remembered points in the frame of `pose` (call once per step).
  void setRobotPose(const Pose2D& pose);

  // Base-frame points (after setRobotPose) within obstacle_max_range_m.
  const std::vector<Eigen::Vector2d>& localPoints() const { return local_; }
  std::size_t mapPointCount() const;

  // Speed measure of a twist: |v_xy| + (footprint half-diagonal) * |wz| [m/s].
  double speedMeasure(const Twist2D& t) const;
  // Distance travelled (in the speed measure) along the arc of the constant twist `t`
  // until the footprint padded by `padding_m` would contain a point more deeply than it
  // does now (points it already overlaps only block motion further into them), checked
  // every `step_m`; +inf if none within `max_distance_m`. `side_padding_m` >= 0 pads the
  // footprint's sides by that instead (front and back keep `padding_m`).
  double firstContactDistance(const Twist2D& t, double max_distance_m, double step_m,
                              double padding_m, double side_padding_m = -1.0) const;
  // Free distance ahead of the footprint's front face within its corridor widened by
  // `lateral_margin_m` (+inf if none within range). Negative velocity: behind.
  double clearanceAhead(double lateral_margin_m, bool backwards = false) const;
  // For `sectors` directions (base frame, angle from -pi), the free distance of a
  // corridor of the footprint's width + 2 padding along it, capped at `range_m`.
  std::vector<double> freeRanges(int sectors, double range_m, double padding_m) const;
  // Distance from the base-frame position `from` to the nearest point within `radius_m`
  // of it (+inf if none): how freely the footprint could turn in place there.
  double nearestPointDistance(const Eigen::Vector2d& from, double radius_m) const;
  // Remembered points (map) within `radius_m` of (x, y).
  int countNear(double x_m, double y_m, double radius_m) const;

  const Footprint& footprint() const { return footprint_; }

 private:
  ControllerConfig config_;
  Footprint footprint_;
  std::deque<std::vector<Eigen::Vector2d>> scans_;          // map frame, newest last
  std::unordered_map<std::int64_t, Eigen::Vector2d> near_;  // aged-out points near the base
  std::vector<Eigen::Vector2d> local_;
  std::vector<std::uint8_t> cell_mark_;  // de-duplication bitmap (cells within range)
  std::vector<int> marked_;
  struct ArcPose {
    double x, y, c, s, t;
  };
  mutable std::vector<ArcPose> pose_scratch_;
};

}  // namespace go2_control
