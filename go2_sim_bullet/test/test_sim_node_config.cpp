// readSimNodeConfig over YAML (what the in-process mission runner does): defaults, the
// shipped lockstep files, gait settings into the Simulator, and one test per kind of bad
// value, each naming the parameter.
#include <go2_params/yaml_param_source.h>
#include <go2_sim_bullet/sim_node_config.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace go2_sim_bullet {
namespace {

go2_params::YamlParamSource doc(const std::string& text) {
  return go2_params::YamlParamSource(YAML::Load("scenario: s1.yaml\n" + text), "sim.yaml");
}

// readSimNodeConfig throws std::invalid_argument whose text contains `name`.
void expectBad(const std::string& text, const std::string& name) {
  try {
    readSimNodeConfig(doc(text));
    ADD_FAILURE() << "no exception for " << text;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(SimNodeConfig, DefaultsMatchTheReadme) {
  const SimNodeConfig c = readSimNodeConfig(doc(""));
  EXPECT_EQ(c.scenario_path, "s1.yaml");
  EXPECT_EQ(c.physics_rate_hz, 1000.0);
  EXPECT_EQ(c.control_rate_hz, 500.0);
  EXPECT_EQ(c.solver_iterations, 10);
  EXPECT_EQ(c.real_time_factor, 1.0);
  EXPECT_EQ(c.clock_rate_hz, 200.0);
  EXPECT_EQ(c.state_rate_hz, 50.0);
  EXPECT_EQ(c.status_rate_hz, 2.0);
  EXPECT_EQ(c.cmd_timeout_s, 0.5);
  EXPECT_TRUE(c.auto_recover);
  EXPECT_EQ(c.fall_tilt_deg, 40.0);
  EXPECT_EQ(c.max_turn_accel_rough_mps2, 0.45);
  EXPECT_EQ(c.max_turn_accel_flat_mps2, 0.0);
  EXPECT_EQ(c.swing_height_rough_m, 0.10);
  EXPECT_EQ(c.spawn_seed, -1);
  EXPECT_FALSE(c.rigid_base);
  EXPECT_EQ(c.map_frame, "map");
  EXPECT_EQ(c.sensor_frames.camera_optical, "camera_optical_frame");
  EXPECT_TRUE(c.sensors_enabled);
  EXPECT_EQ(c.sensors.lidar.rings, 16);
  EXPECT_FALSE(c.lockstep);
  EXPECT_TRUE(c.lockstep_consumers.empty());
  // The defaults reach the Simulator unchanged.
  const SimulatorConfig s = toSimulatorConfig(c);
  const SimulatorConfig d;
  EXPECT_EQ(s.physics_dt_s, d.physics_dt_s);
  EXPECT_EQ(s.control_decimation, d.control_decimation);
  EXPECT_EQ(s.trot.max_turn_accel_rough_mps2, d.trot.max_turn_accel_rough_mps2);
  EXPECT_EQ(s.trot.swing_height_rough_m, d.trot.swing_height_rough_m);
  EXPECT_EQ(s.trot.max_vx_mps, d.trot.max_vx_mps);
  EXPECT_DOUBLE_EQ(s.fall_tilt_rad, 40.0 * M_PI / 180.0);
}

TEST(SimNodeConfig, OverridesAndGaitSettings) {
  const SimNodeConfig c = readSimNodeConfig(
      doc("physics_rate_hz: 2000\ncontrol_rate_hz: 500\nrigid_base: true\n"
          "max_turn_accel_rough_mps2: 0.3\nmax_turn_accel_flat_mps2: 1.2\n"
          "swing_height_rough_m: 0.12\nlidar_frame: l\nlidar: {rings: 8}\nseed: 4\n"
          "odom_drift: {enabled: true, correct_map_to_odom: true}\n"));
  EXPECT_TRUE(c.rigid_base);
  EXPECT_EQ(c.sensor_frames.lidar, "l");
  EXPECT_EQ(c.sensors.lidar.rings, 8);
  EXPECT_EQ(c.sensors.lidar.seed, 4001u);
  EXPECT_TRUE(c.sensors.odom_drift.enabled);
  EXPECT_TRUE(c.odom_drift_correct_map_to_odom);
  const SimulatorConfig s = toSimulatorConfig(c);
  EXPECT_EQ(s.control_decimation, 4);
  EXPECT_DOUBLE_EQ(s.physics_dt_s, 0.0005);
  EXPECT_TRUE(s.rigid_base);
  EXPECT_EQ(s.trot.max_turn_accel_rough_mps2, 0.3);
  EXPECT_EQ(s.trot.max_turn_accel_flat_mps2, 1.2);
  EXPECT_EQ(s.trot.swing_height_rough_m, 0.12);
  const SimStepSchedulerConfig k = toSchedulerConfig(c);
  EXPECT_DOUBLE_EQ(k.physics_dt_s, 0.0005);
  EXPECT_FALSE(k.lockstep);
}

TEST(SimNodeConfig, ShippedLockstepFilesParse) {
  go2_params::YamlParamSource launch =
      go2_params::YamlParamSource::fromFile(std::string(GO2_PACKAGE_DIR) + "/launch/lockstep.yaml");
  launch.merge(YAML::Load("scenario: s1.yaml"));
  const SimNodeConfig a = readSimNodeConfig(launch);
  EXPECT_TRUE(a.lockstep);
  ASSERT_EQ(a.lockstep_consumers.size(), 1u);
  EXPECT_EQ(a.lockstep_consumers[0].name, "controller");
  EXPECT_EQ(a.lockstep_consumers[0].period_s, 0.02);
  EXPECT_EQ(a.lockstep_startup_timeout_s, 60.0);

  go2_params::YamlParamSource test = go2_params::YamlParamSource::fromFile(
      std::string(GO2_PACKAGE_DIR) + "/test/lockstep_test_params.yaml");
  test.merge(YAML::Load("scenario: s1.yaml"));
  const SimNodeConfig b = readSimNodeConfig(test);
  ASSERT_EQ(b.lockstep_consumers.size(), 3u);
  EXPECT_EQ(b.lockstep_consumers[1].name, "mapper");
  EXPECT_EQ(b.lockstep_consumers[1].trigger, "points");
  EXPECT_EQ(b.lockstep_consumers[2].trigger, "camera");
  EXPECT_EQ(b.real_time_factor, 0.0);
  EXPECT_EQ(b.sensors.camera.width, 80);
  EXPECT_TRUE(toSchedulerConfig(b).lockstep);
}

TEST(SimNodeConfig, DefaultLockstepConsumerIsTheController) {
  const SimNodeConfig c = readSimNodeConfig(doc("lockstep: {enabled: true, period_s: 0.05}\n"));
  ASSERT_EQ(c.lockstep_consumers.size(), 1u);
  EXPECT_EQ(c.lockstep_consumers[0].name, "controller");
  EXPECT_EQ(c.lockstep_consumers[0].period_s, 0.05);
}

TEST(SimNodeConfig, BadValuesNameTheParameter) {
  try {
    readSimNodeConfig(go2_params::YamlParamSource(YAML::Load("rigid_base: true"), "sim.yaml"));
    ADD_FAILURE() << "no exception without a scenario";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scenario"), std::string::npos) << e.what();
  }
  expectBad("physics_rate_hz: 50\n", "physics_rate_hz");
  expectBad("control_rate_hz: 300\n", "control_rate_hz");
  expectBad("solver_iterations: 0\n", "solver_iterations");
  expectBad("real_time_factor: -1\n", "real_time_factor");
  expectBad("fall_tilt_deg: 95\n", "fall_tilt_deg");
  expectBad("max_vx: 0\n", "max_vx");
  expectBad("max_turn_accel_rough_mps2: -0.1\n", "max_turn_accel_rough_mps2");
  expectBad("swing_height_rough_m: 0.5\n", "swing_height_rough_m");
  expectBad("spawn_seed: -2\n", "spawn_seed");
  expectBad("odom_frame: ''\n", "odom_frame");
  expectBad("auto_recover: maybe\n", "auto_recover");
  expectBad("lidar: {rings: 0}\n", "lidar/rings");
  expectBad("lockstep: {period_s: 0.0015}\n", "lockstep/period_s");
  expectBad("lockstep: {timeout_s: 0}\n", "lockstep/timeout_s");
  const std::string on = "lockstep:\n  enabled: true\n  required_consumers:\n";
  expectBad(on + "    - {name: a, period_s: 0.03}\n", "required_consumers/0/period_s");
  expectBad(on + "    - {name: a, period_s: 0.02}\n    - {name: a, trigger: points}\n",
            "required_consumers/1/name");
  expectBad(on + "    - {name: a, period_s: 0.02, trigger: points}\n", "required_consumers/0");
  expectBad(on + "    - {name: a}\n", "required_consumers/0");
  expectBad(on + "    - {name: m, trigger: lidar}\n", "required_consumers/0/trigger");
  expectBad(on + "    - {period_s: 0.02}\n", "required_consumers/0");
  expectBad(on + "    - {name: '', period_s: 0.02}\n", "required_consumers/0/name");
  expectBad("lockstep:\n  enabled: true\n  required_consumers: {name: a}\n", "required_consumers");
  expectBad("sensors: {enabled: false}\n" + on + "    - {name: m, trigger: points}\n",
            "required_consumers");
}

}  // namespace
}  // namespace go2_sim_bullet
