#include "go2_mapping/synthetic_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace go2_mapping {

double SyntheticWorld::raycast(const octomap::point3d& o, const octomap::point3d& d,
                               double max_range_m) const {
  double best = std::numeric_limits<double>::infinity();
  const double ox = o.x(), oy = o.y(), oz = o.z();
  const double dx = d.x(), dy = d.y(), dz = d.z();
  const double ix = 1.0 / dx, iy = 1.0 / dy, iz = 1.0 / dz;
  if (floor_ && dz < 0 && oz > 0)
    best = -oz / dz;
  for (const WorldBox& b : boxes_) {
    double t0 = (b.min_x - ox) * ix, t1 = (b.max_x - ox) * ix;
    double tmin = std::min(t0, t1), tmax = std::max(t0, t1);
    t0 = (b.min_y - oy) * iy;
    t1 = (b.max_y - oy) * iy;
    tmin = std::max(tmin, std::min(t0, t1));
    tmax = std::min(tmax, std::max(t0, t1));
    t0 = (b.min_z - oz) * iz;
    t1 = (b.max_z - oz) * iz;
    tmin = std::max(tmin, std::min(t0, t1));
    tmax = std::min(tmax, std::max(t0, t1));
    if (tmax >= std::max(tmin, 0.0) && tmin < best)
      best = std::max(tmin, 0.0);
  }
  return best <= max_range_m ? best : -1.0;
}

std::vector<octomap::point3d> SyntheticWorld::lidarScan(const PlanarPose& pose,
                                                        const LidarModel& lidar) const {
  std::vector<octomap::point3d> pts;
  pts.reserve(size_t(lidar.rings) * size_t(lidar.azimuth_steps));
  const octomap::point3d origin(float(pose.x), float(pose.y), float(lidar.mount_height_m));
  for (int r = 0; r < lidar.rings; ++r) {
    const double el =
        (lidar.min_elevation_deg +
         (lidar.max_elevation_deg - lidar.min_elevation_deg) * r / std::max(1, lidar.rings - 1)) *
        M_PI / 180.0;
    for (int a = 0; a < lidar.azimuth_steps; ++a) {
      const double az = pose.yaw + 2.0 * M_PI * a / lidar.azimuth_steps;
      const octomap::point3d dir(float(std::cos(el) * std::cos(az)),
                                 float(std::cos(el) * std::sin(az)), float(std::sin(el)));
      double t = raycast(origin, dir, lidar.max_range_m);
      if (t >= 0 && t < lidar.min_range_m)
        continue;  // too close: no return
      if (t < 0)
        t = lidar.no_hit_range_m;
      pts.push_back(origin + dir * float(t));
    }
  }
  return pts;
}

SyntheticWorld SyntheticWorld::boxRoom(double sx, double sy, double h) {
  SyntheticWorld w;
  const double t = 0.2;
  w.addBox({-t, -t, 0, sx + t, 0, h});
  w.addBox({-t, sy, 0, sx + t, sy + t, h});
  w.addBox({-t, 0, 0, 0, sy, h});
  w.addBox({sx, 0, 0, sx + t, sy, h});
  return w;
}

SyntheticWorld SyntheticWorld::building(uint32_t seed) {
  const double W = 40.0, H = 30.0, h = 2.5, t = 0.2;
  SyntheticWorld w = boxRoom(W, H, h);
  // Interior walls along x = 10, 20, 30 and y = 15 with 1.2 m door gaps.
  for (double x : {10.0, 20.0, 30.0}) {
    w.addBox({x, 0, 0, x + t, 10.4, h});
    w.addBox({x, 11.6, 0, x + t, 18.4, h});
    w.addBox({x, 19.6, 0, x + t, H, h});
  }
  for (double x0 : {0.0, 10.0, 20.0, 30.0}) {
    w.addBox({x0, 15.0, 0, x0 + 4.0, 15.0 + t, h});
    w.addBox({x0 + 5.2, 15.0, 0, x0 + 10.0, 15.0 + t, h});
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(1.0, W - 1.0), uy(1.0, H - 1.0), us(0.3, 1.2),
      uh(0.3, 1.5);
  for (int i = 0; i < 60; ++i) {
    const double x = ux(rng), y = uy(rng), sx = us(rng), sy = us(rng), bh = uh(rng);
    // Keep the corridor along y = 11 (the robot path) clear.
    if (std::abs(y + 0.5 * sy - 11.0) < 1.5 || std::abs(y + 0.5 * sy - 19.0) < 1.5 ||
        std::abs(x + 0.5 * sx - 4.6) < 1.5 || std::abs(x + 0.5 * sx - 34.6) < 1.5) {
      continue;
    }
    w.addBox({x, y, 0, x + sx, y + sy, bh});
  }
  // Low steps (terrain): plates 0.1 - 0.2 m high.
  w.addBox({4.0, 3.0, 0, 6.0, 5.0, 0.1});
  w.addBox({14.0, 25.0, 0, 16.0, 27.0, 0.2});
  return w;
}

std::vector<PlanarPose> SyntheticWorld::buildingPath(int n, double step) {
  // A loop through the rooms and door gaps: along y = 11, through the gap in
  // the y = 15 wall at x = 34.6, back along y = 19 and down at x = 4.6.
  const std::vector<std::pair<double, double>> wps = {
      {4.6, 11.0}, {34.6, 11.0}, {34.6, 19.0}, {4.6, 19.0}, {4.6, 11.0}};
  std::vector<PlanarPose> out;
  size_t seg = 0;
  double s = 0;
  while (int(out.size()) < n) {
    const auto& a = wps[seg % (wps.size() - 1)];
    const auto& b = wps[seg % (wps.size() - 1) + 1];
    const double len = std::hypot(b.first - a.first, b.second - a.second);
    if (s > len) {
      s -= len;
      ++seg;
      continue;
    }
    PlanarPose p;
    p.x = a.first + (b.first - a.first) * s / len;
    p.y = a.second + (b.second - a.second) * s / len;
    p.yaw = std::atan2(b.second - a.second, b.first - a.first);
    out.push_back(p);
    s += step;
  }
  return out;
}

}  // namespace go2_mapping
