#include "sensor_publisher_hook.h"

#include "sensor_msgs_conversions.h"

#include <go2_sim_bullet/simulator.h>

#include <boost/make_shared.hpp>

namespace go2_sim_bullet {

SensorPublisherHook::SensorPublisherHook(ros::NodeHandle& nh, const World& world,
                                         const SensorSuiteConfig& config,
                                         const SensorLinkNames& frames, bool latch)
    : suite_(std::make_unique<SensorSuite>(world, config)), inputs_(frames), frames_(frames) {
  const SensorSuiteConfig& c = suite_->config();
  if (c.lidar_enabled)
    points_pub_ = nh.advertise<sensor_msgs::PointCloud2>("points", 2, latch);
  if (c.camera_enabled) {
    color_pub_ = nh.advertise<sensor_msgs::Image>("camera/color/image_raw", 2, latch);
    color_info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/color/camera_info", 2, latch);
    depth_pub_ = nh.advertise<sensor_msgs::Image>("camera/depth/image_raw", 2, latch);
    depth_info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 2, latch);
  }
  if (c.imu_enabled)
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu", 50);
}

void SensorPublisherHook::afterStep(const Simulator& sim) {
  suite_->step(inputs_.update(sim), outputs_);
  if (outputs_.lidar_ready) {
    auto msg = boost::make_shared<sensor_msgs::PointCloud2>();
    toPointCloud2(outputs_.scan, frames_.lidar, ros::Time(outputs_.lidar_stamp_s), *msg);
    points_pub_.publish(msg);
  }
  if (outputs_.camera_ready) {
    const ros::Time stamp(outputs_.camera_stamp_s);
    auto color = boost::make_shared<sensor_msgs::Image>();
    auto depth = boost::make_shared<sensor_msgs::Image>();
    auto info = boost::make_shared<sensor_msgs::CameraInfo>();
    toColorImage(outputs_.frame, frames_.camera_optical, stamp, *color);
    toDepthImage(outputs_.frame, frames_.camera_optical, stamp, *depth);
    toCameraInfo(suite_->camera().intrinsics(), frames_.camera_optical, stamp, *info);
    color_pub_.publish(color);
    depth_pub_.publish(depth);
    color_info_pub_.publish(info);
    depth_info_pub_.publish(boost::make_shared<sensor_msgs::CameraInfo>(*info));
  }
  if (outputs_.imu_ready) {
    auto msg = boost::make_shared<sensor_msgs::Imu>();
    toImu(outputs_.imu, suite_->config().imu, frames_.imu, ros::Time(outputs_.imu_stamp_s), *msg);
    imu_pub_.publish(msg);
  }
}

}  // namespace go2_sim_bullet
