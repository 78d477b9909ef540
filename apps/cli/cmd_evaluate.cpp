// teleomap evaluate ROBOT [CLIPS...] [--out DIR] [--table T] [--habitual H] ...
// Held-out evaluation (issue 21): every clip through the robot's mapping; per clip and in total,
// on the mapped target and on the command, what the operator feels (direction cosine, reversed
// windows, intuitive distance), the shares of frames shaped by the speed limits, the position
// limits and the habitual workspace, and the engage time from the start pose.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "commands.hpp"
#include "import_options.hpp"
#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/json_text.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/evaluation.hpp"
#include "teleomap/metrics/metrics_json.hpp"

namespace teleomap::cli {

namespace {

namespace fs = std::filesystem;

struct EvaluateOptions {
  std::string robot;
  std::vector<std::string> clips;
  std::string out;
  std::string mapping = "table";
  std::string table;
  std::string habitual;
  std::string tip;
  std::string engage_from = "home";  // home, zero or angles
  double stature = human::kDefaultStature;
  double rate = 0.0;
  std::string limiter = "follow";
  std::string beyond = "compress";
  double catchup_time = mapping::MapperOptions{}.catchup_time;
  double catchup_lag = mapping::MapperOptions{}.catchup_lag;
  double tool_damping = mapping::MapperOptions{}.tool_damping;
  double limit_band = mapping::MapperOptions{}.limit_band;
  int tool_goal_iterations = mapping::MapperOptions{}.tool_goal_iterations;
  double tool_goal_damping = mapping::MapperOptions{}.tool_goal_damping;
  double engage_time = mapping::MapperOptions{}.engage_time;
  bool left_arm = false;
  bool deg = false;
  ImportFlags import;  // import.force: the verb's --force
};

bool isMotionFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".bvh" || ext == ".fbx" || ext == ".csv";
}

/// Files and built-in names; a folder stands for its motion files (sorted); none: the
/// repository's recordings (data/mocap).
std::vector<std::string> expandClips(const std::vector<std::string>& given) {
  std::vector<std::string> in = given;
  if (in.empty()) in.push_back((dataDir() / "mocap").string());
  std::vector<std::string> out;
  for (const std::string& c : in) {
    std::error_code ec;
    if (fs::is_directory(c, ec)) {
      std::vector<std::string> files;
      for (const auto& entry : fs::directory_iterator(c, ec)) {
        if (entry.is_regular_file(ec) && isMotionFile(entry.path())) files.push_back(entry.path().string());
      }
      if (files.empty()) throw InputError(fmt::format("evaluate: {} holds no .bvh, .fbx or .csv file", c));
      std::sort(files.begin(), files.end());
      out.insert(out.end(), files.begin(), files.end());
    } else {
      out.push_back(c);
    }
  }
  return out;
}

std::string fmtMaybe(const metrics::Maybe& v, int decimals = 3, double mult = 1.0) {
  return metrics::formatMaybe(v, decimals, mult);
}

nlohmann::json toJson(const mapping::ClipEvaluation& e) {
  using metrics::toJson;
  return {{"clip", e.name},
          {"source", e.source},
          {"frames", e.frames},
          {"duration_s", e.duration},
          {"rate_hz", e.rate},
          {"mapped", {{"direction_cosine", toJson(e.mapped_cosine)}, {"reversed_share", toJson(e.mapped_reversed)},
                      {"intuitive_distance", toJson(e.mapped_intuitive)}}},
          {"command", {{"direction_cosine", toJson(e.command_cosine)}, {"reversed_share", toJson(e.command_reversed)},
                       {"intuitive_distance", toJson(e.command_intuitive)}}},
          {"velocity_limited_share", toJson(e.velocity_limited_share)},
          {"position_limited_share", toJson(e.position_limited_share)},
          {"clamped_share", toJson(e.clamped_share)},
          {"engage_time_s", toJson(e.engage_time)},
          {"meets_mapped", e.meets_mapped},
          {"meets_command", e.meets_command},
          {"warnings", e.warnings}};
}

int runEvaluate(const EvaluateOptions& o) {
  // The output place is checked (and staged) before the clips run.
  std::unique_ptr<OutputFolder> out;
  if (!o.out.empty()) {
    out = std::make_unique<OutputFolder>(outputSpec(o.out, OutputKind::Folder, "--out", o.import.force, "teleomap evaluate"));
  }
  const std::vector<std::string> clips = expandClips(o.clips);
  const kinematics::Model master = human::loadHumanArm(o.stature);
  const fs::path slave_path = kinematics::resolveRobot(o.robot);
  const kinematics::Model slave = kinematics::loadUrdfModel(slave_path);
  if (!o.tip.empty() && slave.linkIndex(o.tip) < 0) {
    throw InputError(fmt::format("evaluate: {} has no link '{}' (--tip)", slave_path.string(), o.tip));
  }
  mapping::EvaluationOptions eo;
  eo.run.robot = o.robot;
  eo.run.baseline = o.mapping == "baseline";
  eo.run.table = (o.mapping == "table" || eo.run.baseline) ? o.table : o.mapping;
  eo.run.habitual = o.habitual;
  eo.run.tip_link = o.tip;
  eo.run.mapper.limiter = mapping::limiterFromName(o.limiter).value_or(mapping::Limiter::Follow);  // checked at parse
  eo.run.mapper.catchup_time = o.catchup_time;
  eo.run.mapper.catchup_lag = o.catchup_lag;
  eo.run.mapper.tool_damping = o.tool_damping;
  eo.run.mapper.limit_band = o.limit_band;
  eo.run.mapper.tool_goal_iterations = o.tool_goal_iterations;
  eo.run.mapper.tool_goal_damping = o.tool_goal_damping;
  eo.run.mapper.beyond_habitual = o.beyond == "clamp" ? mapping::BeyondHabitual::Clamp : mapping::BeyondHabitual::Compress;
  eo.run.mapper.engage_time = o.engage_time;
  if (o.engage_from == "zero") {
    eo.engage_from_zero = true;
  } else if (o.engage_from != "home") {
    Eigen::VectorXd q = parseNumberList(o.engage_from, "--engage-from");
    if (q.size() != slave.nq()) {
      throw InputError(fmt::format("evaluate: --engage-from has {} angles; {} has {} joints", q.size(), slave.name(), slave.nq()));
    }
    if (o.deg) q *= M_PI / 180.0;
    for (int k = 0; k < slave.nq(); ++k) {
      if (q[k] < slave.lowerLimits()[k] || q[k] > slave.upperLimits()[k]) {
        throw InputError(fmt::format("evaluate: --engage-from: joint {} at {:.4g} rad is outside its limits [{:.4g}, {:.4g}]",
                                     slave.coordinateName(k), q[k], slave.lowerLimits()[k], slave.upperLimits()[k]));
      }
    }
    eo.engage_from = q;
  }
  io::MotionLoadOptions mlo;
  applyImportOptions(o.import, mlo);
  mlo.stature = o.stature;
  mlo.left_arm = o.left_arm;
  mlo.frame_rate_override = o.rate;

  std::vector<mapping::ClipEvaluation> rows;
  for (size_t i = 0; i < clips.size(); ++i) {
    fmt::print(stderr, "evaluate: [{}/{}] {}\n", i + 1, clips.size(), clips[i]);
    io::ExtractionReport rep;
    const human::MotionClip clip = io::loadMotion(clips[i], mlo, &rep);
    mapping::ClipEvaluation e = mapping::evaluateClip(clip, master, slave, eo);
    e.warnings.insert(e.warnings.begin(), rep.warnings.begin(), rep.warnings.end());
    rows.push_back(std::move(e));
  }
  const mapping::EvaluationSummary s = mapping::summarize(rows);

  fmt::print("{} on {} clip(s), {} ({})\n", slave.name(), rows.size(), eo.run.baseline ? "Cartesian baseline" : "joint-group table",
             eo.run.table.empty() ? std::string("the profile's table") : eo.run.table);
  fmt::print("{:<40} {:>6} {:>6} {:>6} | {:>6} {:>6} {:>6} | {:>5} {:>5} {:>5} {:>6} | {}\n", "clip", "cos", "rev%",
             "intu", "c.cos", "c.rev%", "c.intu", "vel%", "pos%", "clmp%", "eng_s", "meets");
  for (const auto& e : rows) {
    std::string name = e.name.size() > 40 ? e.name.substr(0, 39) + "~" : e.name;
    fmt::print("{:<40} {:>6} {:>6} {:>6} | {:>6} {:>6} {:>6} | {:>5} {:>5} {:>5} {:>6} | {}{}\n", name,
               fmtMaybe(e.mapped_cosine), fmtMaybe(e.mapped_reversed, 1, 100), fmtMaybe(e.mapped_intuitive),
               fmtMaybe(e.command_cosine), fmtMaybe(e.command_reversed, 1, 100), fmtMaybe(e.command_intuitive),
               fmtMaybe(e.velocity_limited_share, 0, 100), fmtMaybe(e.position_limited_share, 0, 100),
               fmtMaybe(e.clamped_share, 0, 100), fmtMaybe(e.engage_time, 2), e.meets_mapped ? "T" : "-",
               e.meets_command ? "C" : "-");
  }
  fmt::print("meets the mapped-target targets (cos >= {}, reversed <= {:.0f} %, intuitive <= {}): {} of {}\n",
             eo.targets.mapped_cosine, 100 * eo.targets.mapped_reversed, eo.targets.mapped_intuitive, s.meets_mapped, s.runs);
  fmt::print("meets the command targets (cos >= {}, reversed <= {:.0f} %, within {} of the target's cos): {} of {}\n",
             eo.targets.command_cosine, 100 * eo.targets.command_reversed, eo.targets.max_cosine_drop, s.meets_command, s.runs);
  fmt::print("median cosine: mapped {}, command {}; median intuitive distance (mapped) {}; worst position-limited "
             "share {} %; slowest engage {} s{}\n",
             fmtMaybe(s.median_mapped_cosine), fmtMaybe(s.median_command_cosine), fmtMaybe(s.median_mapped_intuitive),
             fmtMaybe(s.max_position_limited_share, 1, 100), fmtMaybe(s.max_engage_time, 2),
             s.never_engaged > 0 ? fmt::format(" ({} run(s) never engaged)", s.never_engaged) : std::string());

  if (!o.out.empty()) {
    nlohmann::json j;
    j["robot"] = slave_path.string();
    j["mapping"] = eo.run.baseline ? "baseline" : (eo.run.table.empty() ? "profile default" : eo.run.table);
    j["targets"] = {{"mapped_cosine", eo.targets.mapped_cosine}, {"mapped_reversed", eo.targets.mapped_reversed},
                    {"mapped_intuitive", eo.targets.mapped_intuitive}, {"command_cosine", eo.targets.command_cosine},
                    {"command_reversed", eo.targets.command_reversed}, {"max_cosine_drop", eo.targets.max_cosine_drop}};
    j["summary"] = {{"runs", s.runs},
                    {"meets_mapped", s.meets_mapped},
                    {"meets_command", s.meets_command},
                    {"meets_both", s.meets_both},
                    {"median_mapped_cosine", metrics::toJson(s.median_mapped_cosine)},
                    {"median_command_cosine", metrics::toJson(s.median_command_cosine)},
                    {"median_mapped_intuitive", metrics::toJson(s.median_mapped_intuitive)},
                    {"max_position_limited_share", metrics::toJson(s.max_position_limited_share)},
                    {"max_engage_time_s", metrics::toJson(s.max_engage_time)},
                    {"never_engaged", s.never_engaged}};
    j["clips"] = nlohmann::json::array();
    for (const auto& e : rows) j["clips"].push_back(toJson(e));
    out->write("evaluation.json", jsonText(j, 2) + "\n");
    out->commit();
    fmt::print("wrote {}\n", (fs::path(o.out) / "evaluation.json").string());
  }
  return 0;
}

}  // namespace

void registerEvaluateCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* sub = app.add_subcommand(
      "evaluate",
      "Held-out evaluation: recordings through a robot's mapping; per clip and in total, on the mapped target and on "
      "the command, the direction cosine, reversed windows and intuitive distance, the shares of frames velocity-"
      "limited, at a position limit and outside the habitual workspace, and the engage time (docs/mapping.md, "
      "\"Held-out evaluation\").");
  sub->add_option("ROBOT", o->robot, "Slave robot: URDF file or built-in name")->required();
  sub->add_option("CLIPS", o->clips,
                  "Recordings, CSV angle tables or built-in motions; a folder stands for its .bvh/.fbx/.csv files "
                  "(default: the repository's recordings, data/mocap)");
  sub->add_option("--out", o->out, "Folder for evaluation.json (default: print only); an existing one is replaced only "
                                   "when teleomap wrote it (see --force)");
  addForceFlag(sub, o->import.force);
  sub->add_option("--mapping", o->mapping, "table (the --table, default the robot's own), baseline, or a table "
                                         "FILE.yaml or built-in table name")->capture_default_str();
  sub->add_option("--table", o->table, "Mapping table: file or built-in name (default: the robot's own, from its profile)");
  sub->add_option("--habitual", o->habitual, "Habitual workspace file or built-in name (default: the robot's own); 'none'");
  sub->add_option("--tip", o->tip, "End-effector link of the slave (default: the robot profile's)");
  sub->add_option("--engage-from", o->engage_from,
                  "Slave pose the engage ramp starts from: home (the mapped pose of the middle of the operator's "
                  "habitual workspace), zero (every joint at 0, clamped into its limits) or comma-separated angles [rad]")
      ->capture_default_str();
  sub->add_flag("--deg", o->deg, "--engage-from in degrees");
  sub->add_option("--stature", o->stature, "Operator stature [m]")->capture_default_str()->check(finiteIn(0.5, 2.5, "m"));
  sub->add_option("--rate", o->rate, "Frame rate of the recordings [Hz] (0 = from the file)")
      ->capture_default_str()
      ->check(finiteIn(0, 10000, "Hz"));
  sub->add_option("--limiter", o->limiter,
                  "How the command keeps within the speed limits: follow (the operator's step, corrected at the "
                  "command's pose so that the tool keeps the target's direction, scaled as a whole, plus a bounded "
                  "catch-up), follow-joint (the same without the correction) or per-joint (each joint clipped on "
                  "its own); the last two for comparison")
      ->capture_default_str()
      ->check(CLI::IsMember({"follow", "follow-joint", "per-joint"}));
  sub->add_option("--beyond-habitual", o->beyond,
                  "Past the habitual workspace: compress (the map goes on, compressed into the rest of each range) "
                  "or clamp (it stops at the bound: the paper's reading, for comparison)")
      ->capture_default_str()
      ->check(CLI::IsMember({"compress", "clamp"}));
  sub->add_option("--catchup-time", o->catchup_time, "follow: time constant pulling in the lag the limits left [s]")
      ->capture_default_str()
      ->check(finiteIn(0, 60, "s"));
  sub->add_option("--tool-damping", o->tool_damping,
                  "follow: damping of the tool-direction correction near singular poses [m]")
      ->capture_default_str()
      ->check(finiteIn(1e-6, 10, "m"));
  sub->add_option("--catchup-lag", o->catchup_lag,
                  "follow: a lag beyond this is a jump of the target, pulled in whole within the remaining budget [rad]")
      ->capture_default_str()
      ->check(finiteIn(1e-6, 100, "rad"));
  sub->add_option("--limit-band", o->limit_band,
                  "compress: the slave's output is compressed over at least this much before each position limit [rad]")
      ->capture_default_str()
      ->check(finiteIn(0, 10, "rad"));
  sub->add_option("--tool-goal-iterations", o->tool_goal_iterations,
                  "Damped least-squares steps moving the table's output towards its tool goal (the scaled palm; 0 = the "
                  "rows alone, for comparison; a table without tool_goal: is not changed)")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  sub->add_option("--tool-goal-damping", o->tool_goal_damping, "Damping of those steps [m]")
      ->capture_default_str()
      ->check(finiteIn(1e-6, 10, "m"));
  sub->add_option("--engage-time", o->engage_time, "Duration of the engage ramp [s] (longer when a joint needs it)")
      ->capture_default_str()
      ->check(finiteIn(0, 60, "s"));
  sub->add_flag("--left-arm", o->left_arm, "Take the left arm of every recording (mirrored onto the right-arm model)");
  addImportOptions(sub, o->import);
  sub->callback([o, &runner] {
    runner = [o] {
      if (o->mapping.empty()) throw InputError("evaluate: --mapping must not be empty");
      if (!o->import.save_calibration.empty()) throw InputError("evaluate: --save-calibration is for `motion` and `map`");
      return runEvaluate(*o);
    };
  });
}

}  // namespace teleomap::cli
