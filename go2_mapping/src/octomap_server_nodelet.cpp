// go2_mapping/OctomapServerNodelet: the OctomapServer inside a nodelet manager.
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "octomap_server.h"

namespace go2_mapping {

class OctomapServerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      server_ = std::make_unique<OctomapServer>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<OctomapServer> server_;
};

}  // namespace go2_mapping

PLUGINLIB_EXPORT_CLASS(go2_mapping::OctomapServerNodelet, nodelet::Nodelet)
