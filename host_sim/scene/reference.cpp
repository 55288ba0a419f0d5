#include "tauguard/host_sim/scene/reference.hpp"

#include <cstdio>
#include <stdexcept>

namespace tauguard::sim {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

int column_of(const std::string& name) {
  for (int c = 0; c < kScoredColumns; ++c) {
    if (name == column_name(c)) return c;
  }
  return -1;
}

// When this run's family fired on collision e (s from the start of the run), if it did.
std::optional<double> detected_at(const ScoreResult& s, int column, std::size_t e) {
  const EventResult& r = s.results[static_cast<std::size_t>(column)][e];
  if (!r.detected) return std::nullopt;
  return s.events[e].start_s + r.delay_s;
}

std::string list(const std::vector<int>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i == 0 ? "" : i + 1 == v.size() ? " and " : ", ") + std::to_string(v[i]);
  return out;
}

// A cell of the per-collision table for this run.
std::string here_cell(const ScoreResult& s, int column, int after_column, std::size_t e) {
  const std::optional<double> at = detected_at(s, column, e);
  if (!at) return "missed";
  if (after_column < 0) return fmt("%.3f", *at);
  const std::optional<double> first = detected_at(s, after_column, e);
  if (!first) return "detected at " + fmt("%.3f", *at) + " s, " + std::string(column_name(after_column)) + " missed";
  return fmt("%+.3f", *at - *first);
}

std::string reference_cell(const std::optional<double>& v, bool delay) {
  if (!v) return "missed";
  return delay ? fmt("%+.3f", *v) : fmt("%.3f", *v);
}

}  // namespace

ReferenceComparison compare_with_reference(const ReferenceResults& ref, const ScoreResult& s) {
  ReferenceComparison out;
  const std::size_t n = s.events.size();
  std::vector<int> columns;  // the reference's families, in scored-column order
  for (int c = 0; c < kScoredColumns; ++c) {
    if (ref.families.count(column_name(c)) || ref.false_alarms.count(column_name(c))) columns.push_back(c);
  }
  for (const auto& [name, fam] : ref.families) {
    if (fam.values.size() != n) {
      throw std::invalid_argument("reference family " + name + ": " + std::to_string(fam.values.size()) +
                                  " entries for " + std::to_string(n) + " collisions");
    }
    if (!fam.after.empty() && (!ref.families.count(fam.after) || fam.after == name)) {
      throw std::invalid_argument("reference family " + name + ": after '" + fam.after + "' is not another family of the reference");
    }
  }

  for (int c : columns) {
    FamilyComparison fc;
    fc.family = column_name(c);
    fc.enabled = s.summary[static_cast<std::size_t>(c)].enabled;
    const auto it = ref.families.find(fc.family);
    if (fc.enabled) {
      fc.detected = s.summary[static_cast<std::size_t>(c)].detected;
      fc.false_alarms = s.summary[static_cast<std::size_t>(c)].false_alarms;
    }
    if (const auto fa = ref.false_alarms.find(fc.family); fa != ref.false_alarms.end()) fc.reference_false_alarms = fa->second;
    if (it != ref.families.end()) {
      for (std::size_t e = 0; e < n; ++e) {
        // With `after`, the reference's family detected when it has a delay and the family
        // it is measured from detected too.
        bool there = it->second.values[e].has_value();
        if (there && !it->second.after.empty()) there = ref.families.at(it->second.after).values[e].has_value();
        fc.reference_detected += there ? 1 : 0;
        if (!fc.enabled) continue;
        const bool here = s.results[static_cast<std::size_t>(c)][e].detected;
        if (here && !there) fc.detected_here_only.push_back(static_cast<int>(e) + 1);
        if (there && !here) fc.detected_there_only.push_back(static_cast<int>(e) + 1);
      }
    }
    out.families.push_back(fc);
  }

  // Summary table.
  std::string& md = out.markdown;
  md = "Beside " + ref.source + ":\n\n";
  md += "| family | detected | detected (ref.) | missed | missed (ref.) | false alarms | false alarms (ref.) | "
        "median delay (ms) | detected here, missed in ref. | missed here, detected in ref. |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const FamilyComparison& fc : out.families) {
    const int c = column_of(fc.family);
    const ColumnSummary& m = s.summary[static_cast<std::size_t>(c)];
    const bool has_ref = ref.families.count(fc.family) != 0;
    const std::string nn = std::to_string(n);
    md += "| " + fc.family + " | " + (fc.enabled ? std::to_string(fc.detected) + " of " + nn : "not enabled") + " | " +
          (has_ref ? std::to_string(fc.reference_detected) + " of " + nn : "-") + " | " +
          (fc.enabled ? std::to_string(m.missed) : "-") + " | " +
          (has_ref ? std::to_string(static_cast<int>(n) - fc.reference_detected) : "-") + " | " +
          (fc.false_alarms ? std::to_string(*fc.false_alarms) : "-") + " | " +
          (fc.reference_false_alarms ? std::to_string(*fc.reference_false_alarms) : "-") + " | " +
          (fc.enabled && m.delay_median_s ? fmt("%.0f", *m.delay_median_s * 1e3) : "-") + " | " +
          (fc.detected_here_only.empty() ? "-" : list(fc.detected_here_only)) + " | " +
          (fc.detected_there_only.empty() ? "-" : list(fc.detected_there_only)) + " |\n";
  }

  // Per-collision table: each reference family's published column beside this run's.
  if (!ref.families.empty() && n > 0) {
    md += "\nPer collision, this run beside the reference: a detection time is s from the start of the run; a delay "
          "after another family is s after that family's detection on the same collision.\n\n";
    md += "| # | peak joint torque (N m) |";
    std::string rule = "|---|---|";
    for (int c : columns) {
      const auto it = ref.families.find(column_name(c));
      if (it == ref.families.end()) continue;
      const std::string what = it->second.after.empty() ? "detected at (s)" : "delay after " + it->second.after + " (s)";
      md += " " + std::string(column_name(c)) + ": " + what + " | ref. |";
      rule += "---|---|";
    }
    md += "\n" + rule + "\n";
    for (std::size_t e = 0; e < n; ++e) {
      md += "| " + std::to_string(s.events[e].index) + " | " + fmt("%.2f", s.events[e].peak_joint_torque_Nm) + " |";
      for (int c : columns) {
        const auto it = ref.families.find(column_name(c));
        if (it == ref.families.end()) continue;
        const int after = it->second.after.empty() ? -1 : column_of(it->second.after);
        const bool enabled = s.summary[static_cast<std::size_t>(c)].enabled;
        md += " " + (enabled ? here_cell(s, c, after, e) : std::string("-")) + " | " +
              reference_cell(it->second.values[e], after >= 0) + " |";
      }
      md += "\n";
    }
  }

  // The one line: what differs, then why it may.
  std::vector<std::string> diffs;
  for (const FamilyComparison& fc : out.families) {
    if (!fc.enabled) {
      diffs.push_back(fc.family + " is not enabled in this run");
      continue;
    }
    if (!fc.detected_here_only.empty()) {
      diffs.push_back(fc.family + " detects collision" + (fc.detected_here_only.size() > 1 ? "s " : " ") +
                      list(fc.detected_here_only) + " (missed in the reference)");
    }
    if (!fc.detected_there_only.empty()) {
      diffs.push_back(fc.family + " misses collision" + (fc.detected_there_only.size() > 1 ? "s " : " ") +
                      list(fc.detected_there_only) + " (detected in the reference)");
    }
    if (fc.reference_false_alarms && fc.false_alarms && *fc.false_alarms != *fc.reference_false_alarms) {
      diffs.push_back(fc.family + " raises " + std::to_string(*fc.false_alarms) + " false alarm" +
                      (*fc.false_alarms == 1 ? "" : "s") + " (" + std::to_string(*fc.reference_false_alarms) +
                      " in the reference)");
    }
  }
  std::string line;
  if (diffs.empty()) {
    line = "Same detections and misses as " + ref.source + " for every family.";
  } else {
    line = "Differs from " + ref.source + ": ";
    for (std::size_t i = 0; i < diffs.size(); ++i) line += (i ? "; " : "") + diffs[i];
    line += ".";
  }
  if (!ref.note.empty()) line += " " + ref.note;
  out.differences = line;
  return out;
}

}  // namespace tauguard::sim
