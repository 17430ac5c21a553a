// Borrowed views of one RGB-D camera frame (no copies) and its pinhole model, in the
// conventions of the simulator's camera (REP 118 depth: z in the optical frame [m],
// +inf = nothing within range, -inf = too near, NaN = invalid). ROS-free.
#pragma once

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>

namespace go2_victims {

// Pixel (u, v) sees the ray ((u - cx) / fx, (v - cy) / fy, 1) in the optical frame
// (z forward, x right, y down). From camera_info: fx = K[0], cx = K[2], fy = K[4], cy = K[5].
struct PinholeIntrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  bool valid() const;  // finite, fx and fy > 0
};

// rgb8: 3 bytes per pixel, rows `step_bytes` apart.
struct RgbView {
  const std::uint8_t* data = nullptr;
  std::size_t step_bytes = 0;
  int width = 0, height = 0;
  const std::uint8_t* pixel(int u, int v) const { return data + v * step_bytes + 3 * u; }
};

// 32FC1 depth [m], rows `step_bytes` apart.
struct DepthView {
  const float* data = nullptr;
  std::size_t step_bytes = 0;
  int width = 0, height = 0;
  float at(int u, int v) const {
    return reinterpret_cast<const float*>(reinterpret_cast<const std::uint8_t*>(data) +
                                          v * step_bytes)[u];
  }
};

// What the camera saw in one frame, as the tracker needs it for negative evidence:
// the depth image, the intrinsics and the camera pose in the map.
struct CameraView {
  DepthView depth;
  PinholeIntrinsics intrinsics;
  Eigen::Isometry3d T_map_camera = Eigen::Isometry3d::Identity();  // optical frame in map
};

}  // namespace go2_victims
