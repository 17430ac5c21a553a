// sensor_msgs conversions: PointCloud2 fields/values, images, CameraInfo, Imu.
#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstring>

#include "sensor_msgs_conversions.h"
#include "sensor_test_worlds.h"

namespace go2_sim_bullet {
namespace {

TEST(SensorMsgsConversions, PointCloud2HasDeclaredFieldsAndValues) {
  const World w = test::boxRoom();
  auto caster = makeRayCaster(w);
  LidarModel lidar{LidarConfig()};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 1.2);
  LidarScan scan;
  lidar.scan(*caster, T, scan);
  sensor_msgs::PointCloud2 msg;
  toPointCloud2(scan, "lidar_link", ros::Time(12.5), msg);
  EXPECT_EQ(msg.header.frame_id, "lidar_link");
  EXPECT_EQ(msg.header.stamp, ros::Time(12.5));
  ASSERT_EQ(msg.fields.size(), 5u);
  const char* names[] = {"x", "y", "z", "intensity", "ring"};
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(msg.fields[i].name, names[i]);
  EXPECT_EQ(msg.fields[4].datatype, sensor_msgs::PointField::UINT16);
  EXPECT_EQ(msg.fields[3].datatype, sensor_msgs::PointField::FLOAT32);
  EXPECT_EQ(msg.width, scan.points.size());
  EXPECT_EQ(msg.height, 1u);
  EXPECT_EQ(msg.data.size(), static_cast<std::size_t>(msg.point_step) * msg.width);
  sensor_msgs::PointCloud2ConstIterator<float> x(msg, "x"), in(msg, "intensity");
  sensor_msgs::PointCloud2ConstIterator<std::uint16_t> ring(msg, "ring");
  int max_ring = 0, misses = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i, ++x, ++in, ++ring) {
    ASSERT_EQ(*x, scan.points[i].x);
    ASSERT_EQ(*in, scan.points[i].intensity);
    ASSERT_EQ(*ring, scan.points[i].ring);
    max_ring = std::max<int>(max_ring, *ring);
    misses += *in == 0.f;
  }
  EXPECT_EQ(max_ring, 15);
  EXPECT_EQ(static_cast<std::size_t>(misses), scan.misses);
  EXPECT_GT(misses, 0);
}

TEST(SensorMsgsConversions, ImagesAndCameraInfo) {
  World w = test::boxRoom();
  w.objects[0].colour = Rgb{1.f, 0.f, 0.f};
  auto caster = makeRayCaster(w);
  CameraModel cam(CameraConfig(), w);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 1.0);
  T.linear() = CameraModel::linkToOptical();  // looking at the east wall (x = 5)
  CameraFrame frame;
  cam.render(*caster, T, frame);
  sensor_msgs::Image rgb, depth;
  toColorImage(frame, "camera_optical_frame", ros::Time(3), rgb);
  toDepthImage(frame, "camera_optical_frame", ros::Time(3), depth);
  EXPECT_EQ(rgb.encoding, "rgb8");
  EXPECT_EQ(rgb.step, 960u);
  EXPECT_EQ(depth.encoding, "32FC1");
  EXPECT_EQ(depth.step, 1280u);
  ASSERT_EQ(depth.data.size(), 320u * 240u * 4u);
  const std::size_t px = 120 * 320 + 160;
  float d;
  std::memcpy(&d, &depth.data[4 * px], 4);
  EXPECT_NEAR(d, 5.0f, 1e-3f);
  EXPECT_GT(rgb.data[3 * px], 240);
  EXPECT_EQ(rgb.data[3 * px + 1], 0);
  sensor_msgs::CameraInfo info;
  toCameraInfo(cam.intrinsics(), "camera_optical_frame", ros::Time(3), info);
  EXPECT_DOUBLE_EQ(info.K[0], 160.0);
  EXPECT_DOUBLE_EQ(info.K[2], 159.5);
  EXPECT_DOUBLE_EQ(info.P[6], 119.5);
  EXPECT_EQ(info.D.size(), 5u);
  EXPECT_EQ(info.width, 320u);
}

TEST(SensorMsgsConversions, ImuCovariancesFromConfig) {
  ImuConfig cfg;
  ImuSample s;
  s.linear_acceleration_mps2 = Eigen::Vector3d(0, 0, 9.81);
  sensor_msgs::Imu msg;
  toImu(s, cfg, "imu_link", ros::Time(1), msg);
  EXPECT_DOUBLE_EQ(msg.linear_acceleration.z, 9.81);
  EXPECT_DOUBLE_EQ(msg.linear_acceleration_covariance[0], 0.02 * 0.02);
  EXPECT_DOUBLE_EQ(msg.angular_velocity_covariance[8], 0.002 * 0.002);
  EXPECT_DOUBLE_EQ(msg.orientation.w, 1.0);
}

}  // namespace
}  // namespace go2_sim_bullet
