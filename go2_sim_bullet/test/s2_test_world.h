// go2_rescue's shipped files for the gtests, above all the real S2 building
// (scenarios/s2.yaml) through go2_sim_bullet's own scenario loader. They are found at run
// time through the package path (go2_params::findPackageFile: source the workspace's
// setup.bash), never through a source path compiled in; go2_rescue is not a dependency
// of go2_sim_bullet (it depends on it).
#pragma once

#include <go2_params/package_path.h>
#include <go2_sim_bullet/scenario_loader.h>
#include <go2_sim_bullet/world.h>

#include <stdexcept>
#include <string>

namespace go2_sim_bullet {
namespace test {

// go2_rescue/<relative>; throws std::runtime_error naming the package and the file when
// either is not found.
inline std::string rescueFile(const std::string& relative) {
  try {
    return go2_params::findPackageFile("go2_rescue", relative);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot find go2_rescue's " + relative + ": " + e.what());
  }
}

inline World loadS2World() {
  return ScenarioLoader::loadFile(rescueFile("scenarios/s2.yaml")).world;
}

}  // namespace test
}  // namespace go2_sim_bullet
