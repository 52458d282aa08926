#include "core/cl/consolidation_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "core/cl/wasserstein.hpp"

namespace otec {
namespace {

// Every distance the same: the configured λ exactly, not λ·w/mean rounded.
double strength_factor(double w1, const std::vector<double>& all) {
  if (std::all_of(all.begin(), all.end(), [&](double w) { return w == all.front(); })) return 1.0;
  double sum = 0.0;
  for (double w : all) sum += w;
  return w1 / (sum / static_cast<double>(all.size()));
}

std::string hex(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%a", v);
  return buffer;
}

class Tokens {
 public:
  explicit Tokens(const std::string& text) : in_(text) {}
  std::string word() {
    std::string w;
    if (!(in_ >> w)) throw std::invalid_argument("consolidation state ends early");
    return w;
  }
  double real() {
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0') throw std::invalid_argument("consolidation state: '" + w + "' is no number");
    return v;
  }
  long integer() {
    const double v = real();
    if (v != std::floor(v)) throw std::invalid_argument("consolidation state: an integer expected");
    return static_cast<long>(v);
  }
  std::vector<double> reals() {
    const long n = integer();
    if (n < 0) throw std::invalid_argument("consolidation state: a negative count");
    std::vector<double> out(static_cast<std::size_t>(n));
    for (double& v : out) v = real();
    return out;
  }

 private:
  std::istringstream in_;
};

void put_reals(std::ostringstream& out, const std::vector<double>& values) {
  out << ' ' << values.size();
  for (double v : values) out << ' ' << hex(v);
}

}  // namespace

ConsolidationSchedule::ConsolidationSchedule(const ConsolidationConfig& config, double lambda,
                                             std::vector<double> boundary_w1)
    : config_(config),
      lambda_(lambda),
      strength_(lambda),
      boundary_w1_(std::move(boundary_w1)),
      detector_(config.detector.delta, config.detector.threshold, config.detector.min_gap) {}

void ConsolidationSchedule::observe(long step, double sst, double dt_hat) {
  const bool windows = config_.shift_schedule() && !config_.at_boundaries();
  if (windows) segment_.push_back(dt_hat);
  if (!config_.detected() || !detector_.observe(sst) || pending_detection_ >= 0) return;
  pending_detection_ = step;
  // The change point's position among the segment's samples: the alarm's sample is the last.
  pending_change_ = windows ? std::max(0L, static_cast<long>(segment_.size()) - detector_.change_lag()) : 0;
}

bool ConsolidationSchedule::due(long step) const {
  if (config_.detected()) return pending_detection_ >= 0;
  if (config_.consolidate == "interval") return step - last_consolidation_ >= config_.consolidate_every;
  return false;
}

double ConsolidationSchedule::scaled(double w1) {
  distances_.push_back(w1);
  return lambda_ * strength_factor(w1, distances_);
}

double ConsolidationSchedule::consolidate(long step, std::size_t task) {
  ConsolidationEvent event;
  event.step = step;
  event.task = task;
  event.detected = pending_detection_;
  if (config_.shift_schedule()) {
    if (config_.at_boundaries()) {
      if (task < boundary_w1_.size()) {
        event.w1 = boundary_w1_[task];
        strength_ = lambda_ * strength_factor(event.w1, boundary_w1_);
      }
    } else {
      // Before and after the change: around the estimated change point (detected), or the
      // latest two intervals (interval; the first has nothing before it and keeps λ).
      const auto change = config_.detected() ? segment_.begin() + pending_change_ : segment_.begin();
      const std::vector<double> before =
          config_.detected() ? std::vector<double>(segment_.begin(), change) : previous_segment_;
      const std::vector<double> after(change, segment_.end());
      if (!before.empty() && !after.empty()) {
        event.w1 = wasserstein_1d(before, after);
        strength_ = scaled(event.w1);
      }
      previous_segment_ = std::move(segment_);
      segment_.clear();
    }
  }
  event.strength = strength_;
  events_.push_back(event);
  pending_detection_ = -1;
  pending_change_ = 0;
  last_consolidation_ = step;
  return strength_;
}

std::string ConsolidationSchedule::state() const {
  std::ostringstream out;
  const PageHinkleyState& d = detector_.state();
  out << hex(strength_) << ' ' << pending_detection_ << ' ' << pending_change_ << ' ' << last_consolidation_;
  out << ' ' << d.count << ' ' << hex(d.mean) << ' ' << hex(d.up) << ' ' << hex(d.up_min) << ' ' << hex(d.down) << ' '
      << hex(d.down_max) << ' ' << d.since_alarm << ' ' << d.up_min_at << ' ' << d.down_max_at;
  put_reals(out, distances_);
  put_reals(out, segment_);
  put_reals(out, previous_segment_);
  out << ' ' << events_.size();
  for (const auto& e : events_)
    out << ' ' << e.step << ' ' << e.task << ' ' << e.detected << ' ' << hex(e.w1) << ' ' << hex(e.strength);
  return out.str();
}

void ConsolidationSchedule::restore(const std::string& text) {
  Tokens in(text);
  strength_ = in.real();
  pending_detection_ = in.integer();
  pending_change_ = in.integer();
  last_consolidation_ = in.integer();
  PageHinkleyState d;
  d.count = in.integer();
  d.mean = in.real();
  d.up = in.real();
  d.up_min = in.real();
  d.down = in.real();
  d.down_max = in.real();
  d.since_alarm = in.integer();
  d.up_min_at = in.integer();
  d.down_max_at = in.integer();
  detector_.restore(d);
  distances_ = in.reals();
  segment_ = in.reals();
  previous_segment_ = in.reals();
  const long n = in.integer();
  events_.clear();
  for (long i = 0; i < n; ++i) {
    ConsolidationEvent e;
    e.step = in.integer();
    e.task = static_cast<std::size_t>(in.integer());
    e.detected = in.integer();
    e.w1 = in.real();
    e.strength = in.real();
    events_.push_back(e);
  }
}

}  // namespace otec
