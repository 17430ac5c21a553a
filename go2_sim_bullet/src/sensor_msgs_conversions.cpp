#include "sensor_msgs_conversions.h"

#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cstring>

namespace go2_sim_bullet {

void toPointCloud2(const LidarScan& scan, const std::string& frame_id, const ros::Time& stamp,
                   sensor_msgs::PointCloud2& msg) {
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.height = 1;
  msg.is_bigendian = false;
  msg.is_dense = true;
  sensor_msgs::PointCloud2Modifier modifier(msg);
  modifier.setPointCloud2Fields(
      5, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z", 1,
      sensor_msgs::PointField::FLOAT32, "intensity", 1, sensor_msgs::PointField::FLOAT32, "ring", 1,
      sensor_msgs::PointField::UINT16);
  modifier.resize(scan.points.size());
  std::uint8_t* out = msg.data.data();
  for (const LidarPoint& p : scan.points) {
    std::memcpy(out + 0, &p.x, 4);
    std::memcpy(out + 4, &p.y, 4);
    std::memcpy(out + 8, &p.z, 4);
    std::memcpy(out + 12, &p.intensity, 4);
    std::memcpy(out + 16, &p.ring, 2);
    out += msg.point_step;
  }
}

void toColorImage(const CameraFrame& frame, const std::string& frame_id, const ros::Time& stamp,
                  sensor_msgs::Image& msg) {
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.width = static_cast<std::uint32_t>(frame.width);
  msg.height = static_cast<std::uint32_t>(frame.height);
  msg.encoding = sensor_msgs::image_encodings::RGB8;
  msg.is_bigendian = false;
  msg.step = 3 * msg.width;
  msg.data = frame.rgb;
}

void toDepthImage(const CameraFrame& frame, const std::string& frame_id, const ros::Time& stamp,
                  sensor_msgs::Image& msg) {
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.width = static_cast<std::uint32_t>(frame.width);
  msg.height = static_cast<std::uint32_t>(frame.height);
  msg.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  msg.is_bigendian = false;
  msg.step = 4 * msg.width;
  msg.data.resize(4 * frame.depth_m.size());
  std::memcpy(msg.data.data(), frame.depth_m.data(), msg.data.size());
}

void toCameraInfo(const CameraIntrinsics& k, const std::string& frame_id, const ros::Time& stamp,
                  sensor_msgs::CameraInfo& msg) {
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.width = static_cast<std::uint32_t>(k.width);
  msg.height = static_cast<std::uint32_t>(k.height);
  msg.distortion_model = "plumb_bob";
  msg.D.assign(5, 0.0);
  msg.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  msg.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  msg.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  msg.binning_x = msg.binning_y = 0;
  msg.roi = sensor_msgs::RegionOfInterest();
}

void toImu(const ImuSample& sample, const ImuConfig& config, const std::string& frame_id,
           const ros::Time& stamp, sensor_msgs::Imu& msg, double orientation_variance_rad2) {
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.orientation.w = sample.orientation.w();
  msg.orientation.x = sample.orientation.x();
  msg.orientation.y = sample.orientation.y();
  msg.orientation.z = sample.orientation.z();
  msg.angular_velocity.x = sample.angular_velocity_radps.x();
  msg.angular_velocity.y = sample.angular_velocity_radps.y();
  msg.angular_velocity.z = sample.angular_velocity_radps.z();
  msg.linear_acceleration.x = sample.linear_acceleration_mps2.x();
  msg.linear_acceleration.y = sample.linear_acceleration_mps2.y();
  msg.linear_acceleration.z = sample.linear_acceleration_mps2.z();
  const double va = config.accel_noise_stddev_mps2 * config.accel_noise_stddev_mps2;
  const double vg = config.gyro_noise_stddev_radps * config.gyro_noise_stddev_radps;
  msg.orientation_covariance = {orientation_variance_rad2, 0, 0, 0,
                                orientation_variance_rad2, 0, 0, 0,
                                orientation_variance_rad2};
  msg.angular_velocity_covariance = {vg, 0, 0, 0, vg, 0, 0, 0, vg};
  msg.linear_acceleration_covariance = {va, 0, 0, 0, va, 0, 0, 0, va};
}

}  // namespace go2_sim_bullet
