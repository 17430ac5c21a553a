// VictimTracker on synthetic cues and views: deduplication, confirmation only after N
// observations over the time span with head evidence, negative evidence (and not for
// occlusion), no double counting on return, distractors rejected and never confirmed,
// merging.
#include <go2_victims/victim_tracker.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace go2_victims {
namespace {

constexpr int kW = 320, kH = 240;

// A camera at the origin (height 0.4 m) looking along +x (or along `yaw`), its depth
// image filled with `depth_m` (+inf: nothing in range).
struct View {
  std::vector<float> depth;
  CameraView view;
  explicit View(float depth_m = std::numeric_limits<float>::infinity(), double yaw = 0.0)
      : depth(kW * kH, depth_m) {
    view.depth = DepthView{depth.data(), sizeof(float) * kW, kW, kH};
    view.intrinsics = PinholeIntrinsics{160.0, 160.0, 159.5, 119.5};
    Eigen::Matrix3d link_to_optical;
    link_to_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    view.T_map_camera.linear() =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix() * link_to_optical;
    view.T_map_camera.translation() = Eigen::Vector3d(0, 0, 0.4);
  }
};

// Confidence as the detector gives it: <= no_head_factor (0.4) without a head.
Cue cue(double x, double y, bool head, double range_m = -1.0, double confidence = -1.0) {
  Cue c;
  c.position_m = Eigen::Vector3d(x, y, 0.45);
  c.surface_m = c.position_m;
  c.range_m = range_m > 0 ? range_m : std::hypot(x, y);
  c.confidence = confidence >= 0 ? confidence : (head ? 0.8 : 0.35);
  c.head_seen = head;
  c.area_px = 1000;
  c.valid_depth_fraction = 1.0;
  return c;
}

TrackerConfig config() {
  return TrackerConfig();
}

TEST(VictimTracker, RepeatedCuesOfOneVictimAreOneTrack) {
  VictimTracker t(config());
  View v;
  for (int k = 0; k < 30; ++k) {
    const double jitter = 0.2 * std::sin(k * 1.3);
    t.update({cue(3.0 + jitter, 0.1 - jitter, true)}, v.view, 0.1 * k);
  }
  ASSERT_EQ(t.tracks().size(), 1u);
  EXPECT_EQ(t.tracks()[0].observation_count, 30);
  EXPECT_NEAR(t.tracks()[0].position_m.x(), 3.0, 0.15);
  EXPECT_EQ(t.confirmedCount(), 1);
}

TEST(VictimTracker, TwoCuesInOneFrameNearTheSameTrackCountOnce) {
  VictimTracker t(config());
  View v;
  t.update({cue(3.0, 0.0, true), cue(3.3, 0.2, false)}, v.view, 0.0);
  ASSERT_EQ(t.tracks().size(), 1u);
  EXPECT_EQ(t.tracks()[0].observation_count, 1);
}

TEST(VictimTracker, ConfirmsOnlyAfterMinObservationsAndTimeSpan) {
  TrackerConfig c = config();
  c.min_observations = 5;
  c.min_span_s = 1.0;
  VictimTracker t(c);
  View v;
  // Five observations within 0.4 s: enough observations, not enough time.
  for (int k = 0; k < 5; ++k) {
    const TrackerUpdate u = t.update({cue(3.0, 0.0, true)}, v.view, 0.1 * k);
    EXPECT_TRUE(u.confirmed_ids.empty()) << k;
  }
  EXPECT_EQ(t.tracks()[0].state, TrackState::Tentative);
  EXPECT_GT(t.tracks()[0].support_log_odds, c.confirm_log_odds);  // support alone is not enough
  // Observations continue; confirmation exactly when the span reaches 1 s.
  for (int k = 5; k <= 10; ++k) {
    const TrackerUpdate u = t.update({cue(3.0, 0.0, true)}, v.view, 0.1 * k);
    EXPECT_EQ(u.confirmed_ids.size(), k == 10 ? 1u : 0u) << k;
  }
  EXPECT_EQ(t.tracks()[0].state, TrackState::Confirmed);
  EXPECT_DOUBLE_EQ(t.tracks()[0].confirmed_s, 1.0);
  EXPECT_DOUBLE_EQ(t.tracks()[0].first_seen_s, 0.0);

  // Fewer observations than min_observations over a long span: not confirmed.
  VictimTracker t2(c);
  for (int k = 0; k < 4; ++k) {
    t2.update({cue(3.0, 0.0, true)}, v.view, 2.0 * k);
    t2.update({}, View(1.0f).view, 2.0 * k + 1.0);  // occluded in between: no miss
  }
  EXPECT_EQ(t2.confirmedCount(), 0);
  EXPECT_EQ(t2.tracks()[0].observation_count, 4);
}

TEST(VictimTracker, NeedsHeadEvidenceWithinRange) {
  TrackerConfig c = config();
  VictimTracker no_head(c), too_far(c);
  View v;
  for (int k = 0; k < 50; ++k) {
    no_head.update({cue(5.0, 0.0, false, 5.0)}, v.view, 0.1 * k);  // headless beyond 4 m
    too_far.update({cue(7.0, 0.0, true, 7.0)}, v.view, 0.1 * k);   // head seen at 7 m
  }
  EXPECT_EQ(no_head.confirmedCount(), 0);
  EXPECT_EQ(no_head.tracks()[0].head_observation_count, 0);
  EXPECT_EQ(too_far.confirmedCount(), 0);
  EXPECT_EQ(too_far.tracks()[0].head_observation_count, 0);
  EXPECT_EQ(too_far.tracks()[0].observation_count, 50);
}

TEST(VictimTracker, NegativeEvidenceLowersSupport) {
  VictimTracker t(config());
  View v;  // nothing in front of the camera: the track at 3 m would be visible
  t.update({cue(3.0, 0.0, true)}, v.view, 0.0);
  const double s0 = t.tracks()[0].support_log_odds;
  const TrackerUpdate u = t.update({}, v.view, 0.1);
  EXPECT_EQ(u.misses, 1);
  EXPECT_NEAR(t.tracks()[0].support_log_odds, s0 - config().miss_log_odds, 1e-12);
  for (int k = 2; k < 20; ++k) {
    t.update({}, v.view, 0.1 * k);
  }
  EXPECT_EQ(t.tracks()[0].miss_count, 19);
  EXPECT_LT(t.tracks()[0].confidence, 0.1);
  EXPECT_DOUBLE_EQ(t.tracks()[0].support_log_odds, config().min_log_odds);  // clamped
  // Depth behind the track (a wall at 6 m): still in view, still a miss.
  View wall(6.0f);
  EXPECT_EQ(t.update({}, wall.view, 2.0).misses, 1);
}

TEST(VictimTracker, OcclusionAndOutOfViewAreNotNegativeEvidence) {
  VictimTracker t(config());
  View clear;
  t.update({cue(3.0, 0.0, true)}, clear.view, 0.0);
  const double s0 = t.tracks()[0].support_log_odds;
  View occluder(1.5f);  // something 1.5 m in front of the camera hides the track at 3 m
  View too_near(-std::numeric_limits<float>::infinity());
  View away(std::numeric_limits<float>::infinity(), M_PI);     // looking the other way
  View sideways(std::numeric_limits<float>::infinity(), 1.2);  // outside the 90 deg FOV
  for (int k = 1; k < 20; ++k) {
    const TrackerUpdate u = t.update({}, occluder.view, 0.1 * k);
    EXPECT_EQ(u.misses, 0);
    EXPECT_EQ(u.occluded, 1);
    EXPECT_EQ(t.update({}, too_near.view, 0.1 * k + 0.01).misses, 0);
    EXPECT_EQ(t.update({}, away.view, 0.1 * k + 0.02).misses, 0);
    EXPECT_EQ(t.update({}, sideways.view, 0.1 * k + 0.03).misses, 0);
  }
  EXPECT_DOUBLE_EQ(t.tracks()[0].support_log_odds, s0);
  // Beyond negative_max_range_m: not a miss either.
  VictimTracker far(config());
  far.update({cue(8.0, 0.0, false, 8.0)}, clear.view, 0.0);
  EXPECT_EQ(far.update({}, clear.view, 0.1).misses, 0);
}

TEST(VictimTracker, NoDoubleCountingAfterLeavingAndReturning) {
  VictimTracker t(config());
  View v, away(std::numeric_limits<float>::infinity(), M_PI);
  int confirmations = 0;
  double time = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    for (int k = 0; k < 30; ++k, time += 0.1) {  // in view, detected
      confirmations +=
          t.update({cue(3.0 + 0.1 * pass, 0.2 * pass, true)}, v.view, time).confirmed_ids.size();
    }
    for (int k = 0; k < 100; ++k, time += 0.1) {  // the robot looks elsewhere
      confirmations += t.update({}, away.view, time).confirmed_ids.size();
    }
  }
  EXPECT_EQ(confirmations, 1);
  EXPECT_EQ(t.tracks().size(), 1u);
  EXPECT_EQ(t.confirmedCount(), 1);
  EXPECT_EQ(t.tracks()[0].observation_count, 90);
}

TEST(VictimTracker, ConfirmedIsNeverRevoked) {
  VictimTracker t(config());
  View v;
  for (int k = 0; k < 15; ++k) {
    t.update({cue(3.0, 0.0, true)}, v.view, 0.1 * k);
  }
  ASSERT_EQ(t.confirmedCount(), 1);
  for (int k = 15; k < 60; ++k) {
    t.update({}, v.view, 0.1 * k);  // misses
  }
  EXPECT_EQ(t.tracks()[0].state, TrackState::Confirmed);
  EXPECT_DOUBLE_EQ(t.tracks()[0].confirmed_s, 1.0);
}

TEST(VictimTracker, DistractorInspectedUpCloseIsRejectedAndNeverConfirmed) {
  VictimTracker t(config());
  View v;
  int confirmations = 0;
  bool rejected = false;
  // Approach from 7 m to 1.5 m at 0.5 m/s, seen in every frame, never with a head.
  for (int k = 0; k < 110; ++k) {
    const double range = 7.0 - 0.05 * k;
    const TrackerUpdate u = t.update({cue(7.0, 0.0, false, range)}, v.view, 0.1 * k);
    confirmations += u.confirmed_ids.size();
    rejected = rejected || !u.rejected_ids.empty();
  }
  EXPECT_EQ(confirmations, 0);
  EXPECT_TRUE(rejected);
  ASSERT_EQ(t.tracks().size(), 1u);
  EXPECT_EQ(t.tracks()[0].state, TrackState::Rejected);
  EXPECT_TRUE(t.tracks()[0].inspected);
  // Far away only (never inspected): stays tentative, a weak cue for R(f).
  VictimTracker far(config());
  for (int k = 0; k < 100; ++k) {
    far.update({cue(7.0, 0.0, false, 7.0, 0.1)}, v.view, 0.1 * k);
  }
  EXPECT_EQ(far.tracks()[0].state, TrackState::Tentative);
}

TEST(VictimTracker, TruncatedHeadlessCuesAreNotEvidenceAgainst) {
  // A standing victim up close: the head is above the image, the blob touches the border.
  VictimTracker t(config());
  View v;
  for (int k = 0; k < 50; ++k) {
    Cue c = cue(1.5, 0.0, false, 1.5);
    c.truncated = true;
    t.update({c}, v.view, 0.1 * k);
  }
  EXPECT_EQ(t.tracks()[0].state, TrackState::Tentative);
  EXPECT_GT(t.tracks()[0].support_log_odds, 0.0);
}

TEST(VictimTracker, TracksCloserThanTheGateMerge) {
  VictimTracker t(config());
  View occluded(0.5f);  // no negative evidence in this test
  t.update({cue(3.0, 0.0, true)}, occluded.view, 0.0);
  t.update({cue(3.0, 1.1, true)}, occluded.view, 0.1);  // beyond the 1 m gate: a second track
  ASSERT_EQ(t.tracks().size(), 2u);
  // A cue nearer the second track pulls it within the gate of the first: merged.
  const TrackerUpdate u = t.update({cue(3.0, 0.56, true)}, occluded.view, 0.2);
  EXPECT_EQ(u.merged, 1);
  ASSERT_EQ(t.tracks().size(), 1u);
  EXPECT_EQ(t.tracks()[0].id, 1);
  EXPECT_EQ(t.tracks()[0].observation_count, 3);
  EXPECT_DOUBLE_EQ(t.tracks()[0].first_seen_s, 0.0);
}

TEST(VictimTracker, TwoVictimsFarApartStayTwoConfirmations) {
  VictimTracker t(config());
  View v;
  for (int k = 0; k < 20; ++k) {
    t.update({cue(3.0, -1.0, true), cue(3.0, 1.0, true)}, v.view, 0.1 * k);
  }
  EXPECT_EQ(t.tracks().size(), 2u);
  EXPECT_EQ(t.confirmedCount(), 2);
}

TEST(VictimTracker, IgnoresNonFiniteCues) {
  VictimTracker t(config());
  View v;
  Cue c = cue(3.0, 0.0, true);
  c.position_m.x() = std::numeric_limits<double>::quiet_NaN();
  t.update({c}, v.view, 0.0);
  EXPECT_TRUE(t.tracks().empty());
}

TEST(TrackerConfig, BadValuesNameTheParameter) {
  TrackerConfig c;
  c.min_span_s = -1.0;
  try {
    VictimTracker t(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tracker/min_span_s"), std::string::npos) << e.what();
  }
  c = TrackerConfig();
  c.min_head_observations = c.min_observations + 1;
  EXPECT_THROW(VictimTracker{c}, std::invalid_argument);
}

}  // namespace
}  // namespace go2_victims
