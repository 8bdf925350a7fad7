// The worker thread and its snapshots; run under ThreadSanitizer in CI.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "jobs.hpp"
#include "learning.hpp"
#include "map_catalog.hpp"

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
  LearnOptions opt;
  // slowed to about 0.4 s, so the UI thread below surely reads while the worker writes
  worker.start("train", training_job(w, b.names, b.sets, LearnerKind::Eql, opt, 3, out, 200'000));
  // the UI thread: read every snapshot it can while the worker writes new ones
  double checksum = 0;
  std::size_t seen = 0;
  std::uint64_t last_version = 0;
  while (worker.busy()) {
    if (out.version() != last_version) {
      last_version = out.version();
      const auto snap = out.get();
      for (const auto& e : snap->bases) checksum += e.q[0];
      checksum += snap->sup.q.back() + snap->inf.q.back();
      ++seen;
    }
    const JobStatus st = worker.status();
    CHECK(st.samples >= 0);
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
  LearnOptions opt;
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
  MESSAGE("cancel returned after " << ms << " ms");
  CHECK(ms < 1000);
  CHECK(worker.status().state == JobState::Cancelled);
  CHECK_FALSE(worker.busy());
}

TEST_CASE("a new job cancels the running one; a failing job reports its error; the destructor joins a running job") {
  const auto w = four_rooms(0.3);
  const BaseTasks b = bases_of(*w);
  Latest<TrainingSnapshot> out;
  LearnOptions opt;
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
  worker.start("forty", experiment_job("forty-goals", 50, 1, exp));
  std::this_thread::sleep_for(20ms);
  worker.cancel();
  CHECK(worker.status().state == JobState::Cancelled);
  CHECK(exp.get()->name == "samples");  // nothing half-done was published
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
  worker.start("slow", training_job(w, b.names, b.sets, LearnerKind::Model, {}, 1, out, rate));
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
  CHECK(secs >= 0.9 * static_cast<double>(steps) / rate);
  CHECK(versions >= 3);
  CHECK(out.get()->samples == steps);
  CHECK(out.get()->bases[0].q == fast.get()->bases[0].q);
}
