#include "octomap_server.h"

#include <go2_params_ros/ros_param_source.h>

#include <boost/make_shared.hpp>
#include <cmath>
#include <stdexcept>

#include <diagnostic_msgs/KeyValue.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2/exceptions.h>
#include <visualization_msgs/MarkerArray.h>

namespace go2_mapping {
namespace {

constexpr int kGridChunk = 32;  // published grids grow in chunks of cells

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  out.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                     .normalized()
                     .toRotationMatrix();
  return out;
}

bool hasFloatField(const sensor_msgs::PointCloud2& msg, const std::string& name) {
  for (const auto& f : msg.fields) {
    if (f.name == name)
      return f.datatype == sensor_msgs::PointField::FLOAT32 && f.count >= 1;
  }
  return false;
}

int floorDiv(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

CellBox chunked(const CellBox& b) {
  CellBox c;
  if (b.empty())
    return c;
  c.min_x = floorDiv(b.min_x, kGridChunk) * kGridChunk;
  c.min_y = floorDiv(b.min_y, kGridChunk) * kGridChunk;
  c.max_x = (floorDiv(b.max_x, kGridChunk) + 1) * kGridChunk - 1;
  c.max_y = (floorDiv(b.max_y, kGridChunk) + 1) * kGridChunk - 1;
  return c;
}

template <typename F>
void fillGrid(nav_msgs::OccupancyGrid* msg, const CellBox& grid, const CellBox& region, F value) {
  const CellBox r = region.intersected(grid);
  if (r.empty())
    return;
  const long w = grid.width();
  for (int y = r.min_y; y <= r.max_y; ++y) {
    int8_t* row = &msg->data[size_t((y - grid.min_y) * w)];
    for (int x = r.min_x; x <= r.max_x; ++x)
      row[x - grid.min_x] = value(x, y);
  }
}

void addValue(diagnostic_msgs::DiagnosticStatus* s, const std::string& key, double v) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  std::ostringstream os;
  os << v;
  kv.value = os.str();
  s->values.push_back(kv);
}

// Every parameter, read once; errors become the std::runtime_error the node reports.
MapperNodeConfig readConfig(const ros::NodeHandle& pnh) {
  try {
    return readMapperNodeConfig(go2_params::RosParamSource(pnh));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

}  // namespace

OctomapServer::OctomapServer(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), params_(readConfig(pnh)) {
  mapper_ = std::make_unique<OccupancyMapper>(params_.mapper);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  projected_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("projected_map", 1, true);
  coverage_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("coverage_map", 1, true);
  terrain_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("terrain_map", 1, true);
  markers_pub_ =
      nh_.advertise<visualization_msgs::MarkerArray>("occupied_cells_vis_array", 1, true);
  stats_pub_ = pnh_.advertise<diagnostic_msgs::DiagnosticStatus>("stats", 1, true);
  reset_srv_ = pnh_.advertiseService("reset", &OctomapServer::onReset, this);
  save_srv_ = pnh_.advertiseService("save_map", &OctomapServer::onSaveMap, this);
  if (params_.lockstep) {  // before the subscriptions: their callbacks acknowledge
    lockstep_ = std::make_unique<go2_lockstep::LockstepClient>(
        nh_, params_.lockstep_points_consumer,
        [this](const go2_lockstep::Watermark& w) { onWatermark(w); });
  }
  // Lockstep: the simulator waits for each scan and frame, so nothing queues up; the depth
  // frames' camera_info may, and none may be dropped.
  const uint32_t queue = params_.lockstep ? 100 : 2;
  points_sub_ = nh_.subscribe("points", queue, &OctomapServer::onPoints, this);
  depth_sub_ = nh_.subscribe("camera/depth/image_raw", queue, &OctomapServer::onDepth, this);
  info_sub_ = nh_.subscribe("camera/color/camera_info", params_.lockstep ? 100 : 1,
                            &OctomapServer::onCameraInfo, this);
  points_topic_ = points_sub_.getTopic();
  depth_topic_ = depth_sub_.getTopic();
  if (lockstep_)
    lockstep_->start();
  publishStats();
  ROS_INFO("octomap_server: resolution %.3f m, frame '%s', max range %.1f m",
           params_.mapper.occupancy.resolution_m, params_.frame_id.c_str(),
           params_.mapper.occupancy.max_range_m);
}

bool OctomapServer::lookup(const std::string& target, const std::string& source,
                           const ros::Time& stamp, Eigen::Isometry3d* out) {
  // Lockstep: the simulator publishes the transform of a scan's stamp right after the scan
  // and waits for us, so wait longer rather than drop (a drop would depend on the load).
  // The wait is on the wall clock: tf2's own timeout sleeps in sim time, which stands still
  // while the simulator waits for this acknowledgement.
  try {
    if (params_.lockstep) {
      const ros::WallTime deadline =
          ros::WallTime::now() + ros::WallDuration(std::max(params_.tf_timeout_s, 5.0));
      std::string error;
      while (!tf_buffer_.canTransform(target, source, stamp, &error)) {
        if (ros::WallTime::now() > deadline || !ros::ok())
          throw tf2::TransformException(error);
        ros::WallDuration(0.0005).sleep();
      }
    }
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(
        target, source, stamp, ros::Duration(params_.lockstep ? 0.0 : params_.tf_timeout_s));
    *out = toEigen(t.transform);
    return true;
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "octomap_server: no transform %s <- %s at %.3f, dropped: %s",
                      target.c_str(), source.c_str(), stamp.toSec(), e.what());
    return false;
  }
}

void OctomapServer::acknowledge(const std::string& consumer, const ros::Time& stamp) {
  if (lockstep_)
    lockstep_->acknowledge(stamp, consumer);
}

// Lockstep (README "Lockstep"): scans and depth frames are handled as they arrive, while the
// simulator goes on stepping, but the maps go out only at the step boundary, once every
// input the boundary's watermark announces has been handled: one publication of each map
// per boundary, stamped with the boundary's t_k, then the acknowledgements. Scans change
// the octree, projection and terrain, depth frames the coverage counts; the two commute,
// but the published grids read both (coverage cells by their projection, the grid extent
// by both), so publishing per input would depend on the order the two connections
// deliver in.
void OctomapServer::onWatermark(const go2_lockstep::Watermark& w) {
  pending_boundaries_.push_back(w);
  tryBoundary();
}

void OctomapServer::tryBoundary() {
  while (!pending_boundaries_.empty()) {
    const go2_lockstep::Watermark& w = pending_boundaries_.front();
    const std::int64_t want_scan = w.stampOf(points_topic_);
    const std::int64_t want_depth = w.stampOf(depth_topic_);
    std::int64_t scan_ack = -1, depth_ack = -1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (scan_done_ns_ < want_scan || depth_done_ns_ < want_depth)
        return;  // an announced input has not been handled yet
      if (maps_changed_ || coverage_changed_) {
        ros::Time t_k;
        t_k.fromNSec(static_cast<std::uint64_t>(w.stamp_ns));
        publishMaps(t_k, maps_changed_, coverage_changed_);
        publishMarkers(t_k);
        maps_changed_ = coverage_changed_ = false;
      }
      if (scan_unacked_)
        scan_ack = scan_done_ns_;
      if (depth_unacked_)
        depth_ack = depth_done_ns_;
      scan_unacked_ = depth_unacked_ = false;
    }
    pending_boundaries_.pop_front();
    ros::Time t;
    if (scan_ack >= 0) {
      t.fromNSec(static_cast<std::uint64_t>(scan_ack));
      acknowledge(params_.lockstep_points_consumer, t);
    }
    if (depth_ack >= 0) {
      t.fromNSec(static_cast<std::uint64_t>(depth_ack));
      acknowledge(params_.lockstep_camera_consumer, t);
    }
  }
}

void OctomapServer::markHandled(bool scan, const ros::Time& stamp) {
  if (!lockstep_)
    return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::int64_t& done = scan ? scan_done_ns_ : depth_done_ns_;
    done = std::max(done, go2_lockstep::toNs(stamp));
    (scan ? scan_unacked_ : depth_unacked_) = true;
  }
  tryBoundary();
}

void OctomapServer::onPoints(const sensor_msgs::PointCloud2ConstPtr& msg) {
  // Lockstep: every scan is marked handled (inserted or dropped), then the boundary may go.
  const HandledOnExit handled{this, msg->header.stamp, true};
  Eigen::Isometry3d T_map_sensor, T_base_sensor;
  const bool have_tf =
      lookup(params_.frame_id, msg->header.frame_id, msg->header.stamp, &T_map_sensor) &&
      (!params_.filter_ground ||
       lookup(params_.base_frame_id, msg->header.frame_id, msg->header.stamp, &T_base_sensor));
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.clouds_received;
  if (!have_tf) {
    ++counters_.clouds_dropped_tf;
    publishStats();
    return;
  }
  if (!hasFloatField(*msg, "x") || !hasFloatField(*msg, "y") || !hasFloatField(*msg, "z")) {
    ++counters_.clouds_dropped_bad;
    ROS_WARN_THROTTLE(5.0, "octomap_server: cloud without float32 x, y, z fields dropped");
    publishStats();
    return;
  }
  // The iterators walk point_step by point_step over data: rows must be dense
  // and data must hold width * height points, or they would read past the end.
  if (size_t(msg->row_step) != size_t(msg->width) * msg->point_step ||
      msg->data.size() < size_t(msg->row_step) * msg->height) {
    ++counters_.clouds_dropped_bad;
    ROS_WARN_THROTTLE(5.0,
                      "octomap_server: malformed cloud dropped (width %u height %u point_step %u "
                      "row_step %u, %zu data bytes)",
                      msg->width, msg->height, msg->point_step, msg->row_step, msg->data.size());
    publishStats();
    return;
  }
  const size_t n = size_t(msg->width) * size_t(msg->height);
  points_.resize(n);
  ground_.assign(params_.filter_ground ? n : 0, 0);
  const Eigen::Matrix3f R = T_map_sensor.linear().cast<float>();
  const Eigen::Vector3f t = T_map_sensor.translation().cast<float>();
  const Eigen::Matrix3f Rb = T_base_sensor.linear().cast<float>();
  const Eigen::Vector3f tb = T_base_sensor.translation().cast<float>();
  sensor_msgs::PointCloud2ConstIterator<float> ix(*msg, "x"), iy(*msg, "y"), iz(*msg, "z");
  for (size_t i = 0; i < n; ++i, ++ix, ++iy, ++iz) {
    const Eigen::Vector3f p(*ix, *iy, *iz);
    const Eigen::Vector3f q = R * p + t;
    points_[i] = octomap::point3d(q.x(), q.y(), q.z());
    if (params_.filter_ground) {
      const float zb = (Rb * p + tb).z();
      ground_[i] =
          std::abs(zb - params_.ground_filter_plane_z_m) <= params_.ground_filter_distance_m;
    }
  }
  const octomap::point3d origin(t.x(), t.y(), t.z());
  const ros::WallTime t0 = ros::WallTime::now();
  ScanUpdate update;
  update.insert =
      mapper_->insertVoxels(origin, points_, params_.filter_ground ? &ground_ : nullptr);
  const ros::WallTime t1 = ros::WallTime::now();
  mapper_->updateLayers(&update);
  counters_.last_insert_ms = (t1 - t0).toSec() * 1e3;
  counters_.last_layers_ms = (ros::WallTime::now() - t1).toSec() * 1e3;
  ++counters_.clouds_inserted;
  if (lockstep_) {  // published at the boundary (tryBoundary)
    maps_changed_ = true;
    publishStats();
    return;
  }
  publishMaps(msg->header.stamp, true, true);
  publishMarkers(msg->header.stamp);
  publishStats();
}

void OctomapServer::onCameraInfo(const sensor_msgs::CameraInfoConstPtr& msg) {
  std::deque<sensor_msgs::ImageConstPtr> ready;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    camera_info_ = msg;
    while (!pending_depth_.empty() && pending_depth_.front()->header.stamp <= msg->header.stamp) {
      ready.push_back(pending_depth_.front());
      pending_depth_.pop_front();
    }
  }
  for (const auto& d : ready)
    processDepth(d);
}

void OctomapServer::onDepth(const sensor_msgs::ImageConstPtr& msg) {
  if (params_.lockstep) {
    // The frame's camera_info travels on another connection: wait for it, so that whether a
    // frame is used never depends on the delivery order.
    std::lock_guard<std::mutex> lock(mutex_);
    if (!camera_info_ || camera_info_->header.stamp < msg->header.stamp) {
      pending_depth_.push_back(msg);
      return;
    }
  }
  processDepth(msg);
}

void OctomapServer::processDepth(const sensor_msgs::ImageConstPtr& msg) {
  const HandledOnExit handled{this, msg->header.stamp, false};
  Eigen::Isometry3d T_map_camera;
  const bool have_tf =
      lookup(params_.frame_id, msg->header.frame_id, msg->header.stamp, &T_map_camera);
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.depth_received;
  if (!camera_info_ || camera_info_->K[0] <= 0 || camera_info_->K[4] <= 0) {
    ++counters_.depth_dropped_no_info;
    return;
  }
  if (!have_tf) {
    ++counters_.depth_dropped_tf;
    return;
  }
  if (msg->encoding != sensor_msgs::image_encodings::TYPE_32FC1 || msg->is_bigendian ||
      msg->step % 4 != 0 || msg->step < msg->width * 4 ||
      msg->data.size() < size_t(msg->step) * msg->height || msg->width != camera_info_->width ||
      msg->height != camera_info_->height) {
    ++counters_.depth_dropped_bad;
    ROS_WARN_THROTTLE(5.0,
                      "octomap_server: depth image dropped (need 32FC1 little-endian matching "
                      "camera_info size; got %s %ux%u, info %ux%u)",
                      msg->encoding.c_str(), msg->width, msg->height, camera_info_->width,
                      camera_info_->height);
    return;
  }
  PinholeIntrinsics k;
  k.fx = camera_info_->K[0];
  k.fy = camera_info_->K[4];
  k.cx = camera_info_->K[2];
  k.cy = camera_info_->K[5];
  k.width = int(msg->width);
  k.height = int(msg->height);
  mapper_->integrateDepth(reinterpret_cast<const float*>(msg->data.data()), int(msg->step / 4), k,
                          T_map_camera);
  ++counters_.depth_used;
  if (lockstep_) {  // published at the boundary (tryBoundary)
    coverage_changed_ = true;
    return;
  }
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_coverage_).toSec() >= params_.coverage_publish_period_s) {
    last_coverage_ = now;
    publishMaps(msg->header.stamp, false, true);
  }
}

void OctomapServer::publishMaps(const ros::Time& stamp, bool projection_and_terrain,
                                bool coverage) {
  const CellBox grid = chunked(mapper_->extent());
  if (grid.empty())
    return;
  const bool regrid = grid.min_x != published_box_.min_x || grid.min_y != published_box_.min_y ||
                      grid.max_x != published_box_.max_x || grid.max_y != published_box_.max_y;
  if (regrid) {
    published_box_ = grid;
    const double res = mapper_->resolution();
    for (nav_msgs::OccupancyGrid* m : {&projected_msg_, &coverage_msg_, &terrain_msg_}) {
      m->header.frame_id = params_.frame_id;
      m->info.resolution = float(res);
      m->info.width = uint32_t(grid.width());
      m->info.height = uint32_t(grid.height());
      m->info.origin.position.x = mapper_->keyToCoord(grid.min_x) - 0.5 * res;
      m->info.origin.position.y = mapper_->keyToCoord(grid.min_y) - 0.5 * res;
      m->info.origin.position.z = 0.0;
      m->info.origin.orientation.w = 1.0;
      m->data.assign(size_t(grid.width() * grid.height()), -1);
    }
    projection_and_terrain = coverage = true;
  }
  // Only the changed region is refilled unless the grid geometry changed;
  // the layers themselves are always updated incrementally.
  const CellBox region = regrid ? grid : chunked(mapper_->lastChangedBox());
  auto publish = [&](nav_msgs::OccupancyGrid* m, ros::Publisher& pub) {
    m->header.stamp = stamp;
    m->info.map_load_time = stamp;
    pub.publish(boost::make_shared<nav_msgs::OccupancyGrid>(*m));
    if (lockstep_)
      lockstep_->published(pub.getTopic(), stamp);
  };
  if (projection_and_terrain) {
    fillGrid(&projected_msg_, grid, region, [&](int x, int y) { return mapper_->projected(x, y); });
    fillGrid(&terrain_msg_, grid, region, [&](int x, int y) { return mapper_->terrain(x, y); });
    publish(&projected_msg_, projected_pub_);
    publish(&terrain_msg_, terrain_pub_);
  }
  if (coverage) {
    fillGrid(&coverage_msg_, grid, regrid ? grid : chunked(mapper_->lastCoverageBox()),
             [&](int x, int y) { return mapper_->coverage(x, y); });
    publish(&coverage_msg_, coverage_pub_);
    mapper_->clearCoverageBox();
  }
  if (projection_and_terrain)
    mapper_->clearChangedBox();
}

void OctomapServer::publishCleared(const ros::Time& stamp) {
  const std::pair<nav_msgs::OccupancyGrid*, ros::Publisher*> maps[] = {
      {&projected_msg_, &projected_pub_},
      {&coverage_msg_, &coverage_pub_},
      {&terrain_msg_, &terrain_pub_}};
  for (const auto& m : maps) {
    if (m.first->data.empty())
      continue;
    std::fill(m.first->data.begin(), m.first->data.end(), int8_t(-1));
    m.first->header.stamp = stamp;
    m.second->publish(boost::make_shared<nav_msgs::OccupancyGrid>(*m.first));
  }
  published_box_ = CellBox();
  visualization_msgs::MarkerArray clear;
  clear.markers.resize(1);
  clear.markers[0].header.frame_id = params_.frame_id;
  clear.markers[0].header.stamp = stamp;
  clear.markers[0].action = visualization_msgs::Marker::DELETEALL;
  markers_pub_.publish(clear);
}

void OctomapServer::publishMarkers(const ros::Time& stamp) {
  if (markers_pub_.getNumSubscribers() == 0)
    return;
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_markers_).toSec() < params_.marker_period_s)
    return;
  last_markers_ = now;
  const octomap::OcTree& tree = mapper_->tree();
  const unsigned depth = tree.getTreeDepth();
  auto msg = boost::make_shared<visualization_msgs::MarkerArray>();
  msg->markers.resize(depth + 1);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it))
      continue;
    visualization_msgs::Marker& m = msg->markers[it.getDepth()];
    geometry_msgs::Point p;
    p.x = it.getX();
    p.y = it.getY();
    p.z = it.getZ();
    m.points.push_back(p);
    // Height colour: blue (floor) .. red (2.5 m).
    const double h = std::clamp(p.z / 2.5, 0.0, 1.0);
    std_msgs::ColorRGBA c;
    c.r = float(h);
    c.g = float(1.0 - std::abs(2.0 * h - 1.0));
    c.b = float(1.0 - h);
    c.a = 1.0f;
    m.colors.push_back(c);
  }
  for (unsigned d = 0; d <= depth; ++d) {
    visualization_msgs::Marker& m = msg->markers[d];
    m.header.frame_id = params_.frame_id;
    m.header.stamp = stamp;
    m.ns = params_.frame_id;
    m.id = int(d);
    m.type = visualization_msgs::Marker::CUBE_LIST;
    const double size = tree.getNodeSize(d);
    m.scale.x = m.scale.y = m.scale.z = size;
    m.pose.orientation.w = 1.0;
    m.action =
        m.points.empty() ? visualization_msgs::Marker::DELETE : visualization_msgs::Marker::ADD;
  }
  markers_pub_.publish(msg);
}

void OctomapServer::publishStats() {
  auto s = boost::make_shared<diagnostic_msgs::DiagnosticStatus>();
  s->name = "octomap_server";
  s->hardware_id = params_.frame_id;
  const MapperStats& m = mapper_->stats();
  const ServerCounters& c = counters_;
  const bool drops = c.clouds_dropped_tf + c.clouds_dropped_bad + c.depth_dropped_tf > 0;
  s->level =
      drops ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK;
  s->message = drops ? "some inputs dropped" : "ok";
  addValue(s.get(), "clouds_received", double(c.clouds_received));
  addValue(s.get(), "clouds_inserted", double(c.clouds_inserted));
  addValue(s.get(), "clouds_dropped_tf", double(c.clouds_dropped_tf));
  addValue(s.get(), "clouds_dropped_bad", double(c.clouds_dropped_bad));
  addValue(s.get(), "points_received", double(m.points_received));
  addValue(s.get(), "points_inserted", double(m.points_inserted));
  addValue(s.get(), "points_nonfinite", double(m.points_nonfinite));
  addValue(s.get(), "points_outside_z", double(m.points_outside_z));
  addValue(s.get(), "points_truncated", double(m.points_truncated));
  addValue(s.get(), "voxel_changes", double(m.voxel_changes));
  addValue(s.get(), "depth_received", double(c.depth_received));
  addValue(s.get(), "depth_used", double(c.depth_used));
  addValue(s.get(), "depth_dropped_tf", double(c.depth_dropped_tf));
  addValue(s.get(), "depth_dropped_no_info", double(c.depth_dropped_no_info));
  addValue(s.get(), "depth_dropped_bad", double(c.depth_dropped_bad));
  addValue(s.get(), "depth_invalid_pixels",
           double(mapper_->cameraCoverage().stats().invalid_pixels));
  addValue(s.get(), "tree_nodes", double(mapper_->tree().size()));
  addValue(s.get(), "last_insert_ms", c.last_insert_ms);
  addValue(s.get(), "last_layers_ms", c.last_layers_ms);
  stats_pub_.publish(s);
}

bool OctomapServer::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  mapper_->reset();
  publishCleared(ros::Time::now());
  publishStats();
  ROS_INFO("octomap_server: map reset");
  return true;
}

bool OctomapServer::onSaveMap(go2_msgs::SaveMap::Request& req, go2_msgs::SaveMap::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (req.filename.empty()) {
    res.success = false;
    res.message = "filename is empty";
    return true;
  }
  res.success = mapper_->writeBinary(req.filename);
  res.message = res.success ? "wrote " + req.filename + " (" +
                                  std::to_string(mapper_->tree().size()) + " nodes)"
                            : "could not write " + req.filename;
  return true;
}

}  // namespace go2_mapping
