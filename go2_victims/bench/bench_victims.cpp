// bench_victims: the victim detector and tracker on frames rendered by the simulator's own
// camera model (go2_sim_bullet CameraModel + Embree over the World of the scenario loader)
// along scripted drives of a standing Go2 base (poses set directly, no physics) past every
// victim and distractor of S1, S2 and 10 generated worlds (medium and hard, seeds below).
// Writes $GO2_BENCH_DIR/victims.json (default build/bench).
//   bench_victims [--verbose] [--config victims.yaml] [--out name] [--first-seed N]
// --config: the detector/tracker parameters (default: the shipped config/victims.yaml, read
// with readVictimConfig as the node does); --out: the JSON's name (default victims);
// --first-seed: the generated worlds use seeds N..N+4 (default 101; others for held-out runs).
// Drive per object: a straight, collision-free line (0.35 m robot clearance) passing the
// object at a closest distance cycling through 1, 2, 3, 1.5, 2.5, 4 m, from up to 5 m
// before the closest point to up to 2 m after it, 0.5 m/s, camera 10 Hz, the base facing
// its direction of travel (so the object leaves the 90 deg view on the way); walls, boxes
// and other objects occlude it on the way where they are. One tracker per world over all
// its drives in sequence (sim time continues, 2 s between drives), so an object seen again
// in another drive must not be counted twice. Ground truth per frame: the camera's
// per-pixel object index.
#include <go2_params/package_path.h>
#include <go2_params/yaml_param_source.h>
#include <go2_sim_bullet/camera_model.h>
#include <go2_sim_bullet/ray_caster.h>
#include <go2_sim_bullet/scenario_loader.h>
#include <go2_victims/victim_config.h>
#include <go2_victims/victim_detector.h>
#include <go2_victims/victim_tracker.h>
#include <sys/stat.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim_frames.h"

namespace {

using go2_sim_bullet::ObjectKind;
using go2_sim_bullet::Scenario;
using go2_sim_bullet::World;
using go2_sim_bullet::WorldObject;
using go2_victims::Cue;
using go2_victims::Track;
using go2_victims::TrackState;

constexpr double kFrameDtS = 0.1;  // camera 10 Hz
constexpr double kSpeedMps = 0.5;
constexpr double kClearanceM = 0.35;
constexpr int kInViewPx = 100;    // ground truth "in view": this many pixels of the object
constexpr int kFirstViewPx = 25;  // "first view" for the time to confirm
// "Viewed up close" (a distractor inspected): whole in the image within 4 m for 1 s.
constexpr int kInspectFrames = 10;

double threadCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double wallS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Signed distance from (x, y) to an object's footprint (<= 0 inside).
double footprintDistance(const WorldObject& o, double x, double y) {
  const double dx = x - o.centre_m.x(), dy = y - o.centre_m.y();
  if (o.shape == go2_sim_bullet::Shape::Cylinder) {
    return std::hypot(dx, dy) - 0.5 * o.size_m.x();
  }
  const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
  const double lx = std::abs(c * dx + s * dy) - 0.5 * o.size_m.x();
  const double ly = std::abs(-s * dx + c * dy) - 0.5 * o.size_m.y();
  return std::hypot(std::max(lx, 0.0), std::max(ly, 0.0)) + std::min(std::max(lx, ly), 0.0);
}

bool freeAt(const World& w, double x, double y) {
  if (x < w.min_x_m + 0.3 || x > w.max_x_m - 0.3 || y < w.min_y_m + 0.3 || y > w.max_y_m - 0.3) {
    return false;
  }
  for (const WorldObject& o : w.objects) {
    if (o.kind != ObjectKind::Rubble && footprintDistance(o, x, y) < kClearanceM) {
      return false;
    }
  }
  return true;
}

struct Target {
  bool victim = false;
  int body = -1, head = -1;  // World::objects indices
  std::string name;
  // Ground truth over the world's frames.
  int frames_in_view_5m = 0, frames_in_view_4m = 0, frames_head_visible = 0;
  int frames_whole_4m = 0;  // in view <= 4 m and not touching the image border
  double first_view_4m_s = -1.0;
};

struct Pose {
  double x, y, yaw;
};

// Is the object's centre in the line of sight and in the camera's view (+-42 deg, <= 5 m)
// from a standing base at p facing th?
bool inSight(const World& w, const go2_sim_bullet::RayCaster& caster, const Target& t,
             const Eigen::Vector2d& p, double th) {
  const WorldObject& o = w.objects[t.body];
  const Eigen::Vector2d to2 = o.centre_m.head<2>() - p;
  const double bearing = std::remainder(std::atan2(to2.y(), to2.x()) - th, 2.0 * M_PI);
  if (std::abs(bearing) > 42.0 * M_PI / 180.0 || to2.norm() > 5.0) {
    return false;
  }
  go2_sim_bullet::Ray ray;
  ray.origin_m = Eigen::Vector3f(p.x(), p.y(), 0.365f);
  ray.direction = (o.centre_m - ray.origin_m.cast<double>()).normalized().cast<float>();
  std::vector<go2_sim_bullet::RayHit> hits;
  caster.cast({ray}, 0.05f, 20.f, hits);
  return hits[0].hit && (hits[0].object_index == t.body || hits[0].object_index == t.head);
}

// The drive past target `t` (k-th object of the world), or empty if no free line exists:
// the first line in the preference order (closest distance cycling with k, then 24
// headings) from which the object is in sight at >= 3 of the approach's 0.5 m samples; if
// none, the line with the most such samples (>= 1).
std::vector<Pose> planDrive(const World& w, const go2_sim_bullet::RayCaster& caster,
                            const Target& t, int k) {
  static const double kOffsets[] = {1.0, 2.0, 3.0, 1.5, 2.5, 4.0};
  const Eigen::Vector2d c = w.objects[t.body].centre_m.head<2>();
  int best_score = 0;
  double best_th = 0, best_back = 0, best_ahead = 0;
  Eigen::Vector2d best_closest = c;
  for (int oi = 0; oi < 6 && best_score < 3; ++oi) {
    const double d = kOffsets[(k + oi) % 6];
    for (int ai = 0; ai < 24 && best_score < 3; ++ai) {
      const double th = 2.0 * M_PI * ((7 * k + ai) % 24) / 24.0;
      const Eigen::Vector2d u(std::cos(th), std::sin(th)), n(-u.y(), u.x());
      const Eigen::Vector2d closest = c + d * n;
      auto freeS = [&](double s) {
        const Eigen::Vector2d p = closest + s * u;
        return freeAt(w, p.x(), p.y());
      };
      if (!freeS(0.0)) {
        continue;
      }
      double back = 0.0, ahead = 0.0;
      while (back < 5.0 && freeS(-(back + 0.05))) {
        back += 0.05;
      }
      while (ahead < 2.0 && freeS(ahead + 0.05)) {
        ahead += 0.05;
      }
      if (back < 2.0) {
        continue;
      }
      int score = 0;
      for (double s = -back; s <= 0.0; s += 0.5) {
        score += inSight(w, caster, t, closest + s * u, th);
      }
      if (score > best_score) {
        best_score = score;
        best_th = th;
        best_back = back;
        best_ahead = ahead;
        best_closest = closest;
      }
    }
  }
  std::vector<Pose> poses;
  if (best_score == 0) {
    return poses;
  }
  const Eigen::Vector2d u(std::cos(best_th), std::sin(best_th));
  const double step = kSpeedMps * kFrameDtS;
  for (double s = -best_back; s <= best_ahead + 1e-9; s += step) {
    const Eigen::Vector2d p = best_closest + s * u;
    poses.push_back(Pose{p.x(), p.y(), best_th});
  }
  return poses;
}

struct WorldResult {
  std::string name;
  int frames = 0, drives = 0, undrivable = 0;
  int victims = 0, victims_passed = 0, victims_confirmed = 0;
  int victims_glimpsed = 0, victims_glimpsed_confirmed = 0;
  int confirmations = 0, false_confirmations = 0, double_counts = 0;
  int distractors = 0, distractors_viewed = 0, distractors_rejected = 0;
  std::vector<double> time_to_confirm_s;
};

struct Timing {
  double detect_cpu_s = 0, detect_wall_s = 0, track_cpu_s = 0;
  long frames = 0, cues = 0;
};

WorldResult runWorld(const Scenario& sc, const go2_victims::DetectorConfig& dcfg,
                     const go2_victims::TrackerConfig& tcfg, Timing& timing, bool verbose) {
  const World& w = sc.world;
  WorldResult r;
  r.name = sc.name;
  std::vector<Target> targets;
  for (const auto& v : sc.victims) {
    Target t;
    t.victim = true;
    t.body = v.object_index;
    t.head = v.head_object_index;
    t.name = v.name;
    targets.push_back(t);
  }
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    if (w.objects[i].kind == ObjectKind::Distractor) {
      Target t;
      t.body = static_cast<int>(i);
      t.name = w.objects[i].name;
      targets.push_back(t);
    }
  }
  go2_victims::sim::SimCamera cam(w);
  auto caster = go2_sim_bullet::makeRayCaster(w);
  go2_victims::VictimDetector detector(dcfg);
  go2_victims::VictimTracker tracker(tcfg);
  std::vector<Cue> cues;
  std::vector<int> px(w.objects.size() + 2, 0), border(w.objects.size() + 2, 0);
  double t_s = 0.0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const std::vector<Pose> drive = planDrive(w, *caster, targets[k], static_cast<int>(k));
    if (drive.empty()) {
      ++r.undrivable;
      if (verbose) {
        std::printf("  %s: no free drive past %s\n", sc.name.c_str(), targets[k].name.c_str());
      }
      continue;
    }
    ++r.drives;
    for (const Pose& p : drive) {
      const Eigen::Isometry3d T = go2_victims::sim::opticalPose(p.x, p.y, p.yaw);
      const auto& f = cam.render(T);
      // Ground truth: visible pixels per object.
      std::fill(px.begin(), px.end(), 0);
      std::fill(border.begin(), border.end(), 0);
      for (int v = 0; v < f.height; ++v) {
        for (int u = 0; u < f.width; ++u) {
          const std::int32_t o = f.object[v * f.width + u];
          if (o >= 0) {
            ++px[o];
            border[o] |= u <= 1 || v <= 1 || u >= f.width - 2 || v >= f.height - 2;
          }
        }
      }
      for (Target& t : targets) {
        const int n = px[t.body] + (t.head >= 0 ? px[t.head] : 0);
        const double range = (w.objects[t.body].centre_m - T.translation()).head<2>().norm();
        if (n >= kInViewPx && range <= 5.0) {
          ++t.frames_in_view_5m;
        }
        if (n >= kInViewPx && range <= 4.0) {
          ++t.frames_in_view_4m;
          const bool whole = !border[t.body] && (t.head < 0 || !border[t.head]);
          t.frames_whole_4m += whole;
        }
        if (n >= kInViewPx && range <= tcfg.max_confirm_range_m && t.head >= 0 &&
            px[t.head] >= dcfg.min_head_area_px) {
          ++t.frames_head_visible;
        }
        if (n >= kFirstViewPx && range <= 4.0 && t.first_view_4m_s < 0) {
          t.first_view_4m_s = t_s;
        }
      }
      const double c0 = threadCpuS(), w0 = wallS();
      const auto status = detector.detect(cam.rgb(), cam.depth(), cam.intrinsics(), T, t_s, cues);
      const double c1 = threadCpuS(), w1 = wallS();
      if (status == go2_victims::FrameStatus::Ok) {
        tracker.update(cues, cam.view(T), t_s);
      }
      const double c2 = threadCpuS();
      timing.detect_cpu_s += c1 - c0;
      timing.detect_wall_s += w1 - w0;
      timing.track_cpu_s += c2 - c1;
      ++timing.frames;
      timing.cues += static_cast<long>(cues.size());
      ++r.frames;
      t_s += kFrameDtS;
    }
    t_s += 2.0;
  }

  if (verbose) {
    for (const Track& tr : tracker.tracks()) {
      std::printf(
          "    track %d %s at (%.2f, %.2f) support %.2f obs %d head %d miss %d min range "
          "%.2f first %.1f confirmed %.1f\n",
          tr.id, go2_victims::toString(tr.state), tr.position_m.x(), tr.position_m.y(),
          tr.support_log_odds, tr.observation_count, tr.head_observation_count, tr.miss_count,
          tr.min_range_m, tr.first_seen_s, tr.confirmed_s);
    }
  }
  // Outcome.
  std::vector<int> matched_tracks(targets.size(), 0);
  for (const Track& tr : tracker.tracks()) {
    if (tr.state != TrackState::Confirmed) {
      continue;
    }
    ++r.confirmations;
    int best = -1;
    double best_d = 1.0;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const double d = (w.objects[targets[i].body].centre_m - tr.position_m).head<2>().norm();
      if (targets[i].victim && d <= best_d) {
        best_d = d;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) {
      ++r.false_confirmations;
      if (verbose) {
        std::printf("  %s: FALSE confirmation track %d at (%.2f, %.2f)\n", sc.name.c_str(), tr.id,
                    tr.position_m.x(), tr.position_m.y());
      }
      continue;
    }
    if (++matched_tracks[best] > 1) {
      ++r.double_counts;
      continue;
    }
    Target& t = targets[best];
    if (t.first_view_4m_s >= 0) {
      r.time_to_confirm_s.push_back(std::max(0.0, tr.confirmed_s - t.first_view_4m_s));
    }
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Target& t = targets[i];
    if (t.victim) {
      ++r.victims;
      // Passed in view: identifiable, i.e. the body and >= min_head_area_px head pixels in
      // view within max_confirm_range_m in >= min_observations frames.
      const bool passed = t.frames_head_visible >= tcfg.min_observations;
      const bool glimpsed = t.frames_in_view_5m >= 5;  // the body, in any 5 frames
      r.victims_passed += passed;
      r.victims_confirmed += passed && matched_tracks[i] > 0;
      r.victims_glimpsed += glimpsed;
      r.victims_glimpsed_confirmed += glimpsed && matched_tracks[i] > 0;
      if (verbose) {
        std::printf("  %s: victim %s in view %d frames (<= 4 m: %d, head visible: %d), %s\n",
                    sc.name.c_str(), t.name.c_str(), t.frames_in_view_5m, t.frames_in_view_4m,
                    t.frames_head_visible, matched_tracks[i] ? "CONFIRMED" : "not confirmed");
      }
      continue;
    }
    ++r.distractors;
    if (t.frames_whole_4m < kInspectFrames) {
      continue;
    }
    ++r.distractors_viewed;
    const Track* nearest = nullptr;
    double best_d = 1.0;
    for (const Track& tr : tracker.tracks()) {
      const double d = (w.objects[t.body].centre_m - tr.position_m).head<2>().norm();
      if (d <= best_d) {
        best_d = d;
        nearest = &tr;
      }
    }
    const bool rejected = nearest && nearest->state == TrackState::Rejected;
    r.distractors_rejected += rejected;
    if (verbose) {
      std::printf("  %s: distractor %s in view <= 4 m %d frames (whole %d), %s\n", sc.name.c_str(),
                  t.name.c_str(), t.frames_in_view_4m, t.frames_whole_4m,
                  nearest ? go2_victims::toString(nearest->state) : "no track");
    }
  }
  return r;
}

// go2_rescue's files (S1, S2, the generator) through the package path: go2_rescue is not
// a dependency of go2_victims, so they are looked up at run time (findPackageFile throws
// naming the package and the file when they are missing).
std::string rescueFile(const std::string& relative) {
  try {
    return go2_params::findPackageFile("go2_rescue", relative);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot find go2_rescue's " + relative + ": " + e.what());
  }
}

Scenario generated(const std::string& generator, const std::string& difficulty, int seed) {
  const std::string cmd = "/usr/bin/python3 " + generator + " --difficulty " + difficulty +
                          " --seed " + std::to_string(seed);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    throw std::runtime_error("cannot run " + cmd);
  }
  std::string text;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) {
    text.append(buf, n);
  }
  if (pclose(p) != 0) {
    throw std::runtime_error("failed: " + cmd);
  }
  return go2_sim_bullet::ScenarioLoader::parse(text, difficulty + std::to_string(seed) + ".yaml");
}

}  // namespace

int main(int argc, char** argv) {
  bool verbose = false;
  std::string config_path, out_name = "victims";
  int first_seed = 101;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--verbose") == 0) {
      verbose = true;
    } else if (std::strcmp(argv[i], "--config") == 0 && i + 1 < argc) {
      config_path = argv[++i];
    } else if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out_name = argv[++i];
    } else if (std::strcmp(argv[i], "--first-seed") == 0 && i + 1 < argc) {
      first_seed = std::atoi(argv[++i]);
    } else {
      std::fprintf(
          stderr,
          "usage: bench_victims [--verbose] [--config yaml] [--out name] [--first-seed N]\n");
      return 2;
    }
  }
  go2_victims::VictimConfig config;
  std::vector<Scenario> worlds;
  try {
    if (config_path.empty()) {  // the shipped config, as the node's launch file loads it
      config_path = go2_params::findPackageFile("go2_victims", "config/victims.yaml");
    }
    config = go2_victims::readVictimConfig(go2_params::YamlParamSource::fromFile(config_path));
    worlds.push_back(go2_sim_bullet::ScenarioLoader::loadFile(rescueFile("scenarios/s1.yaml")));
    worlds.push_back(go2_sim_bullet::ScenarioLoader::loadFile(rescueFile("scenarios/s2.yaml")));
    const std::string generator = rescueFile("scripts/generate_scenario");
    for (const char* d : {"medium", "hard"}) {
      for (int seed = first_seed; seed < first_seed + 5; ++seed) {
        worlds.push_back(generated(generator, d, seed));
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_victims: %s\n", e.what());
    return 1;
  }
  const go2_victims::DetectorConfig& dcfg = config.detector;
  const go2_victims::TrackerConfig& tcfg = config.tracker;
  Timing timing;
  WorldResult all;
  std::vector<double> ttc;
  for (const Scenario& sc : worlds) {
    const WorldResult r = runWorld(sc, dcfg, tcfg, timing, verbose);
    std::printf(
        "%-16s frames %4d drives %d (undrivable %d) victims %d passed %d confirmed %d | "
        "confirmations %d false %d double %d | distractors %d viewed %d rejected %d\n",
        r.name.c_str(), r.frames, r.drives, r.undrivable, r.victims, r.victims_passed,
        r.victims_confirmed, r.confirmations, r.false_confirmations, r.double_counts, r.distractors,
        r.distractors_viewed, r.distractors_rejected);
    all.frames += r.frames;
    all.drives += r.drives;
    all.undrivable += r.undrivable;
    all.victims += r.victims;
    all.victims_passed += r.victims_passed;
    all.victims_confirmed += r.victims_confirmed;
    all.victims_glimpsed += r.victims_glimpsed;
    all.victims_glimpsed_confirmed += r.victims_glimpsed_confirmed;
    all.confirmations += r.confirmations;
    all.false_confirmations += r.false_confirmations;
    all.double_counts += r.double_counts;
    all.distractors += r.distractors;
    all.distractors_viewed += r.distractors_viewed;
    all.distractors_rejected += r.distractors_rejected;
    ttc.insert(ttc.end(), r.time_to_confirm_s.begin(), r.time_to_confirm_s.end());
  }
  std::sort(ttc.begin(), ttc.end());
  auto quantile = [&](double q) {
    if (ttc.empty()) {
      return -1.0;
    }
    return ttc[std::min(ttc.size() - 1, static_cast<std::size_t>(q * (ttc.size() - 1) + 0.5))];
  };
  std::map<std::string, double> out;
  out["worlds"] = static_cast<double>(worlds.size());
  out["first_seed"] = first_seed;
  out["frames"] = static_cast<double>(timing.frames);
  out["drives"] = all.drives;
  out["undrivable_objects"] = all.undrivable;
  out["detect_ms_per_frame"] = 1e3 * timing.detect_cpu_s / std::max(1L, timing.frames);
  out["detect_ms_per_frame_wall"] = 1e3 * timing.detect_wall_s / std::max(1L, timing.frames);
  out["track_us_per_frame"] = 1e6 * timing.track_cpu_s / std::max(1L, timing.frames);
  out["cues_per_frame"] = static_cast<double>(timing.cues) / std::max(1L, timing.frames);
  out["confirmations"] = all.confirmations;
  out["false_confirmations"] = all.false_confirmations;
  out["double_counts"] = all.double_counts;
  out["precision"] =
      all.confirmations > 0
          ? static_cast<double>(all.confirmations - all.false_confirmations - all.double_counts) /
                all.confirmations
          : 1.0;
  out["victims"] = all.victims;
  out["victims_passed"] = all.victims_passed;
  out["victims_confirmed"] = all.victims_confirmed;
  out["recall"] = all.victims_passed > 0
                      ? static_cast<double>(all.victims_confirmed) / all.victims_passed
                      : 0.0;
  out["victims_in_view_any"] = all.victims_glimpsed;
  out["recall_any_view"] =
      all.victims_glimpsed > 0
          ? static_cast<double>(all.victims_glimpsed_confirmed) / all.victims_glimpsed
          : 0.0;
  out["distractors"] = all.distractors;
  out["distractors_viewed_up_close"] = all.distractors_viewed;
  out["distractors_rejected"] =
      all.distractors_viewed > 0
          ? static_cast<double>(all.distractors_rejected) / all.distractors_viewed
          : 0.0;
  out["median_time_to_confirm_s"] = quantile(0.5);
  out["p90_time_to_confirm_s"] = quantile(0.9);
  out["max_time_to_confirm_s"] = ttc.empty() ? -1.0 : ttc.back();

  const char* env = std::getenv("GO2_BENCH_DIR");
  const std::string dir = env && *env ? env : "build/bench";
  ::mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/" + out_name + ".json";
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "bench_victims: cannot write %s\n", path.c_str());
    return 1;
  }
  std::fprintf(f, "{\n");
  for (const auto& [k, v] : out) {
    std::fprintf(f, "  \"%s\": %.10g,\n", k.c_str(), v);
    std::printf("  %-28s %.4g\n", k.c_str(), v);
  }
  std::fprintf(f,
               "  \"targets\": {\"detect_ms_per_frame\": \"<= 2\", \"precision\": \">= 1\", "
               "\"recall\": \">= 0.95\", \"median_time_to_confirm_s\": \"<= 3\"}\n}\n");
  const bool ok = std::fclose(f) == 0;
  std::printf("  -> %s\n", path.c_str());
  return ok ? 0 : 1;
}
