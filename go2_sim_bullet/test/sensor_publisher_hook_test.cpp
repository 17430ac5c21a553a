// rostest: the SensorPublisherHook publishes points (x, y, z, intensity, ring in
// lidar_link, 16 rings), camera images + camera_info and imu, stamped in sim time.
#include <go2_params_ros/ros_param_source.h>
#include <go2_sim_bullet/sensor_suite_params.h>
#include <go2_sim_bullet/simulator.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <set>

#include "sensor_publisher_hook.h"
#include "sensor_test_worlds.h"

namespace go2_sim_bullet {
namespace {

TEST(SensorPublisherHook, PublishesDeclaredTopics) {
  ros::NodeHandle nh, pnh("~");
  sensor_msgs::PointCloud2ConstPtr cloud;
  sensor_msgs::ImageConstPtr color, depth;
  sensor_msgs::CameraInfoConstPtr info;
  int imu_count = 0;
  auto s1 = nh.subscribe<sensor_msgs::PointCloud2>(
      "points", 5, [&](const sensor_msgs::PointCloud2ConstPtr& m) { cloud = m; });
  auto s2 = nh.subscribe<sensor_msgs::Image>(
      "camera/color/image_raw", 5, [&](const sensor_msgs::ImageConstPtr& m) { color = m; });
  auto s3 = nh.subscribe<sensor_msgs::Image>(
      "camera/depth/image_raw", 5, [&](const sensor_msgs::ImageConstPtr& m) { depth = m; });
  auto s4 = nh.subscribe<sensor_msgs::CameraInfo>(
      "camera/color/camera_info", 5, [&](const sensor_msgs::CameraInfoConstPtr& m) { info = m; });
  auto s5 = nh.subscribe<sensor_msgs::Imu>("imu", 500,
                                           [&](const sensor_msgs::ImuConstPtr&) { ++imu_count; });

  const World world = test::boxRoom();
  Simulator sim(RobotModel::fromUrdfFile(GO2_URDF_PATH), world, SimulatorConfig());
  SensorPublisherHook hook(nh, world, readSensorSuiteConfig(go2_params::RosParamSource(pnh)),
                           SensorLinkNames(), false);
  // Wait (bounded) until every subscriber is connected, then simulate.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (s1.getNumPublishers() == 0 || s2.getNumPublishers() == 0 || s3.getNumPublishers() == 0 ||
         s4.getNumPublishers() == 0 || s5.getNumPublishers() == 0) {
    ASSERT_LT(ros::WallTime::now(), deadline) << "publishers never connected";
    ros::WallDuration(0.01).sleep();
  }
  for (int k = 0; k < 1050; ++k) {  // 1.05 s of sim time
    sim.step();
    hook.afterStep(sim);
  }
  while ((!cloud || !color || !depth || !info || imu_count < 200) &&
         ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  ASSERT_TRUE(cloud);
  EXPECT_EQ(cloud->header.frame_id, "lidar_link");
  ASSERT_EQ(cloud->fields.size(), 5u);
  const char* names[] = {"x", "y", "z", "intensity", "ring"};
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(cloud->fields[i].name, names[i]);
  std::set<int> rings;
  for (sensor_msgs::PointCloud2ConstIterator<std::uint16_t> r(*cloud, "ring"); r != r.end(); ++r) {
    rings.insert(*r);
  }
  EXPECT_EQ(rings.size(), 16u);
  EXPECT_EQ(cloud->width, 16u * 360u);
  EXPECT_NEAR(cloud->header.stamp.toSec(), 1.0, 1e-6);  // the last scan: 10 Hz
  ASSERT_TRUE(color);
  EXPECT_EQ(color->encoding, "rgb8");
  EXPECT_EQ(color->width, 160u);
  EXPECT_EQ(color->header.frame_id, "camera_optical_frame");
  ASSERT_TRUE(depth);
  EXPECT_EQ(depth->encoding, "32FC1");
  ASSERT_TRUE(info);
  EXPECT_DOUBLE_EQ(info->K[0], 80.0);
  EXPECT_GE(imu_count, 200);  // 200 Hz for 1.05 s
}

}  // namespace
}  // namespace go2_sim_bullet

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sensor_publisher_hook");
  return RUN_ALL_TESTS();
}
