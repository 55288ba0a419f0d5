#include "tauguard/host_sim/scene/report.hpp"

#include <cstdio>
#include <sstream>

namespace tauguard::sim {

std::string detector_label(const ReportHeader& h) {
  return h.arithmetic == "fixed" ? "fixed-point detector" : "double-precision detector";
}

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string ms(const std::optional<double>& s) { return s ? fmt("%.0f", *s * 1e3) : "-"; }

}  // namespace

std::string results_markdown(const ReportHeader& h, const ScoreResult& s) {
  std::ostringstream o;
  o << "# " << h.scene << ": detection results\n\n";
  o << "Scene `" << h.scene_file << "`, robot `" << h.robot << "`"
    << (h.tool_kg > 0 ? " holding a " + fmt("%g", h.tool_kg) + " kg tool (the detector's payload)" : "") << ", seed "
    << h.seed << ", " << detector_label(h) << ". " << fmt("%.1f", s.duration_s) << " s simulated, " << fmt("%.1f", s.collision_free_s)
    << " s of it collision-free; " << s.events.size() << " collisions.\n\n";
  o << "| family | detected | missed | missed while in alarm before the contact | false alarms | per hour | "
       "delay min (ms) | median (ms) | max (ms) | link isolated |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (int c = 0; c < kScoredColumns; ++c) {
    const ColumnSummary& m = s.summary[static_cast<std::size_t>(c)];
    if (!m.enabled) continue;
    o << "| " << column_name(c) << " | " << m.detected << " of " << s.events.size() << " | " << m.missed << " | "
      << m.missed_in_alarm << " | " << m.false_alarms << " | " << fmt("%.1f", m.false_alarms_per_hour) << " | " << ms(m.delay_min_s) << " | "
      << ms(m.delay_median_s) << " | " << ms(m.delay_max_s) << " | " << m.isolated << " of " << m.detected << " |\n";
  }
  if (!s.events.empty()) {
    o << "\nPer collision: detection delay in ms, or `missed` (`missed (in alarm)`: the family was still in "
         "alarm from before when the contact began, and an episode detects only the contacts it begins in); "
         "in brackets the candidate joint when it is not the one a right isolation names (the struck link's "
         "joint, or the most distal watched joint before it).\n\n";
    o << "| # | link | kind | start (s) | length (s) | peak force (N) | peak joint torque (N m) |";
    for (int c = 0; c < kScoredColumns; ++c) {
      if (s.summary[static_cast<std::size_t>(c)].enabled) o << " " << column_name(c) << " |";
    }
    o << "\n|---|---|---|---|---|---|---|";
    for (int c = 0; c < kScoredColumns; ++c) {
      if (s.summary[static_cast<std::size_t>(c)].enabled) o << "---|";
    }
    o << "\n";
    for (std::size_t e = 0; e < s.events.size(); ++e) {
      const CollisionEvent& ev = s.events[e];
      o << "| " << ev.index << " | " << ev.link << " | " << ev.kind << " | " << fmt("%.3f", ev.start_s) << " | "
        << fmt("%.3f", ev.end_s - ev.start_s) << " | " << fmt("%.1f", ev.peak_force_N) << " | "
        << fmt("%.2f", ev.peak_joint_torque_Nm) << " |";
      for (int c = 0; c < kScoredColumns; ++c) {
        if (!s.summary[static_cast<std::size_t>(c)].enabled) continue;
        const EventResult& r = s.results[static_cast<std::size_t>(c)][e];
        if (!r.detected) {
          o << (r.in_alarm_at_start ? " missed (in alarm) |" : " missed |");
        } else {
          o << " " << fmt("%.0f", r.delay_s * 1e3);
          if (r.candidate_joint != r.expected_joint) o << " (" << r.candidate_joint << ")";
          o << " |";
        }
      }
      o << "\n";
    }
  }
  return o.str();
}

std::string summary_csv(const ScoreResult& s) {
  std::ostringstream o;
  o << "family,collisions,detected,missed,false_alarms,false_alarms_per_hour,delay_min_s,delay_median_s,"
       "delay_max_s,isolated,duration_s,collision_free_s,missed_in_alarm\n";
  const auto opt = [](const std::optional<double>& v) { return v ? fmt("%.6f", *v) : std::string(); };
  for (int c = 0; c < kScoredColumns; ++c) {
    const ColumnSummary& m = s.summary[static_cast<std::size_t>(c)];
    if (!m.enabled) continue;
    o << column_name(c) << "," << s.events.size() << "," << m.detected << "," << m.missed << "," << m.false_alarms
      << "," << fmt("%.6f", m.false_alarms_per_hour) << "," << opt(m.delay_min_s) << "," << opt(m.delay_median_s)
      << "," << opt(m.delay_max_s) << "," << m.isolated << "," << fmt("%.6f", s.duration_s) << ","
      << fmt("%.6f", s.collision_free_s) << "," << m.missed_in_alarm << "\n";
  }
  return o.str();
}

std::string events_csv(const ScoreResult& s) {
  std::ostringstream o;
  o << "collision,link,kind,start_s,end_s,peak_force_N,peak_joint_torque_Nm,family,detected,delay_s,candidate_joint,in_alarm_at_start\n";
  for (std::size_t e = 0; e < s.events.size(); ++e) {
    const CollisionEvent& ev = s.events[e];
    for (int c = 0; c < kScoredColumns; ++c) {
      if (!s.summary[static_cast<std::size_t>(c)].enabled) continue;
      const EventResult& r = s.results[static_cast<std::size_t>(c)][e];
      o << ev.index << "," << ev.link << "," << ev.kind << "," << fmt("%.6f", ev.start_s) << ","
        << fmt("%.6f", ev.end_s) << "," << fmt("%.3f", ev.peak_force_N) << "," << fmt("%.4f", ev.peak_joint_torque_Nm)
        << "," << column_name(c) << "," << (r.detected ? 1 : 0) << "," << (r.detected ? fmt("%.6f", r.delay_s) : "")
        << "," << (r.detected ? std::to_string(r.candidate_joint) : "") << "," << (r.in_alarm_at_start ? 1 : 0)
        << "\n";
    }
  }
  return o.str();
}

}  // namespace tauguard::sim
