// One victim cue: an orange (clothing-coloured) blob found by the VictimDetector in a
// camera frame, located in the map, with its evidence and its confidence s_v. ROS-free.
#pragma once

#include <Eigen/Core>

namespace go2_victims {

struct Cue {
  double stamp_s = 0.0;                                  // image stamp (sim time)
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // estimated body centre in map
  Eigen::Vector3d surface_m = Eigen::Vector3d::Zero();   // median visible surface point, map
  double range_m = 0.0;                                  // camera to the median surface point [m]
  double confidence = 0.0;            // s_v in [0, 1]: area, range, valid depth, head evidence
  int area_px = 0;                    // pixels of the blob
  double valid_depth_fraction = 0.0;  // blob pixels with a finite depth
  bool head_seen = false;             // a head-coloured region touches the blob at a similar depth
  int head_area_px = 0;               // head-coloured pixels touching the blob
  bool truncated = false;             // the blob touches the image border (partly out of view)
  int u_min = 0, v_min = 0, u_max = 0, v_max = 0;  // bounding box [px], inclusive
};

}  // namespace go2_victims
