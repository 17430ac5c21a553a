// Every go2_msgs message survives ROS serialization with all fields set.
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <go2_msgs/ControllerStatus.h>
#include <go2_msgs/FrontierArray.h>
#include <go2_msgs/MissionStatus.h>
#include <go2_msgs/Reset.h>
#include <go2_msgs/SaveMap.h>
#include <go2_msgs/SimStatus.h>
#include <go2_msgs/VictimArray.h>
#include <go2_msgs/VictimCueArray.h>

#include <vector>

namespace {

template <typename M>
M roundTrip(const M& in, std::vector<uint8_t>* bytes_out = nullptr) {
  const uint32_t n = ros::serialization::serializationLength(in);
  std::vector<uint8_t> buf(n);
  ros::serialization::OStream os(buf.data(), n);
  ros::serialization::serialize(os, in);
  EXPECT_EQ(os.getLength(), 0u) << "serializationLength disagrees with serialize";
  M out;
  ros::serialization::IStream is(buf.data(), n);
  ros::serialization::deserialize(is, out);
  EXPECT_EQ(is.getLength(), 0u) << "deserialize left bytes unread";
  if (bytes_out)
    *bytes_out = buf;
  return out;
}

// Serialise again and compare bytes: any field lost or mangled shows up.
template <typename M>
void expectSameBytes(const M& a, const M& b) {
  std::vector<uint8_t> ba, bb;
  roundTrip(a, &ba);
  roundTrip(b, &bb);
  EXPECT_EQ(ba, bb);
}

std_msgs::Header header(uint32_t seq) {
  std_msgs::Header h;
  h.seq = seq;
  h.stamp = ros::Time(12, 345678);
  h.frame_id = "map";
  return h;
}

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

geometry_msgs::Pose pose(double x, double y) {
  geometry_msgs::Pose p;
  p.position = point(x, y, 0.3);
  p.orientation.z = 0.38268343;
  p.orientation.w = 0.92387953;
  return p;
}

go2_msgs::VictimCue cue(uint32_t id) {
  go2_msgs::VictimCue c;
  c.header = header(id);
  c.id = id;
  c.position = point(1.5 * id, -2.0, 0.1);
  c.confidence = 0.25f * id;
  c.range_m = 3.5f;
  c.source = "colour_blob";
  return c;
}

go2_msgs::Victim victim(uint32_t id, uint8_t state) {
  go2_msgs::Victim v;
  v.id = id;
  v.state = state;
  v.position = point(4.0, 5.0 + id, 0.2);
  v.confidence = 0.9f;
  v.observation_count = 7 + id;
  v.first_seen = ros::Time(100, 5);
  v.confirmed_stamp = ros::Time(130, 99);
  v.label = "lying";
  return v;
}

go2_msgs::Frontier frontier(uint32_t id) {
  go2_msgs::Frontier f;
  f.id = id;
  f.size_cells = 3;
  f.cells = {point(1, 2, 0), point(1.1, 2, 0), point(1.2, 2, 0)};
  f.centroid = point(1.1, 2, 0);
  f.goal = pose(0.9, 1.8);
  f.info_gain = 120.0;
  f.observation_deficit = 0.7;
  f.rescue_relevance = 0.31;
  f.terrain_penalty = 0.12;
  f.travel_cost = 8.4;
  f.terrain_uncertainty = 0.2;
  f.terrain_max = 0.6;
  f.info_gain_norm = 1.0;
  f.observation_deficit_norm = 0.5;
  f.rescue_relevance_norm = 0.25;
  f.terrain_penalty_norm = 0.125;
  f.terrain_uncertainty_norm = 0.75;
  f.travel_cost_norm = 0.0625;
  f.score = 1.7;
  f.path_length_m = 8.4;
  f.blacklisted = true;
  return f;
}

}  // namespace

TEST(MsgsRoundTrip, VictimCueArray) {
  go2_msgs::VictimCueArray m;
  m.header = header(3);
  m.cues = {cue(1), cue(2)};
  const auto r = roundTrip(m);
  ASSERT_EQ(r.cues.size(), 2u);
  EXPECT_EQ(r.header.frame_id, "map");
  EXPECT_EQ(r.header.stamp, ros::Time(12, 345678));
  EXPECT_EQ(r.cues[1].id, 2u);
  EXPECT_DOUBLE_EQ(r.cues[1].position.x, 3.0);
  EXPECT_FLOAT_EQ(r.cues[1].confidence, 0.5f);
  EXPECT_FLOAT_EQ(r.cues[1].range_m, 3.5f);
  EXPECT_EQ(r.cues[1].source, "colour_blob");
  expectSameBytes(m, r);
}

TEST(MsgsRoundTrip, VictimArray) {
  go2_msgs::VictimArray m;
  m.header = header(4);
  m.victims = {victim(1, go2_msgs::Victim::TENTATIVE), victim(2, go2_msgs::Victim::CONFIRMED),
               victim(3, go2_msgs::Victim::REJECTED)};
  const auto r = roundTrip(m);
  ASSERT_EQ(r.victims.size(), 3u);
  EXPECT_EQ(r.victims[1].state, go2_msgs::Victim::CONFIRMED);
  EXPECT_EQ(r.victims[2].state, go2_msgs::Victim::REJECTED);
  EXPECT_EQ(r.victims[2].observation_count, 10u);
  EXPECT_EQ(r.victims[0].first_seen, ros::Time(100, 5));
  EXPECT_EQ(r.victims[0].confirmed_stamp, ros::Time(130, 99));
  EXPECT_FLOAT_EQ(r.victims[0].confidence, 0.9f);
  EXPECT_DOUBLE_EQ(r.victims[2].position.y, 8.0);
  EXPECT_EQ(r.victims[0].label, "lying");
  expectSameBytes(m, r);
}

TEST(MsgsRoundTrip, FrontierArray) {
  go2_msgs::FrontierArray m;
  m.header = header(5);
  m.method = "go2_frontier/SituationAwareScorer";
  m.selected_id = 7;
  m.exploration_finished = true;
  m.frontiers = {frontier(7), frontier(9)};
  m.goal_switch_reason = "better_score";
  m.plan_stamp = ros::Time(12, 345);
  m.mission_state = "exploring";
  m.unreachable_frontiers = 2;
  const auto r = roundTrip(m);
  EXPECT_EQ(r.goal_switch_reason, "better_score");
  EXPECT_EQ(r.plan_stamp, ros::Time(12, 345));
  EXPECT_EQ(r.mission_state, "exploring");
  EXPECT_EQ(r.unreachable_frontiers, 2u);
  EXPECT_EQ(r.method, m.method);
  EXPECT_EQ(r.selected_id, 7);
  EXPECT_TRUE(r.exploration_finished);
  ASSERT_EQ(r.frontiers.size(), 2u);
  const auto& f = r.frontiers[1];
  EXPECT_EQ(f.id, 9u);
  EXPECT_EQ(f.size_cells, 3u);
  ASSERT_EQ(f.cells.size(), 3u);
  EXPECT_DOUBLE_EQ(f.cells[2].x, 1.2);
  EXPECT_DOUBLE_EQ(f.centroid.x, 1.1);
  EXPECT_DOUBLE_EQ(f.goal.orientation.w, 0.92387953);
  EXPECT_DOUBLE_EQ(f.info_gain, 120.0);
  EXPECT_DOUBLE_EQ(f.observation_deficit, 0.7);
  EXPECT_DOUBLE_EQ(f.rescue_relevance, 0.31);
  EXPECT_DOUBLE_EQ(f.terrain_penalty, 0.12);
  EXPECT_DOUBLE_EQ(f.travel_cost, 8.4);
  EXPECT_DOUBLE_EQ(f.terrain_uncertainty, 0.2);
  EXPECT_DOUBLE_EQ(f.terrain_max, 0.6);
  EXPECT_DOUBLE_EQ(f.info_gain_norm, 1.0);
  EXPECT_DOUBLE_EQ(f.observation_deficit_norm, 0.5);
  EXPECT_DOUBLE_EQ(f.rescue_relevance_norm, 0.25);
  EXPECT_DOUBLE_EQ(f.terrain_penalty_norm, 0.125);
  EXPECT_DOUBLE_EQ(f.terrain_uncertainty_norm, 0.75);
  EXPECT_DOUBLE_EQ(f.travel_cost_norm, 0.0625);
  EXPECT_DOUBLE_EQ(f.score, 1.7);
  EXPECT_DOUBLE_EQ(f.path_length_m, 8.4);
  EXPECT_TRUE(f.blacklisted);
  expectSameBytes(m, r);
}

TEST(MsgsRoundTrip, ControllerStatusPlanStampIsThePlanId) {
  go2_msgs::ControllerStatus m;
  m.state = go2_msgs::ControllerStatus::RECOVERING;
  m.plan_stamp = ros::Time(301, 1);  // a plan made 1 ns after another at 301 s
  const auto r = roundTrip(m);
  EXPECT_EQ(r.state, 5u);
  EXPECT_EQ(r.plan_stamp.toNSec(), 301000000001ull);
  expectSameBytes(m, r);
}

TEST(MsgsRoundTrip, ControllerStatus) {
  go2_msgs::ControllerStatus m;
  m.header = header(6);
  m.state = go2_msgs::ControllerStatus::ABORTED;
  EXPECT_EQ(go2_msgs::ControllerStatus::RECOVERING, 5);
  m.plan_seq = 42;
  m.plan_stamp = ros::Time(12, 345678901);
  m.goal = pose(3, 4);
  m.distance_to_goal_m = 2.5;
  m.path_length_m = 17.25;
  m.message = "blocked by obstacle";
  const auto r = roundTrip(m);
  EXPECT_EQ(r.state, go2_msgs::ControllerStatus::ABORTED);
  EXPECT_EQ(r.plan_seq, 42u);
  EXPECT_EQ(r.plan_stamp, ros::Time(12, 345678901));
  EXPECT_DOUBLE_EQ(r.goal.position.y, 4.0);
  EXPECT_DOUBLE_EQ(r.distance_to_goal_m, 2.5);
  EXPECT_DOUBLE_EQ(r.path_length_m, 17.25);
  EXPECT_EQ(r.message, "blocked by obstacle");
  expectSameBytes(m, r);
}

TEST(MsgsRoundTrip, MissionStatus) {
  go2_msgs::MissionStatus m;
  m.header = header(7);
  m.state = go2_msgs::MissionStatus::COMPLETED;
  m.elapsed_s = 412.5;
  m.budget_s = 1000.0;
  m.victims_confirmed = 2;
  m.victims_total = 2;
  m.first_victim_time_s = 133.25;
  m.path_length_m = 71.5;
  m.method = "sa";
  m.scenario = "s2";
  m.seed = 17;
  m.message = "all victims confirmed";
  const auto r = roundTrip(m);
  EXPECT_EQ(r.state, go2_msgs::MissionStatus::COMPLETED);
  EXPECT_DOUBLE_EQ(r.elapsed_s, 412.5);
  EXPECT_DOUBLE_EQ(r.budget_s, 1000.0);
  EXPECT_EQ(r.victims_confirmed, 2u);
  EXPECT_EQ(r.victims_total, 2u);
  EXPECT_DOUBLE_EQ(r.first_victim_time_s, 133.25);
  EXPECT_DOUBLE_EQ(r.path_length_m, 71.5);
  EXPECT_EQ(r.method, "sa");
  EXPECT_EQ(r.scenario, "s2");
  EXPECT_EQ(r.seed, 17u);
  EXPECT_EQ(r.message, "all victims confirmed");
  expectSameBytes(m, r);
}

TEST(MsgsRoundTrip, SimStatus) {
  go2_msgs::SimStatus m;
  m.header = header(8);
  m.state = go2_msgs::SimStatus::FALLEN;
  m.fall_count = 3;
  m.collision_count = 7;
  m.sim_time_s = 99.5;
  m.real_time_factor = 51.0;
  m.message = "trunk tilt 52 deg";
  const auto r = roundTrip(m);
  EXPECT_EQ(r.state, go2_msgs::SimStatus::FALLEN);
  EXPECT_EQ(r.fall_count, 3u);
  EXPECT_EQ(r.collision_count, 7u);
  EXPECT_DOUBLE_EQ(r.sim_time_s, 99.5);
  EXPECT_DOUBLE_EQ(r.real_time_factor, 51.0);
  EXPECT_EQ(r.message, "trunk tilt 52 deg");
  expectSameBytes(m, r);
}

TEST(MsgsRoundTrip, Services) {
  go2_msgs::Reset::Request rq;
  rq.seed = 1234;
  EXPECT_EQ(roundTrip(rq).seed, 1234u);
  go2_msgs::Reset::Response rs;
  rs.success = true;
  rs.message = "reset";
  const auto rr = roundTrip(rs);
  EXPECT_TRUE(rr.success);
  EXPECT_EQ(rr.message, "reset");

  go2_msgs::SaveMap::Request sq;
  sq.filename = "/tmp/map.bt";
  EXPECT_EQ(roundTrip(sq).filename, "/tmp/map.bt");
  go2_msgs::SaveMap::Response ss;
  ss.success = false;
  ss.message = "cannot write";
  const auto sr = roundTrip(ss);
  EXPECT_FALSE(sr.success);
  EXPECT_EQ(sr.message, "cannot write");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
