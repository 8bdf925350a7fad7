#include "temporal_job.hpp"

namespace ta::app {

Worker::Job temporal_job(const MapContent& c, Latest<TemporalSnapshot>& out) {
  auto snap = std::make_shared<TemporalSnapshot>();
  snap->trained = c.trained();
  snap->formula = c.expression().text;
  snap->starts = c.starts();
  const BaseTasks bases = c.bases();
  return [snap, bases, &out](JobControl& control) {
    const TrainingSnapshot& t = *snap->trained;
    const TaskFamily& family = t.world->family;
    try {
      const EvfSource evfs = table_source(family, t.bases, t.sup);
      snap->view = figures::map_temporal_scene(family, bases, snap->formula, evfs, t.finished ? "EVFs: " + t.source : "EVFs partly learned", TemporalAgent::Planner,
                                               snap->starts, [&control] { control.check(); });
    } catch (const TemporalTaskError& e) {
      snap->error = e.what();
    }
    out.publish(snap);
  };
}

}  // namespace ta::app
