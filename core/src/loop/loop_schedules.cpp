// When the probes and writers are due: their schedules from t = 0, after a restart, and the
// samples of a step.
#include <algorithm>
#include <cmath>
#include <limits>

#include "loop_internal.hpp"
#include "quicksand/loop/coupled_loop.hpp"
#include "quicksand/parallel/gathered_state.hpp"

namespace quicksand {

using loop_detail::time_epsilon;

namespace {
// The first time at or after t (s) at which a scheduled model that has not sampled yet is due:
// as if it had run from t = 0 (its grid of multiples of `every`, or its listed times), or now
// when every = 0.
template <class I>
double first_due(const Scheduled<I>& s, double t, double dt) {
  if (s.at.empty()) return s.every > 0 ? std::ceil((t - time_epsilon * dt) / s.every) * s.every : t;
  const auto next = std::lower_bound(s.at.begin(), s.at.end(), t - time_epsilon * dt);
  return next == s.at.end() ? std::numeric_limits<double>::infinity() : *next;
}

// The time a scheduled model is next due after sampling at time t (s) with DEM step dt (s): the
// next listed time after this step (infinity when none is left), the next step (every = 0), or
// the next multiple of `every` (kept on the grid from t = 0). Only times are kept, no index, so
// that a checkpoint's next times resume any schedule.
template <class I>
double next_due(const Scheduled<I>& s, double next, double t, double dt) {
  if (!s.at.empty()) {
    const auto later = std::upper_bound(s.at.begin(), s.at.end(), t + time_epsilon * dt);
    return later == s.at.end() ? std::numeric_limits<double>::infinity() : *later;
  }
  if (s.every == 0) return t + 0.5 * dt;  // due at the next step, not again at this one after a restart
  return next + s.every;
}
}  // namespace

// A case resumed with other probes or writers than the checkpoint's (allowed: the outputs may
// differ): the checkpoint's due times go to the models at their places, models beyond them
// start at their first due time from now (first_due()).
void CoupledLoop::resume_schedules(double t, double dt) {
  for (std::size_t i = next_probe_.size(); i < models_.probes.size(); ++i)
    next_probe_.push_back(first_due(models_.probes[i], t, dt));
  for (std::size_t i = next_writer_.size(); i < models_.writers.size(); ++i)
    next_writer_.push_back(first_due(models_.writers[i], t, dt));
  next_probe_.resize(models_.probes.size());
  next_writer_.resize(models_.writers.size());
}

// Over ranks, the probes and writers run on rank 0, on the whole state gathered there when one
// is due (the due times are the same on every rank).
void CoupledLoop::sample_due() {
  const double t = state_.step.time;
  bool checked = false;  // the state is checked once before the first sample that is due
  auto check_once = [&] {
    if (!checked) check_blow_up();
    checked = true;
  };
  bool due = false;
  for (std::size_t i = 0; i < models_.probes.size(); ++i) due = due || t + time_epsilon * steps_.dem >= next_probe_[i];
  for (std::size_t i = 0; i < models_.writers.size(); ++i)
    due = due || (t + time_epsilon * steps_.dem >= next_writer_[i] && triggers_.regular(i));
  std::unique_ptr<parallel::GatheredState> whole;
  if (split_ && due) {
    check_once();
    whole = gathered();
  }
  if (split_ && !whole) {  // another rank samples: only the due times move on
    for (std::size_t i = 0; i < models_.probes.size(); ++i)
      if (t + time_epsilon * steps_.dem >= next_probe_[i]) next_probe_[i] = next_due(models_.probes[i], next_probe_[i], t, steps_.dem);
    for (std::size_t i = 0; i < models_.writers.size(); ++i)
      if (t + time_epsilon * steps_.dem >= next_writer_[i] && triggers_.regular(i))
        next_writer_[i] = next_due(models_.writers[i], next_writer_[i], t, steps_.dem);
    return;
  }
  const SimulationState& state = whole ? whole->state : state_;
  for (std::size_t i = 0; i < models_.probes.size(); ++i) {
    if (t + time_epsilon * steps_.dem < next_probe_[i]) continue;
    check_once();
    ScopedPhase timed(timer_, Phase::probes);
    models_.probes[i].model->sample(state);
    next_probe_[i] = next_due(models_.probes[i], next_probe_[i], t, steps_.dem);
    pass_failure_news(i, t);
    if (triggers_.is_source(i)) triggers_.keep(state);
  }
  for (std::size_t i = 0; i < models_.writers.size(); ++i) {
    if (t + time_epsilon * steps_.dem < next_writer_[i] || !triggers_.regular(i)) continue;
    check_once();
    ScopedPhase timed(timer_, Phase::writers);
    models_.writers[i].model->write(state);
    next_writer_[i] = next_due(models_.writers[i], next_writer_[i], t, steps_.dem);
  }
  // Over ranks the failure snapshots are checked at the samples (where rank 0 has the whole state).
  if (triggers_.active() && (!split_ || whole)) {
    ScopedPhase timed(timer_, Phase::writers);
    if (triggers_.write_due(state, models_, *files_)) checked = true;
  }
  if (checked) files_->check();  // something was sampled: a write the disk refused ends the run now
}

void CoupledLoop::pass_failure_news(std::size_t probe, double now) {
  for (FailureNews& news : events_.take_failure_news()) {
    news.source = probe;
    triggers_.observe(news, now);
  }
}

}  // namespace quicksand
