// Held-out random operator paths (mapping/heldout_paths.hpp): deterministic, inside the habitual
// ranges, both sizes of motion; and the paper's Table 1 against the synthesized default on them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "support/cli_runner.hpp"
#include "support/models.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/clip_runner.hpp"
#include "teleomap/mapping/heldout_paths.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;

TEST(HeldoutPaths, DeterministicInsideTheRangesWithSmallAndLargeMotions) {
  const tk::Model master = teleomap::test::builtinHuman();
  const tmap::HabitualWorkspace hab = tmap::loadHabitualWorkspace("operator_habitual", &master);
  tmap::HeldoutPathOptions o;
  o.paths = 60;
  o.seed = 5;
  const auto a = tmap::makeHeldoutPaths(master, hab, o);
  const auto b = tmap::makeHeldoutPaths(master, hab, o);
  o.seed = 6;
  const auto c = tmap::makeHeldoutPaths(master, hab, o);
  ASSERT_EQ(a.size(), 60u);
  int small = 0, large = 0, differ = 0;
  for (size_t p = 0; p < a.size(); ++p) {
    const auto& clip = a[p];
    teleomap::human::validateMotionClip(clip, clip.name);
    ASSERT_EQ(clip.size(), 300u);  // 5 s at 60 Hz
    EXPECT_DOUBLE_EQ(clip.rate, 60.0);
    for (size_t k = 0; k < clip.size(); ++k) EXPECT_EQ(clip.q[k], b[p].q[k]);
    differ += clip.q[0] != c[p].q[0];
    double widest = 0;  // the largest excursion of a joint, as a share of its range
    int moving = 0;
    for (int j = 0; j < 7; ++j) {
      const tmap::JointRange* r = hab.masterRange(master.joint(master.jointOfCoordinate(j)).name);
      ASSERT_NE(r, nullptr);
      double lo = 1e9, hi = -1e9;
      for (const auto& q : clip.q) {
        EXPECT_GE(q[j], r->lower);
        EXPECT_LE(q[j], r->upper);
        lo = std::min(lo, q[j]), hi = std::max(hi, q[j]);
      }
      moving += hi > lo;
      widest = std::max(widest, (hi - lo) / (r->upper - r->lower));
    }
    EXPECT_GE(moving, 1) << clip.name;
    // Two sines of at most 10 % (small) or 30 % (large) of the range each: peak to peak at most 0.4 / 1.2.
    EXPECT_LE(widest, 1.2 + 1e-9);
    small += widest <= 0.4;
    large += widest > 0.4;
  }
  EXPECT_GT(differ, 55);  // another seed, other paths
  EXPECT_GT(small, 10);
  EXPECT_GT(large, 10);
}

TEST(HeldoutPaths, BadOptionsAreRefused) {
  const tk::Model master = teleomap::test::builtinHuman();
  const tmap::HabitualWorkspace hab = tmap::loadHabitualWorkspace("operator_habitual", &master);
  for (const auto& change : {+[](tmap::HeldoutPathOptions& o) { o.paths = 0; },
                             +[](tmap::HeldoutPathOptions& o) { o.paths = 10001; },
                             +[](tmap::HeldoutPathOptions& o) { o.duration = std::nan(""); },
                             +[](tmap::HeldoutPathOptions& o) { o.duration = -1; },
                             +[](tmap::HeldoutPathOptions& o) { o.rate = 0; }}) {
    tmap::HeldoutPathOptions o;
    change(o);
    EXPECT_THROW(tmap::makeHeldoutPaths(master, hab, o), teleomap::InputError);
  }
}

// On motions no fit has seen, the synthesized default follows the operator and Table 1 does not
// (docs/mapping.md: 0.82 against 0.35 on 300 paths).
TEST(HeldoutPaths, SynthesizedDefaultFollowsTheOperatorWhereTable1DoesNot) {
  const tk::Model master = teleomap::test::builtinHuman();
  const tk::Model slave = tk::loadUrdfModel(tk::resolveRobot("lingxi5"));
  const tmap::HabitualWorkspace hab = tmap::loadHabitualWorkspace("lingxi5_habitual", &master, &slave);
  tmap::HeldoutPathOptions o;
  o.paths = 40;
  const auto paths = tmap::makeHeldoutPaths(master, hab, o);
  const auto mean = [&](const std::string& table, bool cosine) {
    double sum = 0;
    int n = 0;
    for (const auto& clip : paths) {
      tmap::ClipRunOptions ro;
      ro.robot = "lingxi5";
      ro.table = table;
      ro.timing_repeat = 1;
      const auto m = tmap::runClip(clip, master, slave, ro).metrics.mapped;
      if (!m.direction.mean_cosine || !m.similarity.valid) continue;
      sum += cosine ? *m.direction.mean_cosine : m.similarity.intuitive_distance;
      ++n;
    }
    EXPECT_GT(n, 35);
    return sum / n;
  };
  const double synth_cos = mean("", true), paper_cos = mean("lingxi5_table1", true);
  EXPECT_GT(synth_cos, 0.75);
  EXPECT_GT(synth_cos, paper_cos + 0.3) << synth_cos << " against " << paper_cos;
  EXPECT_LT(mean("", false), mean("lingxi5_table1", false) - 0.2);
}

TEST(HeldoutPaths, SynthesizePrintsThemAndChecksTheCount) {
  const std::string out = (std::filesystem::temp_directory_path() / "teleomap_cli_synth_heldout.yaml").string();
  const auto ok = teleomap::test::runCli("synthesize lingxi5 --samples 300 --heldout-paths 5 --out " + out);
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("on 5 held-out random paths (seed 2025"), std::string::npos) << ok.output;
  std::filesystem::remove(out);
  for (const char* bad : {"-1", "10001", "many"}) {
    const auto r = teleomap::test::runCli(std::string("synthesize lingxi5 --samples 300 --heldout-paths ") + bad + " --out " + out);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("heldout-paths"), std::string::npos) << bad << ": " << r.output;
  }
}
