// Finds a package's directory at run time the way roslib does, so that ROS-free
// executables (benchmarks, the in-process mission runner) locate shipped files
// (scenarios, URDF, config) in a devel space and in an install space alike, without a
// source path compiled in. ROS-free (reads the environment only).
#pragma once

#include <string>

namespace go2_params {

// The directory of `package` (the one holding its package.xml): searched in every entry
// of ROS_PACKAGE_PATH (the entry itself, then its subdirectories down to three levels),
// then in <prefix>/share/<package> for every entry of CMAKE_PREFIX_PATH. Throws
// std::runtime_error naming the package and both variables when it is not found.
std::string findPackageDir(const std::string& package);

// findPackageDir(package) + "/" + relative, checked to exist (std::runtime_error naming
// the file otherwise).
std::string findPackageFile(const std::string& package, const std::string& relative);

}  // namespace go2_params
