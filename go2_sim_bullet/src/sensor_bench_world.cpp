#include <go2_sim_bullet/sensor_bench_world.h>

#include <cmath>
#include <random>
#include <string>

namespace go2_sim_bullet {
namespace {

constexpr double kLengthX = 40.0, kWidthY = 30.0, kWallT = 0.2, kWallH = 2.5;
constexpr double kCorridorY0 = 14.0, kCorridorY1 = 16.0, kRoomW = 8.0, kDoorW = 1.2;

void addWall(World& w, double x0, double y0, double x1, double y1, const std::string& name) {
  WorldObject o;
  o.kind = ObjectKind::Wall;
  o.shape = Shape::Box;
  const bool along_x = std::abs(y1 - y0) < 1e-9;
  o.centre_m = Eigen::Vector3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * kWallH);
  o.size_m = along_x ? Eigen::Vector3d(std::abs(x1 - x0), kWallT, kWallH)
                     : Eigen::Vector3d(kWallT, std::abs(y1 - y0), kWallH);
  o.colour = Rgb{0.75f, 0.74f, 0.70f};
  o.name = name;
  w.objects.push_back(o);
}

// Wall along x at `y` from x0 to x1 with a door of width kDoorW centred at `door_x`.
void addWallWithDoor(World& w, double x0, double x1, double y, double door_x,
                     const std::string& name) {
  addWall(w, x0, y, door_x - 0.5 * kDoorW, y, name + "_a");
  addWall(w, door_x + 0.5 * kDoorW, y, x1, y, name + "_b");
}

}  // namespace

World makeS2LikeWorld(std::uint32_t seed) {
  World w;
  w.min_x_m = 0.0;
  w.min_y_m = 0.0;
  w.max_x_m = kLengthX;
  w.max_y_m = kWidthY;
  addWall(w, 0, 0, kLengthX, 0, "outer_south");
  addWall(w, 0, kWidthY, kLengthX, kWidthY, "outer_north");
  addWall(w, 0, 0, 0, kWidthY, "outer_west");
  addWall(w, kLengthX, 0, kLengthX, kWidthY, "outer_east");
  const int rooms = static_cast<int>(kLengthX / kRoomW);
  for (int r = 0; r < rooms; ++r) {
    const double x0 = r * kRoomW, x1 = x0 + kRoomW, door = x0 + 0.5 * kRoomW;
    addWallWithDoor(w, x0, x1, kCorridorY0, door, "corridor_s_" + std::to_string(r));
    addWallWithDoor(w, x0, x1, kCorridorY1, door, "corridor_n_" + std::to_string(r));
    if (r > 0) {
      addWall(w, x0, 0, x0, kCorridorY0, "room_s_" + std::to_string(r));
      addWall(w, x0, kCorridorY1, x0, kWidthY, "room_n_" + std::to_string(r));
    }
  }

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * u01(rng); };
  // Furniture-like clutter in the rooms, clear of the walls and doors.
  for (int i = 0; i < 240; ++i) {
    const int room = i % (2 * rooms);
    const double x0 = (room % rooms) * kRoomW;
    const bool south = room < rooms;
    const double y_lo = south ? 0.8 : kCorridorY1 + 0.8,
                 y_hi = south ? kCorridorY0 - 1.5 : kWidthY - 0.8;
    WorldObject o;
    o.centre_m.x() = uniform(x0 + 0.8, x0 + kRoomW - 0.8);
    o.centre_m.y() = uniform(y_lo, y_hi);
    if (u01(rng) < 0.2) {
      o.kind = ObjectKind::Cylinder;
      o.shape = Shape::Cylinder;
      const double d = uniform(0.2, 0.8), h = uniform(0.4, 1.6);
      o.size_m = Eigen::Vector3d(d, d, h);
    } else {
      o.kind = ObjectKind::Box;
      o.size_m = Eigen::Vector3d(uniform(0.3, 1.5), uniform(0.3, 1.5), uniform(0.3, 1.6));
      o.yaw_rad = uniform(-M_PI, M_PI);
    }
    o.centre_m.z() = 0.5 * o.size_m.z();
    o.colour = Rgb{static_cast<float>(uniform(0.2, 0.7)), static_cast<float>(uniform(0.2, 0.6)),
                   static_cast<float>(uniform(0.15, 0.5))};
    o.name = "clutter_" + std::to_string(i);
    w.objects.push_back(o);
  }
  // Rubble: four patches of small low boxes (two in the corridor, two in rooms).
  const Eigen::Vector2d patches[4] = {{10.0, 15.0}, {30.0, 15.0}, {20.0, 6.0}, {4.0, 24.0}};
  for (int p = 0; p < 4; ++p) {
    for (int i = 0; i < 15; ++i) {
      WorldObject o;
      o.kind = ObjectKind::Rubble;
      o.size_m = Eigen::Vector3d(uniform(0.1, 0.4), uniform(0.1, 0.4), uniform(0.05, 0.2));
      o.centre_m = Eigen::Vector3d(patches[p].x() + uniform(-1.0, 1.0),
                                   patches[p].y() + uniform(-0.8, 0.8), 0.5 * o.size_m.z());
      o.yaw_rad = uniform(-M_PI, M_PI);
      o.colour = Rgb{0.45f, 0.42f, 0.38f};
      o.name = "rubble_" + std::to_string(p) + "_" + std::to_string(i);
      w.objects.push_back(o);
    }
  }
  // Victims (lying, high-visibility colour) and look-alike distractors.
  for (int i = 0; i < 6; ++i) {
    const bool victim = i < 4;
    WorldObject o;
    o.kind = victim ? ObjectKind::Victim : ObjectKind::Distractor;
    o.size_m = Eigen::Vector3d(1.7, 0.5, 0.3);
    const int room = (3 * i + 1) % (2 * rooms);
    const double x0 = (room % rooms) * kRoomW;
    o.centre_m = Eigen::Vector3d(x0 + uniform(2.0, 6.0),
                                 room < rooms ? uniform(2.0, 11.0) : uniform(19.0, 28.0), 0.15);
    o.yaw_rad = uniform(-M_PI, M_PI);
    o.colour = victim ? Rgb{0.95f, 0.35f, 0.05f} : Rgb{0.85f, 0.45f, 0.20f};
    o.id = victim ? i : -1;
    o.name = (victim ? "victim_" : "distractor_") + std::to_string(i);
    w.objects.push_back(o);
  }
  return w;
}

std::vector<Eigen::Isometry3d> freeSensorPoses(const World& world, int count, double height_m,
                                               double clearance_m, std::uint32_t seed) {
  std::vector<Eigen::Isometry3d> poses;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  // Distance test against each object's footprint (oriented rectangle; the
  // bounding square for cylinders).
  auto clear = [&](const Eigen::Vector2d& p) {
    for (const WorldObject& o : world.objects) {
      const Eigen::Vector2d d = Eigen::Rotation2Dd(-o.yaw_rad) * (p - o.centre_m.head<2>());
      const Eigen::Vector2d gap = d.cwiseAbs() - 0.5 * o.size_m.head<2>();
      if (gap.x() < clearance_m && gap.y() < clearance_m)
        return false;
    }
    return true;
  };
  for (int i = 0; static_cast<int>(poses.size()) < count && i < 1000 * count; ++i) {
    const Eigen::Vector2d p(world.min_x_m + (world.max_x_m - world.min_x_m) * u01(rng),
                            world.min_y_m + (world.max_y_m - world.min_y_m) * u01(rng));
    const double yaw = 2 * M_PI * u01(rng);
    if (!clear(p))
      continue;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(p.x(), p.y(), height_m);
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
    poses.push_back(T);
  }
  return poses;
}

}  // namespace go2_sim_bullet
