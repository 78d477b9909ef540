// teleomap rig ROBOT [--obstacle-size S] [--rings N] [--per-ring M] [--rig FILE] [--scenes N] [--time-limit S]
//              [--seed S] [--static-only] [--out RIG.yaml]
#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <optional>
#include <thread>

#include "cli_util.hpp"
#include "commands.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/safety_settings.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/sim/rig_coverage.hpp"

namespace teleomap::cli {

namespace {
struct RigOptions {
  std::string robot;
  double size = 0.05;
  int rings = 0;
  int per_ring = 0;
  std::string rig = "paper";
  double rate = 100.0;
  std::string out;
  bool force = false;
  int scenes = 4000;
  double time_limit = 55.0;
  std::uint64_t seed = 20261223;
  bool static_only = false;
};

void printCheck(const char* what, const sim::SceneCheck& c) {
  fmt::print("  {}: {} contacts in {} random scenes = {:.1f} per 10,000 (95 % interval {:.1f} ... {:.1f}), "
             "deepest {:.4f} m, min clearance {:.4f} m; mean joint error {:.4f} rad ({:.1f} s)\n",
             what, c.contacts, c.scenes, c.perTenThousand(), c.lower95(), c.upper95(), c.deepest, c.min_clearance,
             c.joint_error, c.seconds);
}

void printCoverage(const sim::RigCoverage& c, double size) {
  fmt::print("  {} sensors, {} rays\n", c.sensors, c.rays);
  fmt::print("  {:<18} {:>8} {:>8} {:>7} {:>7}   largest blind [m]: {:>7} {:>7} {:>7}\n", "link", "v [m/s]",
             "c_req[m]", "probes", "blind", "sphere", "edge", "corner");
  for (const auto& l : c.links) {
    auto m = [](double v) { return v > 0 ? fmt::format("{:.3f}", v) : std::string("-"); };
    fmt::print("  {:<18} {:>8.2f} {:>8.4f} {:>7} {:>7}                      {:>7} {:>7} {:>7}\n", l.link, l.speed,
               l.required_clearance, l.probes, l.blind, m(l.blind_sphere), m(l.blind_edge), m(l.blind_corner));
    for (size_t k = 0; k < l.blind_spots.size() && k < 3; ++k) {
      const auto& b = l.blind_spots[k];
      fmt::print("      blind at size {:.3f}: {} at ({:.3f}, {:.3f}, {:.3f}) in the link frame\n", size, b.probe, b.point.x(),
                 b.point.y(), b.point.z());
    }
  }
}
}  // namespace

void registerRigCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<RigOptions>();
  CLI::App* sub = app.add_subcommand(
      "rig", "Where a proximity-sensor rig is blind on a robot (the largest sphere, edge and corner that reach "
             "the stop margin unseen at the robot's speed), and the smallest rig that sees every obstacle larger "
             "than --obstacle-size in time, checked in --scenes random scenes (contacts per 10,000 with their 95 % "
             "interval, against the link capsules, which hold the URDF's collision shapes; the motion cost beside "
             "the paper layout's). Exit 2, naming the smallest size some rig covers, when no rig meets the size "
             "(docs/safety.md, \"Sensor coverage and rig design\").");
  sub->add_option("ROBOT", o->robot, "URDF file or built-in robot name")->required();
  sub->add_option("--obstacle-size", o->size, "Smallest obstacle the rig must see in time [m]")
      ->capture_default_str()
      ->check(finiteIn(0.001, 10, "m"));
  sub->add_option("--rig", o->rig, "The rig to analyse: a rig file or built-in (paper, designed, or a rig shipped in data/rigs such as ur5)")->capture_default_str();
  sub->add_option("--rings", o->rings, "Analyse this many rings per link instead of the rig's")->check(finiteIn(1, 64));
  sub->add_option("--per-ring", o->per_ring, "Analyse this many sensors per ring instead of the rig's")
      ->check(finiteIn(1, 64));
  sub->add_option("--rate", o->rate, "Control rate [Hz] (the cycle time of the reaction)")
      ->capture_default_str()
      ->check(finiteIn(1, 1000, "Hz"));
  sub->add_option("--out", o->out, "Write the proposed rig here (YAML; sim --rig, serve --rig); without a rig that "
                                   "meets --obstacle-size nothing is written and the exit is 2");
  addForceFlag(sub, o->force);
  sub->add_option("--scenes", o->scenes,
                  "Random scenes a proposal must pass with no contact (obstacles of --obstacle-size and more, "
                  "against the link capsules, which hold the URDF's collision shapes); then the proposal and the "
                  "paper layout run on as many for the figures")
      ->capture_default_str()
      ->check(finiteIn(1, 1000000));
  sub->add_option("--time-limit", o->time_limit, "Stop the search after this long [s] (0: no limit)")
      ->capture_default_str()
      ->check(finiteIn(0, 86400, "s"));
  sub->add_option("--seed", o->seed, "Seed of the random scenes")->capture_default_str();
  sub->add_flag("--static-only", o->static_only,
                "Propose by the probes alone (no random scenes; the proposal is then not checked)");
  sub->callback([o, &runner] {
    runner = [o] {
      // The output place is checked (and staged) before the analysis.
      std::optional<OutputFile> out;
      if (!o->out.empty()) out.emplace(outputSpec(o->out, OutputKind::File, "--out", o->force, "teleomap rig"));
      const auto path = kinematics::resolveRobot(o->robot);
      const kinematics::Model model = kinematics::loadUrdfModel(path);
      printModelNotes(model);
      for (const auto& w : kinematics::fittedCollisionWarnings(model)) fmt::print(stderr, "teleomap: warning: {}\n", w);
      safety::RigFile analysed;
      try {
        analysed = safety::loadRig(o->rig);
      } catch (const InputError& e) {
        throw InputError(std::string("--rig: ") + e.what());
      }
      if (o->rings > 0) {
        analysed.config.rings_per_link = o->rings;
        analysed.config.ring_spacing = 0.0;
      }
      if (o->per_ring > 0) analysed.config.sensors_per_ring = o->per_ring;
      const cycle::SafetySettings defaults;
      sim::CoverageOptions co;
      co.obstacle_size = o->size;
      co.cycle_time = 1.0 / o->rate;
      co.stop_distance = defaults.filter.zones.stop_distance;
      co.detect_distance = defaults.filter.zones.caution_distance;
      fmt::print("{}: obstacles of {:.3f} m and more, {} Hz, caution distance {:.3f} m, stop margin {:.3f} m\n",
                 model.name(), o->size, o->rate, co.detect_distance, co.stop_distance);
      const sim::RigCoverage cov = sim::analyseCoverage(model, analysed.config, co);
      fmt::print("rig {} ({}): {}\n", analysed.name, analysed.source,
                 cov.seesAll() ? "sees every probe in time" : "blind (below)");
      printCoverage(cov, o->size);
      sim::RigDesignOptions design;
      design.scenes = o->scenes;
      design.quick_scenes = std::min(500, o->scenes);
      design.time_limit = o->time_limit;
      design.check.seed = o->seed;
      design.check.safety = defaults.filter;
      design.check.safety.zones = defaults.filter.zones;
      design.check.threads = static_cast<int>(std::max(1u, std::min(2u, std::thread::hardware_concurrency())));
      const sim::RigProposal p = o->static_only ? sim::proposeRig(model, analysed.config, co)
                                                : sim::designRig(model, analysed.config, co, design);
      if (!p.found) {
        if (p.statically_passed > 0)
          fmt::print(stderr,
                     "teleomap: rig: no rig met {:.3f} m: {} candidates saw every probe, a random scene touched "
                     "each{} ({:.0f} s); try a larger --obstacle-size, a lower --rate or a longer --time-limit\n",
                     o->size, p.statically_passed, p.timed_out ? " tried before the time limit" : "", p.seconds);
        else if (p.smallest_size > 0.0)
          fmt::print(stderr,
                     "teleomap: rig: no rig among the {} candidates sees every probe of {:.3f} m in time; the smallest "
                     "size some candidate covers is {:.3f} m (rig {} --obstacle-size {:.3f})\n",
                     p.candidates, o->size, p.smallest_size, o->robot, p.smallest_size);
        else
          fmt::print(stderr,
                     "teleomap: rig: no rig among the {} candidates sees every probe of {:.3f} m in time, nor of any "
                     "size up to 0.5 m; try a lower --rate\n", p.candidates, o->size);
        // Not a result: the file asked for is not written (its staging file goes), and the exit says so.
        if (out) fmt::print(stderr, "teleomap: rig: {} not written\n", o->out);
        return 2;
      }
      fmt::print("proposed (the smallest of {} candidates, {} tried, that sees every probe{}): ring spacing {} m "
                 "(at least {} rings a link), {} per ring, tip ring {}, end rings {}, cone {} rad, {} rays\n",
                 p.candidates, p.candidates_tried,
                 p.simulated ? fmt::format(" and touched in none of {} random scenes; {} before it saw every probe "
                                           "but touched",
                                           o->scenes, p.rejected_in_scenes)
                             : std::string(""),
                 p.config.ring_spacing, p.config.min_rings, p.config.sensors_per_ring, p.config.tip_ring_sensors,
                 p.config.end_ring_sensors, p.config.cone_half_angle, p.config.rays_per_sensor);
      printCoverage(p.coverage, o->size);
      if (p.simulated) {
        fmt::print("random scenes (obstacles of {:.3f} m and more, contact against the link capsules, which hold "
                   "the URDF's collision shapes):\n", o->size);
        printCheck("proposal", p.check);
        fmt::print("  motion cost, in the first {} of them:\n", p.motion_check.scenes);
        printCheck("proposal", p.motion_check);
        printCheck("paper layout", p.paper_check);
        if (p.paper_check.joint_error > 0.0)
          fmt::print("  motion cost: joint error x{:.3f} the paper layout's in the same scenes\n",
                     p.motion_check.joint_error / p.paper_check.joint_error);
        fmt::print("  search took {:.1f} s\n", p.seconds);
      }
      if (out) {
        safety::RigFile rf;
        rf.name = std::filesystem::path(o->out).stem().string();
        rf.robot = model.name();
        rf.obstacle_size = o->size;
        rf.config = p.config;
        out->write(safety::rigYaml(rf));
        fmt::print("wrote {}\n", o->out);
      }
      return 0;
    };
  });
}

}  // namespace teleomap::cli
