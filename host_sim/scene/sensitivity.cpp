#include "tauguard/host_sim/scene/median.hpp"
#include "tauguard/host_sim/scene/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tauguard::sim {
namespace {


std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string num(double v) { return fmt("%.6g", v); }

struct Sample {
  double torque;
  bool detected;
  double delay;
  bool in_alarm_at_start;
};

// The tail rule of the header: scan from the largest torque down, keeping the tail's counts;
// every distinct torque value is a candidate (ties enter together: "at or above").
void tail_threshold(const std::vector<Sample>& by_torque_desc, const SensitivityOptions& o, FamilySensitivity& f) {
  int n = 0, d = 0;
  for (std::size_t i = 0; i < by_torque_desc.size();) {
    const double t = by_torque_desc[i].torque;
    for (; i < by_torque_desc.size() && by_torque_desc[i].torque == t; ++i) {
      ++n;
      if (by_torque_desc[i].detected) ++d;
    }
    // Integer comparison d >= rate n, with a tolerance for rates like 0.95 that have no
    // exact binary form (19 of 20 must pass).
    if (n >= o.min_tail_count && static_cast<double>(d) >= o.target_rate * n - 1e-9) {
      f.t95_ignoring_false_alarms_Nm = t;
      f.tail_collisions = n;
      f.tail_detected = d;
    }
  }
}

std::string bin_label(const SensitivityBin& b) {
  if (!b.lo_Nm) return "< " + num(*b.hi_Nm);
  if (!b.hi_Nm) return ">= " + num(*b.lo_Nm);
  return num(*b.lo_Nm) + "-" + num(*b.hi_Nm);
}

std::string ms(const std::optional<double>& s) { return s ? fmt("%.0f", *s * 1e3) : "-"; }
std::string nm(const std::optional<double>& v) { return v ? fmt("%.2f", *v) : "-"; }

}  // namespace

void check_sensitivity_options(const SensitivityOptions& o) {
  if (o.bin_edges_Nm.size() < 2) throw std::invalid_argument("sensitivity bins: need at least two edges");
  for (std::size_t i = 0; i < o.bin_edges_Nm.size(); ++i) {
    const double e = o.bin_edges_Nm[i];
    if (!(e > 0) || !std::isfinite(e)) throw std::invalid_argument("sensitivity bins: edge " + num(e) + " is not a positive number");
    if (i > 0 && !(e > o.bin_edges_Nm[i - 1])) {
      throw std::invalid_argument("sensitivity bins: edges must increase, got " + num(o.bin_edges_Nm[i - 1]) + " then " + num(e));
    }
  }
  if (!(o.target_rate > 0 && o.target_rate <= 1)) {
    throw std::invalid_argument("sensitivity target rate must be in (0, 1], got " + num(o.target_rate));
  }
  if (o.min_tail_count < 1) {
    throw std::invalid_argument("sensitivity minimum tail count must be >= 1, got " + std::to_string(o.min_tail_count));
  }
}

SensitivityResult analyse_sensitivity(const ScoreResult& score, const SensitivityOptions& o, const ScoreResult* free_runs) {
  check_sensitivity_options(o);
  SensitivityResult r;
  r.options = o;
  r.duration_s = score.duration_s;
  r.collision_free_s = score.collision_free_s;
  if (free_runs) {
    if (!free_runs->events.empty()) throw std::invalid_argument("sensitivity: the collision-free runs have collisions");
    r.free_runs_given = true;
    r.free_runs_s = free_runs->duration_s;
  }
  const std::vector<double>& edges = o.bin_edges_Nm;
  for (int c = 0; c < kScoredColumns; ++c) {
    const ColumnSummary& m = score.summary[static_cast<std::size_t>(c)];
    if (!m.enabled) continue;
    const std::vector<EventResult>& results = score.results[static_cast<std::size_t>(c)];
    if (results.size() != score.events.size()) {
      throw std::invalid_argument(std::string("sensitivity: column ") + column_name(c) + " has " +
                                  std::to_string(results.size()) + " results for " +
                                  std::to_string(score.events.size()) + " collisions");
    }
    FamilySensitivity f;
    f.column = c;
    f.false_alarms = m.false_alarms;
    f.false_alarms_per_hour = m.false_alarms_per_hour;
    f.false_alarms_collision_free = free_runs ? free_runs->summary[static_cast<std::size_t>(c)].false_alarms : m.false_alarms;
    f.false_alarms_with_collisions = m.false_alarms - (free_runs ? f.false_alarms_collision_free : 0);
    f.false_alarm_joints_collision_free =
        free_runs ? free_runs->summary[static_cast<std::size_t>(c)].false_alarm_joints : m.false_alarm_joints;
    std::vector<Sample> samples;
    for (std::size_t e = 0; e < score.events.size(); ++e) {
      samples.push_back({score.events[e].peak_joint_torque_Nm, results[e].detected, results[e].delay_s,
                         results[e].in_alarm_at_start});
      if (!results[e].detected && results[e].in_alarm_at_start) ++f.missed_in_alarm;
    }
    f.collisions = static_cast<int>(samples.size());
    std::vector<double> delays;
    for (const Sample& s : samples) {
      if (s.detected) {
        ++f.detected;
        delays.push_back(s.delay);
      }
    }
    f.median_delay_s = median(delays);

    std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.torque > b.torque; });
    tail_threshold(samples, o, f);
    if (f.t95_ignoring_false_alarms_Nm) {
      std::vector<double> tail;
      for (const Sample& s : samples) {
        if (s.detected && s.torque >= *f.t95_ignoring_false_alarms_Nm) tail.push_back(s.delay);
      }
      f.median_delay_tail_s = median(tail);
      if (f.false_alarms_collision_free == 0) f.t95_Nm = f.t95_ignoring_false_alarms_Nm;
    }
    std::vector<Sample> settled;
    for (const Sample& s : samples) {
      if (!s.in_alarm_at_start) settled.push_back(s);
    }
    f.settled_collisions = static_cast<int>(settled.size());
    FamilySensitivity on_settled;
    tail_threshold(settled, o, on_settled);
    f.t95_settled_Nm = on_settled.t95_ignoring_false_alarms_Nm;
    f.settled_tail_collisions = on_settled.tail_collisions;
    f.settled_tail_detected = on_settled.tail_detected;

    // Bins: below the first edge, between edges, at or above the last. The open ones are
    // listed only when they hold collisions.
    for (std::size_t b = 0; b <= edges.size(); ++b) {
      SensitivityBin bin;
      if (b > 0) bin.lo_Nm = edges[b - 1];
      if (b < edges.size()) bin.hi_Nm = edges[b];
      std::vector<double> d;
      for (const Sample& s : samples) {
        if ((bin.lo_Nm && s.torque < *bin.lo_Nm) || (bin.hi_Nm && s.torque >= *bin.hi_Nm)) continue;
        ++bin.collisions;
        if (s.detected) {
          ++bin.detected;
          d.push_back(s.delay);
        }
      }
      const bool open = !bin.lo_Nm || !bin.hi_Nm;
      if (open && bin.collisions == 0) continue;
      if (bin.collisions > 0) bin.rate = static_cast<double>(bin.detected) / bin.collisions;
      bin.median_delay_s = median(d);
      f.bins.push_back(bin);
    }
    r.families.push_back(f);
  }
  return r;
}

const FamilySensitivity* find_family(const SensitivityResult& r, const std::string& name) {
  for (const FamilySensitivity& f : r.families) {
    if (name == column_name(f.column)) return &f;
  }
  return nullptr;
}

std::string sensitivity_markdown(const ReportHeader& h, const SensitivityResult& r) {
  const SensitivityOptions& o = r.options;
  std::ostringstream s;
  const std::string pct = fmt("%.0f", o.target_rate * 100);
  s << "# " << h.scene << ": sensitivity\n\n";
  s << "Campaign `" << h.scene_file << "`, robot `" << h.robot << "`, seed " << h.seed << ", " << detector_label(h)
    << ". " << fmt("%.1f", r.duration_s) << " s simulated, " << fmt("%.1f", r.collision_free_s)
    << " s of it collision-free";
  if (r.free_runs_given) s << fmt(", %.1f s in collision-free runs", r.free_runs_s);
  s << ".\n\n";
  s << "T" << pct << ": the smallest peak joint torque T such that the family detects at least " << pct
    << " % of the collisions with peak joint torque >= T, over at least " << o.min_tail_count
    << " collisions; it counts only at zero false alarms "
    << (r.free_runs_given ? "in the collision-free runs" : "") << " (docs/results/sensitivity.md).\n\n";
  const FamilySensitivity* constant = find_family(r, "constant");
  const FamilySensitivity* constant_s = find_family(r, "constant_sensor");
  const auto ratio = [](const FamilySensitivity& f, const FamilySensitivity* base) -> std::string {
    if (!f.t95_Nm || !base || !base->t95_Nm) return "-";
    return fmt("%.2f", *f.t95_Nm / *base->t95_Nm);
  };
  s << "| family | collisions | detected | false alarms, collision-free runs | false alarms, runs with collisions | T" << pct << " (N m) | T" << pct
    << " ignoring false alarms (N m) | detected at or above it | median delay at or above (ms) | median delay, all "
       "detected (ms) | T"
    << pct << " / constant's | T" << pct << " / constant_sensor's |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const FamilySensitivity& f : r.families) {
    s << "| " << column_name(f.column) << " | " << f.collisions << " | " << f.detected << " | "
      << f.false_alarms_collision_free << " | " << (r.free_runs_given ? std::to_string(f.false_alarms_with_collisions) : "-")
      << " | "
      << (f.t95_Nm ? nm(f.t95_Nm)
                   : (f.false_alarms_collision_free > 0 ? std::string("n/a (false alarms)") : std::string("not reached")))
      << " | " << nm(f.t95_ignoring_false_alarms_Nm) << " | "
      << (f.t95_ignoring_false_alarms_Nm ? std::to_string(f.tail_detected) + " of " + std::to_string(f.tail_collisions)
                                         : std::string("-"))
      << " | " << ms(f.median_delay_tail_s) << " | " << ms(f.median_delay_s) << " | " << ratio(f, constant) << " | "
      << ratio(f, constant_s) << " |\n";
  }

  // Where the false alarms that rule a family out were: the joints crossing in the cycle
  // that made each one a false alarm.
  bool any_false_alarm = false;
  for (const FamilySensitivity& f : r.families) any_false_alarm = any_false_alarm || f.false_alarms_collision_free > 0;
  if (any_false_alarm) {
    s << "\nFalse alarms " << (r.free_runs_given ? "in the collision-free runs " : "")
      << "by joint (a false alarm counts on every joint crossing in the cycle that makes it one):";
    for (const FamilySensitivity& f : r.families) {
      if (f.false_alarms_collision_free == 0) continue;
      s << " " << column_name(f.column) << ":";
      const char* sep = " ";
      for (std::size_t j = 0; j < f.false_alarm_joints_collision_free.size(); ++j) {
        if (f.false_alarm_joints_collision_free[j] == 0) continue;
        s << sep << "joint " << (j + 1) << " " << f.false_alarm_joints_collision_free[j];
        sep = ", ";
      }
      s << ";";
    }
    s << "\n";
  }

  // Misses that are not the band's doing: the family was still in alarm when the contact
  // began (after an earlier collision or a false alarm), and an episode detects only the
  // contacts it begins in.
  bool any_in_alarm = false;
  for (const FamilySensitivity& f : r.families) any_in_alarm = any_in_alarm || f.missed_in_alarm > 0;
  if (any_in_alarm) {
    s << "\nMissed while still in alarm from before the contact (of the family's misses), and T" << pct
      << " over only the collisions the family met settled, ignoring false alarms:";
    for (const FamilySensitivity& f : r.families) {
      s << " " << column_name(f.column) << " " << f.missed_in_alarm << " of " << (f.collisions - f.detected) << ", T" << pct
        << " " << (f.t95_settled_Nm ? nm(f.t95_settled_Nm) + " N m (" + std::to_string(f.settled_tail_detected) + " of " +
                                          std::to_string(f.settled_tail_collisions) + " of " +
                                          std::to_string(f.settled_collisions) + " settled)"
                                    : std::string("not reached (") + std::to_string(f.settled_collisions) + " settled)")
        << ";";
    }
    s << "\n";
  }

  // The bins, one column each; the first family's bins name them (all families share them).
  if (!r.families.empty()) {
    // Families may differ in which open bins they list only if their event sets differ,
    // which they do not (one score); take the union of labels from the first.
    const std::vector<SensitivityBin>& labels = r.families.front().bins;
    s << "\nDetection rate per bin of peak joint torque (N m): detected of collisions, and the median delay (ms) "
         "of those detected.\n\n| family |";
    for (const SensitivityBin& b : labels) s << " " << bin_label(b) << " |";
    s << "\n|---|";
    for (std::size_t i = 0; i < labels.size(); ++i) s << "---|";
    s << "\n";
    for (const FamilySensitivity& f : r.families) {
      s << "| " << column_name(f.column) << " |";
      for (const SensitivityBin& b : f.bins) {
        if (b.collisions == 0) {
          s << " no collision |";
        } else {
          s << " " << b.detected << " of " << b.collisions << " (" << fmt("%.0f", *b.rate * 100) << " %), "
            << ms(b.median_delay_s) << " |";
        }
      }
      s << "\n";
    }
  }

  // The goal: the best family (the decision is a combination, not a family) at half
  // the constant threshold's T95 or less.
  const FamilySensitivity* best = nullptr;
  for (const FamilySensitivity& f : r.families) {
    if (f.column == kCombinedColumn || !f.t95_Nm) continue;
    if (!best || *f.t95_Nm < *best->t95_Nm) best = &f;
  }
  s << "\nGoal (issue 6): the best family's T" << pct << " at most half the constant threshold's. ";
  if (!constant || !constant->t95_Nm) {
    s << "Cannot be judged: the constant family has no T" << pct << (constant ? " at zero false alarms" : " (not enabled)")
      << ".\n";
  } else if (!best) {
    s << "Cannot be judged: no family has a T" << pct << ".\n";
  } else {
    const double q = *best->t95_Nm / *constant->t95_Nm;
    s << "Best: " << column_name(best->column) << ", T" << pct << " = " << nm(best->t95_Nm) << " N m against "
      << nm(constant->t95_Nm) << " N m: ratio " << fmt("%.2f", q) << ", " << (q <= 0.5 ? "met" : "not met")
      << ". (The thesis's time-variant bands were about 0.78 of the constant ones, alpha/beta of Table 5.7.)\n";
  }
  return s.str();
}

std::string sensitivity_csv(const SensitivityResult& r) {
  std::ostringstream s;
  s << "family,bin_lo_Nm,bin_hi_Nm,collisions,detected,rate,median_delay_s,false_alarms,false_alarms_collision_free,"
       "target_rate,threshold_Nm,threshold_ignoring_false_alarms_Nm,tail_collisions,tail_detected,median_delay_tail_s,"
       "missed_in_alarm,settled_collisions,threshold_settled_Nm\n";
  const auto opt = [](const std::optional<double>& v) { return v ? num(v.value()) : std::string(); };
  const auto opt6 = [](const std::optional<double>& v) { return v ? fmt("%.6f", *v) : std::string(); };
  for (const FamilySensitivity& f : r.families) {
    const std::string name = column_name(f.column);
    s << name << ",all,all," << f.collisions << "," << f.detected << ","
      << (f.collisions > 0 ? fmt("%.6f", static_cast<double>(f.detected) / f.collisions) : std::string()) << ","
      << opt6(f.median_delay_s) << "," << f.false_alarms << "," << f.false_alarms_collision_free << ","
      << num(r.options.target_rate) << "," << opt(f.t95_Nm) << "," << opt(f.t95_ignoring_false_alarms_Nm) << "," << f.tail_collisions << ","
      << f.tail_detected << "," << opt6(f.median_delay_tail_s) << "," << f.missed_in_alarm << "," << f.settled_collisions
      << "," << opt(f.t95_settled_Nm) << "\n";
    for (const SensitivityBin& b : f.bins) {
      s << name << "," << opt(b.lo_Nm) << "," << opt(b.hi_Nm) << "," << b.collisions << "," << b.detected << ","
        << opt6(b.rate) << "," << opt6(b.median_delay_s) << ",,,,,,,,,,,\n";
    }
  }
  return s.str();
}

}  // namespace tauguard::sim
