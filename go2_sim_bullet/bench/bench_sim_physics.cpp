// placeholder, replaced below
#include "go2_sim_bullet/simulator.h"
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
using namespace go2_sim_bullet;
int main(int argc, char** argv) {
  RobotModel m = RobotModel::fromUrdfFile(argv[1]);
  World w;
  SimulatorConfig c;
  Simulator sim(m, w, c);
  double vx = argc > 2 ? atof(argv[2]) : 0.0;
  double wz = argc > 3 ? atof(argv[3]) : 0.0;
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) {
    if (i == 20) sim.setCmdVel(vx, 0, wz);
    sim.stepFor(0.05);
    auto p = sim.basePose();
    const auto& R = p.linear(); Eigen::Vector3d rpy(std::atan2(R(1,0),R(0,0)), -std::asin(R(2,0)), std::atan2(R(2,1),R(2,2)));
    Eigen::Vector3d v = sim.baseLinearVelocity();
    if (i % 5 == 0) printf("t=%.2f x=%.3f y=%.3f z=%.3f yaw=%.2f pitch=%.3f roll=%.3f vx=%.3f vy=%.3f st=%s\n", sim.timeS(), p.translation().x(), p.translation().y(), p.translation().z(), rpy[0], rpy[1], rpy[2], v.x(), v.y(), toString(sim.state()));
  }
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printf("us/step %.1f rtf %.1f falls %u\n", wall / sim.stepCount() * 1e6, sim.timeS() / wall, sim.fallCount());
}
