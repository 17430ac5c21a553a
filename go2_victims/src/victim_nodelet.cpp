// go2_victims/VictimNodelet: the VictimNode inside a nodelet manager.
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "victim_node.h"

namespace go2_victims {

class VictimNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      node_ = std::make_unique<VictimNode>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<VictimNode> node_;
};

}  // namespace go2_victims

PLUGINLIB_EXPORT_CLASS(go2_victims::VictimNodelet, nodelet::Nodelet)
