#pragma once
// Slows a learner to a number of steps a second for demos: a token bucket whose credit grows
// with running time and is capped at a short burst, so a pause (or a slow frame) never turns
// into a jump ahead, and a new rate takes effect at the next chunk.
#include <algorithm>
#include <chrono>
#include <cmath>

namespace ta::app {

class RateLimiter {
 public:
  using clock = std::chrono::steady_clock;
  explicit RateLimiter(double burst_seconds = 0.05) : burst_(burst_seconds) {}

  // Steps the job may take now at `rate` steps a second (rate <= 0: as many as it likes, up to
  // max_chunk); 0 means wait a little (see wait_hint).
  long take(double rate, clock::time_point now, long max_chunk) {
    if (rate <= 0) {
      started_ = false;
      return max_chunk;
    }
    const double cap = std::max(1.0, rate * burst_);
    if (!started_) {
      credit_ = static_cast<double>(max_chunk);  // the first chunk at once
      started_ = true;
    } else {
      credit_ = std::min(cap, credit_ + rate * std::chrono::duration<double>(now - last_).count());
    }
    last_ = now;
    const long n = std::min(max_chunk, static_cast<long>(std::floor(credit_)));
    credit_ -= static_cast<double>(n);
    return n;
  }
  // How long a job should sleep before asking again for a chunk of `chunk` steps at `rate`: at
  // most 20 ms, so it looks at pause, cancel and a new rate in between.
  static clock::duration wait_hint(double rate, long chunk) {
    const double s = rate > 0 ? std::min(0.02, static_cast<double>(chunk) / rate) : 0.0;
    return std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(s));
  }

 private:
  double burst_;
  double credit_ = 0;
  bool started_ = false;
  clock::time_point last_;
};

}  // namespace ta::app
