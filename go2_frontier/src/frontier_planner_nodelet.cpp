// go2_frontier/FrontierPlannerNodelet: owns a FrontierPlannerRos built from the
// nodelet's handles (never a default NodeHandle, so remaps apply).
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "frontier_planner_ros.h"

namespace go2_frontier {

class FrontierPlannerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    // A bad configuration throws std::runtime_error naming the parameter; log it
    // here because the nodelet loader only reports "Failed to load nodelet".
    try {
      planner_ = std::make_unique<FrontierPlannerRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<FrontierPlannerRos> planner_;
};

}  // namespace go2_frontier

PLUGINLIB_EXPORT_CLASS(go2_frontier::FrontierPlannerNodelet, nodelet::Nodelet)
