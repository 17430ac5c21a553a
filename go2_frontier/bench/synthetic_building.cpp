#include "synthetic_building.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace go2_frontier {

void revealFrom(const OccupancyGrid& truth, const Eigen::Vector2d& p_m, double range_m,
                OccupancyGrid& map) {
  const double res = truth.resolution_m();
  const int rays = static_cast<int>(std::ceil(2.0 * M_PI * range_m / res)) * 2;
  for (int k = 0; k < rays; ++k) {
    const double th = 2.0 * M_PI * k / rays;
    const Eigen::Vector2d dir(std::cos(th), std::sin(th));
    for (double t = 0.0; t <= range_m; t += 0.5 * res) {
      int x = 0;
      int y = 0;
      if (!truth.worldToCell(p_m + t * dir, x, y)) {
        break;
      }
      map.at(x, y) = truth.at(x, y);
      if (truth.at(x, y) >= 50) {
        break;
      }
    }
  }
}

SyntheticScene makeSyntheticBuilding(double width_m, double height_m, double resolution_m,
                                     uint32_t seed, double explored_fraction) {
  std::mt19937 rng(seed);
  const int w = static_cast<int>(std::lround(width_m / resolution_m));
  const int h = static_cast<int>(std::lround(height_m / resolution_m));
  SyntheticScene s;
  s.truth = OccupancyGrid(w, h, resolution_m, Eigen::Vector2d::Zero(), 0);
  const double wall = 0.2;
  auto box = [&s](double x0, double y0, double x1, double y1) {
    s.truth.fillBox({x0, y0}, {x1, y1}, 100);
  };
  // Outer walls.
  box(0, 0, width_m, wall);
  box(0, height_m - wall, width_m, height_m);
  box(0, 0, wall, height_m);
  box(width_m - wall, 0, width_m, height_m);
  // Rooms of 5 m x 5 m on both sides of a 2 m corridor along y = height/2.
  const double room = 5.0;
  const double cy0 = height_m / 2 - 1.0;
  const double cy1 = height_m / 2 + 1.0;
  std::uniform_real_distribution<double> door_pos(1.0, room - 2.0);
  for (double x = room; x < width_m - 0.5; x += room) {
    box(x - wall / 2, wall, x + wall / 2, cy0);  // walls between rooms (south)
    box(x - wall / 2, cy1, x + wall / 2, height_m - wall);
  }
  for (double x = 0.0; x < width_m - 0.5; x += room) {
    // corridor walls with one door per room
    const double ds = x + door_pos(rng);
    box(x, cy0 - wall, ds, cy0);
    box(ds + 1.0, cy0 - wall, std::min(x + room, width_m), cy0);
    const double dn = x + door_pos(rng);
    box(x, cy1, dn, cy1 + wall);
    box(dn + 1.0, cy1, std::min(x + room, width_m), cy1 + wall);
  }
  // Furniture boxes inside rooms.
  std::uniform_real_distribution<double> ux(0.5, width_m - 1.5);
  std::uniform_real_distribution<double> uy(0.5, height_m - 1.5);
  std::uniform_real_distribution<double> us(0.3, 1.0);
  for (int i = 0; i < static_cast<int>(width_m * height_m / 40.0); ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    if (y > cy0 - 0.8 && y < cy1 + 0.8) {
      continue;  // keep the corridor free
    }
    box(x, y, x + us(rng), y + us(rng));
  }
  // Terrain: low noise everywhere, rubble patches of high difficulty.
  OccupancyGrid terrain_truth(w, h, resolution_m, Eigen::Vector2d::Zero(), 0);
  std::uniform_int_distribution<int> noise(0, 10);
  for (auto& v : terrain_truth.data()) {
    v = static_cast<int8_t>(noise(rng));
  }
  for (int i = 0; i < static_cast<int>(width_m * height_m / 100.0); ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    const double r = us(rng) * 1.5;
    terrain_truth.fillBox({x, y}, {x + r, y + r}, static_cast<int8_t>(60 + noise(rng) * 3));
  }
  // Explore along the corridor and into the rooms on the left part.
  s.map = OccupancyGrid(w, h, resolution_m, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  s.coverage = s.map;
  const double x_end = std::max(1.0, explored_fraction * width_m);
  std::vector<Eigen::Vector2d> route;
  for (double x = 1.0; x <= x_end; x += 1.5) {
    route.emplace_back(x, height_m / 2);
  }
  for (double x = room / 2; x <= x_end; x += room) {
    route.emplace_back(x, height_m / 2 - 3.5);
    route.emplace_back(x, height_m / 2 + 3.5);
  }
  for (const Eigen::Vector2d& p : route) {
    revealFrom(s.truth, p, 6.0, s.map);
  }
  // The camera saw less than the lidar: only around the corridor part of the route.
  OccupancyGrid seen = s.map;
  std::fill(seen.data().begin(), seen.data().end(), OccupancyGrid::kUnknown);
  for (const Eigen::Vector2d& p : route) {
    if (std::abs(p.y() - height_m / 2) < 0.1) {
      revealFrom(s.truth, p, 3.0, seen);
    }
  }
  s.terrain = OccupancyGrid(w, h, resolution_m, Eigen::Vector2d::Zero(), OccupancyGrid::kUnknown);
  for (int i = 0; i < s.map.size(); ++i) {
    if (s.map[i] < 0) {
      continue;
    }
    s.coverage.data()[i] = seen[i] >= 0 ? 0 : 100;
    s.terrain.data()[i] = terrain_truth[i];
  }
  s.terrain_truth = terrain_truth;
  s.robot_m = Eigen::Vector2d(x_end, height_m / 2);
  s.cues.push_back({Eigen::Vector2d(x_end + 2.0, height_m / 2 + 4.0), 0.8});
  s.cues.push_back({Eigen::Vector2d(room / 2, height_m / 2 - 4.0), 0.3});
  return s;
}

}  // namespace go2_frontier
