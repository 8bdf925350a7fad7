#pragma once
// The object game's views computed off the UI thread: network passes over 58 pictures per goal
// take a third of a second, the Laws view's 64 tasks seconds, and a network trained live
// changes the set at every report. The window draws the last data computed until the next.
#include <memory>

#include "game_content.hpp"
#include "worker.hpp"

namespace ta::app {

class GameFigureWorker {
 public:
  // The data for the content as it is now when computed; else the last data (to draw until the
  // new one arrives; nullptr before any). Starts the computation when none runs: a newer moment
  // waits for the running one to end, so the UI thread never waits.
  std::shared_ptr<const GameFigureData> get(const GameContent& g, bool laws);
  // The last data computed, whatever it is for.
  std::shared_ptr<const GameFigureData> last() const { return latest_.get(); }
  // The data answers for the content as it is now (or its computation failed: nothing to wait for).
  bool settled(const GameContent& g, bool laws) const;
  // Why the computation for the content as it is now failed ("" when it did not).
  std::string error(const GameContent& g) const;
  bool busy() const { return worker_.busy(); }

 private:
  Latest<GameFigureData> latest_;  // before worker_: the job publishes here until the worker joins
  Worker worker_;
  std::uint64_t asked_views_ = 0, asked_starts_ = 0;  // the keys of the last computation started
};

}  // namespace ta::app
