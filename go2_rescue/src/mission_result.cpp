#include <go2_rescue/mission_result.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#ifndef GO2_RESCUE_SOURCE_DIR
#define GO2_RESCUE_SOURCE_DIR ""
#endif

namespace go2_rescue {
namespace {

using Json = nlohmann::ordered_json;

Json optionalNumber(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

std::uint32_t rotl(std::uint32_t x, int n) {
  return (x << n) | (x >> (32 - n));
}

}  // namespace

std::string resultJson(const MissionInfo& info, const MissionMetrics& m, double wall_time_s) {
  Json j;
  j["schema"] = "go2_rescue/mission_result/1";
  j["complete"] = true;
  j["scenario"] = info.scenario;
  j["scenario_file"] = info.scenario_file;
  j["scenario_sha1"] = info.scenario_sha1;
  j["method"] = info.method;
  j["scorer"] = info.scorer;
  j["seed"] = info.seed;
  j["spawn_seed"] = info.spawn_seed;
  j["start_pose"] = {{"x", info.start_x_m}, {"y", info.start_y_m}, {"yaw", info.start_yaw_rad}};
  j["runner"] = info.runner;
  j["outcome"] = toString(m.outcome);
  j["reason"] = m.reason;
  j["budget_s"] = info.budget_s;
  j["victims_total"] = m.victims_total;
  j["victims_confirmed"] = m.victims_confirmed;
  j["false_confirmations"] = m.false_confirmations;
  j["first_victim_time_s"] = optionalNumber(m.first_victim_time_s);
  j["mission_time_s"] = m.mission_time_s;
  j["path_length_m"] = m.path_length_m;
  j["falls"] = m.falls;
  j["collisions"] = m.collisions;
  j["recoveries"] = m.recoveries;
  j["aborted_goals"] = m.aborted_goals;
  j["frontier_decisions"] = m.frontier_decisions;
  j["goal_switches"] = m.goal_switches;
  j["flip_flops"] = m.flip_flops;
  j["standstill_s"] = m.standstill_s;
  j["standstill_active_s"] = m.standstill_active_s;
  j["stalled_s"] = m.stalled_s;
  j["trajectory"] = m.trajectory;
  Json conf = Json::array();
  for (const Confirmation& c : m.confirmations) {
    conf.push_back({{"t", c.t_s},
                    {"track_id", c.track_id},
                    {"x", c.x_m},
                    {"y", c.y_m},
                    {"victim", c.victim ? Json(*c.victim) : Json(nullptr)}});
  }
  j["confirmations"] = conf;
  j["curves"] = {{"t", m.curves.t_s},
                 {"explored_m2", m.curves.explored_m2},
                 {"covered_m2", m.curves.covered_m2},
                 {"path_m", m.curves.path_m},
                 {"victims", m.curves.victims}};
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = wall_time_s;
  j["sim_mode"] = {{"lockstep", info.sim_mode.lockstep},
                   {"rtf", info.sim_mode.rtf},
                   {"rigid_base", info.sim_mode.rigid_base},
                   {"faults", info.sim_mode.faults},
                   {"odom_drift", info.sim_mode.odom_drift}};
  j["study_valid"] = info.sim_mode.studyValid();
  j["version"] = info.version;
  j["host"] = {{"cpu", hostCpuModel()}, {"simd", hostSimdLevel()}};
  Json weights = Json::object();
  for (const auto& kv : info.scorer_weights)
    weights[kv.first] = kv.second;
  j["params"] = {{"weights", weights}, {"overrides", info.overrides}};
  if (!info.bundle_dir.empty())
    j["bundle"] = {{"dir", info.bundle_dir}, {"files", info.bundle_files}};
  return j.dump(1) + "\n";
}

void writeResultJson(const std::string& path, const MissionInfo& info,
                     const MissionMetrics& metrics, double wall_time_s) {
  const std::string text = resultJson(info, metrics, wall_time_s);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write result file " + tmp + ": " + std::strerror(errno));
  std::size_t done = 0;
  bool ok = true;
  while (ok && done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    ok = n > 0;
    if (ok)
      done += std::size_t(n);
  }
  int err = ok ? 0 : errno;
  if (ok && ::fsync(fd) != 0) {
    ok = false;
    err = errno;
  }
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write result file " + path + ": " + std::strerror(err));
  }
}

std::string sha1Hex(const std::string& bytes) {
  std::uint32_t h[5] = {0x67452301u, 0xEFCDAB89u, 0x98BADCFEu, 0x10325476u, 0xC3D2E1F0u};
  std::string msg = bytes;
  const std::uint64_t bit_len = std::uint64_t(bytes.size()) * 8u;
  msg.push_back(char(0x80));
  while (msg.size() % 64 != 56)
    msg.push_back('\0');
  for (int i = 7; i >= 0; --i)
    msg.push_back(char((bit_len >> (8 * i)) & 0xffu));
  std::array<std::uint32_t, 80> w{};
  for (std::size_t off = 0; off < msg.size(); off += 64) {
    for (int i = 0; i < 16; ++i) {
      const auto* p = reinterpret_cast<const unsigned char*>(msg.data() + off + 4 * i);
      w[i] = (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) |
             (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
    }
    for (int i = 16; i < 80; ++i)
      w[i] = rotl(w[i - 3] ^ w[i - 8] ^ w[i - 14] ^ w[i - 16], 1);
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4];
    for (int i = 0; i < 80; ++i) {
      std::uint32_t f, k;
      if (i < 20) {
        f = (b & c) | (~b & d);
        k = 0x5A827999u;
      } else if (i < 40) {
        f = b ^ c ^ d;
        k = 0x6ED9EBA1u;
      } else if (i < 60) {
        f = (b & c) | (b & d) | (c & d);
        k = 0x8F1BBCDCu;
      } else {
        f = b ^ c ^ d;
        k = 0xCA62C1D6u;
      }
      const std::uint32_t t = rotl(a, 5) + f + e + k + w[i];
      e = d;
      d = c;
      c = rotl(b, 30);
      b = a;
      a = t;
    }
    h[0] += a;
    h[1] += b;
    h[2] += c;
    h[3] += d;
    h[4] += e;
  }
  char out[41];
  for (int i = 0; i < 5; ++i)
    std::snprintf(out + 8 * i, 9, "%08x", h[i]);
  return std::string(out, 40);
}

std::string sha1OfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return sha1Hex(s.str());
}

std::string hostCpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      std::string v = colon == std::string::npos ? "" : line.substr(colon + 1);
      const auto b = v.find_first_not_of(" \t");
      return b == std::string::npos ? "unknown" : v.substr(b);
    }
  }
  return "unknown";
}

std::string hostSimdLevel() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f"))
    return "avx512f";
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    return "avx2+fma";
  if (__builtin_cpu_supports("avx"))
    return "avx";
  if (__builtin_cpu_supports("sse4.2"))
    return "sse4.2";
  return "x86-64";
#else
  return "non-x86";
#endif
}

std::string codeVersion() {
  const std::string dir = GO2_RESCUE_SOURCE_DIR;
  if (dir.empty())
    return "unknown";
  const std::string cmd = "git -C '" + dir + "' describe --always --dirty 2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p)
    return "unknown";
  char buf[256] = {0};
  std::string out;
  while (std::fgets(buf, sizeof(buf), p))
    out += buf;
  const int rc = ::pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r'))
    out.pop_back();
  return rc == 0 && !out.empty() ? out : "unknown";
}

std::string scorerOfMethod(const std::string& method) {
  static const std::map<std::string, std::string> kMethods = {
      {"sa", "go2_frontier/SituationAwareScorer"},
      {"ig", "go2_frontier/InformationGainScorer"},
      {"nf", "go2_frontier/NearestFrontierScorer"},
      {"ra", "go2_frontier/RiskAwareScorer"}};
  const auto it = kMethods.find(method);
  if (it != kMethods.end())
    return it->second;
  return method.find('/') != std::string::npos ? method : std::string();
}

double knownAreaM2(const std::int8_t* data, std::size_t n, double resolution_m) {
  std::size_t known = 0;
  for (std::size_t i = 0; i < n; ++i)
    known += data[i] >= 0;
  return double(known) * resolution_m * resolution_m;
}

double cameraCoveredAreaM2(const std::int8_t* data, std::size_t n, double resolution_m) {
  std::size_t seen = 0;
  for (std::size_t i = 0; i < n; ++i)
    seen += data[i] >= 0 && data[i] < 100;
  return double(seen) * resolution_m * resolution_m;
}

}  // namespace go2_rescue
