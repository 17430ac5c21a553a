#include <go2_sim_bullet/sensor_msgs_conversions.h>
#include <go2_sim_bullet/sensor_params_ros.h>
#include <go2_sim_bullet/sensor_publisher_hook.h>
#include <go2_sim_bullet/simulator.h>

#include <boost/make_shared.hpp>

namespace go2_sim_bullet {
namespace {

std::string frameParam(ros::NodeHandle& pnh, const std::string& name, const std::string& def) {
  std::string v = def;
  RosSensorParamSource(pnh).getString(name, v);
  if (v.empty())
    throw std::invalid_argument("parameter '" + name + "' must not be empty");
  return v;
}

}  // namespace

SensorPublisherHook::SensorPublisherHook(ros::NodeHandle& nh, ros::NodeHandle& pnh,
                                         const World& world)
    : suite_(
          std::make_unique<SensorSuite>(world, readSensorSuiteConfig(RosSensorParamSource(pnh)))),
      inputs_(SensorLinkNames{frameParam(pnh, "lidar_frame", "lidar_link"),
                              frameParam(pnh, "camera_frame", "camera_optical_frame"),
                              frameParam(pnh, "imu_frame", "imu_link")}),
      lidar_frame_(frameParam(pnh, "lidar_frame", "lidar_link")),
      camera_frame_(frameParam(pnh, "camera_frame", "camera_optical_frame")),
      imu_frame_(frameParam(pnh, "imu_frame", "imu_link")) {
  const SensorSuiteConfig& c = suite_->config();
  // In lockstep (the nodelet's lockstep/enabled) points and camera are latched: a consumer
  // that connects late still gets the message the simulation waits for it to acknowledge.
  bool latch = false;
  RosSensorParamSource(pnh).getBool("lockstep/enabled", latch);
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
    toPointCloud2(outputs_.scan, lidar_frame_, ros::Time(outputs_.lidar_stamp_s), *msg);
    points_pub_.publish(msg);
  }
  if (outputs_.camera_ready) {
    const ros::Time stamp(outputs_.camera_stamp_s);
    auto color = boost::make_shared<sensor_msgs::Image>();
    auto depth = boost::make_shared<sensor_msgs::Image>();
    auto info = boost::make_shared<sensor_msgs::CameraInfo>();
    toColorImage(outputs_.frame, camera_frame_, stamp, *color);
    toDepthImage(outputs_.frame, camera_frame_, stamp, *depth);
    toCameraInfo(suite_->camera().intrinsics(), camera_frame_, stamp, *info);
    color_pub_.publish(color);
    depth_pub_.publish(depth);
    color_info_pub_.publish(info);
    depth_info_pub_.publish(boost::make_shared<sensor_msgs::CameraInfo>(*info));
  }
  if (outputs_.imu_ready) {
    auto msg = boost::make_shared<sensor_msgs::Imu>();
    toImu(outputs_.imu, suite_->config().imu, imu_frame_, ros::Time(outputs_.imu_stamp_s), *msg);
    imu_pub_.publish(msg);
  }
}

}  // namespace go2_sim_bullet
