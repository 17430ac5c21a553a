#include <go2_victims/victim_tracker.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace go2_victims {

const char* toString(TrackState s) {
  switch (s) {
    case TrackState::Tentative:
      return "tentative";
    case TrackState::Confirmed:
      return "confirmed";
    case TrackState::Rejected:
      return "rejected";
  }
  return "?";
}

namespace {

void check(const std::string& name, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream o;
    o << "parameter '" << name << "' = " << v << ": must be finite and in [" << lo << ", " << hi
      << "]";
    throw std::invalid_argument(o.str());
  }
}

double xyDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

}  // namespace

void TrackerConfig::validate(const std::string& ns) const {
  check(ns + "gating_radius_m", gating_radius_m, 0.01, 20.0);
  check(ns + "min_log_odds", min_log_odds, -100.0, 0.0);
  check(ns + "max_log_odds", max_log_odds, 0.0, 100.0);
  check(ns + "prior_log_odds", prior_log_odds, min_log_odds, max_log_odds);
  check(ns + "hit_log_odds", hit_log_odds, 0.0, 100.0);
  check(ns + "head_log_odds", head_log_odds, 0.0, 100.0);
  check(ns + "headless_log_odds", headless_log_odds, 0.0, 100.0);
  check(ns + "headless_range_m", headless_range_m, 0.0, 100.0);
  check(ns + "headless_max_log_odds", headless_max_log_odds, min_log_odds, max_log_odds);
  check(ns + "miss_log_odds", miss_log_odds, 0.0, 100.0);
  check(ns + "negative_min_range_m", negative_min_range_m, 0.0, 100.0);
  check(ns + "negative_max_range_m", negative_max_range_m, negative_min_range_m, 100.0);
  check(ns + "image_margin_px", image_margin_px, 0, 1000);
  check(ns + "occlusion_margin_m", occlusion_margin_m, 0.0, 10.0);
  check(ns + "confirm_log_odds", confirm_log_odds, prior_log_odds, max_log_odds);
  check(ns + "min_observations", min_observations, 1, 1e6);
  check(ns + "min_span_s", min_span_s, 0.0, 1e5);
  check(ns + "min_head_observations", min_head_observations, 0, min_observations);
  check(ns + "max_confirm_range_m", max_confirm_range_m, 0.1, 100.0);
  check(ns + "reject_log_odds", reject_log_odds, min_log_odds, prior_log_odds);
  check(ns + "inspect_range_m", inspect_range_m, 0.0, 100.0);
  check(ns + "position_max_weight", position_max_weight, 1.0, 1e6);
}

VictimTracker::VictimTracker(const TrackerConfig& config) : config_(config) {
  config_.validate();
}

void VictimTracker::clear() {
  tracks_.clear();
  next_id_ = 1;
}

int VictimTracker::confirmedCount() const {
  return static_cast<int>(std::count_if(tracks_.begin(), tracks_.end(), [](const Track& t) {
    return t.state == TrackState::Confirmed;
  }));
}

void VictimTracker::setSupport(Track& t, double log_odds) const {
  t.support_log_odds = std::clamp(log_odds, config_.min_log_odds, config_.max_log_odds);
  t.confidence = 1.0 / (1.0 + std::exp(-t.support_log_odds));
}

void VictimTracker::observe(Track& t, const Cue& c, double stamp_s) const {
  const TrackerConfig& k = config_;
  const double l0 = t.support_log_odds;
  double l = l0 + k.hit_log_odds * c.confidence;
  if (c.head_seen) {
    l += k.head_log_odds;
    if (c.range_m <= k.max_confirm_range_m) {
      ++t.head_observation_count;
    }
  } else {
    // Orange without a head is at best a plausible cue: it cannot raise the support
    // above headless_max_log_odds, and up close, fully in view, it counts against.
    l = std::min(l, std::max(l0, k.headless_max_log_odds));
    if (!c.truncated && c.range_m <= k.headless_range_m) {
      l -= k.headless_log_odds;
    }
  }
  setSupport(t, l);
  if (t.observation_count == 0) {
    t.first_seen_s = stamp_s;
    t.min_range_m = c.range_m;
  }
  ++t.observation_count;
  t.last_seen_s = stamp_s;
  t.last_range_m = c.range_m;
  t.min_range_m = std::min(t.min_range_m, c.range_m);
  t.inspected = t.inspected || c.range_m <= k.inspect_range_m;
  const double w = std::max(0.05, c.confidence);
  const double W = std::min(t.position_weight, k.position_max_weight);
  t.position_m = (W * t.position_m + w * c.position_m) / (W + w);
  t.position_weight = W + w;
}

void VictimTracker::decide(Track& t, double stamp_s, TrackerUpdate& u) const {
  const TrackerConfig& k = config_;
  if (t.state == TrackState::Confirmed) {
    return;  // confirmed at most once, never revoked
  }
  if (t.observation_count >= k.min_observations &&
      t.last_seen_s - t.first_seen_s >= k.min_span_s - 1e-9 &&
      t.head_observation_count >= k.min_head_observations &&
      t.support_log_odds >= k.confirm_log_odds) {
    t.state = TrackState::Confirmed;
    t.confirmed_s = stamp_s;
    u.confirmed_ids.push_back(t.id);
  } else if (t.state == TrackState::Tentative && t.inspected &&
             t.support_log_odds < k.reject_log_odds) {
    t.state = TrackState::Rejected;
    u.rejected_ids.push_back(t.id);
  }
}

void VictimTracker::mergeClose(TrackerUpdate& u) {
  bool again = true;
  while (again) {
    again = false;
    for (std::size_t i = 0; i < tracks_.size() && !again; ++i) {
      for (std::size_t j = i + 1; j < tracks_.size() && !again; ++j) {
        Track& a = tracks_[i];
        const Track& b = tracks_[j];
        if (xyDistance(a.position_m, b.position_m) >= config_.gating_radius_m) {
          continue;
        }
        // b joins the older a: weighted position, summed evidence, the larger support.
        const double wa = std::max(a.position_weight, 1e-6), wb = std::max(b.position_weight, 1e-6);
        a.position_m = (wa * a.position_m + wb * b.position_m) / (wa + wb);
        a.position_weight = std::min(wa + wb, config_.position_max_weight);
        setSupport(a, std::max(a.support_log_odds, b.support_log_odds));
        a.observation_count += b.observation_count;
        a.head_observation_count += b.head_observation_count;
        a.miss_count += b.miss_count;
        a.first_seen_s = std::min(a.first_seen_s, b.first_seen_s);
        if (b.last_seen_s > a.last_seen_s) {
          a.last_seen_s = b.last_seen_s;
          a.last_range_m = b.last_range_m;
        }
        a.min_range_m = std::min(a.min_range_m, b.min_range_m);
        a.inspected = a.inspected || b.inspected;
        if (b.state == TrackState::Confirmed) {
          a.confirmed_s = a.state == TrackState::Confirmed ? std::min(a.confirmed_s, b.confirmed_s)
                                                           : b.confirmed_s;
          a.state = TrackState::Confirmed;
        } else if (a.state == TrackState::Rejected && b.state != TrackState::Rejected) {
          a.state = TrackState::Tentative;
        }
        tracks_.erase(tracks_.begin() + static_cast<long>(j));
        ++u.merged;
        again = true;
      }
    }
  }
}

TrackerUpdate VictimTracker::update(const std::vector<Cue>& cues, const CameraView& view,
                                    double stamp_s) {
  const TrackerConfig& k = config_;
  TrackerUpdate u;
  std::vector<std::size_t> order(cues.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cues[a].confidence > cues[b].confidence;
  });
  std::vector<bool> seen(tracks_.size(), false);
  for (std::size_t ci : order) {
    const Cue& c = cues[ci];
    if (!c.position_m.allFinite() || !std::isfinite(c.confidence)) {
      continue;
    }
    int best = -1;
    double best_d = k.gating_radius_m;
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
      const double d = xyDistance(tracks_[j].position_m, c.position_m);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(j);
      }
    }
    if (best >= 0) {
      if (!seen[best]) {  // one observation per track and frame; weaker cues are absorbed
        observe(tracks_[best], c, stamp_s);
        seen[best] = true;
        ++u.associated;
      }
      continue;
    }
    Track t;
    t.id = next_id_++;
    setSupport(t, k.prior_log_odds);
    t.position_m = c.position_m;
    observe(t, c, stamp_s);
    tracks_.push_back(t);
    seen.push_back(true);
    ++u.created;
  }

  // Negative evidence: in view, in range, not occluded, not detected.
  const Eigen::Isometry3d T_camera_map = view.T_map_camera.inverse();
  const PinholeIntrinsics& K = view.intrinsics;
  const DepthView& d = view.depth;
  const bool have_view = d.data && d.width > 0 && d.height > 0 && K.valid();
  for (std::size_t j = 0; have_view && j < tracks_.size(); ++j) {
    if (seen[j]) {
      continue;
    }
    Track& t = tracks_[j];
    const Eigen::Vector3d p = T_camera_map * t.position_m;
    if (p.z() < k.negative_min_range_m || p.norm() > k.negative_max_range_m) {
      continue;
    }
    const double uf = K.fx * p.x() / p.z() + K.cx, vf = K.fy * p.y() / p.z() + K.cy;
    const int m = k.image_margin_px;
    if (!(uf >= m && uf <= d.width - 1 - m && vf >= m && vf <= d.height - 1 - m)) {
      continue;
    }
    const float z = d.at(static_cast<int>(std::lround(uf)), static_cast<int>(std::lround(vf)));
    // +inf: nothing within the depth range, so nothing hides the track; -inf: something
    // nearer than the minimum depth covers it.
    const bool occluded = std::isnan(z) || z == -std::numeric_limits<float>::infinity() ||
                          (std::isfinite(z) && z < p.z() - k.occlusion_margin_m);
    if (occluded) {
      ++u.occluded;
      continue;
    }
    setSupport(t, t.support_log_odds - k.miss_log_odds);
    ++t.miss_count;
    t.inspected = t.inspected || p.norm() <= k.inspect_range_m;
    ++u.misses;
  }

  mergeClose(u);
  for (Track& t : tracks_) {
    decide(t, stamp_s, u);
  }
  return u;
}

}  // namespace go2_victims
