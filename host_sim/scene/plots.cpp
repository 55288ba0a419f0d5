#include "tauguard/host_sim/scene/plots.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace tauguard::sim {

int family_residual(int family) {
  switch (detector::family_residual(static_cast<detector::Family>(family))) {
    case detector::Residual::kSensor:
      return 1;
    case detector::Residual::kDirect:
      return 2;
    case detector::Residual::kMotor:
      break;
  }
  return 0;
}

const char* residual_name(int residual) {
  static constexpr const char* kNames[3] = {"r (motor torque, eq. 4.4)", "r_s (torque sensor, eq. 4.9)",
                                            "tau_c (direct estimate, eq. 3.16)"};
  return kNames[residual];
}

namespace {

constexpr int kFamilies = detector::kNumFamilies;
constexpr int kFieldsPerJoint = 4 + 2 * kFamilies;  // r, r_s, tau_c, tau_ext, lower[families], upper[families]

// 1-based gnuplot column of field k of joint j.
int column(int j, int k) { return 2 + kFieldsPerJoint * j + k; }

void write_data(const std::string& path, const Trace& trace) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "# t";
  for (int j = 0; j < trace.dof(); ++j) {
    f << " r" << j + 1 << " r_s" << j + 1 << " tau_c" << j + 1 << " tau_ext" << j + 1;
    for (int b = 0; b < 2; ++b) {
      for (int fam = 0; fam < kFamilies; ++fam) f << (b == 0 ? " lower" : " upper") << fam << "_" << j + 1;
    }
  }
  f << "\n";
  char buf[32];
  for (const TraceSample& s : trace.samples()) {
    std::snprintf(buf, sizeof buf, "%.4f", s.t);
    f << buf;
    for (int j = 0; j < trace.dof(); ++j) {
      const auto u = static_cast<std::size_t>(j);
      for (float v : {s.r[u], s.r_s[u], s.tau_c[u], s.tau_ext[u]}) {
        std::snprintf(buf, sizeof buf, " %.5g", static_cast<double>(v));
        f << buf;
      }
      for (const auto* band : {&s.lower, &s.upper}) {
        for (int fam = 0; fam < kFamilies; ++fam) {
          std::snprintf(buf, sizeof buf, " %.5g", static_cast<double>((*band)[static_cast<std::size_t>(fam)][u]));
          f << buf;
        }
      }
    }
    f << "\n";
  }
}

// A text as a gnuplot single-quoted string: inside one, '' is a quote and nothing else is
// special (with noenhanced, not even _ ^ { } @ &).
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::vector<std::string> write_plots(const PlotRequest& req, const Trace& trace, const ScoreResult& score) {
  const std::string base = req.out_dir + "/" + req.scene;
  const std::string data = base + "_trace.dat";
  const std::string script = base + "_plots.gp";
  write_data(data, trace);

  std::vector<std::string> pngs;
  std::ofstream g(script);
  if (!g) throw std::runtime_error("cannot write " + script);
  g << "# Plots of scene " << req.scene << ", written by tauguard-sim; rerun with: gnuplot " << script
    << "\n# or as SVG: gnuplot -e \"format='svg'\" " << script << "\n";
  g << "if (!exists('format')) format = 'png'\n";
  g << "terminal = format eq 'svg' ? 'svg' : 'pngcairo'\n";
  g << "datafile = " << quoted(data) << "\n";
  // noenhanced on every terminal: titles and legends are printed as written (enhanced text
  // would make the _v of time_variant a subscript).
  g << "set grid\nset key top right horizontal font ',9'\nset xlabel 'time (s)'\nset ylabel 'N m'\n";
  // 8 % above and below the data: a constant band is often the largest value of a panel, and
  // autoscaling alone would put it on the frame, where it cannot be seen.
  g << "set offsets 0, 0, graph 0.08, graph 0.08\n";
  g << "set autoscale xfix\n";  // the run's time span, not rounded out to the next tic
  // The true contact intervals, shaded in every panel.
  std::string rects;
  for (const CollisionEvent& e : score.events) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "set object rect from %.4f, graph 0 to %.4f, graph 1 fc rgb '#ffd0d0' fs solid 1.0 noborder behind\n",
                  e.start_s, e.end_s);
    rects += buf;
  }
  for (int fam = 0; fam < kFamilies; ++fam) {
    std::vector<int> joints;
    for (int j = 0; j < trace.dof(); ++j) {
      if (req.joints_per_family[static_cast<std::size_t>(fam)][static_cast<std::size_t>(j)]) joints.push_back(j);
    }
    if (joints.empty()) continue;
    const std::string stem = base + "_" + column_name(fam);
    pngs.push_back(stem + ".png");
    const int res = family_residual(fam);
    g << "\n# family " << column_name(fam) << "\n";
    g << "set terminal @terminal noenhanced size 1400," << 80 + 260 * static_cast<int>(joints.size()) << " font ',10'\n";
    g << "set output " << quoted(stem + ".") << ".format\n";
    g << "unset object\n" << rects;
    g << "set multiplot layout " << joints.size() << ",1 title "
      << quoted(req.scene + ": " + column_name(fam) + " band on " + residual_name(res) + "; shaded: true contact") << "\n";
    for (int j : joints) {
      g << "set title " << quoted("joint " + std::to_string(j + 1)) << "\n";
      g << "plot datafile using 1:" << column(j, 3) << " with lines lc rgb '#999999' title 'true external torque', \\\n"
        << "     '' using 1:" << column(j, res) << " with lines lc rgb '#0044cc' title 'residual', \\\n"
        << "     '' using 1:" << column(j, 4 + fam) << " with lines lc rgb '#cc2200' dt 2 title 'band', \\\n"
        << "     '' using 1:" << column(j, 4 + kFamilies + fam) << " with lines lc rgb '#cc2200' dt 2 notitle\n";
    }
    g << "unset multiplot\nset output\n";
  }
  g.close();
  if (pngs.empty()) return pngs;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    throw std::runtime_error("gnuplot not found (Debian package gnuplot-nox; bash toolchain/install-deps.sh installs "
                             "it); the data and script are in " + data + " and " + script);
  }
  const std::string cmd = "gnuplot '" + script + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("plotting failed: " + cmd);
  return pngs;
}

}  // namespace tauguard::sim
