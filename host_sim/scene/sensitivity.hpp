// The sensitivity of each threshold family over a scored campaign (issue 6): which collision
// sizes it finds, measured by the true peak joint torque of each collision (the force a
// campaign draws says little by itself: the same force gives 0.1 or 20 N m depending on the
// link, the direction and the pose).
//
// Definitions (docs/results/sensitivity.md):
// - Bins: collisions with lo <= peak joint torque < hi, for consecutive bin edges, plus an
//   open bin below the first edge and one at or above the last when they hold collisions.
//   Per bin: collisions, detected, the detection rate and the median delay of the detected.
// - T95 (target_rate 0.95): the smallest peak joint torque T among the collisions such that
//   the family detects at least target_rate of the collisions whose peak joint torque is
//   >= T, counting only T with at least min_tail_count collisions at or above it (so that
//   a handful of the largest collisions cannot decide it). Undefined when no T qualifies.
//   It is a tail rate: a miss above T95 is allowed as long as the tail's rate holds.
// - At zero false alarms: T95 counts (t95_Nm) only when the family raised no false alarm
//   in the collision-free runs (the collision-free hour) when those are given, else
//   in the whole scored time; otherwise t95_Nm is empty and t95_ignoring_false_alarms_Nm
//   says what it would have been. The false alarms of the runs with collisions (episodes
//   between their collisions or outlasting a window) are reported beside, not counted: they
//   include the arm's recovery after a collision, which the 1 s grace does not always cover.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tauguard/host_sim/scene/report.hpp"
#include "tauguard/host_sim/scene/score.hpp"

namespace tauguard::sim {

struct SensitivityOptions {
  std::vector<double> bin_edges_Nm = {1, 2, 4, 8, 16, 30};  // strictly increasing, > 0
  double target_rate = 0.95;                                 // in (0, 1]
  int min_tail_count = 20;                                   // >= 1
};

struct SensitivityBin {
  std::optional<double> lo_Nm, hi_Nm;  // empty: open end
  int collisions = 0, detected = 0;
  std::optional<double> rate;            // empty without collisions
  std::optional<double> median_delay_s;  // empty without detections
};

struct FamilySensitivity {
  int column = 0;  // score column (column_name)
  int collisions = 0, detected = 0;
  int false_alarms = 0;             // over the whole scored time
  double false_alarms_per_hour = 0;
  int false_alarms_collision_free = 0;  // in the collision-free runs (= false_alarms without them)
  int false_alarms_with_collisions = 0; // the rest: in the runs with collisions
  // The collision-free runs' false alarms per joint (index j: joint j + 1; ColumnSummary::
  // false_alarm_joints: a false alarm counts on every joint crossing in its cycle).
  std::array<int, kMaxScoredJoints> false_alarm_joints_collision_free{};
  std::optional<double> t95_ignoring_false_alarms_Nm;
  std::optional<double> t95_Nm;  // only with zero false alarms
  int tail_collisions = 0, tail_detected = 0;  // at or above T95 (ignoring false alarms)
  std::optional<double> median_delay_tail_s;   // detected collisions at or above T95
  std::optional<double> median_delay_s;        // every detected collision
  std::vector<SensitivityBin> bins;
  // Misses while the family was still in alarm from before the contact began
  // (EventResult::in_alarm_at_start), and T95 over only the collisions it met settled (not
  // in alarm at their start; ignoring false alarms): what the family finds when it is
  // ready, apart from how long it takes to settle after an earlier collision or false alarm.
  int missed_in_alarm = 0;
  int settled_collisions = 0;
  std::optional<double> t95_settled_Nm;
  int settled_tail_collisions = 0, settled_tail_detected = 0;
};

struct SensitivityResult {
  SensitivityOptions options;
  double duration_s = 0, collision_free_s = 0;
  bool free_runs_given = false;
  double free_runs_s = 0;  // length of the collision-free runs
  std::vector<FamilySensitivity> families;  // enabled columns, in column order
};

// Throws std::invalid_argument for bad options (naming the option and value).
void check_sensitivity_options(const SensitivityOptions& options);
// free_runs: the collision-free runs merged (merge_scores), whose false alarms decide the
// zero-false-alarm rule; nullptr: every false alarm of score counts.
SensitivityResult analyse_sensitivity(const ScoreResult& score, const SensitivityOptions& options,
                                      const ScoreResult* free_runs = nullptr);

// The family's entry, or nullptr if it is not in the result.
const FamilySensitivity* find_family(const SensitivityResult& result, const std::string& name);

std::string sensitivity_markdown(const ReportHeader& header, const SensitivityResult& result);
// One row per family and bin (bin "all" first); empty cells where a value is undefined.
// threshold_Nm is T95 (or the torque of options.target_rate, in the column beside).
std::string sensitivity_csv(const SensitivityResult& result);

}  // namespace tauguard::sim
