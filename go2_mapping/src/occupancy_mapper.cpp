#include "go2_mapping/occupancy_mapper.h"

#include <cmath>

namespace go2_mapping {
namespace {

const MapperConfig& validated(const MapperConfig& c) {
  c.validate();
  return c;
}

}  // namespace

OccupancyMapper::OccupancyMapper(const MapperConfig& config)
    : config_(validated(config)),
      projection_(config.occupancy.resolution_m, config.occupancy.occupancy_min_z_m,
                  config.occupancy.occupancy_max_z_m, config.terrain.min_z_m,
                  config.terrain.max_z_m),
      terrain_(config.terrain),
      coverage_(config.coverage, config.occupancy.resolution_m) {
  makeTree();
}

void OccupancyMapper::makeTree() {
  const OccupancyConfig& o = config_.occupancy;
  tree_ = std::make_unique<octomap::OcTree>(o.resolution_m);
  inserter_.forget();  // a new tree may reuse the old one's address
  tree_->setProbHit(o.prob_hit);
  tree_->setProbMiss(o.prob_miss);
  tree_->setClampingThresMin(o.clamp_min);
  tree_->setClampingThresMax(o.clamp_max);
}

InsertStats OccupancyMapper::insertVoxels(const octomap::point3d& origin,
                                          const std::vector<octomap::point3d>& points,
                                          const std::vector<uint8_t>* ground) {
  const OccupancyConfig& o = config_.occupancy;
  hits_.clear();
  free_only_.clear();
  stats_.points_received += points.size();
  const bool use_ground = ground != nullptr && ground->size() == points.size();
  for (size_t i = 0; i < points.size(); ++i) {
    const octomap::point3d& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      ++stats_.points_nonfinite;
      continue;
    }
    if (p.z() < o.pointcloud_min_z_m || p.z() > o.pointcloud_max_z_m) {
      ++stats_.points_outside_z;
      continue;
    }
    (use_ground && (*ground)[i] ? free_only_ : hits_).push_back(p);
  }
  changes_.clear();
  const double max_range = o.max_range_m > 0 ? o.max_range_m : -1.0;
  const InsertStats s = inserter_.insert(*tree_, origin, hits_, free_only_, max_range, &changes_);
  stats_.points_inserted += hits_.size() + free_only_.size();
  stats_.points_truncated += s.truncated;
  stats_.voxel_changes += changes_.size();
  ++stats_.scans;
  return s;
}

void OccupancyMapper::updateLayers(ScanUpdate* update) {
  update->voxel_changes = changes_.size();
  projection_.apply(changes_, &update->projection);
  update->terrain_box = terrain_.update(projection_, update->projection.terrain_changed);
  changed_box_.add(update->projection.touched);
  changed_box_.add(update->terrain_box);
  coverage_box_.add(update->projection.touched);
}

ScanUpdate OccupancyMapper::insertScan(const octomap::point3d& origin,
                                       const std::vector<octomap::point3d>& points,
                                       const std::vector<uint8_t>* ground) {
  ScanUpdate u;
  u.insert = insertVoxels(origin, points, ground);
  updateLayers(&u);
  return u;
}

CellBox OccupancyMapper::extent() const {
  CellBox b = projection_.extent();
  b.add(coverage_.extent());
  return b;
}

void OccupancyMapper::reset() {
  makeTree();
  projection_.clear();
  terrain_.clear();
  coverage_.clear();
  changed_box_ = coverage_box_ = CellBox();
}

void OccupancyMapper::rebuildLayers() {
  projection_.rebuild(*tree_);
  terrain_.clear();
  terrain_.recompute(projection_, projection_.extent().dilated(TerrainLayer::kRadius));
}

bool OccupancyMapper::writeBinary(const std::string& path) const {
  return tree_->writeBinaryConst(path);
}

}  // namespace go2_mapping
