// SimSensorInputs on the real Go2 model: link poses, IMU of a standing robot.
#include <go2_sim_bullet/sensor_sim_inputs.h>
#include <go2_sim_bullet/simulator.h>
#include <gtest/gtest.h>

namespace go2_sim_bullet {
namespace {

TEST(SimSensorInputs, StandingRobotSeesGravityAndLinkPoses) {
  const RobotModel model = RobotModel::fromUrdfFile(GO2_URDF_PATH);
  Simulator sim(model, World(), SimulatorConfig());
  SimSensorInputs inputs;
  sim.stepFor(2.0);
  SensorInputs in;
  for (int k = 0; k < 100; ++k) {
    sim.step();
    in = inputs.update(sim);
  }
  EXPECT_DOUBLE_EQ(in.sim_time_s, sim.timeS());
  EXPECT_TRUE(in.T_map_lidar.isApprox(sim.linkPose("lidar_link"), 1e-12));
  EXPECT_TRUE(in.T_map_camera_optical.isApprox(sim.linkPose("camera_optical_frame"), 1e-12));
  EXPECT_GT(in.T_map_lidar.translation().z(), 0.2);  // on the trunk, above the ground
  const Eigen::Vector3d f = ImuModel::specificForce(in.q_map_imu, in.imu_accel_map_mps2);
  EXPECT_NEAR(f.z(), 9.81, 0.5);  // at rest: the gravity reaction, up
  EXPECT_LT(in.imu_angular_velocity_radps.norm(), 0.1);
  SimSensorInputs bad(SensorLinkNames{"no_such_link", "camera_optical_frame", "imu_link"});
  try {
    bad.update(sim);
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("'no_such_link'"), std::string::npos);
  }
}

}  // namespace
}  // namespace go2_sim_bullet
