#include "sim_frames.h"

#include <go2_sim_bullet/scenario_loader.h>

namespace go2_victims {
namespace sim {

go2_sim_bullet::Scenario parseScenario(const std::string& yaml) {
  return go2_sim_bullet::ScenarioLoader::parse(yaml, "test.yaml");
}

Eigen::Isometry3d opticalPose(double x_m, double y_m, double yaw_rad) {
  Eigen::Isometry3d T_map_base = Eigen::Isometry3d::Identity();
  T_map_base.translation() = Eigen::Vector3d(x_m, y_m, kBaseHeightM);
  T_map_base.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = T_map_base * kCameraInBaseM;
  T.linear() = T_map_base.linear() * go2_sim_bullet::CameraModel::linkToOptical();
  return T;
}

SimCamera::SimCamera(const go2_sim_bullet::World& world, const go2_sim_bullet::CameraConfig& config)
    : caster_(go2_sim_bullet::makeRayCaster(world)), camera_(config, world) {}

const go2_sim_bullet::CameraFrame& SimCamera::render(const Eigen::Isometry3d& T_map_optical) {
  camera_.render(*caster_, T_map_optical, frame_);
  return frame_;
}

RgbView SimCamera::rgb() const {
  return RgbView{frame_.rgb.data(), 3u * static_cast<std::size_t>(frame_.width), frame_.width,
                 frame_.height};
}

DepthView SimCamera::depth() const {
  return DepthView{frame_.depth_m.data(), sizeof(float) * static_cast<std::size_t>(frame_.width),
                   frame_.width, frame_.height};
}

PinholeIntrinsics SimCamera::intrinsics() const {
  const auto& k = camera_.intrinsics();
  return PinholeIntrinsics{k.fx, k.fy, k.cx, k.cy};
}

CameraView SimCamera::view(const Eigen::Isometry3d& T_map_optical) const {
  CameraView v;
  v.depth = depth();
  v.intrinsics = intrinsics();
  v.T_map_camera = T_map_optical;
  return v;
}

}  // namespace sim
}  // namespace go2_victims
