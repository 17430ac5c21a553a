// Conversions from the ROS-free sensor outputs to sensor_msgs, so the
// SimNodelet publishes with a few calls. ROS side (src/), library go2_sim_ros.
#pragma once

#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/imu_model.h>
#include <go2_sim_bullet/lidar_model.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>

namespace go2_sim_bullet {

// Unorganised cloud (height 1), fields x, y, z, intensity (FLOAT32) and ring
// (UINT16), packed (point_step 18), little-endian, is_dense (no NaN). Misses keep
// their convention: range max_range_m + miss_range_offset_m, intensity 0.
void toPointCloud2(const LidarScan& scan, const std::string& frame_id, const ros::Time& stamp,
                   sensor_msgs::PointCloud2& msg);

// rgb8, step = 3 * width.
void toColorImage(const CameraFrame& frame, const std::string& frame_id, const ros::Time& stamp,
                  sensor_msgs::Image& msg);

// 32FC1 metres along the optical axis, step = 4 * width; +inf too far / no
// return, -inf too close (REP 118).
void toDepthImage(const CameraFrame& frame, const std::string& frame_id, const ros::Time& stamp,
                  sensor_msgs::Image& msg);

// plumb_bob with zero distortion; K, R = I, P from the pinhole intrinsics.
void toCameraInfo(const CameraIntrinsics& k, const std::string& frame_id, const ros::Time& stamp,
                  sensor_msgs::CameraInfo& msg);

// Covariances: diagonal white-noise variances from `config`; orientation
// covariance `orientation_variance_rad2` on the diagonal (ground truth: small).
void toImu(const ImuSample& sample, const ImuConfig& config, const std::string& frame_id,
           const ros::Time& stamp, sensor_msgs::Imu& msg, double orientation_variance_rad2 = 1e-6);

}  // namespace go2_sim_bullet
