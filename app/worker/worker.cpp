#include "worker.hpp"

namespace ta::app {

const char* job_state_name(JobState s) {
  switch (s) {
    case JobState::Idle: return "idle";
    case JobState::Running: return "running";
    case JobState::Paused: return "paused";
    case JobState::Finished: return "finished";
    case JobState::Cancelled: return "cancelled";
    case JobState::Failed: return "failed";
  }
  return "?";
}

bool JobControl::stop_requested() { return worker_->wait_while_paused(); }

void JobControl::check() {
  if (stop_requested()) throw JobCancelled();
}

void JobControl::report(double fraction, long samples, const std::string& detail) {
  Worker& w = *worker_;
  std::lock_guard lock(w.mutex_);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - w.started_).count() - w.paused_seconds_;
  w.status_.fraction = fraction;
  w.status_.samples = samples;
  w.status_.seconds = secs;
  w.status_.samples_per_second = secs > 0 ? static_cast<double>(samples) / secs : 0;
  w.status_.detail = detail;
}

Worker::~Worker() { cancel(); }

void Worker::join() {
  if (thread_.joinable()) thread_.join();
}

void Worker::start(const std::string& title, Job job) {
  cancel();
  std::lock_guard lock(mutex_);
  cancel_ = false;
  paused_ = false;
  paused_seconds_ = 0;
  started_ = std::chrono::steady_clock::now();
  status_ = JobStatus{title, JobState::Running, 0, 0, 0, 0, "", ++serial_};
  thread_ = std::thread([this, job = std::move(job), serial = serial_] { run(job, serial); });
}

void Worker::run(Job job, std::uint64_t serial) {
  JobControl control(*this);
  JobState end = JobState::Finished;
  std::string error;
  try {
    job(control);
    if (cancel_) end = JobState::Cancelled;
  } catch (const JobCancelled&) {
    end = JobState::Cancelled;
  } catch (const std::exception& e) {
    end = JobState::Failed;
    error = e.what();
  }
  std::lock_guard lock(mutex_);
  if (status_.serial != serial) return;
  status_.state = end;
  status_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() - paused_seconds_;
  if (end == JobState::Finished) status_.fraction = 1;
  if (!error.empty()) status_.detail = error;
}

bool Worker::wait_while_paused() {
  std::unique_lock lock(mutex_);
  parked_ = paused_ && !cancel_;
  resumed_.wait(lock, [this] { return !paused_ || cancel_; });
  parked_ = false;
  return cancel_;
}

bool Worker::parked() const {
  std::lock_guard lock(mutex_);
  return parked_;
}

void Worker::pause() {
  std::lock_guard lock(mutex_);
  if (status_.state != JobState::Running) return;
  paused_ = true;
  pause_began_ = std::chrono::steady_clock::now();
  status_.state = JobState::Paused;
}

void Worker::resume() {
  {
    std::lock_guard lock(mutex_);
    if (status_.state != JobState::Paused) return;
    paused_ = false;
    paused_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - pause_began_).count();
    status_.state = JobState::Running;
  }
  resumed_.notify_all();
}

void Worker::cancel() {
  {
    std::lock_guard lock(mutex_);
    cancel_ = true;
  }
  resumed_.notify_all();
  join();
}

JobStatus Worker::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace ta::app
