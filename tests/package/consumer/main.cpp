// Maps a built-in motion onto the built-in slave through the built-in table, as `teleomap map`
// does, using nothing but the installed headers, library and data. Prints the data folder the
// library found (the package test checks that it is the installed one) and exits 1 when a result
// is implausible.
#include <teleomap/core/data_paths.hpp>
#include <teleomap/core/error.hpp>
#include <teleomap/human/human_arm.hpp>
#include <teleomap/io/motion_source.hpp>
#include <teleomap/kinematics/forward_kinematics.hpp>
#include <teleomap/kinematics/urdf_loader.hpp>
#include <teleomap/mapping/clip_runner.hpp>
#include <teleomap/metrics/metrics_json.hpp>  // its nlohmann-json must come with the package

#include <cmath>
#include <iostream>

namespace tl = teleomap;

int main() {
  try {
    std::cout << "data " << tl::dataDir().string() << "\n";
    const tl::human::MotionClip clip = tl::io::loadMotion("kite");
    const tl::kinematics::Model master = tl::human::loadHumanArm();
    const tl::kinematics::Model slave =
        tl::kinematics::loadUrdfModel(tl::kinematics::resolveRobot("lingxi5"));
    tl::mapping::ClipRunOptions options;
    options.table = "lingxi5_table1";
    options.habitual = "lingxi5_habitual";
    options.tip_link = "tool_link";
    options.timing_repeat = 1;
    const tl::mapping::ClipRun run = tl::mapping::runClip(clip, master, slave, options);

    tl::kinematics::Data data(slave);
    tl::kinematics::forwardKinematics(slave, data, run.target.back());
    const Eigen::Vector3d tip = data.link_pose.back().p;
    std::cout << "frames " << run.target.size() << " slave_dof " << slave.nq()
              << " shape_distance " << run.similarity.shape_distance << " tip " << tip.transpose()
              << "\n";

    bool ok = run.target.size() == clip.size() && clip.size() > 10 && slave.nq() == 5 &&
              std::isfinite(run.similarity.shape_distance) && tip.allFinite() && tip.norm() > 0.01;
    for (const auto& q : run.target) {
      for (int j = 0; j < q.size(); ++j) {
        ok = ok && q[j] >= slave.lowerLimits()[j] - 1e-9 && q[j] <= slave.upperLimits()[j] + 1e-9;
      }
    }
    // Bad input is an InputError naming the problem, across the installed library too.
    try {
      (void)tl::io::loadMotion("no_such_motion");
      ok = false;
    } catch (const tl::InputError& e) {
      std::cout << "error " << e.what() << "\n";
    }
    std::cout << (ok ? "ok" : "FAILED") << "\n";
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 2;
  }
}
