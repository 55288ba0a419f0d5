// The one page a person opens first after a scene's run: DIR/index.html, beside the files it
// links. It shows the run's tables (converted from the very Markdown the run writes, so the
// page and the .md cannot disagree), the comparison with the scene's published results, the
// calibration that was applied with its band checks, the plots, and links to every result
// file. Self-contained HTML with relative links: the directory can be moved or served as is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tauguard/formats/calibration/calibration.hpp"
#include "tauguard/host_sim/scene/reference.hpp"
#include "tauguard/host_sim/scene/report.hpp"

namespace tauguard::sim {

struct HtmlReportInput {
  ReportHeader header;
  std::string description;               // the scene's line about itself
  std::string results_markdown;          // results_markdown() of the run
  std::optional<ReferenceComparison> reference;
  std::string reference_source;          // the reference's source, for the section's heading
  // The applied calibration, as copied into the results directory (file name relative to
  // it), its content and the path it was read from; empty file: none applied.
  std::string calibration_file;
  std::string calibration_from;
  std::optional<calibration::Calibration> calibration;
  std::string calibration_text;          // the file as it is, shown folded
  std::vector<std::string> images;       // file names relative to the page (PNG plots)
  std::vector<std::string> files;        // file names relative to the page, linked in order
  std::string run_line;                  // e.g. "161.0 s simulated in 0.92 s wall (...)"
};

std::string html_report(const HtmlReportInput& input);

// The Markdown subset the result tables are written in (# headings, pipe tables, paragraphs,
// `code`) as HTML; every text is escaped. Tables get ids "<id_prefix>-1", "-2", ... in order.
std::string markdown_to_html(const std::string& markdown, const std::string& id_prefix);

std::string html_escape(const std::string& text);

}  // namespace tauguard::sim
