#pragma once
// One background thread for everything slow (training, experiments, law checks). The UI thread
// starts jobs, pauses, resumes and cancels them, and only ever reads what a job published:
// immutable snapshots behind shared_ptr<const T>, swapped in under a mutex.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace ta::app {

// Called from any thread whenever a job reports, publishes or ends, so a window that sleeps until
// its next event wakes to draw what changed (the app sets glfwPostEmptyEvent; nothing by default).
void set_wake_hook(void (*hook)());
void wake_ui();

// The latest value a producer published; readers get a shared, never-changing snapshot.
template <class T>
class Latest {
 public:
  void publish(std::shared_ptr<const T> value) {
    {
      std::lock_guard lock(mutex_);
      value_ = std::move(value);
      ++version_;
    }
    wake_ui();
  }
  std::shared_ptr<const T> get() const {
    std::lock_guard lock(mutex_);
    return value_;
  }
  std::uint64_t version() const {
    std::lock_guard lock(mutex_);
    return version_;
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const T> value_;
  std::uint64_t version_ = 0;
};

enum class JobState { Idle, Running, Paused, Finished, Cancelled, Failed };
const char* job_state_name(JobState s);

struct JobStatus {
  std::string title;
  JobState state = JobState::Idle;
  double fraction = 0;          // 0..1, or < 0 when unknown
  long samples = 0;             // environment steps so far
  double samples_per_second = 0;
  double seconds = 0;           // running time, pauses excluded
  std::string detail;           // what the job is doing now, or its error
  std::uint64_t serial = 0;     // which start() this status belongs to
  bool active() const { return state == JobState::Running || state == JobState::Paused; }
};

class JobCancelled : public std::exception {
 public:
  const char* what() const noexcept override { return "cancelled"; }
};

// What a job sees of its worker: whether to stop, and where to report progress.
class JobControl {
 public:
  enum class Go { Run, Step, Stop };
  // Blocks while paused. Run: carry on; Step: paused, but the user asked for one chunk (do it,
  // then look again); Stop: cancelled, the job should return.
  Go wait();
  // Blocks while paused; true once the job was cancelled (the job should return).
  bool stop_requested();
  // Throws JobCancelled when stop_requested(): for jobs deep inside a loop they do not own.
  void check();
  // Without blocking: the job was cancelled (a Step chunk, which runs while paused, looks here).
  bool cancelled() const;
  void report(double fraction, long samples, const std::string& detail);

 private:
  friend class Worker;
  explicit JobControl(class Worker& w) : worker_(&w) {}
  Worker* worker_;
};

class Worker {
 public:
  using Job = std::function<void(JobControl&)>;
  Worker() = default;
  ~Worker();  // cancels the running job and joins: nothing outlives the window
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // Cancels any running job (waiting for it to return), then runs this one on the thread
  // (paused from the start when asked: the job waits at its first look).
  void start(const std::string& title, Job job, bool paused = false);
  void pause();
  void resume();
  // While paused: lets the job through its next look once (JobControl::wait says Step).
  void step_once();
  void cancel();  // returns once the job has stopped
  JobStatus status() const;
  bool busy() const { return status().active(); }
  // Paused and the job is waiting at its next look (its last report stands): nothing moves now.
  bool parked() const;

 private:
  friend class JobControl;
  void join();
  void run(Job job, std::uint64_t serial);
  JobControl::Go wait_while_paused();  // on the worker thread
  double active_seconds() const;       // since start, pauses excluded, Step chunks included (mutex held)

  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable resumed_;
  std::atomic<bool> cancel_{false};
  bool paused_ = false;
  bool parked_ = false;  // the job thread waits in wait_while_paused
  int steps_granted_ = 0;
  bool stepping_ = false;  // a Step chunk runs during a pause: its time counts as running
  JobStatus status_;
  std::uint64_t serial_ = 0;
  std::chrono::steady_clock::time_point started_;
  double paused_seconds_ = 0;
  std::chrono::steady_clock::time_point pause_began_;
};

}  // namespace ta::app
