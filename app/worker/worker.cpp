#include "worker.hpp"

#include "support/file_access.hpp"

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

JobControl::Go JobControl::wait() { return worker_->wait_while_paused(); }

bool JobControl::stop_requested() {
  // jobs that do not step (laws, experiments) treat a step grant as running on
  return worker_->wait_while_paused() == Go::Stop;
}

bool JobControl::cancelled() const { return worker_->cancel_; }

void JobControl::check() {
  if (stop_requested()) throw JobCancelled();
}

namespace {
std::atomic<void (*)()> g_wake_hook{nullptr};
}  // namespace

void set_wake_hook(void (*hook)()) { g_wake_hook = hook; }

void wake_ui() {
  if (const auto hook = g_wake_hook.load()) hook();
}

void JobControl::report(double fraction, long samples, const std::string& detail) {
  {
    Worker& w = *worker_;
    std::lock_guard lock(w.mutex_);
    const double secs = w.active_seconds();
    w.status_.fraction = fraction;
    w.status_.samples = samples;
    w.status_.seconds = secs;
    w.status_.samples_per_second = secs > 0 ? static_cast<double>(samples) / secs : 0;
    w.status_.detail = detail;
  }
  wake_ui();  // a progress bar moves
}

Worker::~Worker() { cancel(); }

double Worker::active_seconds() const {
  // the pause under way counts as paused too, except while a Step chunk runs in it (so steps/s
  // stays the rate the chunk ran at)
  const auto now = std::chrono::steady_clock::now();
  const double paused = paused_seconds_ + (paused_ && !stepping_ ? std::chrono::duration<double>(now - pause_began_).count() : 0.0);
  return std::chrono::duration<double>(now - started_).count() - paused;
}

void Worker::join() {
  if (thread_.joinable()) thread_.join();
}

void Worker::start(const std::string& title, Job job, bool paused) {
  cancel();
  std::lock_guard lock(mutex_);
  cancel_ = false;
  paused_ = paused;
  steps_granted_ = 0;
  stepping_ = false;
  paused_seconds_ = 0;
  started_ = std::chrono::steady_clock::now();
  pause_began_ = started_;
  status_ = JobStatus{title, paused ? JobState::Paused : JobState::Running, 0, 0, 0, 0, "", ++serial_};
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
    error = shown_error(e);
  }
  {
    std::lock_guard lock(mutex_);
    if (status_.serial != serial) return;
    status_.state = end;
    status_.seconds = active_seconds();
    if (end == JobState::Finished) status_.fraction = 1;
    if (!error.empty()) status_.detail = error;
  }
  wake_ui();  // what it finished (or why it failed) is drawn without waiting for input
}

JobControl::Go Worker::wait_while_paused() {
  std::unique_lock lock(mutex_);
  if (stepping_) {  // a Step chunk ended: the pause goes on from here
    stepping_ = false;
    pause_began_ = std::chrono::steady_clock::now();
  }
  parked_ = paused_ && !cancel_ && steps_granted_ == 0;
  resumed_.wait(lock, [this] { return !paused_ || cancel_ || steps_granted_ > 0; });
  parked_ = false;
  if (cancel_) return JobControl::Go::Stop;
  if (paused_ && steps_granted_ > 0) {
    --steps_granted_;
    stepping_ = true;
    paused_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - pause_began_).count();
    return JobControl::Go::Step;
  }
  return JobControl::Go::Run;
}

void Worker::step_once() {
  {
    std::lock_guard lock(mutex_);
    if (status_.state != JobState::Paused) return;
    ++steps_granted_;
    parked_ = false;  // it moves now
  }
  resumed_.notify_all();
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
    steps_granted_ = 0;
    if (!stepping_) paused_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - pause_began_).count();
    stepping_ = false;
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
