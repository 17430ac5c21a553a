// Victim cue detector (OpenCV): segments clothing-coloured pixels by HSV thresholds,
// splits them at depth discontinuities, keeps connected blobs of a minimum area,
// back-projects each with the depth image (median of valid depth per axis), moves
// it to the map and looks for head-coloured (skin) pixels touching the blob at a
// similar depth. Each blob becomes a Cue with s_v in [0, 1]. ROS-free, deterministic.
#pragma once

#include <go2_victims/camera_view.h>
#include <go2_victims/cue.h>

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace go2_victims {

// An HSV box: hue in degrees (min may be negative to wrap around red: -10 = 350),
// saturation and value in [0, 1] (value = max(r, g, b) / 255).
struct HsvRange {
  double hue_min_deg = 0.0, hue_max_deg = 360.0;
  double sat_min = 0.0, sat_max = 1.0;
  double val_min = 0.0;
  bool contains(double hue_deg, double sat, double val) const;
};

struct DetectorConfig {
  // Orange clothing (0.95, 0.40, 0.05): hue 23 deg, saturation 0.95.
  HsvRange body{8.0, 38.0, 0.75, 1.0, 0.10};
  // Skin tones (light 12 deg / 0.33 ... dark 21 deg / 0.51); boxes (31 deg) and the grey
  // walls, floor and rubble (saturation <= 0.12) stay outside.
  HsvRange head{-10.0, 26.0, 0.20, 0.62, 0.08};
  int min_blob_area_px = 25;              // smaller blobs are dropped
  double min_valid_depth_fraction = 0.2;  // blobs with less finite depth are dropped
  double max_range_m = 9.0;               // blobs farther than this are dropped
  double depth_split_m = 0.3;             // neighbours differing more are not connected
  int head_search_px = 3;                 // a head pixel within this of the blob touches it
  int min_head_area_px = 4;               // head evidence needs this many touching pixels
  double head_depth_tolerance_m = 1.2;    // |head depth - blob depth| for head evidence
  int border_margin_px = 1;               // a blob this close to the border is truncated
  double centre_offset_m = 0.15;          // surface point -> body centre, horizontally away
  // s_v = valid_fraction * (1 - exp(-area / area_scale_px)) * range_factor * head_factor,
  // range_factor 1 up to full_confidence_range_m, linear to 0.1 at max_range_m;
  // head_factor 1 with head evidence, else no_head_factor.
  double area_scale_px = 300.0;
  double full_confidence_range_m = 3.0;
  double no_head_factor = 0.4;

  // Throws std::invalid_argument naming the first bad field ("detector/min_blob_area_px").
  void validate(const std::string& ns = "detector/") const;
};

// Why a frame was not processed (counted on ~stats by the node).
enum class FrameStatus { Ok, BadSize, BadIntrinsics, BadPose, NanDepth };
const char* toString(FrameStatus s);

class VictimDetector {
 public:
  explicit VictimDetector(const DetectorConfig& config);  // validates

  // One frame: rgb8 and 32FC1 of the same size, the intrinsics, the optical frame's
  // pose in the map and the image stamp. On anything but Ok `cues` is empty and the
  // frame must be skipped (also by the tracker). Cues are sorted by confidence
  // (descending). Not re-entrant (scratch images are members).
  FrameStatus detect(const RgbView& rgb, const DepthView& depth, const PinholeIntrinsics& K,
                     const Eigen::Isometry3d& T_map_camera, double stamp_s, std::vector<Cue>& cues);

  const DetectorConfig& config() const { return config_; }
  // Masks of the last detect() (CV_8U, 1 = body / head colour), for tests and tuning.
  const cv::Mat& bodyMask() const { return body_; }
  const cv::Mat& headMask() const { return head_; }

 private:
  DetectorConfig config_;
  cv::Mat body_, head_, labels_, stats_, centroids_, head_labels_, head_stats_, head_centroids_,
      labels_f_, dilated_;
  std::vector<float> xs_, ys_, zs_, head_z_;
  // The colour classes of recently seen rgb8 values (direct mapped, 2^14 entries;
  // entry = ((rgb + 1) << 2) | head << 1 | body, 0 = empty): a rendered image has far
  // fewer distinct colours than pixels, and the class is a function of the colour.
  std::vector<std::uint32_t> colour_cache_;
  unsigned colourClasses(const std::uint8_t* p);
};

}  // namespace go2_victims
