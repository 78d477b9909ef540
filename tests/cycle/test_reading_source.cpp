// The cycle reads its proximity sensors through one interface (cycle::ReadingSource): a
// simulation plugged into the pipeline and the robot's own readings reach the safety layer the
// same way, the robot's taking precedence; the simulation's guard limits the command after the
// safety filter.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "teleomap/core/error.hpp"
#include "teleomap/cycle/reading_source.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/sim/scene_simulation.hpp"

namespace cy = teleomap::cycle;
namespace ts = teleomap::safety;

namespace {

// What the fake simulation saw and makes.
struct Log {
  int reads = 0;
  int reads_with_poses = 0;
  Eigen::VectorXd last_q;
  int guards_made = 0;
  int limits = 0;
  double distance = 0.02;  // [m] every sensor's simulated reading (inside the stop margin)
};

class FakeReadings final : public cy::ReadingSource {
 public:
  explicit FakeReadings(Log& log) : log_(log) {}
  void read(const Eigen::Ref<const Eigen::VectorXd>& q, const teleomap::kinematics::Data* poses, double /*t*/,
            std::span<ts::Reading> out) noexcept override {
    ++log_.reads;
    if (poses) ++log_.reads_with_poses;
    log_.last_q = q;
    for (auto& r : out) r = ts::Reading{log_.distance, true};
  }

 private:
  Log& log_;
};

// Holds the command where it was: the guard's effect is then exact to check.
class HoldGuard final : public cy::CommandGuard {
 public:
  explicit HoldGuard(Log& log) : log_(log) {}
  void limit(const Eigen::Ref<const Eigen::VectorXd>& previous, Eigen::Ref<Eigen::VectorXd> command,
             double /*t*/) noexcept override {
    ++log_.limits;
    command = previous;
  }

 private:
  Log& log_;
};

class FakeSimulation final : public cy::Simulation {
 public:
  explicit FakeSimulation(Log& log) : log_(log) {}
  std::unique_ptr<cy::ReadingSource> makeReadings(const teleomap::kinematics::Model&, const ts::SensorRig&,
                                                  const ts::ProximityConfig&) const override {
    return std::make_unique<FakeReadings>(log_);
  }
  std::unique_ptr<cy::CommandGuard> makeGuard(const teleomap::kinematics::Model&, double) const override {
    ++log_.guards_made;
    return std::make_unique<HoldGuard>(log_);
  }

 private:
  Log& log_;
};

cy::TeleopConfig config() {
  cy::TeleopConfig c;
  c.table = "lingxi5_table1";
  return c;
}

}  // namespace

TEST(ReadingSource, SimulatedReadingsReachTheSafetyLayerAtThePreviousCommandOrTheMeasuredPose) {
  Log log;
  cy::TeleopPipeline p(config(), std::make_unique<FakeSimulation>(log));
  ASSERT_GT(p.numSensors(), 0);
  EXPECT_EQ(log.guards_made, 0);  // safety.geometric_guard is off by default
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
  p.engage(cmd);
  const teleomap::human::ArmAngles q = teleomap::human::ArmAngles::Zero();
  const cy::PipelineStatus st = p.step(q, 0.0, 0.01, cmd);
  EXPECT_EQ(log.reads, 1);
  EXPECT_EQ(log.reads_with_poses, 1);  // no measured pose: the link poses at the previous command
  EXPECT_EQ(st.safety, cy::SafetyLevel::Stop);
  EXPECT_NEAR(st.min_distance, log.distance, 1e-12);
  ASSERT_EQ(p.readings().size(), static_cast<std::size_t>(p.numSensors()));
  EXPECT_EQ(p.readings()[0].distance, log.distance);

  // A measured pose: the source reads there, without poses.
  std::vector<double> measured(static_cast<std::size_t>(p.slaveDof()), 0.1);
  p.setFeedback(measured, {});
  p.step(q, 0.01, 0.01, cmd);
  EXPECT_EQ(log.reads, 2);
  EXPECT_EQ(log.reads_with_poses, 1);
  ASSERT_EQ(log.last_q.size(), p.slaveDof());
  EXPECT_EQ(log.last_q[0], 0.1);
}

TEST(ReadingSource, TheRobotsReadingsTakePrecedenceOverTheSimulation) {
  Log log;
  cy::TeleopPipeline p(config(), std::make_unique<FakeSimulation>(log));
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
  p.engage(cmd);
  const std::vector<ts::Reading> reported(static_cast<std::size_t>(p.numSensors()), ts::Reading{});  // nothing near
  p.setFeedback({}, reported);
  const cy::PipelineStatus st = p.step(teleomap::human::ArmAngles::Zero(), 0.0, 0.01, cmd);
  EXPECT_EQ(log.reads, 0);
  EXPECT_EQ(st.safety, cy::SafetyLevel::Free);
  // An incomplete report (one reading short) is not the robot's view: the simulation reads.
  p.setFeedback({}, std::span<const ts::Reading>(reported.data(), reported.size() - 1));
  EXPECT_EQ(p.step(teleomap::human::ArmAngles::Zero(), 0.01, 0.01, cmd).safety, cy::SafetyLevel::Stop);
  EXPECT_EQ(log.reads, 1);
}

TEST(ReadingSource, TheSimulationsGuardLimitsTheCommandAfterTheFilter) {
  Log log;
  log.distance = ts::Reading::kNothing;  // the sensors see nothing: only the guard holds the arm
  cy::TeleopConfig c = config();
  c.safety.geometric_guard = true;
  cy::TeleopPipeline p(c, std::make_unique<FakeSimulation>(log));
  EXPECT_EQ(log.guards_made, 1);
  ASSERT_NE(p.commandGuard(), nullptr);
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
  p.engage(cmd);
  teleomap::human::ArmAngles q = teleomap::human::ArmAngles::Zero();
  q[1] = 0.8;  // the mapping moves the slave away from zero ...
  for (int i = 0; i < 20; ++i) p.step(q, 0.01 * static_cast<double>(i), 0.01, cmd);
  EXPECT_EQ(log.limits, 20);
  EXPECT_TRUE(cmd.isZero(0.0));  // ... and the guard held every step
  EXPECT_FALSE(p.target().isZero(1e-6));
}

TEST(ReadingSource, WithoutASimulationOrAReportTheSensorsSeeNothing) {
  cy::TeleopPipeline p(config());
  EXPECT_EQ(p.simulation(), nullptr);
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
  p.engage(cmd);
  EXPECT_EQ(p.step(teleomap::human::ArmAngles::Zero(), 0.0, 0.01, cmd).safety, cy::SafetyLevel::Free);
}

TEST(ReadingSource, AnEmptySceneNameIsNoSimulationAndAMissingOneIsAnError) {
  EXPECT_EQ(teleomap::sim::sceneSimulation(""), nullptr);
  EXPECT_THROW(teleomap::sim::sceneSimulation("no_such_scene_here"), teleomap::InputError);
  const auto wall = teleomap::sim::sceneSimulation("fig8b_wall");
  ASSERT_NE(wall, nullptr);
  EXPECT_FALSE(wall->scene().obstacles.empty());
}
