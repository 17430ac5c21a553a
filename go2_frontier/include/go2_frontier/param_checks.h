// Validation of core parameters: a bad value throws std::invalid_argument
// naming the parameter, so a node never starts half-configured.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace go2_frontier {

inline void requirePositive(const char* name, double v) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(std::string(name) + " must be finite and > 0, got " +
                                std::to_string(v));
  }
}

inline void requireNonNegative(const char* name, double v) {
  if (!std::isfinite(v) || v < 0.0) {
    throw std::invalid_argument(std::string(name) + " must be finite and >= 0, got " +
                                std::to_string(v));
  }
}

inline void requireInRange(const char* name, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument(std::string(name) + " must be in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(v));
  }
}

inline void requireIntInRange(const char* name, int v, int lo, int hi, const char* note = "") {
  if (v < lo || v > hi) {
    throw std::invalid_argument(std::string(name) + " must be in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]" + note + ", got " + std::to_string(v));
  }
}

}  // namespace go2_frontier
