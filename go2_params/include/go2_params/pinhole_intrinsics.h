// Pinhole camera intrinsics (sensor_msgs/CameraInfo's K without distortion), the one
// struct the simulator's camera produces (go2_sim_bullet::CameraIntrinsics) and the
// mapper's coverage consumes (go2_mapping::PinholeIntrinsics): pixel (u, v) at z-depth d
// is ((u - cx) d / fx, (v - cy) d / fy, d) in the optical frame. Here because go2_params
// is the one ROS-free library both cores link. Header-only.
#pragma once

namespace go2_params {

struct PinholeIntrinsics {
  int width = 0, height = 0;  // pixels
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

}  // namespace go2_params
