// Extension point of the simulator loop: objects called after every physics step with
// the (read-only) simulator, e.g. sensor publishers that render at their own rates from
// sim.timeS() and linkPose("lidar_link"). Called on the simulation thread; a hook may block
// (lockstep with consumers) and the simulation waits. ROS-free interface.
#pragma once

namespace go2_sim_bullet {

class Simulator;

class SimStepHook {
 public:
  virtual ~SimStepHook() = default;
  virtual void afterStep(const Simulator& sim) = 0;
};

}  // namespace go2_sim_bullet
