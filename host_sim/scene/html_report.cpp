#include "tauguard/host_sim/scene/html_report.hpp"

#include <cstdio>
#include <sstream>

namespace tauguard::sim {

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// `code` spans as <code>, the rest escaped.
std::string inline_html(const std::string& text) {
  std::string out;
  bool in_code = false;
  std::string run;
  for (char c : text) {
    if (c == '`') {
      out += in_code ? "<code>" + html_escape(run) + "</code>" : html_escape(run);
      run.clear();
      in_code = !in_code;
    } else {
      run += c;
    }
  }
  out += in_code ? html_escape("`" + run) : html_escape(run);  // an unclosed ` stays as text
  return out;
}

// The cells of a pipe-table row; "\|" is a literal bar inside a cell.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {  // line[0] is the leading '|'
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      const std::size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      out.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

bool is_rule(const std::string& line) { return line.rfind("|---", 0) == 0 || line.rfind("| ---", 0) == 0; }

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

constexpr const char* kStyle = R"(body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1450px;padding:0 1em;color:#222}
h1{margin-bottom:.2em}p.description{margin-top:0;color:#555}
table{border-collapse:collapse;margin:.6em 0 1.2em;font-size:90%}
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:left}th{background:#f2f2f2}
tr:nth-child(even) td{background:#fafafa}
p.differences{background:#fff6d6;border-left:4px solid #e0b000;padding:.5em .8em}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}
pre{background:#f7f7f7;padding:.8em;overflow:auto;font-size:85%}code{background:#f2f2f2;padding:0 .2em}
nav a{margin-right:1em})";

}  // namespace

std::string markdown_to_html(const std::string& md, const std::string& id_prefix) {
  std::istringstream in(md);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out, paragraph;
  int tables = 0;
  const auto flush = [&] {
    if (!paragraph.empty()) out += "<p>" + inline_html(paragraph) + "</p>\n";
    paragraph.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.empty()) {
      flush();
    } else if (l.rfind("## ", 0) == 0) {
      flush();
      out += "<h3>" + inline_html(l.substr(3)) + "</h3>\n";
    } else if (l.rfind("# ", 0) == 0) {
      flush();
      out += "<h2>" + inline_html(l.substr(2)) + "</h2>\n";
    } else if (l[0] == '|') {
      flush();
      out += "<table id=\"" + html_escape(id_prefix) + "-" + std::to_string(++tables) + "\">\n<thead><tr>";
      for (const std::string& c : cells(l)) out += "<th>" + inline_html(c) + "</th>";
      out += "</tr></thead>\n<tbody>\n";
      std::size_t k = i + 1;
      if (k < lines.size() && is_rule(lines[k])) ++k;
      for (; k < lines.size() && !lines[k].empty() && lines[k][0] == '|'; ++k) {
        out += "<tr>";
        for (const std::string& c : cells(lines[k])) out += "<td>" + inline_html(c) + "</td>";
        out += "</tr>\n";
      }
      out += "</tbody></table>\n";
      i = k - 1;
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + l;
    }
  }
  flush();
  return out;
}

std::string html_report(const HtmlReportInput& r) {
  const ReportHeader& h = r.header;
  std::string o = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_escape(h.scene) +
                  ": tauguard-sim results</title>\n<style>\n" + kStyle + "\n</style>\n</head>\n<body>\n";
  o += "<h1>" + html_escape(h.scene) + "</h1>\n";
  if (!r.description.empty()) o += "<p class=\"description\">" + html_escape(r.description) + "</p>\n";
  o += "<p>Scene <code>" + html_escape(h.scene_file) + "</code>, robot <code>" + html_escape(h.robot) + "</code>, seed " +
       std::to_string(h.seed) + ", " + html_escape(detector_label(h)) +
       (r.calibration ? ", calibrated thresholds (below)" : ", the robot's default thresholds") + ". " +
       html_escape(r.run_line) + "</p>\n";
  o += "<nav>";
  if (r.reference) o += "<a href=\"#reference\">beside the reference</a>";
  o += "<a href=\"#results\">results</a>";
  if (!r.images.empty()) o += "<a href=\"#plots\">plots</a>";
  if (r.calibration) o += "<a href=\"#calibration\">calibration</a>";
  o += "<a href=\"#files\">files</a></nav>\n";

  if (r.reference) {
    o += "<section id=\"reference\">\n<h2>Beside " + html_escape(r.reference_source) + "</h2>\n";
    o += "<p class=\"differences\">" + html_escape(r.reference->differences) + "</p>\n";
    o += markdown_to_html(r.reference->markdown, "reference");
    o += "</section>\n";
  }
  o += "<section id=\"results\">\n" + markdown_to_html(r.results_markdown, "results") + "</section>\n";

  if (!r.images.empty()) {
    o += "<section id=\"plots\">\n<h2>Plots</h2>\n<p>Per family, one panel per joint it watches: the residual, the band's "
         "edges and the true external joint torque; the true contact intervals are shaded.</p>\n";
    for (const std::string& img : r.images) {
      o += "<figure><a href=\"" + html_escape(img) + "\"><img src=\"" + html_escape(img) + "\" alt=\"" + html_escape(img) +
           "\"></a><figcaption>" + html_escape(img) + "</figcaption></figure>\n";
    }
    o += "</section>\n";
  }

  if (r.calibration) {
    const calibration::Calibration& c = *r.calibration;
    o += "<section id=\"calibration\">\n<h2>Calibration</h2>\n";
    o += "<p>Applied: <a href=\"" + html_escape(r.calibration_file) + "\">" + html_escape(r.calibration_file) +
         "</a> (a copy of <code>" + html_escape(r.calibration_from) + "</code>), fitted at T = " + fmt("%g", c.control_period_s) +
         " s with margin " + fmt("%g", c.margin) + ".</p>\n";
    std::string md;
    const auto logs = [&](const char* what, const std::vector<calibration::SourceLog>& list) {
      if (list.empty()) return;
      md += std::string(what) + "\n\n| log | rows | SHA-256 |\n|---|---|---|\n";
      for (const auto& s : list) md += "| `" + s.file + "` | " + std::to_string(s.rows) + " | `" + s.sha256 + "` |\n";
      md += "\n";
    };
    logs("Fitted on (collision-free):", c.sources);
    logs("Checked on (collision-free, not fitted on):", c.evaluation);
    if (!c.checks.empty()) {
      md += "How the logs sit in the fitted bands (peak distance from the band's centre over its half-width; above 1 is "
            "outside, and a cycle outside on a collision-free log would be a false alarm):\n\n"
            "| logs | joint | family | peak / half-width | cycles outside | cycles |\n|---|---|---|---|---|---|\n";
      for (const auto& k : c.checks) {
        md += "| " + k.logs + " | " + std::to_string(k.joint) + " | " + k.family + " | " + fmt("%.3f", k.peak_over_band) +
              " | " + std::to_string(k.cycles_outside) + " | " + std::to_string(k.cycles) + " |\n";
      }
      md += "\n";
    }
    o += markdown_to_html(md, "calibration");
    if (!c.notes.empty()) {
      o += "<p>The fit's notes:</p>\n<ul>\n";
      for (const auto& n : c.notes) o += "<li>" + html_escape(n) + "</li>\n";
      o += "</ul>\n";
    }
    o += "<details><summary>The calibration file</summary>\n<pre>" + html_escape(r.calibration_text) + "</pre></details>\n";
    o += "</section>\n";
  }

  o += "<section id=\"files\">\n<h2>Files</h2>\n<ul>\n";
  for (const std::string& f : r.files) o += "<li><a href=\"" + html_escape(f) + "\">" + html_escape(f) + "</a></li>\n";
  o += "</ul>\n</section>\n</body>\n</html>\n";
  return o;
}

}  // namespace tauguard::sim
