#include "quicksand/loop/snapshot_triggers.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "quicksand/dem/contact_graph.hpp"
#include "quicksand/errors.hpp"

namespace quicksand {

namespace {
// Times within this of each other are equal (sums of many DEM steps), s.
constexpr double same_time = 1e-12;

ParameterError refused(const std::string& pointer, const std::string& what, const std::string& fix) {
  return ParameterError({pointer + "/failure_snapshots", what, {fix}});
}
}  // namespace

namespace {
// The pairs of `from` whose spheres touch (dem::spheres_touch, as dem::touching_contacts), with their forces and history, into `to` (its memory reused). The
// generation is changed so that no cache of pair indices takes `to` for `from`.
void copy_touching_pairs(const dem::PairList& from, const ParticleArrays& p, dem::PairList& to) {
  const std::size_t stride = from.stride;
  to.stride = stride, to.generation = ~from.generation;
  to.i.clear(), to.j.clear(), to.history.clear(), to.normal_force.clear(), to.tangential_force.clear();
  to.tangential_vector.clear(), to.sliding.clear();
  for (std::size_t k = 0; k < from.size(); ++k) {
    const std::uint32_t i = from.i[k], j = from.j[k];
    if (!dem::spheres_touch(p, i, j)) continue;
    to.i.push_back(i), to.j.push_back(j);
    to.history.insert(to.history.end(), from.history.begin() + static_cast<std::ptrdiff_t>(k * stride),
                      from.history.begin() + static_cast<std::ptrdiff_t>((k + 1) * stride));
    if (k < from.normal_force.size()) to.normal_force.push_back(from.normal_force[k]);
    if (k < from.tangential_force.size()) to.tangential_force.push_back(from.tangential_force[k]);
    if (3 * k + 2 < from.tangential_vector.size())
      to.tangential_vector.insert(to.tangential_vector.end(), from.tangential_vector.begin() + static_cast<std::ptrdiff_t>(3 * k),
                                  from.tangential_vector.begin() + static_cast<std::ptrdiff_t>(3 * k + 3));
    if (k < from.sliding.size()) to.sliding.push_back(from.sliding[k]);
  }
}
}  // namespace

void SnapshotTriggers::setup(const CaseModels& models) {
  std::optional<std::size_t> named;
  const auto add = [&](bool writer, std::size_t i, const auto& s) {
    if (!s.failure) return;
    if (s.failure->probe) {
      const std::size_t p = *s.failure->probe;
      if (p >= models.probes.size() || !models.probes[p].model->publishes_failure_windows())
        throw refused(s.pointer, fmt::format("/probes/{} is no probe that publishes failure windows", p),
                      "name the index of a probe.shear in /probes");
      if (named && *named != p)
        throw refused(s.pointer, "every failure_snapshots must follow the same probe", "give each the same 'probe'");
      named = p;
    }
    triggers_.push_back({writer, i, s.pointer, s.type, *s.failure, {}});
    most_lead_ = std::max(most_lead_, s.failure->lead);
    most_kept_ = std::max(most_kept_, s.failure->buffer);
  };
  for (std::size_t i = 0; i < models.probes.size(); ++i) {
    const auto& p = models.probes[i];
    if (p.failure && !p.model->has_snapshots())
      throw refused(p.pointer, fmt::format("probe.{} has no snapshot outputs to write around a failure", p.type),
                    "remove failure_snapshots here (probes with histograms or maps take it)");
    add(false, i, p);
  }
  for (std::size_t i = 0; i < models.writers.size(); ++i) add(true, i, models.writers[i]);
  if (triggers_.empty()) return;
  if (named) {
    source_ = *named;
    return;
  }
  for (std::size_t i = 0; i < models.probes.size(); ++i)
    if (models.probes[i].model->publishes_failure_windows()) {
      source_ = i;
      return;
    }
  throw refused(triggers_.front().pointer, "no probe of the case publishes failure windows",
                "add a probe.shear to /probes");
}

bool SnapshotTriggers::regular(std::size_t writer) const {
  for (const auto& t : triggers_)
    if (t.writer && t.index == writer) return t.spec.regular;
  return true;
}

void SnapshotTriggers::observe(const FailureNews& news, double now) {
  if (!active() || news.source != source_) return;
  news_ = news;
  if (!news.restored || !news.first) return;
  // The run that wrote the checkpoint wrote pre- and during-failure when the window opened, and
  // post-failure when it was due.
  for (auto& t : triggers_) {
    t.done[0] = t.done[1] = true;
    t.done[2] = news.first->closed && news.first->end + t.spec.lag <= now + same_time;
  }
  kept_.clear();
}

void SnapshotTriggers::keep(const SimulationState& state) {
  if (!active() || (news_ && news_->first)) return;  // the pre-failure snapshots are written
  // A state dropped earlier is reused (assigning into its arrays keeps their memory), and only the
  // touching pairs are kept: the snapshots' writers and probes see no other, and the candidate
  // list is several times longer (on the reduced study's 10k-sphere layer a kept state costs
  // about 2 ms for the particles and 5 ms for the touching pairs; docs/benchmarks.md).
  Kept& k = kept_.emplace_back();
  if (!spare_.empty()) k = std::move(spare_.back()), spare_.pop_back();
  k.state = state;
  if (state.pairs) copy_touching_pairs(*state.pairs, state.particles, k.pairs);
  if (state.wall_pairs) k.wall_pairs = *state.wall_pairs;
  k.state.pairs = state.pairs ? &k.pairs : nullptr;
  k.state.wall_pairs = state.wall_pairs ? &k.wall_pairs : nullptr;
  // The pre-failure target of any window to come is at least the candidate maximum minus the
  // longest lead: keep the last state at or before it and everything after.
  const double target = (news_ ? news_->candidate_time : state.step.time) - most_lead_;
  while (kept_.size() >= 2 && kept_[1].state.step.time <= target + same_time) drop_oldest();
  if (kept_.size() > most_kept_) {
    drop_oldest();
    if (!warned_)
      spdlog::warn("failure_snapshots: more than {} states to keep (a long fall before a window opens); the "
                   "pre-failure snapshot may come later than its lead asks (failure_snapshots.json says when)",
                   most_kept_);
    warned_ = true;
  }
}

void SnapshotTriggers::drop_oldest() {
  if (spare_.empty()) spare_.push_back(std::move(kept_.front()));  // one spare is all keep() needs
  kept_.pop_front();
}

const SimulationState& SnapshotTriggers::pre_failure_state(double target, const SimulationState& now) const {
  const SimulationState* chosen = kept_.empty() ? &now : &kept_.front().state;
  for (const auto& k : kept_)
    if (k.state.step.time <= target + same_time) chosen = &k.state;
  return *chosen;
}

void SnapshotTriggers::write(Trigger& t, std::size_t label, const SimulationState& state, double target,
                             CaseModels& models) {
  if (t.writer)
    models.writers[t.index].model->write(state);
  else
    models.probes[t.index].model->snapshot(state, labels[label]);
  t.done[label] = true;
  record_.push_back({{"model", t.pointer}, {"type", t.type}, {"label", labels[label]}, {"target_time_s", target},
                     {"time_s", state.step.time}});
}

bool SnapshotTriggers::write_due(const SimulationState& state, CaseModels& models, io::OutputFiles& files) {
  if (!active() || !news_ || !news_->first) return false;
  const FailureWindowTimes& w = *news_->first;
  const double now = state.step.time;
  const std::size_t before = record_.size();
  for (auto& t : triggers_) {
    if (!t.done[0]) write(t, 0, pre_failure_state(w.start - t.spec.lead, state), w.start - t.spec.lead, models);
    if (!t.done[1]) write(t, 1, state, w.detected, models);
    if (!t.done[2] && w.closed && now + same_time >= w.end + t.spec.lag) write(t, 2, state, w.end + t.spec.lag, models);
  }
  if (record_.size() == before) return false;
  kept_.clear();  // the pre-failure snapshots are written
  const nlohmann::json j = {{"source", fmt::format("/probes/{}", source_)},
                              {"first_window", {{"start_time_s", w.start}, {"detected_time_s", w.detected},
                                                {"end_time_s", w.end}, {"closed", w.closed}}},
                              {"snapshots", record_}};
  files.write_file("failure_snapshots.json", j.dump(2) + "\n");
  return true;
}

}  // namespace quicksand
