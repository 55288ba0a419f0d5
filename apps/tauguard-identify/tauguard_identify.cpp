// tauguard-identify: base parameters and friction from logs (thesis Chapter 2;
// docs/identification.md). See kIdentifyUsage for what it does.
#include <cstdio>
#include <exception>
#include <iostream>
#include <numeric>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/identification/data/log_samples.hpp"
#include "tauguard/identification/estimation/elimination.hpp"
#include "tauguard/identification/estimation/meta_analysis.hpp"
#include "tauguard/formats/log/log_reader.hpp"
#include "tauguard/identification/model/robot_model.hpp"
#include "tauguard/identification/output/parameter_file.hpp"
#include "tauguard/identification/output/table_report.hpp"
#include "tauguard/identification/regression/accumulate_samples.hpp"
#include "tauguard/apps/tauguard-identify/identify_options.hpp"

namespace {

using namespace tauguard::identification;

// One accumulator per segment_s of every log (the last segment of a log takes the rest).
std::vector<RegressionAccumulator> segment_accumulators(const IdentifyOptions& o, const RobotModel& robot,
                                                        const ColumnLayout& layout) {
  std::vector<RegressionAccumulator> segments;
  tauguard::calibration::LogReadOptions read;
  read.robot = robot.name;
  for (const auto& path : o.logs) {
    const auto log = tauguard::calibration::read_log(path, read);
    const Samples all = prepare_samples(log, robot, o.preparation);
    // Split the prepared samples into segments by time.
    int k = 0;
    while (k < all.count()) {
      const double t_end = all.t[static_cast<std::size_t>(k)] + o.segment_s;
      Samples seg;
      seg.source = all.source;
      seg.dof = all.dof;
      const auto n = static_cast<std::size_t>(all.dof);
      for (; k < all.count() && all.t[static_cast<std::size_t>(k)] < t_end; ++k) {
        const auto at = static_cast<std::size_t>(k) * n;
        seg.t.push_back(all.t[static_cast<std::size_t>(k)]);
        seg.q.insert(seg.q.end(), all.q.begin() + static_cast<long>(at), all.q.begin() + static_cast<long>(at + n));
        seg.qd.insert(seg.qd.end(), all.qd.begin() + static_cast<long>(at), all.qd.begin() + static_cast<long>(at + n));
        seg.qdd.insert(seg.qdd.end(), all.qdd.begin() + static_cast<long>(at), all.qdd.begin() + static_cast<long>(at + n));
        seg.tau.insert(seg.tau.end(), all.tau.begin() + static_cast<long>(at), all.tau.begin() + static_cast<long>(at + n));
        seg.tau_dot.insert(seg.tau_dot.end(), all.tau_dot.begin() + static_cast<long>(at),
                           all.tau_dot.begin() + static_cast<long>(at + n));
      }
      segments.emplace_back(layout.columns(), robot.dof);
      accumulate_samples(robot, layout, seg, segments.back(), o.rows);
    }
  }
  return segments;
}

int run(const IdentifyOptions& o) {
  const RobotModel& robot = robot_model(o.robot);
  const ColumnLayout layout = make_layout(robot, o.friction, o.elasticity);
  std::vector<RegressionAccumulator> segments = segment_accumulators(o, robot, layout);

  const SegmentFits meta = meta_analysis(segments, layout.names);
  RegressionAccumulator all(layout.columns(), robot.dof);
  for (auto& s : segments) all.merge(s);

  EliminationOptions e = o.elimination;
  if (o.keep_friction) {
    for (int c = layout.base; c < layout.columns(); ++c) e.keep.push_back(c);
  }
  if (!o.eliminate) e.max_iterations = 1;
  std::vector<int> columns(static_cast<std::size_t>(layout.columns()));
  std::iota(columns.begin(), columns.end(), 0);
  EliminationResult result;
  if (o.eliminate) {
    result = eliminate(all, columns, layout.names, e);
  } else {
    // One fit, nothing dropped.
    result.iterations.push_back(fit_least_squares(all, columns, layout.names));
    const auto& f = result.iterations.back();
    result.final_estimate = f.estimate;
    result.final_standard_error = f.standard_error;
    result.significant.assign(columns.size(), true);
    result.eliminated_in.assign(columns.size(), 0);
  }
  if (!o.quiet) {
    int alone = 0;
    for (const auto& err : meta.segment_errors) alone += err.empty() ? 1 : 0;
    std::printf("%s: %zu log(s), %zu segment(s) of %g s (%d identifiable alone), %ld equations, %d unknowns\n",
                robot.name.c_str(), o.logs.size(), segments.size(), o.segment_s, alone, all.rows(), layout.columns());
    std::fputs(table_report(result, layout.names, contributing_joints(all.joint_energy()), e).c_str(), stdout);
  }
  if (!o.out.empty()) {
    ParameterFileInput in;
    in.robot = robot.name;
    in.sources = o.logs;
    in.torque_source = o.torque_name;
    in.confidence_sigmas = o.confidence_sigmas;
    in.layout = &layout;
    in.result = &result;
    in.elimination = e;
    in.eliminated = o.eliminate;
    write_parameter_file(o.out, in);
    if (!o.quiet) std::printf("wrote %s\n", o.out.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  IdentifyOptions o;
  try {
    o = parse_identify_options(argc, argv);
    if (!o.help) robot_model(o.robot);  // an unknown robot is a bad command line
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "tauguard-identify: --robot: %s\n", e.what());
    return 2;
  } catch (const tauguard::apps::UsageError& e) {
    return tauguard::apps::usage_error("tauguard-identify", e.what());
  }
  if (o.help) {
    std::fputs(kIdentifyUsage, stdout);
    return 0;
  }
  try {
    return run(o);
  } catch (const IdentifiabilityError& e) {
    std::fprintf(stderr, "tauguard-identify: %s\n", e.what());
    return 1;
  } catch (const tauguard::calibration::LogError& e) {
    std::fprintf(stderr, "tauguard-identify: %s\n", e.what());
    return 2;
  } catch (const DataError& e) {
    std::fprintf(stderr, "tauguard-identify: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tauguard-identify: %s\n", e.what());
    return 1;
  }
}
