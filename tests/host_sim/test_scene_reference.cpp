// A run beside its published results (scene/reference.hpp) and the report page
// (scene/html_report.hpp), on constructed scores whose comparison is known.
#include <gtest/gtest.h>

#include <string>

#include "tauguard/host_sim/scene/html_report.hpp"
#include "tauguard/host_sim/scene/reference.hpp"
#include "tauguard/host_sim/scene/score.hpp"

namespace tauguard::sim {
namespace {

constexpr int kConstant = 0, kTimeVariant = 5;

// Three collisions starting at 10, 20 and 30 s: the time-variant band detects all three
// (after 0.05, 0.06 and 0.07 s), the constant band the first (0.08 s) and the third (0.20 s).
ScoreResult three_collisions() {
  ScoreResult s;
  for (int e = 0; e < 3; ++e) {
    CollisionEvent ev;
    ev.index = e + 1;
    ev.link = 2;
    ev.kind = "ramp";
    ev.start_s = 10.0 * (e + 1);
    ev.end_s = ev.start_s + 0.5;
    ev.peak_joint_torque_Nm = 2.0 + e;
    s.events.push_back(ev);
  }
  for (auto& column : s.results) column.assign(3, EventResult{});
  const auto detect = [&](int column, int e, double delay) {
    s.results[static_cast<std::size_t>(column)][static_cast<std::size_t>(e)].detected = true;
    s.results[static_cast<std::size_t>(column)][static_cast<std::size_t>(e)].delay_s = delay;
  };
  detect(kTimeVariant, 0, 0.05);
  detect(kTimeVariant, 1, 0.06);
  detect(kTimeVariant, 2, 0.07);
  detect(kConstant, 0, 0.08);
  detect(kConstant, 2, 0.20);
  s.summary[kConstant].enabled = s.summary[kTimeVariant].enabled = true;
  s.summary[kTimeVariant].false_alarms = 2;
  s.duration_s = 40;
  s.collision_free_s = 30;
  summarize(s);
  return s;
}

// The reference: the time-variant band fired at 10.1, 20.1 and 30.1 s; the constant band
// missed the first and fired 0.03 and 0.3 s after the time-variant band on the others.
ReferenceResults published() {
  ReferenceResults r;
  r.source = "Table X";
  r.note = "Pushes by hand.";
  r.families["time_variant"].values = {10.1, 20.1, 30.1};
  r.families["constant"].after = "time_variant";
  r.families["constant"].values = {std::nullopt, 0.03, 0.3};
  r.false_alarms["time_variant"] = 0;
  r.false_alarms["constant"] = 0;
  return r;
}

TEST(SceneReference, CountsAndNamesEveryDisagreement) {
  const ReferenceComparison c = compare_with_reference(published(), three_collisions());
  ASSERT_EQ(c.families.size(), 2u);  // in scored-column order: constant, then time_variant
  const FamilyComparison& constant = c.families[0];
  EXPECT_EQ(constant.family, "constant");
  EXPECT_EQ(constant.detected, 2);
  EXPECT_EQ(constant.reference_detected, 2);
  EXPECT_EQ(constant.detected_here_only, (std::vector<int>{1}));
  EXPECT_EQ(constant.detected_there_only, (std::vector<int>{2}));
  const FamilyComparison& tv = c.families[1];
  EXPECT_EQ(tv.detected, 3);
  EXPECT_EQ(tv.reference_detected, 3);
  EXPECT_TRUE(tv.detected_here_only.empty());
  EXPECT_EQ(tv.false_alarms, 2);
  EXPECT_EQ(tv.reference_false_alarms, 0);

  EXPECT_EQ(c.differences,
            "Differs from Table X: constant detects collision 1 (missed in the reference); constant misses collision 2 "
            "(detected in the reference); time_variant raises 2 false alarms (0 in the reference). Pushes by hand.");
  // Per collision: this run's time-variant detection times, the constant band's delay after
  // it (0.20 - 0.07 = +0.130 s on collision 3), the reference's values beside them.
  EXPECT_NE(c.markdown.find("| 1 | 2.00 | +0.030 | missed | 10.050 | 10.100 |"), std::string::npos) << c.markdown;
  EXPECT_NE(c.markdown.find("| 2 | 3.00 | missed | +0.030 | 20.060 | 20.100 |"), std::string::npos) << c.markdown;
  EXPECT_NE(c.markdown.find("| 3 | 4.00 | +0.130 | +0.300 | 30.070 | 30.100 |"), std::string::npos) << c.markdown;
  EXPECT_NE(c.markdown.find("| constant | 2 of 3 | 2 of 3 | 1 | 1 | 0 | 0 | 140 | 1 | 2 |"), std::string::npos)
      << c.markdown;
}

TEST(SceneReference, AgreementIsSaidAsSuch) {
  ScoreResult s = three_collisions();
  s.results[kConstant][0].detected = false;  // now the constant band misses 1, detects 2 and 3
  s.results[kConstant][1].detected = true;
  s.results[kConstant][1].delay_s = 0.1;
  s.summary[kTimeVariant].false_alarms = 0;
  summarize(s);
  const ReferenceComparison c = compare_with_reference(published(), s);
  EXPECT_EQ(c.differences, "Same detections and misses as Table X for every family. Pushes by hand.");
}

TEST(SceneReference, FamilyNotScoredIsSaid) {
  ScoreResult s = three_collisions();
  s.summary[kConstant].enabled = false;
  const ReferenceComparison c = compare_with_reference(published(), s);
  EXPECT_NE(c.differences.find("constant is not enabled in this run"), std::string::npos) << c.differences;
  EXPECT_NE(c.markdown.find("| constant | not enabled |"), std::string::npos) << c.markdown;
}

TEST(SceneReference, WrongLengthIsRefused) {
  ReferenceResults r = published();
  r.families["time_variant"].values.pop_back();
  EXPECT_THROW(compare_with_reference(r, three_collisions()), std::invalid_argument);
}

TEST(HtmlReport, MarkdownTablesBecomeTablesAndTextIsEscaped) {
  const std::string html = markdown_to_html("# Title <x>\n\nSome `code & more` text\nover two lines.\n\n"
                                            "| a | b \\| c |\n|---|---|\n| 1 | <2> |\n| 3 | 4 |\n",
                                            "t");
  EXPECT_NE(html.find("<h2>Title &lt;x&gt;</h2>"), std::string::npos) << html;
  EXPECT_NE(html.find("<p>Some <code>code &amp; more</code> text over two lines.</p>"), std::string::npos) << html;
  EXPECT_NE(html.find("<table id=\"t-1\">"), std::string::npos) << html;
  EXPECT_NE(html.find("<th>a</th><th>b | c</th>"), std::string::npos) << html;
  EXPECT_NE(html.find("<tr><td>1</td><td>&lt;2&gt;</td></tr>\n<tr><td>3</td><td>4</td></tr>"), std::string::npos) << html;
  EXPECT_EQ(html.find("---"), std::string::npos) << html;  // the rule row is not a row
}

TEST(HtmlReport, PageHasItsSectionsImagesAndLinks) {
  HtmlReportInput in;
  in.header = {"scene-a", "scenes/a.yaml", "lwr4", 3, "fixed"};
  in.description = "ten pushes";
  in.results_markdown = "# scene-a: detection results\n\n| family | detected |\n|---|---|\n| constant | 2 of 3 |\n";
  const ScoreResult s = three_collisions();
  in.reference = compare_with_reference(published(), s);
  in.reference_source = "Table X";
  calibration::Calibration cal;
  cal.control_period_s = 0.003;
  cal.margin = 0.1;
  cal.sources = {{"train.csv", "abcd", 100}};
  cal.evaluation = {{"held-out.csv", "ef01", 100}};
  cal.checks = {{"evaluation", 2, "time_variant", 0.5, 0, 100}};
  in.calibration = cal;
  in.calibration_file = "scene-a_calibration.yaml";
  in.calibration_from = "fits/cal.yaml";
  in.calibration_text = "format: tauguard-calibration-1 # <&>";
  in.images = {"scene-a_constant.png"};
  in.files = {"scene-a_summary.csv", "scene-a_constant.png"};
  in.run_line = "40 s simulated";
  const std::string html = html_report(in);
  for (const char* want : {"<section id=\"reference\">", "<section id=\"results\">", "<section id=\"plots\">",
                           "<section id=\"calibration\">", "<section id=\"files\">", "<table id=\"results-1\">",
                           "<table id=\"reference-1\">", "<img src=\"scene-a_constant.png\"",
                           "<a href=\"scene-a_summary.csv\">", "<a href=\"scene-a_calibration.yaml\">",
                           "<td><code>held-out.csv</code></td>", "<td>evaluation</td><td>2</td><td>time_variant</td><td>0.500</td>",
                           "format: tauguard-calibration-1 # &lt;&amp;&gt;", "Differs from Table X"}) {
    EXPECT_NE(html.find(want), std::string::npos) << want;
  }
  in.reference.reset();
  in.calibration.reset();
  in.images.clear();
  const std::string bare = html_report(in);
  EXPECT_EQ(bare.find("id=\"reference\""), std::string::npos);
  EXPECT_EQ(bare.find("id=\"calibration\""), std::string::npos);
  EXPECT_EQ(bare.find("<img"), std::string::npos);
  EXPECT_NE(bare.find("the robot's default thresholds"), std::string::npos);
}

}  // namespace
}  // namespace tauguard::sim
