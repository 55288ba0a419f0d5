// Scoring a run against its ground truth, for every threshold family at once: the detector
// reports every cycle which family's band each joint crosses (Output::crossed), so one run
// scores all families, and the combined decision (Output::collision_now) besides.
//
// Rules (docs/host-sim.md says why):
// - A collision event is the interval in which its contact force exceeds the contact
//   threshold. Its detection window runs from the contact's start to its end plus a grace
//   time (1 s unless the scene says otherwise: the residual decays with 1/K_I = 50 ms after
//   the contact ends, but the controller then pulls the displaced arm back, with
//   accelerations the model knows only approximately).
// - A family detects the event when any joint crosses its band inside the window; the
//   delay is from the contact's start to the first crossing cycle; the isolation is right
//   when the most distal joint that crosses in the window is the most distal joint the
//   family watches up to the struck link (the struck link's own joint when watched: a force
//   on link k moves joints 1..k only; the proximal joints, with the longer lever, often
//   cross first).
// - An episode is a run of consecutive crossing cycles. It detects only the events in
//   whose windows it begins: a family already in alarm when a contact starts has not
//   detected it (EventResult::in_alarm_at_start records that it was).
// - A false alarm is an episode that begins outside every window, or one that began in a
//   window and outlasts it (counted once). Its rate is per hour of collision-free time
//   (the total minus the windows). Its joints are those crossing in the cycle that makes it
//   one (its first cycle, or its first cycle past the window).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tauguard/firmware/detector/families/all.hpp"

namespace tauguard::sim {

// Columns scored: the families (firmware/detector/families/, by their Family values), then
// the combined decision of the detector's combination rule.
inline constexpr int kScoredColumns = detector::kNumFamilies + 1;
inline constexpr int kCombinedColumn = detector::kNumFamilies;
inline constexpr int kMaxScoredJoints = 8;
const char* column_name(int column);  // "constant", ..., "time_variant", "decision"

struct CollisionEvent {
  int index = 0;        // 1-based, in the order of the scene file
  int link = 0;         // 1-based link number (link i moves with joint i)
  std::string kind;     // "impulse", "ramp", "clamp", "obstacle"
  double start_s = 0, end_s = 0;  // contact interval (force above the contact threshold)
  double peak_force_N = 0;
  double peak_joint_torque_Nm = 0;  // max over joints and time of |J_c^T F|
};

struct EventResult {
  bool detected = false;
  double delay_s = 0;
  int candidate_joint = 0;  // 1-based, the most distal joint crossing in the window
  int expected_joint = 0;   // 1-based, the joint a right isolation names (0: none watched)
  // The family was in alarm when the window opened: an episode begun before the contact
  // was still running inside its window. Such an episode detects nothing (the rule above),
  // so a miss with this set says the family had not settled from what came before, not
  // that the contact stayed inside the band.
  bool in_alarm_at_start = false;
};

struct ColumnSummary {
  bool enabled = false;  // the family is enabled on some joint (the decision always is)
  int detected = 0, missed = 0, false_alarms = 0;
  int missed_in_alarm = 0;  // of the missed, those with in_alarm_at_start
  // Per joint (index j: joint j + 1), the false alarms in which it crossed: a false alarm
  // whose cycle has two joints crossing counts on both (the decision's: its candidate joint).
  std::array<int, kMaxScoredJoints> false_alarm_joints{};
  double false_alarms_per_hour = 0;
  std::optional<double> delay_min_s, delay_median_s, delay_max_s;
  int isolated = 0;  // detections whose candidate joint is the struck link
};

struct ScoreResult {
  double duration_s = 0;
  double collision_free_s = 0;
  std::vector<CollisionEvent> events;
  // results[column][event]
  std::array<std::vector<EventResult>, kScoredColumns> results;
  std::array<ColumnSummary, kScoredColumns> summary;
};

// Recomputes the detection columns of the summary (detected, missed, delays, isolation)
// from results and events, and the false-alarm rate from false_alarms and collision_free_s.
void summarize(ScoreResult& score);
// Several runs as one: events renumbered in order, false alarms and times added.
ScoreResult merge_scores(const std::vector<ScoreResult>& runs);

// Streaming scorer: call cycle() once per control cycle, in time order, then finish().
class Scorer {
 public:
  // events: the ground-truth contact intervals, known once the run is over (contacts are
  // recorded during the run), so the scorer keeps per-cycle crossing masks compactly and
  // evaluates at finish(). enabled_mask: family bits enabled on some joint.
  Scorer(int dof, double sample_time_s, double grace_s, std::uint8_t enabled_mask);
  // crossed[j]: family bits joint j crosses now; decision: the detector's collision_now;
  // decision_joint: its candidate joint (0-based, -1 none).
  void cycle(double t, const std::uint8_t* crossed, bool decision, int decision_joint);
  // The joints (bit j: joint j + 1) a family watches, for the isolation; default all.
  void watch(int family, std::uint32_t joint_bits);
  ScoreResult finish(std::vector<CollisionEvent> events) const;

 private:
  struct Cycle {
    std::uint64_t k;              // cycle index
    double t;
    std::uint8_t any;             // family bits crossed on any joint, bit 6: decision
    std::int8_t distal[kScoredColumns];  // most distal crossing joint per column, -1 none
    std::uint8_t joints[kScoredColumns];  // the joints crossing per column (bit j: joint j + 1)
  };
  // Only cycles where something crosses are kept, plus the count of all cycles, so a
  // collision-free hour costs nothing.
  int dof_;
  double sample_time_, grace_;
  std::uint8_t enabled_;
  std::array<std::uint32_t, kScoredColumns> watched_;
  std::vector<Cycle> crossing_cycles_;
  std::uint64_t cycles_ = 0;
  double last_t_ = 0;
};

}  // namespace tauguard::sim
