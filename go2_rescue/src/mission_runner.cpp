#include <go2_rescue/mission_runner.h>

#include <go2_rescue/mission_supervisor.h>
#include "runner_stages.h"

#include <go2_control/controller_types.h>
#include <go2_params/yaml_param_source.h>
#include <go2_sim_bullet/scenario_loader.h>

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <sstream>

#ifndef GO2_SOURCE_ROOT
#define GO2_SOURCE_ROOT ""
#endif

namespace go2_rescue {
namespace {

double threadCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double processCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Adds the CPU time of its scope to `acc`.
class CpuTimer {
 public:
  explicit CpuTimer(double& acc) : acc_(acc), t0_(threadCpuS()) {}
  ~CpuTimer() { acc_ += threadCpuS() - t0_; }

 private:
  double& acc_;
  double t0_;
};

YAML::Node loadYaml(const std::string& path, bool required) {
  if (!std::filesystem::exists(path)) {
    if (required)
      throw BadInput(path + ": file not found");
    return YAML::Node(YAML::NodeType::Map);
  }
  try {
    YAML::Node n = YAML::LoadFile(path);
    if (n.IsNull())
      return YAML::Node(YAML::NodeType::Map);
    if (!n.IsMap())
      throw BadInput(path + ": must be a YAML map");
    return n;
  } catch (const YAML::Exception& e) {
    throw BadInput(path + ": " + e.what());
  }
}

// dst <- src, maps merged key by key (src wins).
void mergeInto(YAML::Node dst, const YAML::Node& src) {
  for (const auto& kv : src) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsMap() && dst[key] && dst[key].IsMap()) {
      mergeInto(dst[key], kv.second);
    } else {
      dst[key] = YAML::Clone(kv.second);
    }
  }
}

void setPath(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
             const YAML::Node& value) {
  if (i + 1 == parts.size()) {
    node[parts[i]] = value;
    return;
  }
  YAML::Node child = node[parts[i]];
  if (!child.IsMap())
    child = YAML::Node(YAML::NodeType::Map);
  setPath(child, parts, i + 1, value);
}

// Runs `make`; an std::invalid_argument that does not name the section gets it as prefix.
template <typename F>
auto inSection(const std::string& section, F make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.find(section + "/") != std::string::npos)
      throw;
    throw std::invalid_argument(section + ": " + what);
  }
}

std::string source(const std::string& rel) {
  return std::string(GO2_SOURCE_ROOT) + "/" + rel;
}

// One JSON line: the controller's state, message and command, the base pose.
void traceController(std::FILE* f, double t, const ControllerOutputSnapshot& c,
                     const SimBoundary& b) {
  std::string msg;
  for (char ch : c.message)
    msg += ch == '"' || ch == '\\' ? '\'' : ch;
  std::fprintf(f,
               "{\"t\": %.2f, \"controller\": \"%s\", \"message\": \"%s\", "
               "\"cmd\": [%.3f, %.3f, %.3f], \"pose\": [%.2f, %.2f, %.3f]}\n",
               t, go2_control::toString(go2_control::ControllerState(int(c.report.state))),
               msg.c_str(), c.cmd.vx_mps, c.cmd.vy_mps, c.cmd.wz_radps, b.base_pose.x_m,
               b.base_pose.y_m, b.base_pose.yaw_rad);
}

// One JSON line each second the controller drives: how its command came about (the
// regulation factors, the clearance ahead, the mode), the measured base speed and the pose.
void traceDrive(std::FILE* f, double t, const ControllerOutputSnapshot& c, const SimBoundary& b) {
  const go2_control::ControllerDiagnostics& d = c.diag;
  std::string mode = d.reversing             ? "reversing"
                     : d.turn_walking        ? "turn_walking"
                     : d.rotating_to_heading ? "rotating"
                     : d.narrow_passage      ? "narrow"
                                             : "tracking";
  if (!d.recovery_step.empty())
    mode = d.recovery_step;
  std::fprintf(f,
               "{\"t\": %.2f, \"drive\": \"%s\", \"cmd\": [%.3f, %.3f, %.3f], "
               "\"desired\": [%.3f, %.3f, %.3f], \"speed\": %.3f, \"factors\": {\"curvature\": "
               "%.2f, \"proximity\": %.2f, "
               "\"terrain\": %.2f, \"approach\": %.2f, \"collision\": %.2f}, "
               "\"clearance_ahead\": %.2f, \"cross_track\": %.2f, \"pose\": "
               "[%.2f, %.2f, %.3f]}\n",
               t, mode.c_str(), c.cmd.vx_mps, c.cmd.vy_mps, c.cmd.wz_radps, d.desired.vx_mps,
               d.desired.vy_mps, d.desired.wz_radps,
               std::hypot(b.base_twist.vx_mps, b.base_twist.vy_mps), d.curvature_factor,
               d.proximity_factor, d.terrain_factor, d.approach_factor, d.collision_factor,
               std::isfinite(d.clearance_ahead_m) ? std::min(d.clearance_ahead_m, 99.0) : 99.0,
               d.cross_track_m, b.base_pose.x_m, b.base_pose.y_m, b.base_pose.yaw_rad);
}

// One JSON line per simulator contact event not traced yet (when, which part, what, where).
void traceCollisions(std::FILE* f, const std::vector<go2_sim_bullet::CollisionEvent>& events,
                     std::size_t& traced) {
  for (; traced < events.size(); ++traced) {
    const go2_sim_bullet::CollisionEvent& e = events[traced];
    std::fprintf(f,
                 "{\"t\": %.2f, \"collision\": {\"part\": \"%s\", \"object\": \"%s\", "
                 "\"at\": [%.2f, %.2f, %.2f]}}\n",
                 e.t_s, e.robot_part.c_str(), e.object.c_str(), e.point_world.x(),
                 e.point_world.y(), e.point_world.z());
  }
}

}  // namespace

std::string scorerForMethod(const std::string& method) {
  const std::string scorer = scorerOfMethod(method);
  if (scorer.empty())
    throw BadInput("--method '" + method +
                   "': must be sa, ig, nf, ra or a scorer plugin name (package/Class)");
  return scorer;
}

struct MissionRunner::Impl {
  RunnerOptions opt;
  go2_sim_bullet::Scenario scenario;
  YAML::Node tree;  // the whole parameter tree (sections sim, mapper, planner, ...)
  std::unique_ptr<go2_params::YamlParamSource> params;
  MissionInfo info;
  double period_s = 0.02;
  int physics_per_period = 20;
  int planner_period_steps = 50;
  std::unique_ptr<SimStage> sim;
  std::unique_ptr<MapperStage> mapper;
  std::unique_ptr<PlannerStage> planner;
  std::unique_ptr<ControllerStage> controller;
  std::unique_ptr<VictimStage> victims;
  std::unique_ptr<MissionSupervisor> supervisor;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> trace{nullptr, &std::fclose};
};

MissionRunner::MissionRunner(const RunnerOptions& o) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.opt = o;
  if (o.scenario_path.empty())
    throw BadInput("--scenario: required (a scenario YAML file)");
  const std::string scorer = scorerForMethod(o.method);
  try {
    m.scenario = go2_sim_bullet::ScenarioLoader::loadFile(o.scenario_path);
  } catch (const go2_sim_bullet::ScenarioError& e) {
    throw BadInput(e.what());
  } catch (const std::exception& e) {
    throw BadInput(o.scenario_path + ": " + e.what());
  }
  if (o.budget_s != -1.0 && !(std::isfinite(o.budget_s) && o.budget_s > 0.0))
    throw BadInput("--budget-s " + std::to_string(o.budget_s) + ": must be > 0");
  if (o.seed < 0 || o.seed > 2000000)
    throw BadInput("--seed " + std::to_string(o.seed) + ": must be in [0, 2000000]");
  if (o.spawn_seed < -1 || o.spawn_seed > 0xffffffffLL)
    throw BadInput("--spawn-seed " + std::to_string(o.spawn_seed) + ": must be >= 0");

  // The parameter tree: package defaults, then mission.yaml's section, then --set.
  const std::string config_dir = o.config_dir.empty() ? source("go2_rescue/config") : o.config_dir;
  const YAML::Node mission = loadYaml(config_dir + "/mission.yaml", true);
  const YAML::Node methods = loadYaml(config_dir + "/methods.yaml", true);
  m.tree = YAML::Node(YAML::NodeType::Map);
  struct Section {
    const char* name;
    std::vector<std::string> defaults;
  };
  const Section sections[] = {{"sim", {}},
                              {"mapper", {source("go2_mapping/config/octomap_server.yaml")}},
                              {"planner", {source("go2_frontier/config/frontier_planner.yaml")}},
                              {"controller", {source("go2_control/config/controller.yaml")}},
                              {"victims", {source("go2_victims/config/victims.yaml")}},
                              {"supervisor", {}},
                              {"runner", {}}};
  for (const Section& s : sections) {
    YAML::Node sec(YAML::NodeType::Map);
    for (const std::string& f : s.defaults)
      mergeInto(sec, loadYaml(f, false));
    if (std::string(s.name) == "planner")
      mergeInto(sec, methods);
    if (mission[s.name]) {
      if (!mission[s.name].IsMap())
        throw BadInput(config_dir + "/mission.yaml: section '" + s.name + "' must be a map");
      mergeInto(sec, mission[s.name]);
    }
    m.tree[s.name] = sec;
  }
  for (const std::string& ov : o.overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0)
      throw BadInput("--set '" + ov + "': must be section/key=value");
    std::vector<std::string> parts;
    std::stringstream ss(ov.substr(0, eq));
    for (std::string p; std::getline(ss, p, '/');) {
      if (p.empty())
        throw BadInput("--set '" + ov + "': empty name component");
      parts.push_back(p);
    }
    if (parts.size() < 2 || !m.tree[parts[0]])
      throw BadInput("--set '" + ov +
                     "': must start with a section (sim, mapper, planner, controller, victims, "
                     "supervisor, runner)");
    YAML::Node value;
    try {
      value = YAML::Load(ov.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw BadInput("--set '" + ov + "': " + e.what());
    }
    setPath(m.tree, parts, 0, value);
  }
  // What the launch files pass as node parameters.
  m.tree["sim"]["scenario"] = o.scenario_path;
  m.tree["sim"]["seed"] = o.seed;
  m.tree["sim"]["spawn_seed"] = o.spawn_seed;
  m.tree["planner"]["scorer"] = scorer;
  m.params = std::make_unique<go2_params::YamlParamSource>(m.tree, "mission");

  try {
    const go2_params::ParamSource& p = *m.params;
    go2_params::readPositive(p, "runner/lockstep_period_s", m.period_s);
    m.sim = inSection("sim", [&] {
      return std::make_unique<SimStage>(m.scenario, *p.sub("sim"),
                                        source("go2_sim_bullet/urdf/go2.urdf"));
    });
    const double dt = m.sim->physicsDtS();
    m.physics_per_period = int(std::lround(m.period_s / dt));
    if (m.physics_per_period < 1 ||
        std::abs(m.physics_per_period * dt - m.period_s) > 1e-9 * m.period_s + 1e-12) {
      throw BadInput("parameter 'runner/lockstep_period_s' = " + std::to_string(m.period_s) +
                     ": must be a multiple of the physics step " + std::to_string(dt));
    }
    m.mapper = inSection("mapper", [&] { return std::make_unique<MapperStage>(*p.sub("mapper")); });
    m.mapper->setIntrinsics(m.sim->cameraIntrinsics());  // the camera_info it would receive
    m.planner =
        inSection("planner", [&] { return std::make_unique<PlannerStage>(*p.sub("planner")); });
    const double planner_period_s = m.planner->periodS();
    m.planner_period_steps = int(std::lround(planner_period_s / m.period_s));
    if (m.planner_period_steps < 1 ||
        std::abs(m.planner_period_steps * m.period_s - planner_period_s) > 1e-6) {
      throw BadInput("parameter 'planner/planner_frequency': the planning period " +
                     std::to_string(planner_period_s) +
                     " s must be a multiple of runner/lockstep_period_s");
    }
    m.controller = inSection("controller", [&] {
      return std::make_unique<ControllerStage>(*p.sub("controller"), m.sim->lidarInBase());
    });
    m.victims = inSection(
        "victims", [&] { return VictimStage::make(*p.sub("victims"), m.sim->cameraIntrinsics()); });
    SupervisorConfig sc = readSupervisorConfig(p);
    sc.budget_s = o.budget_s > 0 ? o.budget_s : m.scenario.time_budget_s;
    if (!m.victims)
      sc.watched = {"planner", "controller"};  // no victim core in this build
    std::vector<GroundTruthVictim> gt;
    for (const go2_sim_bullet::VictimSpec& v : m.scenario.victims)
      gt.push_back({v.name, v.x_m, v.y_m});
    m.supervisor = std::make_unique<MissionSupervisor>(sc, gt);

    MissionInfo& i = m.info;
    i.scenario = m.scenario.name;
    i.scenario_file = std::filesystem::absolute(o.scenario_path).lexically_normal().string();
    i.scenario_sha1 = sha1OfFile(o.scenario_path);
    i.method = o.method;
    i.scorer = scorer;
    i.seed = o.seed;
    i.spawn_seed = m.sim->spawnSeed();
    i.start_x_m = m.sim->spawn().x_m;
    i.start_y_m = m.sim->spawn().y_m;
    i.start_yaw_rad = m.sim->spawn().yaw_rad;
    i.runner = "inprocess";
    i.budget_s = sc.budget_s;
    i.sim_mode = m.sim->mode();
    i.version = codeVersion();
    i.scorer_weights = m.planner->scorerWeights();
    i.overrides = o.overrides;
    for (const std::string& ov : o.overrides) {  // every component has read its parameters
      const std::string name = ov.substr(0, ov.find('='));
      if (!m.params->wasRead(name))
        throw BadInput("--set '" + ov + "': no component reads '" + name +
                       "' (not a parameter; the sections' parameters are in their packages' "
                       "config/*.yaml and READMEs)");
    }
    if (!o.trace_path.empty()) {  // last: nothing is half-started by a bad path
      m.trace.reset(std::fopen(o.trace_path.c_str(), "w"));
      if (!m.trace)
        throw BadInput("--trace " + o.trace_path + ": cannot write (" + std::strerror(errno) + ")");
      m.planner->setTrace(m.trace.get());
    }
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  } catch (const go2_sim_bullet::ScenarioError& e) {
    throw BadInput(e.what());
  }
}

MissionRunner::~MissionRunner() = default;

const MissionInfo& MissionRunner::info() const {
  return impl_->info;
}

RunnerResult MissionRunner::run() {
  Impl& m = *impl_;
  RunnerResult out;
  ComponentTimes& cpu = out.cpu;
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuS();

  // Outputs of the previous boundary (version k-1) that the components read at k.
  MapSnapshot maps_prev;  // empty until the first scan
  VictimOutput victims_prev;
  PlanSnapshot plan_prev;
  ControllerOutputSnapshot ctrl_prev;
  double next_progress_s = 10.0;
  struct {  // what the supervisor reads one period late
    double t_s = 0.0;
    bool planned = false;
    PlannerReport planner_report;
    double tracks_stamp_s = -1.0;
    std::uint64_t fed_maps_version = 0;
  } prev;

  std::size_t traced_collisions = 0;
  for (std::uint64_t k = 0;; ++k) {
    const double t = asStampS(double(k) * m.period_s);  // as ros::Time carries it
    SimBoundary& b = m.sim->boundary();  // data delivered in [t_{k-1}, t_k), pose at t_k

    // Mapper: scans and depth frames of the last period -> map version k.
    MapSnapshot maps_cur = maps_prev;
    {
      CpuTimer timer(cpu.mapper_s);
      if (m.mapper->process(b.scans, b.frames))
        maps_cur = m.mapper->snapshot(t);
    }
    // Victims: frames of the last period -> tracks and cues version k.
    VictimOutput victims_cur = victims_prev;
    if (m.victims) {
      CpuTimer timer(cpu.victims_s);
      if (!b.frames.empty())
        victims_cur = m.victims->process(b.frames, t);
    }
    // Planner: every planning period, from maps and cues of k-1, the controller status of
    // k-1 and the robot position at t_k.
    PlanSnapshot plan_cur = plan_prev;
    bool planned = false;
    PlannerReport planner_report;
    {
      CpuTimer timer(cpu.planner_s);
      m.planner->onControllerStatus(ctrl_prev);
      if (k % std::uint64_t(m.planner_period_steps) == 0) {
        m.planner->cycle(t, maps_prev, victims_prev, b.base_xy, plan_cur, planner_report);
        planned = true;
      }
    }
    // Controller: pose at t_k, the latest scan, plan and maps of k-1 -> status k and the
    // command for [t_k, t_{k+1}).
    ControllerOutputSnapshot ctrl_cur;
    {
      CpuTimer timer(cpu.controller_s);
      ctrl_cur = m.controller->update(t, b, plan_prev, maps_prev);
    }
    if (m.trace && (k == 0 || ctrl_cur.report.state != ctrl_prev.report.state ||
                    ctrl_cur.message != ctrl_prev.message))
      traceController(m.trace.get(), t, ctrl_cur, b);
    if (m.trace && k % std::uint64_t(m.planner_period_steps) == 0 &&
        (ctrl_cur.report.state == ControllerState::Active ||
         ctrl_cur.report.state == ControllerState::Recovering))
      traceDrive(m.trace.get(), t, ctrl_cur, b);
    // Supervisor, as the node: the components' outputs of k-1 (what the watermark of k
    // announces), each with its message's stamp, then the simulator's status and the base
    // pose at t_k.
    bool done = false;
    const double tracks_stamp_cur =
        m.victims && !b.frames.empty() ? asStampS(b.frames.back().stamp_s) : -1.0;
    {
      CpuTimer timer(cpu.supervisor_s);
      MissionSupervisor& s = *m.supervisor;
      if (prev.planned)
        s.onPlannerCycle(prev.t_s, prev.planner_report);
      if (k > 0)
        s.onControllerStatus(prev.t_s, ctrl_prev.report);
      if (prev.tracks_stamp_s >= 0.0)
        s.onVictimTracks(prev.tracks_stamp_s, victims_prev.tracks);
      if (maps_prev.version != prev.fed_maps_version) {
        s.onMapAreas(prev.t_s, maps_prev.explored_m2, maps_prev.covered_m2);
        prev.fed_maps_version = maps_prev.version;
      }
      s.onSimStatus(t, m.sim->status());
      done = s.step(t, b.base_pose.x_m, b.base_pose.y_m, b.base_pose.yaw_rad);
    }
    prev.t_s = t;
    prev.planned = planned;
    prev.planner_report = planner_report;
    prev.tracks_stamp_s = tracks_stamp_cur;
    out.explored_m2_final = maps_cur.explored_m2;
    if (m.opt.progress && t + 1e-9 >= next_progress_s) {
      next_progress_s += 10.0;
      const SupervisorStatus st = m.supervisor->status();
      std::fprintf(stderr, "t %7.1f s  explored %7.1f m2  path %6.1f m  victims %d/%d  %s\n", t,
                   maps_cur.explored_m2, st.path_length_m, st.victims_confirmed, st.victims_total,
                   m.planner->stateName());
    }
    if (done)
      break;
    // Commit version k, apply the command, run the simulator to t_{k+1}.
    maps_prev = std::move(maps_cur);
    victims_prev = std::move(victims_cur);
    plan_prev = std::move(plan_cur);
    ctrl_prev = std::move(ctrl_cur);
    m.sim->runPeriod(ctrl_prev.cmd, m.physics_per_period, cpu.physics_s, cpu.sensors_s);
    if (m.trace)
      traceCollisions(m.trace.get(), m.sim->collisionEvents(), traced_collisions);
  }

  out.info = m.info;
  out.metrics = m.supervisor->metrics();
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  out.cpu_time_s = processCpuS() - cpu0;
  return out;
}

}  // namespace go2_rescue
