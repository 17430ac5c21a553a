// Conservative victim confirmation (after hector_object_tracker): cues are associated
// with tracks by a gating radius in the map; each track's support is a log-odds value,
// raised by observations (more with head evidence), lowered by headless observations up
// close and by negative evidence: the track projects into the image, within range, and
// is not occluded (depth there >= its range - margin), yet was not detected. Occlusion
// is not negative evidence. A track is CONFIRMED once, after repeated evidence (count,
// sim-time span, head observations within range, support); a track inspected up close
// whose support falls below a threshold is REJECTED (a distractor) but may still be
// confirmed later by head evidence. Tracks closer than the gating radius are merged.
// Tracks are never deleted, so leaving and returning does not count a victim twice.
// ROS-free, deterministic (sim time from the stamps only).
#pragma once

#include <go2_victims/camera_view.h>
#include <go2_victims/cue.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace go2_victims {

struct TrackerConfig {
  double gating_radius_m = 1.0;        // cue-track association and track merging (xy)
  double prior_log_odds = -1.0;        // support of a new track before its first cue
  double hit_log_odds = 0.6;           // + hit * s_v per observation
  double head_log_odds = 0.8;          // + per observation with head evidence
  double headless_log_odds = 0.5;      // - per observation without head, untruncated, in range
  double headless_range_m = 4.0;       // ... within this range (a head would be seen)
  double headless_max_log_odds = 1.0;  // headless observations raise support at most to this
  double miss_log_odds = 0.4;          // - per frame of negative evidence
  double negative_min_range_m = 0.5, negative_max_range_m = 6.0;  // where misses count
  int image_margin_px = 8;          // the track must project this far inside the image
  double occlusion_margin_m = 0.5;  // depth < range - margin at the projection: occluded
  double min_log_odds = -6.0, max_log_odds = 8.0;  // support clamp
  double confirm_log_odds = 2.0;                   // support needed to confirm
  int min_observations = 5;
  double min_span_s = 1.0;        // first to last observation, sim time
  int min_head_observations = 3;  // with head evidence, within max_confirm_range_m
  double max_confirm_range_m = 5.0;
  double reject_log_odds = -2.0;      // below this after close inspection: REJECTED
  double inspect_range_m = 4.0;       // "close inspection": observed or missed within this
  double position_max_weight = 30.0;  // cap of the running mean's weight (stays adaptive)

  // Throws std::invalid_argument naming the first bad field ("tracker/min_span_s").
  void validate(const std::string& ns = "tracker/") const;
};

enum class TrackState { Tentative, Confirmed, Rejected };
const char* toString(TrackState s);

struct Track {
  int id = 0;  // 1, 2, ... in order of creation
  TrackState state = TrackState::Tentative;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // fused body centre in map
  double support_log_odds = 0.0;
  double confidence = 0.0;         // logistic(support) in [0, 1]: s_v of the tentative track
  int observation_count = 0;       // frames with a cue associated
  int head_observation_count = 0;  // of those with head evidence within max_confirm_range_m
  int miss_count = 0;              // frames of negative evidence
  double first_seen_s = 0.0, last_seen_s = 0.0;
  double confirmed_s = 0.0;                      // sim time of confirmation (0 while not confirmed)
  double last_range_m = 0.0, min_range_m = 0.0;  // camera range when observed / missed
  bool inspected = false;                        // observed or missed within inspect_range_m
  double position_weight = 0.0;
};

// What one update did (for ~stats and logging).
struct TrackerUpdate {
  int associated = 0, created = 0, misses = 0, occluded = 0, merged = 0;
  std::vector<int> confirmed_ids, rejected_ids;
};

class VictimTracker {
 public:
  explicit VictimTracker(const TrackerConfig& config);  // validates

  // One processed frame: its cues (from VictimDetector::detect on this frame) and the
  // view for negative evidence. Frames must come in stamp order.
  TrackerUpdate update(const std::vector<Cue>& cues, const CameraView& view, double stamp_s);

  const std::vector<Track>& tracks() const { return tracks_; }  // in id order
  int confirmedCount() const;
  const TrackerConfig& config() const { return config_; }
  void clear();

 private:
  void observe(Track& t, const Cue& c, double stamp_s) const;
  void setSupport(Track& t, double log_odds) const;
  void mergeClose(TrackerUpdate& u);
  void decide(Track& t, double stamp_s, TrackerUpdate& u) const;

  TrackerConfig config_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

}  // namespace go2_victims
