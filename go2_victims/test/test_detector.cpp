// VictimDetector on frames rendered by the simulator's camera model over small worlds
// from the scenario loader (victims with heads, distractors, occluders).
#include <go2_victims/victim_detector.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sim_frames.h"

namespace go2_victims {
namespace {

std::string world(const std::string& objects) {
  return "name: t\nseed: 1\nextent: {min: [0, 0], max: [12, 10]}\n"
         "spawn: {x: 0.5, y: 0.5}\n" +
         objects;
}

struct Shot {
  std::vector<Cue> cues;
  FrameStatus status = FrameStatus::Ok;
  go2_sim_bullet::Scenario scenario;
};

// Renders the world from a standing Go2 at (x, y, yaw) and runs the detector.
Shot shoot(const std::string& objects, double x, double y, double yaw,
           const DetectorConfig& config = DetectorConfig()) {
  Shot s;
  s.scenario = sim::parseScenario(world(objects));
  sim::SimCamera cam(s.scenario.world);
  const Eigen::Isometry3d T = sim::opticalPose(x, y, yaw);
  cam.render(T);
  VictimDetector det(config);
  s.status = det.detect(cam.rgb(), cam.depth(), cam.intrinsics(), T, 1.5, s.cues);
  return s;
}

// Horizontal distance from a cue to the centre of World object `index`.
double xyError(const Cue& c, const go2_sim_bullet::Scenario& s, int index) {
  const auto& o = s.world.objects[index];
  return std::hypot(c.position_m.x() - o.centre_m.x(), c.position_m.y() - o.centre_m.y());
}

// Base x so that the camera is `range` in front of the point x = 6 (base faces +x).
double baseXFor(double range) {
  return 6.0 - range - sim::kCameraInBaseM.x();
}

class VictimAtThreeMetres : public ::testing::TestWithParam<std::string> {};

TEST_P(VictimAtThreeMetres, GivesAStrongCueWithHeadWithin30cm) {
  // Lying victims are seen from the side (yaw pi/2: body along y, head at +y).
  const std::string yaw = GetParam() == "lying" ? "1.5708" : "0.0";
  const Shot s = shoot(
      "victims:\n  - {id: 1, position: [6, 5], yaw: " + yaw + ", posture: " + GetParam() + "}\n",
      baseXFor(3.0), 5.0, 0.0);
  ASSERT_EQ(s.status, FrameStatus::Ok);
  ASSERT_GE(s.cues.size(), 1u);
  const Cue& c = s.cues.front();
  EXPECT_LT(xyError(c, s.scenario, s.scenario.victims[0].object_index), 0.3)
      << c.position_m.transpose();
  EXPECT_TRUE(c.head_seen) << c.head_area_px;
  EXPECT_GT(c.confidence, 0.6);
  EXPECT_NEAR(c.range_m, 3.0, 0.6);
  EXPECT_GT(c.valid_depth_fraction, 0.99);
  EXPECT_EQ(c.stamp_s, 1.5);
}

INSTANTIATE_TEST_SUITE_P(Postures, VictimAtThreeMetres,
                         ::testing::Values("lying", "sitting", "standing"));

TEST(VictimDetector, DistractorGivesAWeakCueWithoutHead) {
  for (const char* d : {"{position: [6, 5], shape: cylinder, size: [0.6, 0.6, 0.9]}",
                        "{position: [6, 5], shape: box, size: [1.4, 0.9, 0.3], yaw: 1.5708}"}) {
    const Shot s = shoot(std::string("distractors:\n  - ") + d + "\n", baseXFor(3.0), 5.0, 0.0);
    ASSERT_EQ(s.status, FrameStatus::Ok);
    ASSERT_EQ(s.cues.size(), 1u) << d;
    EXPECT_FALSE(s.cues[0].head_seen) << d;
    EXPECT_EQ(s.cues[0].head_area_px, 0) << d;
    EXPECT_LE(s.cues[0].confidence, DetectorConfig().no_head_factor + 1e-9) << d;
    EXPECT_GT(s.cues[0].confidence, 0.05) << d;
    EXPECT_LT(xyError(s.cues[0], s.scenario, 0), 0.5) << d;
  }
}

TEST(VictimDetector, HalfHiddenVictimStillGivesACue) {
  // A 1 m high crate between the camera and the sitting victim covers its left half.
  const Shot s = shoot(
      "boxes:\n  - {centre: [4.6, 5.25], size: [0.3, 0.5, 1.2]}\n"
      "victims:\n  - {id: 1, position: [6, 5], posture: sitting}\n",
      baseXFor(3.0), 5.0, 0.0);
  ASSERT_EQ(s.status, FrameStatus::Ok);
  ASSERT_GE(s.cues.size(), 1u);
  EXPECT_LT(xyError(s.cues[0], s.scenario, s.scenario.victims[0].object_index), 0.4);
  // Really half hidden: fewer body pixels than unoccluded.
  const Shot free =
      shoot("victims:\n  - {id: 1, position: [6, 5], posture: sitting}\n", baseXFor(3.0), 5.0, 0.0);
  ASSERT_GE(free.cues.size(), 1u);
  EXPECT_LT(s.cues[0].area_px, 0.75 * free.cues[0].area_px);
  EXPECT_GT(s.cues[0].area_px, 0.2 * free.cues[0].area_px);
}

TEST(VictimDetector, ConfidenceFallsWithRangeAndBlobsFarAwayAreWeak) {
  const std::string v = "victims:\n  - {id: 1, position: [6, 5], posture: sitting}\n";
  const Shot near = shoot(v, baseXFor(2.0), 5.0, 0.0);
  const Shot far = shoot(v, baseXFor(7.5), 5.0, 0.0);
  ASSERT_GE(near.cues.size(), 1u);
  ASSERT_GE(far.cues.size(), 1u);
  EXPECT_LT(far.cues[0].confidence, 0.5 * near.cues[0].confidence);
  EXPECT_GT(far.cues[0].confidence, 0.0);
}

TEST(VictimDetector, OverlappingVictimAndDistractorAtDifferentDepthsAreSplit) {
  // The distractor 2.5 m behind the victim overlaps it in the image.
  const Shot s = shoot(
      "victims:\n  - {id: 1, position: [5, 5], posture: sitting}\n"
      "distractors:\n  - {position: [7.5, 5.6], shape: cylinder, size: [0.6, 0.6, 0.9]}\n",
      baseXFor(2.0) - 1.0, 5.0, 0.0);
  ASSERT_EQ(s.cues.size(), 2u);
  const int vi = s.scenario.victims[0].object_index;
  const bool first_is_victim = xyError(s.cues[0], s.scenario, vi) < 0.3;
  EXPECT_TRUE(first_is_victim);
  EXPECT_TRUE(s.cues[0].head_seen);
  EXPECT_FALSE(s.cues[1].head_seen);
  // Without the depth split they are one blob.
  DetectorConfig joined;
  joined.depth_split_m = 100.0;
  EXPECT_EQ(
      shoot("victims:\n  - {id: 1, position: [5, 5], posture: sitting}\n"
            "distractors:\n  - {position: [7.5, 5.6], shape: cylinder, size: [0.6, 0.6, 0.9]}\n",
            baseXFor(2.0) - 1.0, 5.0, 0.0, joined)
          .cues.size(),
      1u);
}

TEST(VictimDetector, NothingOrangeGivesNoCue) {
  const Shot s = shoot("boxes:\n  - {centre: [6, 5], size: [1, 1, 1]}\n", baseXFor(2.0), 5.0, 0.0);
  EXPECT_EQ(s.status, FrameStatus::Ok);
  EXPECT_TRUE(s.cues.empty());
}

TEST(VictimDetector, SameFrameSameCues) {
  const std::string v = "victims:\n  - {id: 1, position: [6, 5], posture: standing}\n";
  const Shot a = shoot(v, baseXFor(3.0), 4.7, 0.1), b = shoot(v, baseXFor(3.0), 4.7, 0.1);
  ASSERT_EQ(a.cues.size(), b.cues.size());
  for (std::size_t i = 0; i < a.cues.size(); ++i) {
    EXPECT_EQ(a.cues[i].position_m, b.cues[i].position_m);
    EXPECT_EQ(a.cues[i].confidence, b.cues[i].confidence);
  }
}

// The colour classes come from a cache of recent colours: over images of 2^20 colours
// (a 5-bit grid of every channel plus orange and skin tones; many share a cache slot),
// seen twice by one detector, the masks equal the HSV rule applied to every pixel.
TEST(VictimDetector, ColourClassesEqualTheHsvRuleForEveryColour) {
  const int w = 1024, h = 1024;
  std::vector<std::uint8_t> rgb(3u * w * h);
  for (int i = 0; i < w * h; ++i) {
    std::uint8_t* p = &rgb[3u * std::size_t(i)];
    if (i % 4 == 0) {  // orange and skin-like colours, where the class boundaries are
      p[0] = std::uint8_t(128 + (i >> 2) % 128);
      p[1] = std::uint8_t((i >> 9) % 160);
      p[2] = std::uint8_t((i >> 16) % 96);
    } else {
      p[0] = std::uint8_t((i & 31) * 8 + 3);
      p[1] = std::uint8_t(((i >> 5) & 31) * 8 + 5);
      p[2] = std::uint8_t(((i >> 10) & 31) * 8 + 7);
    }
  }
  const std::vector<float> depth(std::size_t(w) * h, 2.0f);
  const DetectorConfig config;
  auto expected = [&](const std::uint8_t* p, bool head) {
    const int r = p[0], g = p[1], b = p[2];
    const int mx = std::max(r, std::max(g, b)), mn = std::min(r, std::min(g, b));
    double hue = 0.0, sat = 0.0;
    if (mx != 0 && mx != mn) {
      const double d = mx - mn;
      sat = d / mx;
      hue = mx == r   ? 60.0 * (g - b) / d
            : mx == g ? 60.0 * (b - r) / d + 120.0
                      : 60.0 * (r - g) / d + 240.0;
      if (hue < 0.0)
        hue += 360.0;
    }
    const bool body = config.body.contains(hue, sat, mx / 255.0);
    return head ? !body && config.head.contains(hue, sat, mx / 255.0) : body;
  };
  VictimDetector det(config);
  std::vector<Cue> cues;
  for (int pass = 0; pass < 2; ++pass) {
    ASSERT_EQ(det.detect(RgbView{rgb.data(), 3u * w, w, h}, DepthView{depth.data(), 4u * w, w, h},
                         PinholeIntrinsics{500.0, 500.0, 511.5, 511.5},
                         Eigen::Isometry3d::Identity(), 1.0, cues),
              FrameStatus::Ok);
    int wrong = 0, body = 0, head = 0;
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::uint8_t* p = &rgb[3u * std::size_t(v * w + u)];
        body += det.bodyMask().at<std::uint8_t>(v, u);
        head += det.headMask().at<std::uint8_t>(v, u);
        wrong += det.bodyMask().at<std::uint8_t>(v, u) != expected(p, false) ||
                 det.headMask().at<std::uint8_t>(v, u) != expected(p, true);
      }
    }
    EXPECT_EQ(wrong, 0) << "pass " << pass;
    EXPECT_GT(body, 1000);
    EXPECT_GT(head, 1000);
  }
}

// Bad input: the frame is refused with a reason, no cue, no crash.
class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    rgb_.assign(3 * w_ * h_, 200);
    depth_.assign(w_ * h_, 2.0f);
    K_ = PinholeIntrinsics{20.0, 20.0, 7.5, 5.5};
  }
  FrameStatus run(const RgbView& r, const DepthView& d, const PinholeIntrinsics& K,
                  const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity()) {
    cues_.assign(1, Cue());
    const FrameStatus s = det_.detect(r, d, K, T, 0.0, cues_);
    EXPECT_TRUE(cues_.empty());
    return s;
  }
  RgbView rgb() { return RgbView{rgb_.data(), 3u * w_, w_, h_}; }
  DepthView depth() { return DepthView{depth_.data(), 4u * w_, w_, h_}; }
  int w_ = 16, h_ = 12;
  std::vector<std::uint8_t> rgb_;
  std::vector<float> depth_;
  PinholeIntrinsics K_;
  VictimDetector det_{DetectorConfig()};
  std::vector<Cue> cues_;
};

TEST_F(BadInput, Accepted) {
  EXPECT_EQ(run(rgb(), depth(), K_), FrameStatus::Ok);
}

TEST_F(BadInput, SizeMismatch) {
  DepthView d = depth();
  d.width = w_ - 1;
  EXPECT_EQ(run(rgb(), d, K_), FrameStatus::BadSize);
  RgbView r = rgb();
  r.step_bytes = 2u * w_;  // not rgb8
  EXPECT_EQ(run(r, depth(), K_), FrameStatus::BadSize);
  r = rgb();
  r.data = nullptr;
  EXPECT_EQ(run(r, depth(), K_), FrameStatus::BadSize);
  EXPECT_EQ(run(RgbView{}, DepthView{}, K_), FrameStatus::BadSize);
}

TEST_F(BadInput, MissingOrBadIntrinsics) {
  EXPECT_EQ(run(rgb(), depth(), PinholeIntrinsics{}), FrameStatus::BadIntrinsics);
  PinholeIntrinsics k = K_;
  k.cx = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(run(rgb(), depth(), k), FrameStatus::BadIntrinsics);
}

TEST_F(BadInput, NanDepth) {
  depth_[37] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(run(rgb(), depth(), K_), FrameStatus::NanDepth);
}

TEST_F(BadInput, InfiniteDepthIsValidRep118) {
  depth_[37] = std::numeric_limits<float>::infinity();
  depth_[38] = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(run(rgb(), depth(), K_), FrameStatus::Ok);
}

TEST_F(BadInput, NonFinitePose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(run(rgb(), depth(), K_, T), FrameStatus::BadPose);
}

TEST(DetectorConfig, BadValuesNameTheParameter) {
  DetectorConfig c;
  c.min_blob_area_px = 0;
  EXPECT_THROW(
      {
        try {
          c.validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("detector/min_blob_area_px"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  c = DetectorConfig();
  c.head.sat_max = 0.1;  // below sat_min
  EXPECT_THROW(VictimDetector{c}, std::invalid_argument);
}

}  // namespace
}  // namespace go2_victims
