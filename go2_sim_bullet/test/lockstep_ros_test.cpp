// rostest: LockstepAckListener feeds the barrier from sim/lockstep_ack messages.
#include <gtest/gtest.h>

#include "lockstep_ros.h"

#include <go2_msgs/LockstepWatermark.h>

#include <map>
#include <mutex>
#include <vector>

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
  ros::Publisher pub = nh.advertise<go2_msgs::LockstepAck>("sim/lockstep_ack", 10);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (pub.getNumSubscribers() == 0) {
    ASSERT_LT(ros::WallTime::now(), deadline) << "listener never connected";
    ros::WallDuration(0.01).sleep();
  }
  go2_msgs::LockstepAck ack;
  ack.header.frame_id = "mapper";
  ack.header.stamp = ros::Time(0.1);  // step 10
  pub.publish(ack);
  ack.header.frame_id = "victims";  // not registered: ignored and counted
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
  ack.header.frame_id = "planner";
  ack.header.stamp = ros::Time(0.12);  // step 12 covers step 10
  pub.publish(ack);
  EXPECT_TRUE(barrier.waitFor(10));
  EXPECT_EQ(listener.unknownAcks(), 1u);
}

TEST(LockstepRos, WatermarkAnnouncesOnlyOutputsAcknowledgedBeforeTheFreeze) {
  ros::NodeHandle nh("watermark_test");
  LockstepBarrier barrier(1.0);
  barrier.registerConsumer("planner");
  LockstepAckListener listener(nh, barrier, 0.02);
  ros::Publisher pub = nh.advertise<go2_msgs::LockstepAck>("sim/lockstep_ack", 10);
  std::vector<go2_msgs::LockstepWatermark> got;
  std::mutex got_mutex;
  ros::Subscriber sub = nh.subscribe<go2_msgs::LockstepWatermark>(
      "sim/lockstep_watermark", 10, [&](const go2_msgs::LockstepWatermark::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(got_mutex);
        got.push_back(*m);
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0) {
    ASSERT_LT(ros::WallTime::now(), deadline) << "never connected";
    ros::WallDuration(0.01).sleep();
  }
  go2_msgs::LockstepAck ack;
  ack.header.frame_id = "planner";
  ack.header.stamp = ros::Time(0.0);
  go2_msgs::TopicStamp plan;
  plan.topic = "/plan";
  plan.stamp = ros::Time(0.0);
  ack.outputs.push_back(plan);
  pub.publish(ack);
  ASSERT_TRUE(barrier.waitFor(0));
  listener.freeze();
  listener.acknowledgedOutputs({"/controller/status"}, ros::Time(0.0));  // after the freeze
  listener.publishWatermark(1, ros::Time(0.02), {{"/odom", ros::Time(0.02)}});
  while (true) {
    {
      std::lock_guard<std::mutex> lock(got_mutex);
      if (!got.empty())
        break;
    }
    ASSERT_LT(ros::WallTime::now(), deadline) << "no watermark";
    ros::WallDuration(0.005).sleep();
  }
  std::lock_guard<std::mutex> lock(got_mutex);
  const go2_msgs::LockstepWatermark& w = got.front();
  EXPECT_EQ(w.step, 1u);
  EXPECT_EQ(w.header.stamp, ros::Time(0.02));
  std::map<std::string, ros::Time> topics;
  for (const auto& t : w.topics)
    topics[t.topic] = t.stamp;
  EXPECT_EQ(topics.count("/plan"), 1u);
  EXPECT_EQ(topics.count("/odom"), 1u);
  EXPECT_EQ(topics.count("/controller/status"), 0u) << "acknowledged after the freeze";
}

}  // namespace
}  // namespace go2_sim_bullet

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_lockstep_ros");
  ros::start();
  return RUN_ALL_TESTS();
}
