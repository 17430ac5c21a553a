#include <go2_victims/victim_detector.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace go2_victims {

bool PinholeIntrinsics::valid() const {
  return std::isfinite(fx) && std::isfinite(fy) && std::isfinite(cx) && std::isfinite(cy) &&
         fx > 0.0 && fy > 0.0;
}

bool HsvRange::contains(double hue_deg, double sat, double val) const {
  if (sat < sat_min || sat > sat_max || val < val_min) {
    return false;
  }
  return (hue_deg >= hue_min_deg && hue_deg <= hue_max_deg) ||
         (hue_deg - 360.0 >= hue_min_deg && hue_deg - 360.0 <= hue_max_deg);
}

const char* toString(FrameStatus s) {
  switch (s) {
    case FrameStatus::Ok:
      return "ok";
    case FrameStatus::BadSize:
      return "bad_size";
    case FrameStatus::BadIntrinsics:
      return "bad_intrinsics";
    case FrameStatus::BadPose:
      return "bad_pose";
    case FrameStatus::NanDepth:
      return "nan_depth";
  }
  return "?";
}

namespace {

[[noreturn]] void bad(const std::string& name, double v, const std::string& reason) {
  std::ostringstream o;
  o << "parameter '" << name << "' = " << v << ": " << reason;
  throw std::invalid_argument(o.str());
}

void check(const std::string& name, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream r;
    r << "must be finite and in [" << lo << ", " << hi << "]";
    bad(name, v, r.str());
  }
}

void checkRange(const HsvRange& r, const std::string& ns) {
  check(ns + "hue_min_deg", r.hue_min_deg, -180.0, 360.0);
  check(ns + "hue_max_deg", r.hue_max_deg, r.hue_min_deg, 360.0);
  check(ns + "sat_min", r.sat_min, 0.0, 1.0);
  check(ns + "sat_max", r.sat_max, r.sat_min, 1.0);
  check(ns + "val_min", r.val_min, 0.0, 1.0);
}

// Hue [deg], saturation and value [0, 1] of an rgb8 pixel.
inline void hsv(const std::uint8_t* p, double& h, double& s, double& v) {
  const int r = p[0], g = p[1], b = p[2];
  const int mx = std::max(r, std::max(g, b)), mn = std::min(r, std::min(g, b));
  v = mx / 255.0;
  if (mx == 0 || mx == mn) {
    h = 0.0;
    s = 0.0;
    return;
  }
  const double d = mx - mn;
  s = d / mx;
  if (mx == r) {
    h = 60.0 * (g - b) / d;
    if (h < 0.0) {
      h += 360.0;
    }
  } else if (mx == g) {
    h = 60.0 * (b - r) / d + 120.0;
  } else {
    h = 60.0 * (r - g) / d + 240.0;
  }
}

float median(std::vector<float>& v) {
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

void DetectorConfig::validate(const std::string& ns) const {
  checkRange(body, ns + "body/");
  checkRange(head, ns + "head/");
  check(ns + "min_blob_area_px", min_blob_area_px, 1, 1e6);
  check(ns + "min_valid_depth_fraction", min_valid_depth_fraction, 0.0, 1.0);
  check(ns + "max_range_m", max_range_m, 0.1, 100.0);
  check(ns + "depth_split_m", depth_split_m, 0.01, 100.0);
  check(ns + "head_search_px", head_search_px, 0, 50);
  check(ns + "min_head_area_px", min_head_area_px, 1, 1e6);
  check(ns + "head_depth_tolerance_m", head_depth_tolerance_m, 0.0, 100.0);
  check(ns + "border_margin_px", border_margin_px, 0, 100);
  check(ns + "centre_offset_m", centre_offset_m, 0.0, 2.0);
  check(ns + "area_scale_px", area_scale_px, 1.0, 1e6);
  check(ns + "full_confidence_range_m", full_confidence_range_m, 0.0, max_range_m);
  check(ns + "no_head_factor", no_head_factor, 0.0, 1.0);
}

VictimDetector::VictimDetector(const DetectorConfig& config)
    : config_(config), colour_cache_(std::size_t(1) << 14, 0u) {
  config_.validate();
}

inline unsigned VictimDetector::colourClasses(const std::uint8_t* p) {
  const std::uint32_t rgb = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
  std::uint32_t& entry = colour_cache_[(rgb * 2654435761u) >> 18];
  if ((entry >> 2) == rgb + 1)
    return entry & 3u;
  double hue, sat, val;
  hsv(p, hue, sat, val);
  const bool body = config_.body.contains(hue, sat, val);
  const bool head = !body && config_.head.contains(hue, sat, val);
  entry = ((rgb + 1) << 2) | (head ? 2u : 0u) | (body ? 1u : 0u);
  return entry & 3u;
}

FrameStatus VictimDetector::detect(const RgbView& rgb, const DepthView& depth,
                                   const PinholeIntrinsics& K,
                                   const Eigen::Isometry3d& T_map_camera, double stamp_s,
                                   std::vector<Cue>& cues) {
  cues.clear();
  const int w = rgb.width, h = rgb.height;
  if (w <= 0 || h <= 0 || depth.width != w || depth.height != h || !rgb.data || !depth.data ||
      rgb.step_bytes < 3u * w || depth.step_bytes < sizeof(float) * w) {
    return FrameStatus::BadSize;
  }
  if (!K.valid()) {
    return FrameStatus::BadIntrinsics;
  }
  if (!T_map_camera.matrix().allFinite() || !std::isfinite(stamp_s)) {
    return FrameStatus::BadPose;
  }
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (std::isnan(depth.at(u, v))) {
        return FrameStatus::NanDepth;
      }
    }
  }
  const DetectorConfig& c = config_;

  // 1. Colour classes.
  body_.create(h, w, CV_8U);
  head_.create(h, w, CV_8U);
  bool any_body = false;
  for (int v = 0; v < h; ++v) {
    std::uint8_t* bm = body_.ptr<std::uint8_t>(v);
    std::uint8_t* hm = head_.ptr<std::uint8_t>(v);
    for (int u = 0; u < w; ++u) {
      const unsigned classes = colourClasses(rgb.pixel(u, v));
      bm[u] = classes & 1u;
      hm[u] = (classes >> 1) & 1u;
      any_body |= bm[u] != 0;
    }
  }
  if (!any_body)
    return FrameStatus::Ok;  // no blob (what the labelling below would find)
  // 2. Cut body pixels at depth discontinuities (two objects overlapping in the image).
  auto jump = [&](float a, float b) {
    return std::isfinite(a) && std::isfinite(b) && std::abs(a - b) > c.depth_split_m;
  };
  for (int v = 0; v < h; ++v) {
    std::uint8_t* bm = body_.ptr<std::uint8_t>(v);
    const std::uint8_t* below = v + 1 < h ? body_.ptr<std::uint8_t>(v + 1) : nullptr;
    for (int u = 0; u < w; ++u) {
      if (!bm[u]) {
        continue;
      }
      const float z = depth.at(u, v);
      // Mark the farther pixel of a jump as a seam (value 2, cleared below).
      if (u + 1 < w && bm[u + 1] == 1 && jump(z, depth.at(u + 1, v))) {
        (z > depth.at(u + 1, v) ? bm[u] : bm[u + 1]) = 2;
      }
      if (below && below[u] && jump(z, depth.at(u, v + 1))) {
        if (z > depth.at(u, v + 1)) {
          bm[u] = 2;
        } else {
          body_.ptr<std::uint8_t>(v + 1)[u] = 2;
        }
      }
    }
  }
  for (int v = 0; v < h; ++v) {
    std::uint8_t* bm = body_.ptr<std::uint8_t>(v);
    for (int u = 0; u < w; ++u) {
      bm[u] = bm[u] == 1 ? 1 : 0;
    }
  }

  // 3. Blobs; head regions and which blob each touches (label image dilated by max).
  const int n = cv::connectedComponentsWithStats(body_, labels_, stats_, centroids_, 8, CV_32S);
  if (n <= 1) {
    return FrameStatus::Ok;
  }
  const int nh = cv::connectedComponentsWithStats(head_, head_labels_, head_stats_, head_centroids_,
                                                  8, CV_32S);
  std::vector<int> head_blob(nh, 0);  // head component -> touching blob label (0 = none)
  if (nh > 1) {
    const int k = 2 * c.head_search_px + 1;
    labels_.convertTo(labels_f_, CV_32F);  // dilate has no CV_32S; labels < 2^24 are exact
    cv::dilate(labels_f_, dilated_, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
    for (int v = 0; v < h; ++v) {
      const int* hl = head_labels_.ptr<int>(v);
      const float* dl = dilated_.ptr<float>(v);
      for (int u = 0; u < w; ++u) {
        if (hl[u] > 0 && dl[u] > 0.f && head_blob[hl[u]] == 0) {
          head_blob[hl[u]] = static_cast<int>(dl[u]);
        }
      }
    }
  }

  for (int l = 1; l < n; ++l) {
    const int area = stats_.at<int>(l, cv::CC_STAT_AREA);
    if (area < c.min_blob_area_px) {
      continue;
    }
    const int u0 = stats_.at<int>(l, cv::CC_STAT_LEFT), v0 = stats_.at<int>(l, cv::CC_STAT_TOP);
    const int u1 = u0 + stats_.at<int>(l, cv::CC_STAT_WIDTH) - 1;
    const int v1 = v0 + stats_.at<int>(l, cv::CC_STAT_HEIGHT) - 1;
    xs_.clear();
    ys_.clear();
    zs_.clear();
    for (int v = v0; v <= v1; ++v) {
      const int* lab = labels_.ptr<int>(v);
      for (int u = u0; u <= u1; ++u) {
        if (lab[u] != l) {
          continue;
        }
        const float z = depth.at(u, v);
        if (std::isfinite(z) && z > 0.f) {
          xs_.push_back(static_cast<float>((u - K.cx) / K.fx * z));
          ys_.push_back(static_cast<float>((v - K.cy) / K.fy * z));
          zs_.push_back(z);
        }
      }
    }
    const double valid = static_cast<double>(zs_.size()) / area;
    if (zs_.empty() || valid < c.min_valid_depth_fraction) {
      continue;
    }
    const Eigen::Vector3d p_cam(median(xs_), median(ys_), median(zs_));
    const double range = p_cam.norm();
    if (range > c.max_range_m) {
      continue;
    }
    // Head evidence: touching head regions whose median depth is near the blob's.
    int head_px = 0;
    for (int k = 1; k < nh; ++k) {
      if (head_blob[k] != l) {
        continue;
      }
      const int hu0 = head_stats_.at<int>(k, cv::CC_STAT_LEFT);
      const int hv0 = head_stats_.at<int>(k, cv::CC_STAT_TOP);
      const int hu1 = hu0 + head_stats_.at<int>(k, cv::CC_STAT_WIDTH);
      const int hv1 = hv0 + head_stats_.at<int>(k, cv::CC_STAT_HEIGHT);
      head_z_.clear();
      for (int v = hv0; v < hv1; ++v) {
        const int* hl = head_labels_.ptr<int>(v);
        for (int u = hu0; u < hu1; ++u) {
          const float z = depth.at(u, v);
          if (hl[u] == k && std::isfinite(z)) {
            head_z_.push_back(z);
          }
        }
      }
      if (!head_z_.empty() && std::abs(median(head_z_) - p_cam.z()) <= c.head_depth_tolerance_m) {
        head_px += head_stats_.at<int>(k, cv::CC_STAT_AREA);
      }
    }

    Cue cue;
    cue.stamp_s = stamp_s;
    cue.surface_m = T_map_camera * p_cam;
    Eigen::Vector3d away = cue.surface_m - T_map_camera.translation();
    away.z() = 0.0;
    cue.position_m = cue.surface_m;
    if (away.norm() > 1e-6) {
      cue.position_m += c.centre_offset_m * away.normalized();
    }
    cue.range_m = range;
    cue.area_px = area;
    cue.valid_depth_fraction = valid;
    cue.head_area_px = head_px;
    cue.head_seen = head_px >= c.min_head_area_px;
    const int m = c.border_margin_px;
    cue.truncated = u0 <= m || v0 <= m || u1 >= w - 1 - m || v1 >= h - 1 - m;
    cue.u_min = u0;
    cue.v_min = v0;
    cue.u_max = u1;
    cue.v_max = v1;
    const double area_f = 1.0 - std::exp(-area / c.area_scale_px);
    double range_f = 1.0;
    if (range > c.full_confidence_range_m) {
      const double span = std::max(1e-6, c.max_range_m - c.full_confidence_range_m);
      range_f = 1.0 - 0.9 * std::min(1.0, (range - c.full_confidence_range_m) / span);
    }
    const double head_f = cue.head_seen ? 1.0 : c.no_head_factor;
    cue.confidence = std::clamp(valid * area_f * range_f * head_f, 0.0, 1.0);
    cues.push_back(cue);
  }
  std::stable_sort(cues.begin(), cues.end(),
                   [](const Cue& a, const Cue& b) { return a.confidence > b.confidence; });
  return FrameStatus::Ok;
}

}  // namespace go2_victims
