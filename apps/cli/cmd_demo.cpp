// teleomap demo: the README's main job on built-in defaults.
#include <fmt/core.h>

#include "cli_util.hpp"
#include "commands.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"

namespace teleomap::cli {

void registerDemoCommand(CLI::App& app, Runner& runner) {
  CLI::App* sub = app.add_subcommand(
      "demo", "Run the built-in demonstration (for now: the forward kinematics of both built-in "
              "arms at the start pose of the paper's wrist-wrestling motion).");
  sub->callback([&runner] {
    runner = [] {
      const kinematics::Model human = human::loadHumanArm();
      Eigen::VectorXd qh = Eigen::VectorXd::Zero(human.nq());
      qh[3] = M_PI / 2;  // elbow bent 90 deg, forearm up: the start of the wrist-wrestling motion
      fmt::print("Human right arm (stature {:.2f} m), wrist-wrestling start pose:\n",
                 human::kDefaultStature);
      printChainFrames(human, kinematics::resolveRobot("human_right_arm").string(), qh, false);

      const auto slave_path = kinematics::resolveRobot("lingxi5");
      const kinematics::Model slave = kinematics::loadUrdfModel(slave_path);
      Eigen::VectorXd qs = Eigen::VectorXd::Zero(slave.nq());
      qs[2] = M_PI / 2;  // elbow bent 90 deg
      fmt::print("\nSlave arm, elbow bent 90 deg:\n");
      printChainFrames(slave, slave_path.string(), qs, false);
      return 0;
    };
  });
}

}  // namespace teleomap::cli
