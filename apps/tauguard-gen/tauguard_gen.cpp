// tauguard-gen: robot description -> base parameters, model summary and generated C++.
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tauguard/apps/common/command_line.hpp"
#include "tauguard/codegen/dynamics/derived_model.hpp"
#include "tauguard/codegen/dynamics/identified_model.hpp"
#include "tauguard/codegen/emit/fixed_model_files.hpp"
#include "tauguard/codegen/emit/model_files.hpp"
#include "tauguard/codegen/emit/summary.hpp"
#include "tauguard/codegen/dynamics/model_band.hpp"
#include "tauguard/codegen/emit/detector_header.hpp"
#include "tauguard/formats/detector/detector_file.hpp"
#include "tauguard/formats/robot/identified_parameters.hpp"
#include "tauguard/formats/robot/load.hpp"
#include "tauguard/formats/robot/model_band.hpp"

namespace fs = std::filesystem;
using namespace tauguard;

namespace {

const char* kUsage = R"(usage: tauguard-gen --robot FILE [options]
       tauguard-gen --detector FILE --out DIR [--depfile FILE] [options]

Derives the rigid-body model of a serial revolute robot (forward kinematics, M(q),
C(q,qd), C'qd, g(q), inverse dynamics, the base parameters and the base regressor with
its pieces Y_k of the thesis's eq. 3.12), prints a model summary and writes straight-line
C++ for it: double precision, and integer-only fixed point with proven ranges, Q formats
and error bounds over the description's joint limits.

options:
  --detector FILE        a robot's detector-parameters file (tauguard-detector-1,
                         docs/detector-file.md): it names the description, its URDF
                         overrides, model band and identified parameters, and the robot's
                         name; writes, besides the model files, DIR/<robot>/<robot>_detector.hpp
                         (the detector's binding, its constexpr defaults and their fixed-point
                         Config). Instead of --robot, --urdf-overrides, --model-band,
                         --parameters and --name.
  --depfile FILE         with --detector and --out: write the files read, as a Makefile rule
                         (for a build system's dependencies)
  --robot FILE           robot description: tauguard YAML (tauguard-robot-1) or URDF (.urdf)
  --urdf-overrides FILE  for URDF input: acceleration limits, friction, rotor inertia
                         (format tauguard-urdf-overrides-1)
  --model-band FILE      the bounds of the model-based collision threshold B_c (thesis eq.
                         3.36), format tauguard-model-band-1: adds the generated function
                         model_band(q, qd, qdd) and its fixed twin model_band_fx. Default for
                         a YAML description X.yaml: X_model_band.yaml beside it, when that
                         file exists (none for URDF). The file and its digest go into the
                         banner, so --check reports a changed band file as drift.
  --no-model-band        no model band, even when X_model_band.yaml exists
  --parameters FILE      the detector's model from an identification (tauguard-identify's
                         tauguard-identification-1 file for this robot) instead of the
                         description's parameters: the regrouped, unidentifiable and
                         known-zero classical parameters keep the description's values and
                         the others are solved so that the base parameters are the file's
                         (docs/identification.md, "From the parameter file to the
                         detector"); a 'commanded' fit's friction replaces the description's.
                         The model band file is still the description's (its B_theta
                         applies to the identified values). The file and its digest go into
                         the banner.
  --name NAME            the generated robot's name (namespace, folder, file names); with
                         --parameters the default is <robot>_identified
  --out DIR              write DIR/<robot>/<robot>_model.{hpp,cpp} (double),
                         <robot>_model_fx.{hpp,cpp} (fixed point: the .cpp has the functions
                         the detector calls, <robot>_model_fx_aux.cpp the others),
                         <robot>_model_fx_report.json and <robot>_model_fx_bounds.hpp
                         (host-only bounds)
  --check                with --out: write nothing, exit 1 if the files in DIR differ
                         from what would be generated (drift check)
  --source-root DIR      record input paths relative to DIR in the banner (default: .)
  --quiet                no summary
  --help                 this text

exit status: 0 success, 1 generated files out of date (--check), 2 bad input or usage,
3 internal error.
)";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The command line as given.
struct GenOptions {
  std::string robot_path, overrides, out_dir, source_root = ".", band_path, parameters_path, name;
  std::string detector_path, depfile;
  bool check = false, quiet = false, no_band = false;
};

// Fills o; false after --help. Throws apps::UsageError for a bad command line.
bool parse_command_line(int argc, char** argv, GenOptions& o) {
  apps::CommandLine cli("tauguard-gen");
  CLI::App& app = cli.app();
  app.add_option("--detector", o.detector_path);
  app.add_option("--depfile", o.depfile);
  app.add_option("--robot", o.robot_path);
  app.add_option("--urdf-overrides", o.overrides);
  app.add_option("--model-band", o.band_path);
  app.add_flag("--no-model-band", o.no_band);
  app.add_option("--parameters", o.parameters_path);
  app.add_option("--name", o.name);
  app.add_option("--out", o.out_dir);
  app.add_flag("--check", o.check);
  app.add_option("--source-root", o.source_root);
  app.add_flag("--quiet", o.quiet);
  return cli.parse(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  GenOptions o;
  try {
    if (!parse_command_line(argc, argv, o)) {
      std::cout << kUsage;
      return 0;
    }
  } catch (const apps::UsageError& e) {
    return apps::usage_error("tauguard-gen", e.what());
  }
  std::optional<detector_file::DetectorFile> detector;
  if (!o.detector_path.empty()) {
    if (!o.robot_path.empty() || !o.overrides.empty() || !o.band_path.empty() || !o.parameters_path.empty() ||
        !o.name.empty() || o.no_band) {
      std::cerr << "tauguard-gen: --detector names the description, overrides, model band, parameters and name itself; "
                   "give none of --robot, --urdf-overrides, --model-band, --no-model-band, --parameters, --name with it\n";
      return 2;
    }
    try {
      detector = detector_file::load_detector_file(o.detector_path);
    } catch (const detector_file::DetectorFileError& e) {
      std::cerr << "tauguard-gen: " << e.what() << "\n";
      return 2;
    }
    o.robot_path = detector->description;
    o.overrides = detector->urdf_overrides;
    o.band_path = detector->model_band;
    o.parameters_path = detector->identified_parameters;
    o.name = detector->robot;
  } else if (!o.depfile.empty()) {
    std::cerr << "tauguard-gen: --depfile needs --detector\n";
    return 2;
  }
  if (o.robot_path.empty()) {
    std::cerr << "tauguard-gen: --robot (or --detector) is required\n" << kUsage;
    return 2;
  }
  if (o.no_band && !o.band_path.empty()) {
    std::cerr << "tauguard-gen: --model-band and --no-model-band exclude each other\n";
    return 2;
  }
  if (o.band_path.empty() && !o.no_band) {
    const std::string beside = robot::default_model_band_path(o.robot_path);
    if (!beside.empty() && fs::exists(beside)) o.band_path = beside;
  }
  if (!o.name.empty()) {
    bool ok = std::isalpha(static_cast<unsigned char>(o.name[0])) != 0;
    for (char c : o.name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_');
    if (!ok) {
      std::cerr << "tauguard-gen: --name '" << o.name << "': a C++ identifier is needed (letters, digits, _)\n";
      return 2;
    }
  }
  if (o.check && o.out_dir.empty()) {
    std::cerr << "tauguard-gen: --check needs --out\n";
    return 2;
  }
  try {
    const bool urdf = o.robot_path.size() > 5 && o.robot_path.substr(o.robot_path.size() - 5) == ".urdf";
    robot::RobotDescription robot = urdf ? robot::load_urdf(o.robot_path, o.overrides) : robot::load_yaml(o.robot_path);
    dynamics::DerivedModel model = dynamics::derive(robot);
    // The band file belongs to the description (its robot field names it), whichever
    // parameters the model is made with.
    std::optional<robot::ModelBand> band;
    if (!o.band_path.empty()) band = robot::load_model_band(o.band_path, robot, model.base.independent.size());
    if (!o.parameters_path.empty()) {
      if (o.name.empty()) o.name = robot.name + "_identified";
      if (detector && detector->robot == robot.name) {
        throw robot::DescriptionError(o.detector_path + ": robot: '" + detector->robot +
                                      "' is the description's own name; a model from identified parameters needs its own");
      }
      const dynamics::IdentifiedModel identified = dynamics::with_identified_parameters(
          robot, model.base, robot::load_identified_parameters(o.parameters_path), o.name);
      for (const auto& w : identified.warnings) std::cerr << "tauguard-gen: " << o.parameters_path << ": " << w << "\n";
      robot = identified.robot;
      model = dynamics::derive(robot);
    } else if (!o.name.empty()) {
      robot.name = o.name;
      model.robot.name = o.name;
    }
    if (band) {
      band->robot = robot.name;  // checked against the description above; the model may be renamed
      dynamics::add_model_band(model, *band);
    }
    if (!o.quiet) {
      emit::print_summary(std::cout, model);
      std::cout << "model band: ";
      if (!o.band_path.empty()) {
        std::cout << o.band_path << " (function model_band, " << model.function("model_band").outputs.size()
                  << " outputs)\n";
      } else {
        std::cout << "none" << (o.no_band ? " (--no-model-band)" : " (no --model-band given and no file beside the robot's)")
                  << "\n";
      }
    }
    if (o.out_dir.empty()) return 0;

    auto label = [&](const std::string& path) {
      return fs::relative(fs::absolute(path), fs::absolute(o.source_root)).generic_string();
    };
    emit::Provenance prov;
    prov.input_label = label(o.robot_path);
    prov.input_digest = emit::fnv1a64_hex(read_file(o.robot_path));
    if (!o.band_path.empty()) {
      prov.band_label = label(o.band_path);
      prov.band_digest = emit::fnv1a64_hex(read_file(o.band_path));
    }
    if (!o.parameters_path.empty()) {
      prov.parameters_label = label(o.parameters_path);
      prov.parameters_digest = emit::fnv1a64_hex(read_file(o.parameters_path));
    }
    prov.command = detector ? "tauguard-gen --detector " + label(o.detector_path) + " --out " + label(o.out_dir)
                            : emit::regenerate_command(prov.input_label, prov.band_label, label(o.out_dir),
                                                       prov.parameters_label, o.name.empty() ? "" : robot.name);
    const emit::ModelFiles files = emit::emit_model_files(model, prov);
    const emit::FixedModelFiles fixed_files = emit::emit_fixed_model_files(model, prov);
    const fs::path dir = fs::path(o.out_dir) / robot.name;
    std::vector<std::pair<std::string, const std::string*>> outputs = {{files.header_name, &files.header},
                                                                      {files.source_name, &files.source}};
    for (const auto& [name, text] : fixed_files.files) outputs.emplace_back(name, &text);
    const std::string detector_text = detector ? codegen::detector_header(*detector, robot, label(o.detector_path)) : "";
    if (detector) outputs.emplace_back(robot.name + "_detector.hpp", &detector_text);
    if (!o.quiet) emit::print_fixed_summary(std::cout, fixed_files);
    if (o.check) {
      int stale = 0;
      for (const auto& [name, text] : outputs) {
        const fs::path p = dir / name;
        if (!fs::exists(p) || read_file(p) != *text) {
          std::cerr << "tauguard-gen: " << p.generic_string() << " is out of date with " << o.robot_path
                    << (o.band_path.empty() ? std::string() : " and " + o.band_path)
                    << (o.parameters_path.empty() ? std::string() : " and " + o.parameters_path) << (detector ? "; the build regenerates it (cmake --build <build dir>)\n"
                                : "; regenerate it (tauguard-gen without --check)\n");
          ++stale;
        }
      }
      if (stale == 0 && !o.quiet) std::cout << "generated files in " << dir.generic_string() << " are up to date\n";
      return stale == 0 ? 0 : 1;
    }
    fs::create_directories(dir);
    for (const auto& [name, text] : outputs) {
      // Unchanged files keep their time stamps, so that a build recompiles only what changed.
      if (fs::exists(dir / name) && read_file(dir / name) == *text) continue;
      std::ofstream(dir / name, std::ios::binary) << *text;
      if (!o.quiet) std::cout << "wrote " << (dir / name).generic_string() << "\n";
    }
    if (!o.depfile.empty()) {
      // One rule: the detector header (the build's stamp of this robot) depends on every file read.
      std::string rule = (dir / (robot.name + "_detector.hpp")).generic_string() + ":";
      for (const std::string& input : detector->inputs) rule += " \\\n  " + fs::absolute(input).lexically_normal().generic_string();
      std::ofstream(o.depfile, std::ios::binary) << rule << "\n";
    }
  } catch (const robot::DescriptionError& e) {
    std::cerr << "tauguard-gen: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tauguard-gen: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
