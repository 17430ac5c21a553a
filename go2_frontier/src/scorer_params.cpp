#include "go2_frontier/scorer_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace go2_frontier {

double ScorerParams::get(const std::string& key, double fallback, double min, double max) const {
  used_.insert(key);
  const auto it = values_.find(key);
  const double v = it == values_.end() ? fallback : it->second;
  if (!std::isfinite(v) || v < min || v > max) {
    std::ostringstream msg;
    msg << "parameter '" << (ns_.empty() ? key : ns_ + "/" + key) << "' = " << v
        << ": must be finite and in [" << min << ", " << max << "]";
    throw std::invalid_argument(msg.str());
  }
  return v;
}

double ScorerParams::weight(const std::string& key, double fallback) const {
  return get(key, fallback, 0.0, 1e6);
}

std::vector<std::string> ScorerParams::unusedKeys() const {
  std::vector<std::string> unused;
  for (const auto& kv : values_) {
    if (used_.count(kv.first) == 0) {
      unused.push_back(kv.first);
    }
  }
  return unused;
}

}  // namespace go2_frontier
