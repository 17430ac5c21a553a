// SensorSuite scheduling in sim time, faults, determinism; parameter reading.
#include <go2_sim_bullet/sensor_suite.h>
#include <go2_sim_bullet/sensor_suite_params.h>
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "sensor_test_worlds.h"

namespace go2_sim_bullet {
namespace {

class MapSource : public go2_params::ParamSource {
 public:
  std::map<std::string, double> d;
  std::map<std::string, int> i;
  std::map<std::string, bool> b;
  std::map<std::string, std::string> s;
  template <typename M, typename T>
  bool find(const M& m, const std::string& name, T& value) const {
    auto it = m.find(name);
    if (it == m.end()) {
      if (d.count(name) + i.count(name) + b.count(name) + s.count(name)) {
        throw std::invalid_argument("parameter '" + name + "' has the wrong type");
      }
      return false;
    }
    value = it->second;
    return true;
  }
  bool getDouble(const std::string& n, double& v) const override {
    if (i.count(n)) {  // like ROS: an int is a valid double
      v = i.at(n);
      return true;
    }
    return find(d, n, v);
  }
  bool getInt(const std::string& n, int& v) const override { return find(i, n, v); }
  bool getBool(const std::string& n, bool& v) const override { return find(b, n, v); }
  bool getString(const std::string& n, std::string& v) const override { return find(s, n, v); }
  bool getDoubleList(const std::string&, std::vector<double>&) const override { return false; }
  bool has(const std::string& n) const override {
    return d.count(n) + i.count(n) + b.count(n) + s.count(n) > 0;
  }
  std::vector<std::string> keys(const std::string&) const override { return {}; }
  std::string fullName(const std::string& n) const override { return n; }
};

TEST(SensorSuiteParams, DefaultsOverridesAndSeed) {
  MapSource src;
  SensorSuiteConfig c = readSensorSuiteConfig(src);
  EXPECT_EQ(c.lidar.rings, 16);
  EXPECT_EQ(c.camera.width, 320);
  EXPECT_EQ(c.ray.backend, RayBackend::Embree);
  EXPECT_FALSE(c.odom_drift.enabled);
  EXPECT_EQ(c.lidar_faults.dropout_probability, 0.0);
  src.s["ray_backend"] = "bullet";
  src.s["lidar/pattern"] = "hemispherical";
  src.i["lidar/hemi_points_per_scan"] = 500;
  src.i["camera/width"] = 160;
  src.i["camera/max_depth_m"] = 8;  // int accepted for a double
  src.d["faults/camera/dropout_probability"] = 0.25;
  src.b["odom_drift/enabled"] = true;
  src.i["seed"] = 3;
  c = readSensorSuiteConfig(src);
  EXPECT_EQ(c.ray.backend, RayBackend::Bullet);
  EXPECT_EQ(c.lidar.pattern, LidarPattern::Hemispherical);
  EXPECT_EQ(c.lidar.hemi_points_per_scan, 500);
  EXPECT_EQ(c.camera.width, 160);
  EXPECT_EQ(c.camera.max_depth_m, 8.0);
  EXPECT_EQ(c.camera_faults.dropout_probability, 0.25);
  EXPECT_TRUE(c.odom_drift.enabled);
  EXPECT_EQ(c.lidar.seed, 3001u);
  EXPECT_EQ(c.imu_faults.seed, 3006u);
}

TEST(SensorSuiteParams, BadValuesNameTheParameter) {
  auto expectNaming = [](const MapSource& src, const std::string& name) {
    try {
      readSensorSuiteConfig(src);
      ADD_FAILURE() << "no exception for " << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  };
  MapSource a;
  a.i["lidar/rings"] = 0;
  expectNaming(a, "lidar/rings");
  MapSource b;
  b.d["faults/imu/dropout_probability"] = 2.0;
  expectNaming(b, "faults/imu/dropout_probability");
  MapSource c;
  c.s["embree_mode"] = "packet4";
  expectNaming(c, "embree_mode");
  MapSource isa;
  isa.s["embree_isa"] = "avx3";
  expectNaming(isa, "embree_isa");
  MapSource d;
  d.s["camera/width"] = "wide";
  expectNaming(d, "camera/width");
  MapSource e;
  e.d["camera/ambient"] = -1;
  expectNaming(e, "camera/ambient");
}

SensorInputs inputsAt(double t) {
  SensorInputs in;
  in.sim_time_s = t;
  in.T_map_lidar.translation() = Eigen::Vector3d(0, 0, 0.45);
  in.T_map_camera_optical.translation() = Eigen::Vector3d(0, 0, 0.35);
  in.T_map_camera_optical.linear() = CameraModel::linkToOptical();
  return in;
}

TEST(SensorSuite, RatesInSimTime) {
  SensorSuiteConfig cfg;
  cfg.camera.width = 64;
  cfg.camera.height = 48;
  SensorSuite suite(test::boxRoom(), cfg);
  SensorOutputs out;
  std::vector<double> lidar_stamps;
  int camera = 0, imu = 0;
  for (int k = 0; k <= 1000; ++k) {  // (0, 1] s at 1 kHz: sample n >= 1 is due at n / rate
    suite.step(inputsAt(0.001 * k), out);
    if (out.lidar_ready)
      lidar_stamps.push_back(out.lidar_stamp_s);
    camera += out.camera_ready;
    imu += out.imu_ready;
    if (out.imu_ready) {
      EXPECT_NEAR(out.imu.linear_acceleration_mps2.z(), 9.81, 0.2);
    }
  }
  ASSERT_EQ(lidar_stamps.size(), 10u);
  for (int n = 0; n < 10; ++n)
    EXPECT_DOUBLE_EQ(lidar_stamps[n], 0.1 * (n + 1));  // none at t = 0 (sensor_suite.h)
  EXPECT_EQ(camera, 9);  // stamps 0.1 ... 0.9 (1.0 is delivered camera_latency_s after 1 s)
  EXPECT_EQ(imu, 200);
  EXPECT_EQ(out.scan.points.size(), 5760u);
  // A coarse step yields the latest due sample only, never a burst.
  suite.step(inputsAt(2.0), out);
  EXPECT_TRUE(out.lidar_ready);
  EXPECT_DOUBLE_EQ(out.lidar_stamp_s, 2.0);
  suite.step(inputsAt(2.0), out);
  EXPECT_FALSE(out.lidar_ready);
  suite.step(inputsAt(2.1), out);
  EXPECT_TRUE(out.lidar_ready);
}

TEST(SensorSuite, FaultsAndDisabledSensors) {
  SensorSuiteConfig cfg;
  cfg.camera_enabled = false;
  cfg.lidar_faults.stall_start_s = 0.3;
  cfg.lidar_faults.stall_duration_s = 0.2;  // withholds 0.3 and 0.4
  cfg.imu_faults.dropout_probability = 1.0;
  SensorSuite suite(test::boxRoom(), cfg);
  SensorOutputs out;
  std::vector<double> stamps;
  for (int k = 0; k <= 1000; ++k) {
    suite.step(inputsAt(0.001 * k), out);
    EXPECT_FALSE(out.camera_ready);
    EXPECT_FALSE(out.imu_ready);
    if (out.lidar_ready)
      stamps.push_back(out.lidar_stamp_s);
  }
  EXPECT_EQ(stamps, (std::vector<double>{0.1, 0.2, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0}));
  EXPECT_EQ(suite.lidarFaults().stalled(), 2u);
  EXPECT_EQ(suite.imuFaults().dropped(), 200u);
}

TEST(SensorSuite, IdenticalRunsGiveIdenticalOutputs) {
  SensorSuiteConfig cfg;
  cfg.camera.width = 32;
  cfg.camera.height = 24;
  cfg.lidar_faults.dropout_probability = 0.3;
  SensorSuite a(test::boxRoom(), cfg), b(test::boxRoom(), cfg);
  SensorOutputs oa, ob;
  int delivered = 0;
  for (int k = 0; k < 2000; ++k) {
    SensorInputs in = inputsAt(0.001 * k);
    in.T_map_lidar.translation().x() = 0.001 * k;
    a.step(in, oa);
    b.step(in, ob);
    ASSERT_EQ(oa.lidar_ready, ob.lidar_ready);
    if (oa.lidar_ready) {
      ++delivered;
      ASSERT_EQ(oa.scan.points.size(), ob.scan.points.size());
      for (std::size_t i = 0; i < oa.scan.points.size(); i += 97) {
        ASSERT_EQ(oa.scan.points[i].x, ob.scan.points[i].x);
      }
    }
    if (oa.imu_ready) {
      ASSERT_EQ(oa.imu.angular_velocity_radps, ob.imu.angular_velocity_radps);
    }
  }
  EXPECT_GT(delivered, 5);
  EXPECT_LT(delivered, 20);
}

TEST(SensorSuite, CameraLatencyAndAsyncRenderAreDeterministic) {
  SensorSuiteConfig cfg;
  cfg.camera.width = 80;
  cfg.camera.height = 60;
  cfg.lidar_enabled = false;
  cfg.camera_async = false;  // the immediate, synchronous reference
  cfg.camera_latency_s = 0.0;
  SensorSuiteConfig late = cfg;
  late.camera_latency_s = 0.05;
  SensorSuiteConfig async = late;
  async.camera_async = true;
  World w = test::boxRoom();
  SensorSuite now(w, cfg), delayed(w, late), threaded(w, async);
  SensorOutputs o0, o1, o2;
  std::vector<CameraFrame> f0;
  std::vector<double> t1, t2;
  int matched = 0;
  for (int k = 0; k <= 1100; ++k) {
    SensorInputs in = inputsAt(0.001 * k);
    in.T_map_camera_optical.translation().x() = 0.002 * k;  // moving camera
    now.step(in, o0);
    delayed.step(in, o1);
    threaded.step(in, o2);
    if (o0.camera_ready)
      f0.push_back(o0.frame);
    ASSERT_EQ(o1.camera_ready, o2.camera_ready) << k;
    if (o1.camera_ready) {
      t1.push_back(0.001 * k);
      EXPECT_NEAR(0.001 * k - o1.camera_stamp_s, 0.05, 1e-9);  // delivered 50 ms later
      EXPECT_EQ(o1.camera_stamp_s, o2.camera_stamp_s);
      EXPECT_EQ(o1.frame.rgb, o2.frame.rgb);
      EXPECT_EQ(o1.frame.depth_m, o2.frame.depth_m);
      const std::size_t n = t1.size() - 1;  // same content as the immediate render
      ASSERT_LT(n, f0.size());
      EXPECT_EQ(o1.frame.rgb, f0[n].rgb);
      ++matched;
    }
  }
  EXPECT_EQ(f0.size(), 11u);   // 0.1 ... 1.1
  EXPECT_EQ(matched, 10);      // 0.15 ... 1.05: all but the last delivered within the run
  cfg.camera_latency_s = 0.2;  // >= one period (0.1 s)
  EXPECT_THROW(SensorSuite(w, cfg), std::invalid_argument);
}

}  // namespace
}  // namespace go2_sim_bullet
