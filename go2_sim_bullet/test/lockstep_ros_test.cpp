// rostest: LockstepAckListener feeds the barrier from sim/lockstep_ack messages.
#include <gtest/gtest.h>

#include "lockstep_ros.h"

namespace go2_sim_bullet {
namespace {

TEST(LockstepRos, StepOfStamp) {
  EXPECT_EQ(lockstepStepOf(0.0, 0.002), 0u);
  EXPECT_EQ(lockstepStepOf(1.0, 0.002), 500u);
  EXPECT_EQ(lockstepStepOf(0.0049999, 0.001), 5u);  // rounding, not truncation
  EXPECT_EQ(lockstepStepOf(-1.0, 0.001), 0u);
}

TEST(LockstepRos, AcksReleaseTheBarrierAndAStalledConsumerIsNamed) {
  ros::NodeHandle nh;
  LockstepBarrier barrier(1.0);
  barrier.registerConsumer("mapper");
  barrier.registerConsumer("planner");
  LockstepAckListener listener(nh, barrier, 0.01);
  ros::Publisher pub = nh.advertise<std_msgs::Header>("sim/lockstep_ack", 10);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (pub.getNumSubscribers() == 0) {
    ASSERT_LT(ros::WallTime::now(), deadline) << "listener never connected";
    ros::WallDuration(0.01).sleep();
  }
  std_msgs::Header ack;
  ack.frame_id = "mapper";
  ack.stamp = ros::Time(0.1);  // step 10
  pub.publish(ack);
  ack.frame_id = "victims";  // not registered: ignored and counted
  pub.publish(ack);
  // Bounded wait until the mapper's ack has been applied (no fixed sleep).
  while (barrier.pending(10) != std::vector<std::string>{"planner"} ||
         listener.unknownAcks() == 0) {
    ASSERT_LT(ros::WallTime::now(), deadline) << "acks never arrived";
    ros::WallDuration(0.005).sleep();
  }
  try {
    barrier.waitFor(10);
    FAIL() << "expected LockstepTimeout";
  } catch (const LockstepTimeout& e) {
    EXPECT_EQ(e.consumers(), (std::vector<std::string>{"planner"})) << e.what();
    EXPECT_NE(std::string(e.what()).find("'planner'"), std::string::npos);
  }
  ack.frame_id = "planner";
  ack.stamp = ros::Time(0.12);  // step 12 covers step 10
  pub.publish(ack);
  EXPECT_TRUE(barrier.waitFor(10));
  EXPECT_EQ(listener.unknownAcks(), 1u);
}

}  // namespace
}  // namespace go2_sim_bullet

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_lockstep_ros");
  ros::start();
  return RUN_ALL_TESTS();
}
