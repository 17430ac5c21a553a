// The consumer side of the lockstep watermark protocol, ROS-free (go2_sim_bullet/README.md,
// "Lockstep protocol"): at boundary k the simulator announces, per topic, the stamp of the
// newest message whose producer had published it when step k-1 was released. A consumer
// answering step k uses on each topic the newest message with stamp <= that stamp, and
// waits until it has received that message. Stamps are integer nanoseconds of sim time.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace go2_lockstep {

struct Watermark {
  std::uint64_t step = 0;
  std::int64_t stamp_ns = 0;                   // t_k
  std::map<std::string, std::int64_t> topics;  // topic -> newest announced stamp
  // The announced stamp of `topic`, -1 when it has had no message yet.
  std::int64_t stampOf(const std::string& topic) const {
    const auto it = topics.find(topic);
    return it == topics.end() ? -1 : it->second;
  }
};

// The messages of one input topic, held until the step that may use them.
// Producers stamp their messages strictly increasingly on each topic.
template <class T>
class StampedInbox {
 public:
  void push(std::int64_t stamp_ns, T value) {
    if (stamp_ns > newest_ns_)
      newest_ns_ = stamp_ns;
    queue_.emplace_back(stamp_ns, std::move(value));
  }
  // Every message up to `limit_ns` has arrived (limit -1: nothing was announced).
  bool ready(std::int64_t limit_ns) const { return limit_ns < 0 || newest_ns_ >= limit_ns; }
  // Advances to the newest message with stamp <= limit_ns and returns it (the one held
  // before when no newer one qualifies; nullptr when there is none). Later messages stay
  // queued for later steps.
  const T* take(std::int64_t limit_ns) {
    while (!queue_.empty() && queue_.front().first <= limit_ns) {
      current_ = std::move(queue_.front());
      has_current_ = true;
      queue_.pop_front();
    }
    return has_current_ ? &current_.second : nullptr;
  }
  // Calls f(stamp_ns, value) for every queued message with stamp <= limit_ns, in arrival
  // order, and keeps the last one as the current message (consumers that need every
  // message, e.g. the supervisor counting decisions).
  template <class F>
  void drain(std::int64_t limit_ns, F&& f) {
    while (!queue_.empty() && queue_.front().first <= limit_ns) {
      current_ = std::move(queue_.front());
      has_current_ = true;
      queue_.pop_front();
      f(current_.first, current_.second);
    }
  }
  // Stamp of the message take() returned last, -1 when none.
  std::int64_t currentStamp() const { return has_current_ ? current_.first : -1; }
  std::size_t queued() const { return queue_.size(); }

 private:
  std::deque<std::pair<std::int64_t, T>> queue_;
  std::pair<std::int64_t, T> current_{};
  bool has_current_ = false;
  std::int64_t newest_ns_ = -1;
};

// Watermarks waiting for their inputs: poll() runs `run(w)` for each pending watermark in
// order, as soon as `ready(w)` holds (call it from every input callback).
class WatermarkQueue {
 public:
  using Predicate = std::function<bool(const Watermark&)>;
  using Action = std::function<void(const Watermark&)>;
  WatermarkQueue(Predicate ready, Action run) : ready_(std::move(ready)), run_(std::move(run)) {}
  void push(const Watermark& w) {
    pending_.push_back(w);
    poll();
  }
  void poll() {
    while (!pending_.empty() && ready_(pending_.front())) {
      const Watermark w = pending_.front();
      pending_.pop_front();
      run_(w);
    }
  }
  std::size_t pending() const { return pending_.size(); }

 private:
  Predicate ready_;
  Action run_;
  std::deque<Watermark> pending_;
};

// The newest stamp this consumer has published on each of its output topics, for its
// acknowledgements.
class OutputLedger {
 public:
  void published(const std::string& topic, std::int64_t stamp_ns) { outputs_[topic] = stamp_ns; }
  const std::map<std::string, std::int64_t>& outputs() const { return outputs_; }

 private:
  std::map<std::string, std::int64_t> outputs_;
};

// The simulator's side: collects acknowledged output stamps and its own topics' stamps,
// and freezes them into the watermark of the next boundary.
class WatermarkBook {
 public:
  // A consumer's acknowledgement listed `outputs` (monotonic per topic).
  void acknowledged(const std::map<std::string, std::int64_t>& outputs);
  void acknowledged(const std::string& topic, std::int64_t stamp_ns);
  // Freezes what has been acknowledged so far (call when step k-1 is released, before any
  // data of step k exists).
  void freeze();
  // The watermark of boundary `step` at t_k: the frozen consumer outputs plus the
  // simulator's own topics (`own`: topic -> newest stamp published in the last period).
  Watermark make(std::uint64_t step, std::int64_t stamp_ns,
                 const std::map<std::string, std::int64_t>& own) const;

 private:
  std::map<std::string, std::int64_t> live_, frozen_;
};

}  // namespace go2_lockstep
