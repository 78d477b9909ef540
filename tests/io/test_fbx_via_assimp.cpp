// FBX through Assimp: our BVH, converted to (ASCII) FBX by Assimp's own exporter, read back by
// loadMotion (.fbx -> Assimp importer -> extraction) gives the same poses.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <filesystem>

#include "teleomap/human/arm_decomposition.hpp"
#include "teleomap/human/motion_source.hpp"
#include "teleomap/human/synthetic_motion.hpp"
#include "teleomap/io/skeleton_animation.hpp"

namespace th = teleomap::human;
namespace ti = teleomap::io;

TEST(Fbx, AssimpExportedFbxReadsBackToTheSameAngles) {
  th::SyntheticOptions so;
  so.rate = 30;
  so.hold = 0;
  const th::MotionClip clip = th::makeSyntheticMotion("kite", so);
  const std::string base = (std::filesystem::temp_directory_path() / ("teleomap_fbx_" + std::to_string(::getpid()))).string();
  ti::writeMotionBvh(clip, base + ".bvh");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(base + ".bvh", 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(scene, "fbxa", base + ".fbx"), AI_SUCCESS) << exporter.GetErrorString();
  const th::MotionClip back = th::loadMotion(base + ".fbx");
  // Assimp 5.2's FBX exporter keeps the poses of the first frames but writes them one second
  // apart and drops the rest (one key per second of the clip): so compare pose by pose, key i
  // with frame i, and leave the timing out.
  ASSERT_GE(back.size(), 5u);
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_LT((back.q[i] - clip.q[i]).cwiseAbs().maxCoeff(), 1e-4) << "frame " << i;  // FBX stores floats
  }
  std::filesystem::remove(base + ".bvh");
  std::filesystem::remove(base + ".fbx");
}
