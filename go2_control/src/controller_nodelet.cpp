// go2_control/ControllerNodelet: owns a ControllerRos built from the nodelet's handles
// (never a default NodeHandle, so remaps apply).
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "controller_ros.h"

namespace go2_control {

class ControllerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    // A bad parameter throws std::invalid_argument naming it; log it here because the
    // nodelet loader only reports "Failed to load nodelet".
    try {
      controller_ = std::make_unique<ControllerRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<ControllerRos> controller_;
};

}  // namespace go2_control

PLUGINLIB_EXPORT_CLASS(go2_control::ControllerNodelet, nodelet::Nodelet)
