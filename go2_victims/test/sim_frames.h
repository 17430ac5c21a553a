// Frames from the simulator's own camera model (go2_sim_bullet::CameraModel over the
// ray caster of a World from the scenario loader) for the gtests and the bench: the
// Go2 base is placed directly (standing height, no physics). Not part of the core.
#pragma once

#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/scenario.h>
#include <go2_victims/camera_view.h>

#include <memory>
#include <string>

namespace go2_victims {
namespace sim {

constexpr double kBaseHeightM = 0.322;  // standing (go2_sim_bullet README)
// camera_joint of the URDF: base -> camera_link.
const Eigen::Vector3d kCameraInBaseM(0.326, 0.0, 0.043);

// Scenario from YAML text (the loader's validation and geometry, heads included).
go2_sim_bullet::Scenario parseScenario(const std::string& yaml);

// Optical-frame pose of a standing Go2 at (x, y, yaw).
Eigen::Isometry3d opticalPose(double x_m, double y_m, double yaw_rad);

class SimCamera {
 public:
  explicit SimCamera(const go2_sim_bullet::World& world,
                     const go2_sim_bullet::CameraConfig& config = go2_sim_bullet::CameraConfig());
  const go2_sim_bullet::CameraFrame& render(const Eigen::Isometry3d& T_map_optical);
  RgbView rgb() const;
  DepthView depth() const;
  PinholeIntrinsics intrinsics() const;
  CameraView view(const Eigen::Isometry3d& T_map_optical) const;
  const go2_sim_bullet::CameraFrame& frame() const { return frame_; }
  const go2_sim_bullet::CameraModel& model() const { return camera_; }

 private:
  std::unique_ptr<go2_sim_bullet::RayCaster> caster_;
  go2_sim_bullet::CameraModel camera_;
  go2_sim_bullet::CameraFrame frame_;
};

}  // namespace sim
}  // namespace go2_victims
