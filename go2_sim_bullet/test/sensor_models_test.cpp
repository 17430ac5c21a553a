// IMU noise model, odometry drift and sensor fault injection.
#include <go2_sim_bullet/imu_model.h>
#include <go2_sim_bullet/sensor_fault_injector.h>
#include <go2_sim_bullet/sensor_odometry_drift.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace go2_sim_bullet {
namespace {

template <typename F>
void expectThrowNaming(F f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no exception for " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
  }
}

TEST(ImuModel, SpecificForceOfABodyAtRest) {
  const Eigen::Vector3d f =
      ImuModel::specificForce(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(f.z(), 9.81, 1e-12);
  // Rolled 90 deg about x: the gravity reaction appears along +y of the IMU.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d g = ImuModel::specificForce(q, Eigen::Vector3d::Zero());
  EXPECT_NEAR(g.y(), 9.81, 1e-9);
  EXPECT_NEAR(g.z(), 0.0, 1e-9);
}

TEST(ImuModel, NoiseStatisticsAndSeeding) {
  ImuConfig cfg;
  cfg.accel_bias_walk_mps2_sqrt_s = 0;
  cfg.gyro_bias_walk_radps_sqrt_s = 0;
  ImuModel a(cfg), b(cfg);
  cfg.seed = 99;
  ImuModel c(cfg);
  const Eigen::Vector3d f(0.1, -0.2, 9.81), w(0.01, 0.02, -0.3);
  const int n = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  bool differs = false;
  for (int i = 0; i < n; ++i) {
    const ImuSample sa = a.sample(f, w, Eigen::Quaterniond::Identity(), 0.005);
    const ImuSample sb = b.sample(f, w, Eigen::Quaterniond::Identity(), 0.005);
    const ImuSample sc = c.sample(f, w, Eigen::Quaterniond::Identity(), 0.005);
    ASSERT_EQ(sa.linear_acceleration_mps2, sb.linear_acceleration_mps2);
    ASSERT_EQ(sa.angular_velocity_radps, sb.angular_velocity_radps);
    differs = differs || sa.linear_acceleration_mps2 != sc.linear_acceleration_mps2;
    const Eigen::Vector3d e = sa.linear_acceleration_mps2 - f;
    sum += e;
    sum2 += e.cwiseProduct(e);
  }
  EXPECT_TRUE(differs);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(sum[k] / n, 0.0, 0.001);
    EXPECT_NEAR(std::sqrt(sum2[k] / n), 0.02, 0.001);
  }
}

TEST(ImuModel, BiasWalksAndZeroNoiseIsExact) {
  ImuConfig cfg;
  cfg.accel_noise_stddev_mps2 = 0;
  cfg.gyro_noise_stddev_radps = 0;
  cfg.accel_bias_walk_mps2_sqrt_s = 0;
  cfg.gyro_bias_walk_radps_sqrt_s = 0;
  ImuModel exact(cfg);
  const ImuSample s = exact.sample(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6),
                                   Eigen::Quaterniond::Identity(), 0.01);
  EXPECT_EQ(s.linear_acceleration_mps2, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.angular_velocity_radps, Eigen::Vector3d(4, 5, 6));
  cfg.gyro_bias_walk_radps_sqrt_s = 0.01;
  ImuModel walking(cfg);
  for (int i = 0; i < 10000; ++i) {  // 100 s: bias stddev 0.1 rad/s per axis
    walking.sample(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
                   0.01);
  }
  EXPECT_GT(walking.gyroBias().norm(), 0.005);
  EXPECT_LT(walking.gyroBias().norm(), 1.0);
  EXPECT_EQ(walking.accelBias(), Eigen::Vector3d::Zero());
}

TEST(ImuModel, ValidationNamesTheParameter) {
  ImuConfig cfg;
  cfg.rate_hz = 0;
  expectThrowNaming([&] { ImuModel m(cfg); }, "imu/rate_hz");
  cfg = ImuConfig();
  cfg.gyro_noise_stddev_radps = std::nan("");
  expectThrowNaming([&] { ImuModel m(cfg); }, "imu/gyro_noise_stddev_radps");
}

Eigen::Isometry3d planar(double x, double y, double yaw, double z = 0.3) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
  return T;
}

TEST(OdometryDrift, DisabledIsGroundTruth) {
  OdometryDriftModel m{OdometryDriftConfig()};
  for (int i = 0; i < 100; ++i) {
    const Eigen::Isometry3d T = planar(1 + 0.05 * i, 2 - 0.01 * i, 0.02 * i);
    EXPECT_TRUE(m.update(T).isApprox(T, 1e-12));
    EXPECT_TRUE(m.correctingMapToOdom(T).isApprox(Eigen::Isometry3d::Identity(), 1e-9));
  }
}

TEST(OdometryDrift, ScaleAndYawDriftAccumulateWithDistance) {
  OdometryDriftConfig cfg;
  cfg.enabled = true;
  cfg.scale_error = 0.02;
  OdometryDriftModel scale(cfg);
  for (int i = 0; i <= 1000; ++i)
    scale.update(planar(0.01 * i, 0, 0));  // 10 m along x
  EXPECT_NEAR(scale.travelledM(), 10.0, 1e-9);
  EXPECT_NEAR(scale.odomPose().translation().x(), 10.2, 1e-9);
  EXPECT_NEAR(scale.odomPose().translation().z(), 0.3, 1e-12);

  cfg.scale_error = 0;
  cfg.yaw_drift_rad_per_m = 0.01;
  OdometryDriftModel yaw(cfg);
  for (int i = 0; i <= 500; ++i)
    yaw.update(planar(0.01 * i, 0, 0));  // 5 m
  const Eigen::Matrix3d r = yaw.odomPose().linear();
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), 0.05, 1e-9);
  EXPECT_GT(yaw.odomPose().translation().y(), 0.05);  // curved away by the heading error
  // The correcting map -> odom keeps map -> base exact.
  const Eigen::Isometry3d truth = planar(5, 0, 0);
  EXPECT_TRUE((yaw.correctingMapToOdom(truth) * yaw.odomPose()).isApprox(truth, 1e-9));
}

TEST(OdometryDrift, RandomWalkIsSeeded) {
  OdometryDriftConfig cfg;
  cfg.enabled = true;
  cfg.position_walk_m_per_sqrt_m = 0.01;
  cfg.yaw_walk_rad_per_sqrt_m = 0.005;
  OdometryDriftModel a(cfg), b(cfg);
  for (int i = 0; i <= 300; ++i) {
    const Eigen::Isometry3d T = planar(0.02 * i, 0.01 * i, 0.001 * i);
    ASSERT_TRUE(a.update(T).isApprox(b.update(T), 0.0));
  }
  EXPECT_FALSE(a.odomPose().isApprox(planar(6, 3, 0.3), 1e-6));
  cfg.scale_error = 0.9;
  expectThrowNaming([&] { OdometryDriftModel m(cfg); }, "odom_drift/scale_error");
}

TEST(SensorFaults, OffByDefaultDeliversEverything) {
  SensorFaultInjector f(SensorFaultConfig{}, "faults/lidar/");
  for (int i = 0; i < 1000; ++i)
    EXPECT_TRUE(f.deliver(0.1 * i));
  EXPECT_EQ(f.delivered(), 1000u);
}

TEST(SensorFaults, DropoutRateAndStallWindow) {
  SensorFaultConfig cfg;
  cfg.dropout_probability = 0.3;
  cfg.stall_start_s = 100.0;
  cfg.stall_duration_s = 5.0;
  SensorFaultInjector f(cfg, "faults/lidar/"), twin(cfg, "faults/lidar/");
  int delivered_in_stall = 0;
  for (int i = 0; i < 20000; ++i) {
    const double t = 0.01 * i;
    const bool d = f.deliver(t);
    ASSERT_EQ(d, twin.deliver(t));
    if (t >= 100.0 && t < 105.0 && d)
      ++delivered_in_stall;
  }
  EXPECT_EQ(delivered_in_stall, 0);
  EXPECT_EQ(f.stalled(), 500u);
  const double rate = static_cast<double>(f.dropped()) / (20000 - 500);
  EXPECT_NEAR(rate, 0.3, 0.015);
}

TEST(SensorFaults, ValidationNamesTheParameter) {
  SensorFaultConfig cfg;
  cfg.dropout_probability = 1.5;
  expectThrowNaming([&] { SensorFaultInjector f(cfg, "faults/camera/"); },
                    "faults/camera/dropout_probability");
  cfg = SensorFaultConfig();
  cfg.stall_duration_s = -1;
  expectThrowNaming([&] { SensorFaultInjector f(cfg, "faults/imu/"); },
                    "faults/imu/stall_duration_s");
}

}  // namespace
}  // namespace go2_sim_bullet
