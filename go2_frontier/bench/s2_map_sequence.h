// A recorded sequence of S2 projected maps (test/data/s2_map_sequence.bin,
// written by test/record_s2_map_sequence.cpp from the real simulator's lidar
// and go2_mapping's OccupancyMapper along a walk through S2's pinch points).
// Format (little endian): "G2S2MAPS", uint32 version 1, uint32 count; per map:
// uint32 scan index, float64 robot x, y [m], int32 width, height, float64
// resolution, origin x, y [m], uint32 runs, runs of (int8 value, uint16 length).
#pragma once

#include <go2_frontier/occupancy_grid.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace go2_frontier_test {

struct RecordedMap {
  int scan = 0;
  Eigen::Vector2d robot_m = Eigen::Vector2d::Zero();
  go2_frontier::OccupancyGrid map;
};

template <typename T>
void writePod(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <typename T>
T readPod(std::istream& in) {
  T v{};
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) {
    throw std::runtime_error("s2_map_sequence: truncated file");
  }
  return v;
}

inline void writeMapSequence(const std::string& path, const std::vector<RecordedMap>& maps) {
  std::ofstream out(path, std::ios::binary);
  out.write("G2S2MAPS", 8);
  writePod<uint32_t>(out, 1);
  writePod<uint32_t>(out, static_cast<uint32_t>(maps.size()));
  for (const RecordedMap& r : maps) {
    writePod<uint32_t>(out, static_cast<uint32_t>(r.scan));
    writePod<double>(out, r.robot_m.x());
    writePod<double>(out, r.robot_m.y());
    writePod<int32_t>(out, r.map.width());
    writePod<int32_t>(out, r.map.height());
    writePod<double>(out, r.map.resolution_m());
    writePod<double>(out, r.map.origin_m().x());
    writePod<double>(out, r.map.origin_m().y());
    std::vector<std::pair<int8_t, uint16_t>> runs;
    for (int8_t v : r.map.data()) {
      if (runs.empty() || runs.back().first != v || runs.back().second == 65535) {
        runs.emplace_back(v, 0);
      }
      ++runs.back().second;
    }
    writePod<uint32_t>(out, static_cast<uint32_t>(runs.size()));
    for (const auto& run : runs) {
      writePod<int8_t>(out, run.first);
      writePod<uint16_t>(out, run.second);
    }
  }
  if (!out) {
    throw std::runtime_error("s2_map_sequence: cannot write " + path);
  }
}

inline std::vector<RecordedMap> readMapSequence(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("s2_map_sequence: cannot open " + path);
  }
  char magic[8];
  in.read(magic, 8);
  if (!in || std::memcmp(magic, "G2S2MAPS", 8) != 0 || readPod<uint32_t>(in) != 1) {
    throw std::runtime_error("s2_map_sequence: " + path + " is not a version 1 map sequence");
  }
  std::vector<RecordedMap> maps(readPod<uint32_t>(in));
  for (RecordedMap& r : maps) {
    r.scan = static_cast<int>(readPod<uint32_t>(in));
    r.robot_m.x() = readPod<double>(in);
    r.robot_m.y() = readPod<double>(in);
    const int w = readPod<int32_t>(in);
    const int h = readPod<int32_t>(in);
    const double res = readPod<double>(in);
    const double ox = readPod<double>(in);
    const double oy = readPod<double>(in);
    std::vector<int8_t> data;
    data.reserve(static_cast<size_t>(w) * static_cast<size_t>(h));
    const uint32_t n = readPod<uint32_t>(in);
    for (uint32_t k = 0; k < n; ++k) {
      const int8_t v = readPod<int8_t>(in);
      data.insert(data.end(), readPod<uint16_t>(in), v);
    }
    if (data.size() != static_cast<size_t>(w) * static_cast<size_t>(h)) {
      throw std::runtime_error("s2_map_sequence: run lengths do not match the map size");
    }
    r.map = go2_frontier::OccupancyGrid(w, h, res, Eigen::Vector2d(ox, oy), std::move(data));
  }
  return maps;
}

}  // namespace go2_frontier_test
