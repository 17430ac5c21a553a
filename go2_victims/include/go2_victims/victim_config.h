// Every parameter of the victim node's core, read from one go2_params::ParamSource (the
// nodelet's private namespace, or config/victims.yaml in the in-process runner) and
// validated; errors name the parameter. ROS-free.
#pragma once

#include <go2_params/param_source.h>
#include <go2_victims/victim_detector.h>
#include <go2_victims/victim_tracker.h>

namespace go2_victims {

struct VictimConfig {
  DetectorConfig detector;  // parameters detector/...
  TrackerConfig tracker;    // parameters tracker/...
};

// Unset parameters keep their defaults; a wrong type or an out-of-range value throws
// std::invalid_argument("parameter '<full name>' = <value>: <reason>").
VictimConfig readVictimConfig(const go2_params::ParamSource& source);

}  // namespace go2_victims
