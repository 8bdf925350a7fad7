// The worker thread and its snapshots; run under ThreadSanitizer in CI.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "jobs.hpp"
#include "rate_limiter.hpp"
#include "learn/learning.hpp"
#include "problem/map_catalog.hpp"

using namespace ta;
using namespace ta::app;
using namespace std::chrono_literals;

namespace {

std::shared_ptr<const World> four_rooms(double slip = 0) {
  WorldSettings s;
  s.slip = slip;
  return make_world(load_shipped_map("four-rooms"), s);
}

BaseTasks bases_of(const World& w) { return named_boolean_tasks(w.map()); }

template <class Pred>
bool eventually(Pred pred, std::chrono::milliseconds limit = 20s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(1ms);
  }
  return pred();
}

}  // namespace

TEST_CASE("training on the worker publishes snapshots the UI reads while it learns; the last equals learn_tables") {
  const auto w = four_rooms();
  const BaseTasks b = bases_of(*w);
  Latest<TrainingSnapshot> out;
  Worker worker;
  LearnerOptions opt;
  // slowed to about 0.4 s, so the UI thread below surely reads while the worker writes
  worker.start("train", training_job(w, b.names, b.sets, LearnerKind::Eql, opt, 3, out, make_rate(200'000)));
  // the UI thread: read every snapshot it can while the worker writes new ones
  double checksum = 0;
  std::size_t seen = 0;
  std::uint64_t last_version = 0;
  long last_samples = 0;
  while (worker.busy()) {
    if (out.version() != last_version) {
      last_version = out.version();
      const auto snap = out.get();
      for (const auto& e : snap->bases) checksum += e.q[0];
      checksum += snap->sup.q.back() + snap->inf.q.back();
      ++seen;
    }
    // progress only grows
    const JobStatus st = worker.status();
    CHECK(st.samples >= last_samples);
    last_samples = st.samples;
    std::this_thread::sleep_for(200us);
  }
  const auto last = out.get();
  REQUIRE(last);
  CHECK(worker.status().state == JobState::Finished);
  CHECK(last->finished);
  CHECK(last->generation == 3);
  std::vector<Task> tasks;
  for (const auto& s : b.sets) tasks.push_back(boolean_task(s, w->family.spec()));
  tasks.push_back(task_sup(w->domain.goal_count(), w->family.spec()));
  const LearnedTables whole = learn_tables(w->family, tasks, LearnerKind::Eql, opt);
  CHECK(last->samples == whole.samples);
  CHECK(last->bases[0].q == whole.evfs[0].q);
  CHECK(last->sup.q == whole.evfs.back().q);
  CHECK(last->inf.q == inf_from_sup(w->family, whole.evfs.back()).q);
  CHECK(seen >= 5);
  MESSAGE("snapshots read while training: " << seen << " (checksum " << checksum << ")");
}

TEST_CASE("pause holds the learner still, resume continues, cancel stops at once") {
  const auto w = four_rooms();
  const BaseTasks b = bases_of(*w);
  Latest<TrainingSnapshot> out;
  Worker worker;
  LearnerOptions opt;
  opt.max_steps = 2'000'000'000;  // far more than needed: the job runs until cancelled
  opt.epsilon = 1.0;
  // an unreachable target is not possible; slip makes convergence slow enough to observe
  const auto slippery = four_rooms(0.3);
  worker.start("train", training_job(slippery, b.names, b.sets, LearnerKind::Stream, opt, 1, out));
  REQUIRE(eventually([&] { return worker.status().samples > 0; }));
  worker.pause();
  CHECK(worker.status().state == JobState::Paused);
  REQUIRE(eventually([&] { return worker.parked(); }));  // the chunk in flight has finished
  const long held = worker.status().samples;
  std::this_thread::sleep_for(100ms);
  CHECK(worker.status().samples == held);
  worker.resume();
  CHECK(eventually([&] { return worker.status().samples > held; }));
  const auto t0 = std::chrono::steady_clock::now();
  worker.cancel();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  MESSAGE("cancel returned after " << ms << " ms (bench --only app-training measures it: cancel_ms)");
  CHECK(worker.status().state == JobState::Cancelled);
  const long stopped = worker.status().samples;
  std::this_thread::sleep_for(50ms);
  CHECK(worker.status().samples == stopped);  // nothing runs after cancel returned
  CHECK_FALSE(worker.busy());
}

TEST_CASE("a new job cancels the running one; a failing job reports its error; the destructor joins a running job") {
  const auto w = four_rooms(0.3);
  const BaseTasks b = bases_of(*w);
  Latest<TrainingSnapshot> out;
  LearnerOptions opt;
  opt.max_steps = 2'000'000'000;
  {
    Worker worker;
    worker.start("first", training_job(w, b.names, b.sets, LearnerKind::Stream, opt, 1, out));
    REQUIRE(eventually([&] { return worker.status().samples > 0; }));
    worker.start("second", [](JobControl& c) { c.report(0.5, 42, "half"); });
    REQUIRE(eventually([&] { return !worker.busy(); }));
    CHECK(worker.status().title == "second");
    CHECK(worker.status().samples == 42);
    CHECK(worker.status().state == JobState::Finished);
    worker.start("broken", [](JobControl&) { throw std::runtime_error("no such goal"); });
    REQUIRE(eventually([&] { return !worker.busy(); }));
    CHECK(worker.status().state == JobState::Failed);
    CHECK(worker.status().detail == "no such goal");
    worker.start("left running", training_job(w, b.names, b.sets, LearnerKind::Stream, opt, 2, out));
    REQUIRE(eventually([&] { return worker.status().samples > 0; }));
  }  // the worker goes out of scope mid-training
  REQUIRE(out.get());
  CHECK(out.get()->generation >= 1);
}

TEST_CASE("laws and experiments run on the worker and can be cancelled") {
  const auto w = four_rooms();
  const BaseTasks b = bases_of(*w);
  Latest<TrainingSnapshot> trained;
  Worker worker;
  worker.start("exact", training_job(w, b.names, b.sets, LearnerKind::Exact, {}, 5, trained));
  REQUIRE(eventually([&] { return !worker.busy(); }));
  Latest<LawSnapshot> laws;
  worker.start("laws", laws_job(trained.get(), laws));
  REQUIRE(eventually([&] { return !worker.busy(); }));
  REQUIRE(laws.get());
  CHECK(laws.get()->generation == 5);
  for (const auto& l : laws.get()->report.laws) CHECK(l.max_error <= 1e-12);
  Latest<ExperimentSnapshot> exp;
  worker.start("samples", experiment_job("samples", 2, 1, exp));
  REQUIRE(eventually([&] { return !worker.busy(); }, 60s));
  REQUIRE(exp.get());
  CHECK(exp.get()->samples.eql.size() == 2);
  const std::uint64_t published = exp.version();
  worker.start("forty", experiment_job("forty-goals", 50, 1, exp));
  REQUIRE(eventually([&] { return worker.status().fraction > 0; }, 60s));  // at least one run done
  worker.cancel();
  CHECK(worker.status().state == JobState::Cancelled);
  // a cancelled experiment publishes nothing: the samples result stands, unchanged
  CHECK(exp.version() == published);
  CHECK(exp.get()->samples.eql.size() == 2);
}

TEST_CASE("a slowed-down training keeps to its rate, shows many snapshots and still ends with the same tables") {
  const auto w = four_rooms();
  const BaseTasks b = bases_of(*w);
  Latest<TrainingSnapshot> out, fast;
  Worker worker;
  worker.start("fast", training_job(w, b.names, b.sets, LearnerKind::Model, {}, 1, fast));
  REQUIRE(eventually([&] { return !worker.busy(); }));
  const long steps = fast.get()->samples;  // about 650 for the model learner
  const double rate = 4000;                // steps a second
  const auto t0 = std::chrono::steady_clock::now();
  worker.start("slow", training_job(w, b.names, b.sets, LearnerKind::Model, {}, 1, out, make_rate(rate)));
  std::uint64_t versions = 0, seen = 0;
  while (worker.busy()) {
    if (out.version() != seen) {
      seen = out.version();
      ++versions;
    }
    std::this_thread::sleep_for(1ms);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  MESSAGE(steps << " steps at " << rate << " steps/s took " << secs << " s, " << versions << " snapshots seen");
  // the first chunk (a fiftieth of a second's steps) goes at once, the rest at the rate
  CHECK(secs >= 0.95 * static_cast<double>(steps - static_cast<long>(rate / 50)) / rate);
  CHECK(versions >= 3);
  CHECK(out.get()->samples == steps);
  CHECK(out.get()->bases[0].q == fast.get()->bases[0].q);
}

TEST_CASE("the rate limiter: a burst at most, no credit for a pause, a new rate at the next chunk") {
  using clock = RateLimiter::clock;
  RateLimiter limiter(0.05);
  const clock::time_point t0{};
  CHECK(limiter.take(1000, t0, 20) == 20);  // the first chunk at once
  CHECK(limiter.take(1000, t0, 20) == 0);
  // a 10 s pause: the credit is capped at 50 ms worth, not 10,000 steps
  long after_pause = 0;
  const clock::time_point t1 = t0 + std::chrono::seconds(10);
  for (int i = 0; i < 10; ++i) after_pause += limiter.take(1000, t1, 20);
  CHECK(after_pause == 50);
  // one simulated second at 1 ms ticks: 1000 steps; then at 10k steps/s: 10,000
  long steps = 0;
  for (int ms = 1; ms <= 1000; ++ms) steps += limiter.take(1000, t1 + std::chrono::milliseconds(ms), 20);
  CHECK(steps == doctest::Approx(1000).epsilon(0.02));
  steps = 0;
  for (int ms = 1001; ms <= 2000; ++ms) steps += limiter.take(10'000, t1 + std::chrono::milliseconds(ms), 200);
  CHECK(steps == doctest::Approx(10'000).epsilon(0.02));
  CHECK(limiter.take(0, t1, 20'000) == 20'000);  // full speed
}

TEST_CASE("a slowed training: pause and resume do not jump ahead, a new speed applies while it runs, Step does one chunk") {
  const auto w = four_rooms(0.3);  // slip: far from converged for the whole test
  const BaseTasks b = bases_of(*w);
  Latest<TrainingSnapshot> out;
  Worker worker;
  LearnerOptions opt;
  opt.max_steps = 2'000'000'000;
  const Rate rate = make_rate(1000);
  worker.start("slow", training_job(w, b.names, b.sets, LearnerKind::Stream, opt, 1, out, rate));
  std::this_thread::sleep_for(300ms);
  worker.pause();
  REQUIRE(eventually([&] { return worker.parked(); }));
  const JobStatus at_pause = worker.status();
  std::this_thread::sleep_for(700ms);
  CHECK(worker.status().seconds == doctest::Approx(at_pause.seconds).epsilon(1e-6));  // a pause is not running time
  worker.resume();
  std::this_thread::sleep_for(300ms);
  const JobStatus st = worker.status();
  MESSAGE("1k steps/s: " << at_pause.samples << " steps before the pause, " << st.samples << " after; " << st.seconds << " s running");
  // the job's own running time bounds its steps (however slowly this machine ran the test):
  // no jump ahead at the start, and no credit for the pause's 0.7 s after it
  CHECK(st.samples <= static_cast<long>(1000 * st.seconds) + 100);
  CHECK(st.samples - at_pause.samples <= static_cast<long>(1000 * (st.seconds - at_pause.seconds)) + 100);
  // a new speed while it runs: the next chunk is a second's worth at that speed
  worker.pause();
  REQUIRE(eventually([&] { return worker.parked(); }));
  rate->store(50'000);
  long held = worker.status().samples;
  worker.step_once();
  REQUIRE(eventually([&] { return worker.parked() && worker.status().samples > held; }));
  CHECK(worker.status().samples == held + step_chunk(50'000));
  // Step while paused: exactly one chunk (a second's worth at the rate), then paused again
  rate->store(1000);
  held = worker.status().samples;
  const double before = worker.status().seconds;
  worker.step_once();
  REQUIRE(eventually([&] { return worker.parked() && worker.status().samples > held; }));
  CHECK(worker.status().samples == held + step_chunk(1000));
  // the chunk's time counts as running (1,000 steps at 1,000 a second sleep at least 0.9 s), so
  // steps/s does not rise while the clock stands still
  CHECK(worker.status().seconds >= before + 0.5);
  CHECK(worker.status().state == JobState::Paused);
  CHECK(out.get()->samples == held + 1000);  // the step's result is published at once
  std::this_thread::sleep_for(100ms);
  CHECK(worker.status().samples == held + 1000);
  worker.cancel();
}

TEST_CASE("training reports the share of entries converged per table; a finished run has all of them") {
  const auto w = four_rooms();
  const BaseTasks b = bases_of(*w);
  Latest<TrainingSnapshot> out;
  Worker worker;
  const Rate rate = make_rate(20'000);
  worker.start("paused", training_job(w, b.names, b.sets, LearnerKind::Eql, {}, 1, out, rate), true);
  CHECK(worker.status().state == JobState::Paused);
  worker.step_once();  // 20,000 steps: T partly learned, L and Q̄_SUP not started
  REQUIRE(eventually([&] { return out.get() != nullptr && worker.parked(); }));
  const auto mid = out.get();
  REQUIRE(mid->converged_fraction.size() == 3);
  CHECK(mid->converged_fraction[1] == 0.0);
  CHECK(mid->converged_fraction[2] == 0.0);
  const JobStatus st = worker.status();
  MESSAGE("after one step of 20k: " << st.detail << " (" << st.fraction << ")");
  CHECK(st.detail.find("learning T (1 of 3)") != std::string::npos);
  CHECK(st.detail.find("L waiting") != std::string::npos);
  CHECK(st.fraction < 0.5);
  rate->store(0);  // the rest at full speed
  worker.resume();
  REQUIRE(eventually([&] { return !worker.busy(); }, 60s));
  const auto last = out.get();
  CHECK(last->finished);
  for (double f : last->converged_fraction) CHECK(f == 1.0);
  CHECK(worker.status().fraction == 1.0);
}
