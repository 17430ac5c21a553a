// go2_rescue/SupervisorNodelet: the mission supervisor in the mission's nodelet manager.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "supervisor_ros.h"

namespace go2_rescue {

class SupervisorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    supervisor_ = std::make_unique<SupervisorRos>(getNodeHandle(), getPrivateNodeHandle());
  }
  std::unique_ptr<SupervisorRos> supervisor_;
};

}  // namespace go2_rescue

PLUGINLIB_EXPORT_CLASS(go2_rescue::SupervisorNodelet, nodelet::Nodelet)
