// Parameter checks for the sensor models: every failure names the parameter,
// its value and the allowed range. ROS-free.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace go2_sim_bullet {

// Throws std::invalid_argument unless `value` is finite and in [lo, hi].
inline void requireInRange(const std::string& name, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream s;
    s << "parameter '" << name << "' = " << value << ": must be finite and in [" << lo << ", " << hi
      << "]";
    throw std::invalid_argument(s.str());
  }
}

// Throws std::invalid_argument unless `a` < `b` (both already range-checked).
inline void requireLess(const std::string& name_a, double a, const std::string& name_b, double b) {
  if (!(a < b)) {
    std::ostringstream s;
    s << "parameter '" << name_a << "' = " << a << " must be < '" << name_b << "' = " << b;
    throw std::invalid_argument(s.str());
  }
}

}  // namespace go2_sim_bullet
