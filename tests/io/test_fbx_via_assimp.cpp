// FBX through Assimp: our BVH, converted to (ASCII) FBX by Assimp's own exporter, read back by
// loadMotion (.fbx -> Assimp importer -> extraction) gives the same pose. Assimp 5.2's FBX
// exporter does not keep an animation's timing (it writes one key per second of the clip, the
// poses shifted), so each file holds one pose, held: that checks the node tree, the bind pose,
// the key sampling and the extraction, not the exporter's timing.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <random>

#include "support/kdl_oracle.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/io/skeleton_animation.hpp"

namespace th = teleomap::human;
namespace ti = teleomap::io;

TEST(Fbx, AssimpExportedFbxReadsBackToTheSamePose) {
  const auto model = th::loadHumanArm();
  std::mt19937_64 rng(teleomap::test::testSeed(31));
  const std::string base = (std::filesystem::temp_directory_path() / ("teleomap_fbx_" + std::to_string(::getpid()))).string();
  for (int trial = 0; trial < 5; ++trial) {
    th::ArmAngles q = teleomap::test::randomConfiguration(model, rng);
    if (std::abs(q[1] - M_PI / 2) < 5 * M_PI / 180) q[1] = 0.3;
    th::MotionClip clip;
    clip.name = "pose";
    clip.rate = 30;
    for (int i = 0; i < 60; ++i) {
      clip.time.push_back(i / 30.0);
      clip.q.push_back(q);
    }
    ti::writeMotionBvh(clip, base + ".bvh");
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(base + ".bvh", 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    Assimp::Exporter exporter;
    ASSERT_EQ(exporter.Export(scene, "fbxa", base + ".fbx"), AI_SUCCESS) << exporter.GetErrorString();
    const th::MotionClip back = ti::loadMotion(base + ".fbx");
    ASSERT_GE(back.size(), 2u);
    for (size_t i = 0; i < back.size(); ++i) {
      EXPECT_LT((back.q[i] - q).cwiseAbs().maxCoeff(), 1e-4) << "trial " << trial << " key " << i;  // FBX floats
    }
  }
  std::filesystem::remove(base + ".bvh");
  std::filesystem::remove(base + ".fbx");
}
