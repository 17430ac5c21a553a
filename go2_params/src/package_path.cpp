#include <go2_params/package_path.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace go2_params {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitPath(const char* value) {
  std::vector<std::string> out;
  if (!value)
    return out;
  std::stringstream s(value);
  std::string item;
  while (std::getline(s, item, ':')) {
    if (!item.empty())
      out.push_back(item);
  }
  return out;
}

// `dir` holds the package.xml of `package` (its <name> element, as catkin requires).
bool isPackage(const fs::path& dir, const std::string& package) {
  std::error_code ec;
  const fs::path xml = dir / "package.xml";
  if (!fs::is_regular_file(xml, ec))
    return false;
  std::ifstream in(xml);
  std::stringstream text;
  text << in.rdbuf();
  return text.str().find("<name>" + package + "</name>") != std::string::npos;
}

bool search(const fs::path& dir, const std::string& package, int depth, fs::path& found) {
  std::error_code ec;
  if (isPackage(dir, package)) {
    found = dir;
    return true;
  }
  if (depth == 0 || !fs::is_directory(dir, ec))
    return false;
  if (dir.filename() == package && fs::exists(dir / "package.xml", ec))
    return false;  // a different package with the same folder name
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory(ec) || name.empty() || name[0] == '.' || name == "build" ||
        name == "devel" || name == "install")
      continue;
    if (search(e.path(), package, depth - 1, found))
      return true;
  }
  return false;
}

}  // namespace

std::string findPackageDir(const std::string& package) {
  fs::path found;
  for (const std::string& entry : splitPath(std::getenv("ROS_PACKAGE_PATH"))) {
    if (search(fs::path(entry), package, 3, found))
      return found.string();
  }
  for (const std::string& prefix : splitPath(std::getenv("CMAKE_PREFIX_PATH"))) {
    const fs::path dir = fs::path(prefix) / "share" / package;
    if (isPackage(dir, package))
      return dir.string();
  }
  throw std::runtime_error("package '" + package +
                           "' not found in ROS_PACKAGE_PATH or CMAKE_PREFIX_PATH/share (source "
                           "the workspace's setup.bash)");
}

std::string findPackageFile(const std::string& package, const std::string& relative) {
  const std::string path = findPackageDir(package) + "/" + relative;
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw std::runtime_error("file '" + relative + "' of package '" + package + "' not found (" +
                             path + ")");
  return path;
}

}  // namespace go2_params
