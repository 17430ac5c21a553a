#include <go2_lockstep/watermark.h>

namespace go2_lockstep {

void WatermarkBook::acknowledged(const std::map<std::string, std::int64_t>& outputs) {
  for (const auto& kv : outputs)
    acknowledged(kv.first, kv.second);
}

void WatermarkBook::acknowledged(const std::string& topic, std::int64_t stamp_ns) {
  auto it = live_.find(topic);
  if (it == live_.end())
    live_.emplace(topic, stamp_ns);
  else if (stamp_ns > it->second)
    it->second = stamp_ns;
}

void WatermarkBook::freeze() {
  frozen_ = live_;
}

Watermark WatermarkBook::make(std::uint64_t step, std::int64_t stamp_ns,
                              const std::map<std::string, std::int64_t>& own) const {
  Watermark w;
  w.step = step;
  w.stamp_ns = stamp_ns;
  w.topics = frozen_;
  for (const auto& kv : own)
    w.topics[kv.first] = kv.second;
  return w;
}

}  // namespace go2_lockstep
