#include <go2_sim_bullet/sensor_sim_inputs.h>
#include <go2_sim_bullet/simulator.h>

#include <stdexcept>

namespace go2_sim_bullet {
namespace {

Eigen::Isometry3d link(const Simulator& sim, const std::string& name) {
  try {
    return sim.linkPose(name);
  } catch (const std::out_of_range&) {
    throw std::out_of_range("sensor link '" + name + "' is not in the robot model");
  }
}

}  // namespace

SensorInputs SimSensorInputs::update(const Simulator& sim) {
  SensorInputs in;
  in.sim_time_s = sim.timeS();
  in.T_map_lidar = link(sim, links_.lidar);
  in.T_map_camera_optical = link(sim, links_.camera_optical);
  const Eigen::Isometry3d T_map_imu = link(sim, links_.imu);
  in.q_map_imu = Eigen::Quaterniond(T_map_imu.rotation());
  const Eigen::Vector3d v_map = sim.baseLinearVelocityWorld();
  if (have_last_ && in.sim_time_s > last_t_s_) {
    in.imu_accel_map_mps2 = (v_map - last_v_map_) / (in.sim_time_s - last_t_s_);
  }
  have_last_ = true;
  last_t_s_ = in.sim_time_s;
  last_v_map_ = v_map;
  // Angular velocity: base frame -> map -> imu_link.
  const Eigen::Vector3d w_map = sim.basePose().rotation() * sim.baseAngularVelocity();
  in.imu_angular_velocity_radps = T_map_imu.rotation().transpose() * w_map;
  return in;
}

}  // namespace go2_sim_bullet
