#pragma once
// SIGINT/SIGTERM as a request to stop, not a kill: while an InterruptWatcher lives, the two
// signals are blocked in every thread started after it, and a watcher thread turns them into
// a flag that the runs poll at each step boundary. A second signal exits at once (status 130).
#include <atomic>
#include <csignal>
#include <thread>

namespace otec::app {

class InterruptWatcher {
 public:
  InterruptWatcher();  // call before starting worker threads, so they inherit the mask
  ~InterruptWatcher();
  InterruptWatcher(const InterruptWatcher&) = delete;
  InterruptWatcher& operator=(const InterruptWatcher&) = delete;

  const std::atomic<bool>& stop_flag() const { return stop_; }
  bool interrupted() const { return stop_.load(); }
  int signal_number() const { return signal_.load(); }

 private:
  void watch();

  sigset_t signals_{};
  sigset_t previous_mask_{};
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  std::atomic<int> signal_{0};
  std::thread thread_;
};

}  // namespace otec::app
