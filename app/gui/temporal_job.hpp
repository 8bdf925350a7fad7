#pragma once
// A map document's temporal formula judged on the worker (beyond the thesis, its section 6.1):
// the product's oracle, the planner and the skill machine on the trained EVFs, and the planner's
// episodes from the content's starts, published as a snapshot the views draw.
#include <memory>
#include <string>
#include <vector>

#include "map_content.hpp"
#include "temporal_views.hpp"
#include "worker.hpp"

namespace ta::app {

struct TemporalSnapshot {
  // what it was computed from: it is current while these are the content's
  std::shared_ptr<const TrainingSnapshot> trained;
  std::string formula;
  std::vector<std::size_t> starts;
  figures::MapTemporalScene view;
  std::string error;  // the product refused (e.g. a dsp class without a step cost)
  bool current_for(const MapContent& c) const { return trained == c.trained() && formula == c.expression().text && starts == c.starts(); }
};

// The job for the content's current formula (it must be temporal, with EVFs).
Worker::Job temporal_job(const MapContent& c, Latest<TemporalSnapshot>& out);

}  // namespace ta::app
