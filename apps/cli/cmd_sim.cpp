// teleomap sim SCENARIO [--out DIR]
#include <fmt/core.h>

#include <memory>

#include "cli_util.hpp"
#include "commands.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "sim_summary.hpp"
#include "teleomap/sim/report_writer.hpp"
#include "teleomap/sim/scenario.hpp"

namespace teleomap::cli {

namespace {
struct SimOptions {
  std::string scenario;
  std::string out;
  std::string rig;
  bool force = false;
};
}  // namespace

void registerSimCommand(CLI::App& app, Runner& runner) {
  auto opt = std::make_shared<SimOptions>();
  CLI::App* sub = app.add_subcommand(
      "sim", "Run a scenario (motion -> mapping -> safety) and write per-cycle CSV, alarms (JSON "
             "lines), metrics (JSON) and an offline HTML report.");
  sub->add_option("SCENARIO", opt->scenario, "Scenario YAML file or built-in scenario name")->required();
  sub->add_option("--out", opt->out, "Output folder (default: sim-<scenario name>); an existing one is replaced only "
                                     "when teleomap wrote it (see --force)");
  addForceFlag(sub, opt->force);
  sub->add_option("--rig", opt->rig, "Sensor rig file or built-in rig (designed, paper, or a rig shipped in data/rigs such as ur5); replaces the scenario's `rig:` "
                                     "(its `safety:` rig keys still apply on top)");
  sub->callback([opt, &runner] {
    runner = [opt] {
      sim::Scenario scenario = sim::loadScenario(opt->scenario);
      if (!opt->rig.empty()) {
        try {
          sim::setScenarioRig(scenario, opt->rig);
        } catch (const InputError& e) {
          throw InputError(std::string("--rig: ") + e.what());
        }
      }
      // The run's folder inside the output is named after the scenario: a name such as
      // "../../x" would leave it (issue 22 item 3).
      try {
        checkOutputName(scenario.name, "name");
      } catch (const InputError& e) {
        throw InputError(opt->scenario + ": " + e.what());
      }
      // The output place is checked (and staged) before the run.
      const std::string out_path = opt->out.empty() ? "sim-" + scenario.name : opt->out;
      OutputSpec spec = outputSpec(out_path, OutputKind::Folder, "--out", opt->force, "teleomap sim");
      spec.adopt = sim::previousReportFiles;  // a report written before outputs were marked
      OutputFolder out(std::move(spec));
      {
        const kinematics::Model slave = kinematics::loadUrdfModel(kinematics::resolveRobot(scenario.teleop.robot));
        printModelNotes(slave);
        for (const auto& w : kinematics::fittedCollisionWarnings(slave)) fmt::print(stderr, "teleomap: warning: {}\n", w);
      }
      std::vector<sim::SimResult> results;
      results.push_back(sim::runScenario(scenario));
      for (const auto& w : results.back().warnings) fmt::print(stderr, "teleomap: warning: {}\n", w);
      sim::ReportOptions ro;
      ro.title = "teleomap sim: " + scenario.name;
      sim::writeReport(results, out, ro);
      printSimSummary(results);
      fmt::print("wrote {0}/index.html and {0}/runs/{1}/ (cycles.csv, alarms.jsonl, metrics.json)\n",
                 out_path, scenario.name);
      return 0;
    };
  });
}

}  // namespace teleomap::cli
