// Published results a scene reproduces (its `reference` block: docs/host-sim.md, "Reference
// results"), and this run's results beside them. A reference gives, per threshold family and
// per collision of the scene, either when the published detector fired (Table 5.9's
// time-variant column: a detection time) or how long after another family it fired (Table
// 5.9's constant column: a delay after the time-variant detection), or that it missed; and
// optionally the published false-alarm counts. The comparison lists, per family, what this
// run detected and missed against the reference, and names every collision on which the two
// disagree.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tauguard/host_sim/scene/score.hpp"

namespace tauguard::sim {

struct ReferenceFamily {
  // Per collision of the scene: the published value in seconds, or nullopt for "missed".
  // Without `after`, a detection time (s from the start of the run); with it, the delay
  // after family `after` fired on the same collision.
  std::vector<std::optional<double>> values;
  std::string after;
};

struct ReferenceResults {
  std::string source;  // where the numbers come from (table, paper)
  std::string note;    // why results may differ (one line, printed with the differences)
  std::map<std::string, ReferenceFamily> families;  // scored column name -> its published results
  std::map<std::string, int> false_alarms;          // scored column name -> published count
};

// One family's comparison.
struct FamilyComparison {
  std::string family;
  bool enabled = false;  // the run scored this family
  int detected = 0, reference_detected = 0;
  std::optional<int> false_alarms, reference_false_alarms;
  std::vector<int> detected_here_only, detected_there_only;  // 1-based collision numbers
};

struct ReferenceComparison {
  std::vector<FamilyComparison> families;  // in the order of the scored columns
  std::string markdown;                    // the tables, with the reference beside this run
  std::string differences;                 // one line: what differs (or that nothing does), and the note
};

// Throws std::invalid_argument naming the family when a reference family's `after` names a
// family the reference does not have; the scene reader checks names and counts first.
ReferenceComparison compare_with_reference(const ReferenceResults& reference, const ScoreResult& score);

}  // namespace tauguard::sim
