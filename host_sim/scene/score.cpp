#include "tauguard/host_sim/scene/median.hpp"
#include "tauguard/host_sim/scene/score.hpp"

#include <algorithm>
#include <stdexcept>

namespace tauguard::sim {

const char* column_name(int column) {
  if (column < 0 || column >= kScoredColumns) throw std::out_of_range("column_name: no column " + std::to_string(column));
  return column == kCombinedColumn ? "decision" : detector::family_name(static_cast<detector::Family>(column));
}

Scorer::Scorer(int dof, double sample_time_s, double grace_s, std::uint8_t enabled_mask)
    : dof_(dof), sample_time_(sample_time_s), grace_(grace_s), enabled_(enabled_mask) {
  if (dof < 1 || dof > kMaxScoredJoints) {
    throw std::invalid_argument("Scorer: dof " + std::to_string(dof) + " outside 1.." + std::to_string(kMaxScoredJoints));
  }
  if (!(sample_time_s > 0)) throw std::invalid_argument("Scorer: sample time must be positive");
  if (!(grace_s >= 0)) throw std::invalid_argument("Scorer: grace time must be >= 0");
  watched_.fill((1u << dof) - 1u);
}

void Scorer::watch(int family, std::uint32_t joint_bits) {
  if (family < 0 || family >= kCombinedColumn) throw std::out_of_range("Scorer::watch: no family " + std::to_string(family));
  watched_[static_cast<std::size_t>(family)] = joint_bits;
  // The decision watches what any enabled family watches.
  std::uint32_t all = 0;
  for (int f = 0; f < kCombinedColumn; ++f) {
    if (enabled_ & (1u << f)) all |= watched_[static_cast<std::size_t>(f)];
  }
  watched_[kCombinedColumn] = all;
}

void Scorer::cycle(double t, const std::uint8_t* crossed, bool decision, int decision_joint) {
  Cycle c{cycles_, t, 0, {}, {}};
  for (int col = 0; col < kScoredColumns; ++col) c.distal[col] = -1;
  for (int j = 0; j < dof_; ++j) {
    c.any = static_cast<std::uint8_t>(c.any | crossed[j]);
    for (int f = 0; f < kCombinedColumn; ++f) {
      if (crossed[j] & (1u << f)) {
        c.distal[f] = static_cast<std::int8_t>(j);
        c.joints[f] = static_cast<std::uint8_t>(c.joints[f] | (1u << j));
      }
    }
  }
  if (decision) {
    c.any = static_cast<std::uint8_t>(c.any | (1u << kCombinedColumn));
    c.distal[kCombinedColumn] = static_cast<std::int8_t>(decision_joint);
    if (decision_joint >= 0 && decision_joint < dof_) c.joints[kCombinedColumn] = static_cast<std::uint8_t>(1u << decision_joint);
  }
  if (c.any != 0) crossing_cycles_.push_back(c);
  ++cycles_;
  last_t_ = t;
}

ScoreResult Scorer::finish(std::vector<CollisionEvent> events) const {
  ScoreResult out;
  out.duration_s = static_cast<double>(cycles_) * sample_time_;
  std::sort(events.begin(), events.end(),
            [](const CollisionEvent& a, const CollisionEvent& b) { return a.start_s < b.start_s; });
  out.events = events;

  // Windows [start, end + grace], and their union's length for the collision-free time.
  std::vector<std::pair<double, double>> windows;
  for (const auto& e : events) windows.emplace_back(e.start_s, e.end_s + grace_);
  double covered = 0, reach = -1e300;
  for (const auto& w : windows) {  // sorted by start
    const double a = std::max(w.first, reach);
    if (w.second > a) covered += w.second - a;
    reach = std::max(reach, w.second);
  }
  out.collision_free_s = std::max(0.0, out.duration_s - covered);

  for (int col = 0; col < kScoredColumns; ++col) {
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << col);
    ColumnSummary& s = out.summary[static_cast<std::size_t>(col)];
    s.enabled = col == kCombinedColumn || (enabled_ & bit) != 0;
    auto& res = out.results[static_cast<std::size_t>(col)];
    res.assign(events.size(), EventResult{});
    for (std::size_t e = 0; e < events.size(); ++e) {
      for (int j = 1; j <= std::min(events[e].link, dof_); ++j) {
        if (watched_[static_cast<std::size_t>(col)] & (1u << (j - 1))) res[e].expected_joint = j;
      }
    }
    // An episode is a run of consecutive crossing cycles. It detects the events whose
    // windows it begins in; one already running when a window opens detects nothing (the
    // family was in alarm before the contact). It is a false alarm if it begins outside
    // every window, or if it outlasts the windows it began in.
    std::uint64_t previous_k = 0;
    bool have_previous = false, previous_inside = false, began_inside = false;
    std::vector<bool> origin(events.size(), false);  // the windows the episode began in
    for (const Cycle& c : crossing_cycles_) {
      if (!(c.any & bit)) continue;
      const bool episode_start = !have_previous || c.k != previous_k + 1;
      previous_k = c.k;
      have_previous = true;
      bool inside = false;
      for (std::size_t e = 0; e < events.size(); ++e) {
        const bool in_e = c.t >= windows[e].first && c.t <= windows[e].second;
        if (episode_start) origin[e] = in_e;
        inside = inside || in_e;
        if (in_e && !origin[e]) res[e].in_alarm_at_start = true;  // begun before the window, running in it
        if (!in_e || !origin[e]) continue;
        if (!res[e].detected) {
          res[e].detected = true;
          res[e].delay_s = c.t - events[e].start_s;
        }
        res[e].candidate_joint = std::max(res[e].candidate_joint, c.distal[col] + 1);
      }
      if (episode_start) began_inside = inside;
      if (!inside && (episode_start || (previous_inside && began_inside))) {
        ++s.false_alarms;
        for (int j = 0; j < dof_; ++j) {
          if (c.joints[col] & (1u << j)) ++s.false_alarm_joints[static_cast<std::size_t>(j)];
        }
        began_inside = false;  // counted once, however many windows it crosses later
      }
      previous_inside = inside;
    }
  }
  summarize(out);
  return out;
}

void summarize(ScoreResult& out) {
  for (int col = 0; col < kScoredColumns; ++col) {
    ColumnSummary& s = out.summary[static_cast<std::size_t>(col)];
    const auto& res = out.results[static_cast<std::size_t>(col)];
    s.detected = s.missed = s.missed_in_alarm = s.isolated = 0;
    std::vector<double> delays;
    for (std::size_t e = 0; e < out.events.size(); ++e) {
      if (res[e].detected) {
        ++s.detected;
        delays.push_back(res[e].delay_s);
        if (res[e].expected_joint > 0 && res[e].candidate_joint == res[e].expected_joint) ++s.isolated;
      } else {
        ++s.missed;
        if (res[e].in_alarm_at_start) ++s.missed_in_alarm;
      }
    }
    s.delay_min_s = s.delay_max_s = s.delay_median_s = std::nullopt;
    if (!delays.empty()) {
      s.delay_min_s = *std::min_element(delays.begin(), delays.end());
      s.delay_max_s = *std::max_element(delays.begin(), delays.end());
      s.delay_median_s = median(delays);
    }
    s.false_alarms_per_hour = out.collision_free_s > 0 ? s.false_alarms * 3600.0 / out.collision_free_s : 0.0;
  }
}

ScoreResult merge_scores(const std::vector<ScoreResult>& runs) {
  ScoreResult out;
  for (const ScoreResult& r : runs) {
    out.duration_s += r.duration_s;
    out.collision_free_s += r.collision_free_s;
    const int offset = static_cast<int>(out.events.size());
    for (const CollisionEvent& e : r.events) {
      CollisionEvent m = e;
      m.index = e.index + offset;
      out.events.push_back(m);
    }
    for (int col = 0; col < kScoredColumns; ++col) {
      const auto c = static_cast<std::size_t>(col);
      auto& res = out.results[c];
      res.insert(res.end(), r.results[c].begin(), r.results[c].end());
      out.summary[c].enabled = out.summary[c].enabled || r.summary[c].enabled;
      out.summary[c].false_alarms += r.summary[c].false_alarms;
      for (std::size_t j = 0; j < out.summary[c].false_alarm_joints.size(); ++j) {
        out.summary[c].false_alarm_joints[j] += r.summary[c].false_alarm_joints[j];
      }
    }
  }
  summarize(out);
  return out;
}

}  // namespace tauguard::sim
