#pragma once
// The worlds of the gtests, all go2_sim_bullet scenarios scanned with the simulator's
// own lidar (go2_mapping_bench::SimLidar / recordS2 in bench/s2_recording.h): the real
// S2 (go2_rescue/scenarios/s2.yaml, found through the package path) for building-sized
// input, and test/box_room.yaml where a test needs a geometry it can reason about.
#include <string>

#include <go2_sim_bullet/scenario.h>
#include <go2_sim_bullet/scenario_loader.h>

namespace go2_mapping_test {

// test/box_room.yaml: a closed room, inner wall faces at x = 0, x = 6, y = 0, y = 4,
// walls 0.2 m thick and 2 m high, floor z = 0.
inline go2_sim_bullet::Scenario loadBoxRoom() {
  return go2_sim_bullet::ScenarioLoader::loadFile(GO2_MAPPING_TEST_DIR "/box_room.yaml");
}

// Height of the level lidar in the box-room tests [m]: between the floor and the wall
// tops, as in the tests' earlier analytic room (the Go2's lidar_link is at 0.41 m).
constexpr double kRoomLidarHeightM = 0.45;

}  // namespace go2_mapping_test
