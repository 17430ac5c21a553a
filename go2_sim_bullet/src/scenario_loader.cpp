#include "go2_sim_bullet/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>

namespace go2_sim_bullet {

ScenarioError::ScenarioError(const std::string& file, int line, const std::string& field,
                             const std::string& reason)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (field.empty() ? std::string() : field + ": ") + reason),
      file_(file),
      field_(field),
      reason_(reason),
      line_(line) {}

const char* toString(Posture p) {
  switch (p) {
    case Posture::Lying:
      return "lying";
    case Posture::Sitting:
      return "sitting";
    case Posture::Standing:
      return "standing";
  }
  return "?";
}

Pose2D perturbedSpawn(const SpawnSpec& s, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pose2D p;
  p.x_m = s.x_m + s.xy_perturbation_m * u(rng);
  p.y_m = s.y_m + s.xy_perturbation_m * u(rng);
  p.yaw_rad = s.yaw_rad + s.yaw_perturbation_rad * u(rng);
  return p;
}

namespace {

const Rgb kWallColour{0.75f, 0.74f, 0.70f};
const Rgb kBoxColour{0.55f, 0.42f, 0.28f};
const Rgb kRubbleColour{0.50f, 0.47f, 0.44f};
const Rgb kVictimColour{0.95f, 0.40f, 0.05f};  // high-visibility orange clothing
const Rgb kSkinColour{0.90f, 0.66f, 0.60f};    // default head (a light skin tone)

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& field,
                         const std::string& reason) const {
    const int line = n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
    throw ScenarioError(file_, line, field, reason);
  }

  void checkMap(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap()) {
      fail(n, path, "expected a mapping (key: value)");
    }
  }

  void checkKeys(const YAML::Node& n, const std::string& path,
                 const std::set<std::string>& allowed) const {
    checkMap(n, path);
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) {
          list += (list.empty() ? "" : ", ") + a;
        }
        fail(kv.first, join(path, key), "unknown field (allowed: " + list + ")");
      }
    }
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  YAML::Node required(const YAML::Node& parent, const std::string& path,
                      const std::string& key) const {
    const YAML::Node n = parent[key];
    if (!n.IsDefined() || n.IsNull()) {
      fail(parent, join(path, key), "missing required field");
    }
    return n;
  }

  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) {
      fail(n, field, "expected a number");
    }
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, field, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) {
      fail(n, field, "must be finite");
    }
    return v;
  }

  // Number with range check [lo, hi]; `lo_open` makes the lower bound exclusive.
  double number(const YAML::Node& parent, const std::string& path, const std::string& key,
                bool is_required, double def, double lo, double hi, bool lo_open = false) const {
    const YAML::Node n = parent[key];
    if (!n.IsDefined() || n.IsNull()) {
      if (is_required) {
        fail(parent, join(path, key), "missing required field");
      }
      return def;
    }
    const double v = number(n, join(path, key));
    if (v < lo || v > hi || (lo_open && v == lo)) {
      std::ostringstream r;
      r << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << "] (got " << v << ")";
      fail(n, join(path, key), r.str());
    }
    return v;
  }

  long long integer(const YAML::Node& parent, const std::string& path, const std::string& key,
                    bool is_required, long long def, long long lo, long long hi) const {
    const YAML::Node n = parent[key];
    if (!n.IsDefined() || n.IsNull()) {
      if (is_required) {
        fail(parent, join(path, key), "missing required field");
      }
      return def;
    }
    long long v = 0;
    try {
      if (!n.IsScalar()) {
        throw YAML::Exception(n.Mark(), "");
      }
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      fail(n, join(path, key), "expected an integer");
    }
    if (v < lo || v > hi) {
      fail(n, join(path, key),
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
               std::to_string(v) + ")");
    }
    return v;
  }

  std::string string(const YAML::Node& parent, const std::string& path, const std::string& key,
                     bool is_required, const std::string& def) const {
    const YAML::Node n = parent[key];
    if (!n.IsDefined() || n.IsNull()) {
      if (is_required) {
        fail(parent, join(path, key), "missing required field");
      }
      return def;
    }
    if (!n.IsScalar()) {
      fail(n, join(path, key), "expected a string");
    }
    return n.Scalar();
  }

  bool boolean(const YAML::Node& parent, const std::string& path, const std::string& key,
               bool def) const {
    const YAML::Node n = parent[key];
    if (!n.IsDefined() || n.IsNull()) {
      return def;
    }
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, join(path, key), "expected true or false");
    }
  }

  std::vector<double> vector(const YAML::Node& parent, const std::string& path,
                             const std::string& key, bool is_required, size_t min_size,
                             size_t max_size) const {
    const YAML::Node n = parent[key];
    const std::string field = join(path, key);
    if (!n.IsDefined() || n.IsNull()) {
      if (is_required) {
        fail(parent, field, "missing required field");
      }
      return {};
    }
    if (!n.IsSequence() || n.size() < min_size || n.size() > max_size) {
      fail(n, field,
           min_size == max_size ? "expected a list of " + std::to_string(min_size) + " numbers"
                                : "expected a list of " + std::to_string(min_size) + " to " +
                                      std::to_string(max_size) + " numbers");
    }
    std::vector<double> v;
    for (size_t i = 0; i < n.size(); ++i) {
      v.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
    }
    return v;
  }

  Rgb colour(const YAML::Node& parent, const std::string& path, const Rgb& def,
             const std::string& key = "colour") const {
    const std::vector<double> c = vector(parent, path, key, false, 3, 3);
    if (c.empty()) {
      return def;
    }
    for (double x : c) {
      if (x < 0.0 || x > 1.0) {
        fail(parent[key], join(path, key), "each component must be in [0, 1]");
      }
    }
    return Rgb{static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

struct Extent {
  double min_x, min_y, max_x, max_y;
  bool contains(double x, double y, double tol = 1e-9) const {
    return x >= min_x - tol && x <= max_x + tol && y >= min_y - tol && y <= max_y + tol;
  }
};

// Distance from point to the footprint (rotated rectangle) of an object, <= 0 inside.
double footprintDistance(const WorldObject& o, double x, double y) {
  const double dx = x - o.centre_m.x(), dy = y - o.centre_m.y();
  if (o.shape == Shape::Cylinder) {
    return std::hypot(dx, dy) - 0.5 * o.size_m.x();
  }
  const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
  const double lx = std::abs(c * dx + s * dy) - 0.5 * o.size_m.x();
  const double ly = std::abs(-s * dx + c * dy) - 0.5 * o.size_m.y();
  return std::hypot(std::max(lx, 0.0), std::max(ly, 0.0)) + std::min(std::max(lx, ly), 0.0);
}

}  // namespace

Scenario ScenarioLoader::loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ScenarioError(path, 0, "", "cannot open file");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

Scenario ScenarioLoader::parse(const std::string& text, const std::string& source) {
  const Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    throw ScenarioError(source, 0, "", "empty file");
  }
  r.checkKeys(root, "",
              {"name", "description", "seed", "time_budget_s", "extent", "ground_colour", "spawn",
               "walls", "boxes", "cylinders", "rubble", "victims", "distractors"});
  Scenario sc;
  sc.source = source;
  sc.name = r.string(root, "", "name", true, "");
  sc.description = r.string(root, "", "description", false, "");
  sc.seed = static_cast<std::uint32_t>(r.integer(root, "", "seed", true, 0, 0, 4294967295LL));
  sc.time_budget_s = r.number(root, "", "time_budget_s", false, 1000.0, 0.0, 1e5, true);

  // Extent.
  const YAML::Node ext = r.required(root, "", "extent");
  r.checkKeys(ext, "extent", {"min", "max"});
  const auto mn = r.vector(ext, "extent", "min", true, 2, 2);
  const auto mx = r.vector(ext, "extent", "max", true, 2, 2);
  if (!(mx[0] > mn[0] && mx[1] > mn[1])) {
    r.fail(ext, "extent", "max must be greater than min on x and y");
  }
  if (mx[0] - mn[0] > 500.0 || mx[1] - mn[1] > 500.0) {
    r.fail(ext, "extent", "larger than 500 m");
  }
  const Extent extent{mn[0], mn[1], mx[0], mx[1]};
  World& w = sc.world;
  w.min_x_m = mn[0];
  w.min_y_m = mn[1];
  w.max_x_m = mx[0];
  w.max_y_m = mx[1];
  if (root["ground_colour"].IsDefined()) {
    YAML::Node g;
    g["colour"] = root["ground_colour"];
    w.ground_colour = r.colour(g, "ground", w.ground_colour);
  }

  auto list = [&](const std::string& key,
                  const std::function<void(const YAML::Node&, const std::string&)>& f) {
    const YAML::Node n = root[key];
    if (!n.IsDefined() || n.IsNull()) {
      return;
    }
    if (!n.IsSequence()) {
      r.fail(n, key, "expected a list");
    }
    for (size_t i = 0; i < n.size(); ++i) {
      f(n[i], key + "[" + std::to_string(i) + "]");
    }
  };
  auto inside = [&](const YAML::Node& n, const std::string& path, double x, double y) {
    if (!extent.contains(x, y, 0.5)) {
      r.fail(n, path, "outside the extent");
    }
  };

  list("walls", [&](const YAML::Node& n, const std::string& p) {
    r.checkKeys(n, p, {"from", "to", "thickness", "height", "colour", "name"});
    const auto a = r.vector(n, p, "from", true, 2, 2);
    const auto b = r.vector(n, p, "to", true, 2, 2);
    const double t = r.number(n, p, "thickness", false, 0.15, 0.0, 2.0, true);
    const double h = r.number(n, p, "height", false, 2.0, 0.0, 10.0, true);
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (len < 1e-3) {
      r.fail(n, p, "from and to are the same point");
    }
    inside(n["from"], p + ".from", a[0], a[1]);
    inside(n["to"], p + ".to", b[0], b[1]);
    WorldObject o;
    o.kind = ObjectKind::Wall;
    o.shape = Shape::Box;
    o.centre_m = Eigen::Vector3d(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * h);
    o.yaw_rad = std::atan2(b[1] - a[1], b[0] - a[0]);
    o.size_m = Eigen::Vector3d(len + t, t, h);  // + t closes the corners
    o.colour = r.colour(n, p, kWallColour);
    o.name = r.string(n, p, "name", false, p);
    w.objects.push_back(o);
  });

  auto objectCommon = [&](const YAML::Node& n, const std::string& p, WorldObject& o,
                          double height) {
    const auto c = r.vector(n, p, "centre", true, 2, 3);
    inside(n["centre"], p + ".centre", c[0], c[1]);
    const double z = c.size() == 3 ? c[2] : 0.5 * height;
    if (z - 0.5 * height < -1e-6) {
      r.fail(n["centre"], p + ".centre", "object reaches below the ground (z - height/2 < 0)");
    }
    o.centre_m = Eigen::Vector3d(c[0], c[1], z);
    o.yaw_rad = r.number(n, p, "yaw", false, 0.0, -10.0, 10.0);
    o.is_static = r.boolean(n, p, "static", true);
    if (!o.is_static) {
      // The robot collides with static objects only and the sensors render every object at
      // its start pose, so a dynamic body would be walked through and seen where it was.
      r.fail(n["static"], p + ".static",
             "static: false (a dynamic body) is not supported: the robot would walk through it "
             "and the sensors would render it at its start pose; leave it out (default true)");
    }
    o.name = r.string(n, p, "name", false, p);
  };
  list("boxes", [&](const YAML::Node& n, const std::string& p) {
    r.checkKeys(n, p, {"name", "centre", "size", "yaw", "colour", "static"});
    const auto s = r.vector(n, p, "size", true, 3, 3);
    for (double v : s) {
      if (!(v > 0.0 && v <= 50.0)) {
        r.fail(n["size"], p + ".size", "each extent must be in (0, 50] m");
      }
    }
    WorldObject o;
    o.kind = ObjectKind::Box;
    o.shape = Shape::Box;
    o.size_m = Eigen::Vector3d(s[0], s[1], s[2]);
    objectCommon(n, p, o, s[2]);
    o.colour = r.colour(n, p, kBoxColour);
    w.objects.push_back(o);
  });
  list("cylinders", [&](const YAML::Node& n, const std::string& p) {
    r.checkKeys(n, p, {"name", "centre", "radius", "height", "yaw", "colour", "static"});
    const double rad = r.number(n, p, "radius", true, 0.0, 0.0, 20.0, true);
    const double h = r.number(n, p, "height", true, 0.0, 0.0, 20.0, true);
    WorldObject o;
    o.kind = ObjectKind::Cylinder;
    o.shape = Shape::Cylinder;
    o.size_m = Eigen::Vector3d(2 * rad, 2 * rad, h);
    objectCommon(n, p, o, h);
    o.colour = r.colour(n, p, kBoxColour);
    w.objects.push_back(o);
  });
  list("rubble", [&](const YAML::Node& n, const std::string& p) {
    r.checkKeys(n, p, {"region", "density_per_m2", "max_height_m", "seed", "colour"});
    const YAML::Node reg = r.required(n, p, "region");
    r.checkKeys(reg, p + ".region", {"min", "max"});
    const auto a = r.vector(reg, p + ".region", "min", true, 2, 2);
    const auto b = r.vector(reg, p + ".region", "max", true, 2, 2);
    if (!(b[0] > a[0] && b[1] > a[1])) {
      r.fail(reg, p + ".region", "max must be greater than min on x and y");
    }
    if (!extent.contains(a[0], a[1]) || !extent.contains(b[0], b[1])) {
      r.fail(reg, p + ".region", "outside the extent");
    }
    const double density = r.number(n, p, "density_per_m2", true, 0.0, 0.0, 40.0, true);
    const double max_h = r.number(n, p, "max_height_m", true, 0.0, 0.01, 0.12);
    const auto seed = static_cast<std::uint32_t>(r.integer(n, p, "seed", true, 0, 0, 4294967295LL));
    const Rgb colour = r.colour(n, p, kRubbleColour);
    // Small blocks the Go2 can step over: 6-20 cm footprint, 1 cm .. max_height_m high.
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(a[0], b[0]), uy(a[1], b[1]);
    std::uniform_real_distribution<double> us(0.06, 0.20), uh(0.01, max_h), uyaw(0.0, M_PI);
    const int count = static_cast<int>(std::lround(density * (b[0] - a[0]) * (b[1] - a[1])));
    for (int i = 0; i < count; ++i) {
      WorldObject o;
      o.kind = ObjectKind::Rubble;
      o.shape = Shape::Box;
      const double sx = us(rng), sy = us(rng), h = uh(rng);
      const double x = ux(rng), y = uy(rng), yaw = uyaw(rng);
      o.size_m = Eigen::Vector3d(sx, sy, h);
      o.centre_m = Eigen::Vector3d(x, y, 0.5 * h);
      o.yaw_rad = yaw;
      o.colour = colour;
      o.name = p + ".block" + std::to_string(i);
      w.objects.push_back(o);
    }
  });
  std::set<long long> ids;
  list("victims", [&](const YAML::Node& n, const std::string& p) {
    r.checkKeys(n, p, {"id", "name", "position", "yaw", "posture", "colour", "appearance"});
    VictimSpec v;
    const long long id = r.integer(n, p, "id", true, 0, 0, 1000000);
    if (!ids.insert(id).second) {
      r.fail(n["id"], p + ".id", "duplicate victim id " + std::to_string(id));
    }
    v.id = static_cast<int>(id);
    v.name = r.string(n, p, "name", false, "victim" + std::to_string(id));
    const auto pos = r.vector(n, p, "position", true, 2, 2);
    inside(n["position"], p + ".position", pos[0], pos[1]);
    v.x_m = pos[0];
    v.y_m = pos[1];
    v.yaw_rad = r.number(n, p, "yaw", false, 0.0, -10.0, 10.0);
    const std::string posture = r.string(n, p, "posture", true, "");
    if (posture == "lying") {
      v.posture = Posture::Lying;
    } else if (posture == "sitting") {
      v.posture = Posture::Sitting;
    } else if (posture == "standing") {
      v.posture = Posture::Standing;
    } else {
      r.fail(n["posture"], p + ".posture",
             "must be lying, sitting or standing (got '" + posture + "')");
    }
    // appearance: {body, head}; `colour` is the older spelling of appearance.body.
    v.colour = r.colour(n, p, kVictimColour);
    v.head_colour = kSkinColour;
    const YAML::Node app = n["appearance"];
    if (app.IsDefined() && !app.IsNull()) {
      if (n["colour"].IsDefined()) {
        r.fail(n["colour"], p + ".colour", "give either colour or appearance.body, not both");
      }
      r.checkKeys(app, p + ".appearance", {"body", "head"});
      v.colour = r.colour(app, p + ".appearance", kVictimColour, "body");
      v.head_colour = r.colour(app, p + ".appearance", kSkinColour, "head");
    }
    WorldObject o;
    o.kind = ObjectKind::Victim;
    o.id = v.id;
    o.name = v.name;
    o.colour = v.colour;
    o.yaw_rad = v.yaw_rad;
    switch (v.posture) {
      case Posture::Lying:
        o.shape = Shape::Box;
        o.size_m = Eigen::Vector3d(1.60, 0.50, 0.25);
        break;
      case Posture::Sitting:
        o.shape = Shape::Box;
        o.size_m = Eigen::Vector3d(0.55, 0.45, 0.90);
        break;
      case Posture::Standing:
        o.shape = Shape::Cylinder;
        o.size_m = Eigen::Vector3d(0.45, 0.45, 1.70);
        break;
    }
    o.centre_m = Eigen::Vector3d(v.x_m, v.y_m, 0.5 * o.size_m.z());
    v.object_index = static_cast<int>(w.objects.size());
    w.objects.push_back(o);
    // The head: a skin-coloured box on top of the body, at its +x end when lying (so it
    // shows above the body from every side, as a lying person's head does from a low
    // camera), centred when sitting or standing.
    WorldObject head;
    head.kind = ObjectKind::VictimHead;
    head.shape = Shape::Box;
    head.id = v.id;
    head.name = v.name + ".head";
    head.colour = v.head_colour;
    head.yaw_rad = v.yaw_rad;
    head.size_m = Eigen::Vector3d::Constant(kVictimHeadSizeM);
    const double hh = 0.5 * kVictimHeadSizeM;
    const double ax = v.posture == Posture::Lying ? 0.5 * o.size_m.x() - hh : 0.0;
    head.centre_m = Eigen::Vector3d(v.x_m + ax * std::cos(v.yaw_rad),
                                    v.y_m + ax * std::sin(v.yaw_rad), o.size_m.z() + hh);
    inside(n["position"], p + ".position (head)", head.centre_m.x(), head.centre_m.y());
    v.head_object_index = static_cast<int>(w.objects.size());
    w.objects.push_back(head);
    sc.victims.push_back(v);
  });
  list("distractors", [&](const YAML::Node& n, const std::string& p) {
    r.checkKeys(n, p, {"name", "position", "yaw", "shape", "size", "colour"});
    WorldObject o;
    o.kind = ObjectKind::Distractor;
    const auto pos = r.vector(n, p, "position", true, 2, 2);
    inside(n["position"], p + ".position", pos[0], pos[1]);
    const std::string shape = r.string(n, p, "shape", false, "box");
    if (shape == "box") {
      o.shape = Shape::Box;
    } else if (shape == "cylinder") {
      o.shape = Shape::Cylinder;
    } else {
      r.fail(n["shape"], p + ".shape", "must be box or cylinder (got '" + shape + "')");
    }
    const auto s = r.vector(n, p, "size", true, 3, 3);
    for (double v : s) {
      if (!(v > 0.0 && v <= 10.0)) {
        r.fail(n["size"], p + ".size", "each extent must be in (0, 10] m");
      }
    }
    if (o.shape == Shape::Cylinder && s[0] != s[1]) {
      r.fail(n["size"], p + ".size", "a cylinder needs size [diameter, diameter, height]");
    }
    o.size_m = Eigen::Vector3d(s[0], s[1], s[2]);
    o.centre_m = Eigen::Vector3d(pos[0], pos[1], 0.5 * s[2]);
    o.yaw_rad = r.number(n, p, "yaw", false, 0.0, -10.0, 10.0);
    o.colour = r.colour(n, p, kVictimColour);
    o.name = r.string(n, p, "name", false, p);
    w.objects.push_back(o);
  });

  // Spawn: inside the extent and clear of every obstacle taller than rubble.
  const YAML::Node sp = r.required(root, "", "spawn");
  r.checkKeys(sp, "spawn", {"x", "y", "yaw", "xy_perturbation_m", "yaw_perturbation_rad"});
  sc.spawn.x_m = r.number(sp, "spawn", "x", true, 0.0, extent.min_x, extent.max_x);
  sc.spawn.y_m = r.number(sp, "spawn", "y", true, 0.0, extent.min_y, extent.max_y);
  sc.spawn.yaw_rad = r.number(sp, "spawn", "yaw", false, 0.0, -10.0, 10.0);
  sc.spawn.xy_perturbation_m = r.number(sp, "spawn", "xy_perturbation_m", false, 0.0, 0.0, 2.0);
  sc.spawn.yaw_perturbation_rad =
      r.number(sp, "spawn", "yaw_perturbation_rad", false, 0.0, 0.0, M_PI);
  const double reach = kSpawnClearanceM + sc.spawn.xy_perturbation_m * std::sqrt(2.0);
  for (const WorldObject& o : w.objects) {
    if (o.kind != ObjectKind::Rubble && footprintDistance(o, sc.spawn.x_m, sc.spawn.y_m) < reach) {
      r.fail(sp, "spawn",
             "closer than " + std::to_string(reach) + " m (clearance + perturbation) to " + o.name);
    }
  }
  return sc;
}

}  // namespace go2_sim_bullet
