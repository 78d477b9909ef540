// Skeleton animations through Assimp (FBX, Collada, glTF, ...): the node tree with its bind
// transforms as the rest pose, the first animation sampled at the keys of the busiest channel.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/core.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>

#include "teleomap/core/error.hpp"
#include "teleomap/io/skeleton_animation.hpp"

namespace teleomap::io {

namespace {

void flatten(const aiNode* node, int parent, SkeletonAnimation& anim, int depth) {
  if (depth > 500 || anim.joints.size() > 100000) throw InputError(anim.source + ": node tree too deep or too large");
  SkeletonJoint j;
  j.name = node->mName.C_Str();
  j.parent = parent;
  aiVector3D scale, pos;
  aiQuaternion rot;
  node->mTransformation.Decompose(scale, rot, pos);
  j.rest_rotation = Eigen::Quaterniond(rot.w, rot.x, rot.y, rot.z).normalized();
  j.rest_translation = Eigen::Vector3d(pos.x, pos.y, pos.z);
  const int self = static_cast<int>(anim.joints.size());
  anim.joints.push_back(j);
  for (unsigned c = 0; c < node->mNumChildren; ++c) flatten(node->mChildren[c], self, anim, depth + 1);
}

template <class Key>
size_t findKey(const Key* keys, unsigned n, double t, size_t cursor) {
  // Keys are sorted by time; the cursor only moves forward with t.
  while (cursor + 1 < n && keys[cursor + 1].mTime <= t) ++cursor;
  return cursor;
}

}  // namespace

SkeletonAnimation readWithAssimp(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such file");
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);  // no $AssimpFbx$ helper nodes
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(fmt::format("{}: cannot read ({})", path, importer.GetErrorString()));
  }
  SkeletonAnimation anim;
  anim.source = path;
  flatten(scene->mRootNode, -1, anim, 0);
  if (scene->mNumAnimations == 0) throw InputError(path + ": the file has no animation");
  const aiAnimation* a = scene->mAnimations[0];
  const double tps = a->mTicksPerSecond > 0 ? a->mTicksPerSecond : 25.0;  // Assimp's documented default
  std::vector<const aiNodeAnim*> channel(anim.joints.size(), nullptr);
  const aiNodeAnim* busiest = nullptr;
  for (unsigned c = 0; c < a->mNumChannels; ++c) {
    const aiNodeAnim* ch = a->mChannels[c];
    const int j = anim.jointIndex(ch->mNodeName.C_Str());
    if (j < 0) continue;
    channel[static_cast<size_t>(j)] = ch;
    if (busiest == nullptr || ch->mNumRotationKeys > busiest->mNumRotationKeys) busiest = ch;
  }
  if (busiest == nullptr || busiest->mNumRotationKeys == 0) throw InputError(path + ": the animation has no rotation keys");
  const unsigned n = busiest->mNumRotationKeys;
  std::vector<double> ticks(n);
  for (unsigned i = 0; i < n; ++i) ticks[i] = busiest->mRotationKeys[i].mTime;
  for (unsigned i = 0; i < n; ++i) {
    if (!std::isfinite(ticks[i]) || (i > 0 && !(ticks[i] > ticks[i - 1]))) {
      throw InputError(fmt::format("{}: frame {}: key times do not increase", path, i));
    }
    anim.time.push_back((ticks[i] - ticks[0]) / tps);
  }
  anim.rate = n > 1 ? static_cast<double>(n - 1) / anim.time.back() : tps;
  const size_t nj = anim.joints.size();
  anim.rotation.resize(nj * n);
  anim.translation.resize(nj * n);
  std::vector<size_t> rc(nj, 0), pc(nj, 0);
  for (unsigned i = 0; i < n; ++i) {
    const double t = ticks[i];
    for (size_t j = 0; j < nj; ++j) {
      Eigen::Quaterniond r = anim.joints[j].rest_rotation;
      Eigen::Vector3d p = anim.joints[j].rest_translation;
      if (const aiNodeAnim* ch = channel[j]) {
        if (ch->mNumRotationKeys > 0) {
          const size_t k = rc[j] = findKey(ch->mRotationKeys, ch->mNumRotationKeys, t, rc[j]);
          const aiQuatKey& k0 = ch->mRotationKeys[k];
          Eigen::Quaterniond q0(k0.mValue.w, k0.mValue.x, k0.mValue.y, k0.mValue.z);
          if (k + 1 < ch->mNumRotationKeys && t > k0.mTime) {
            const aiQuatKey& k1 = ch->mRotationKeys[k + 1];
            const Eigen::Quaterniond q1(k1.mValue.w, k1.mValue.x, k1.mValue.y, k1.mValue.z);
            const double s = (t - k0.mTime) / (k1.mTime - k0.mTime);
            q0 = q0.slerp(s, q1);
          }
          r = q0.normalized();
        }
        if (ch->mNumPositionKeys > 0) {
          const size_t k = pc[j] = findKey(ch->mPositionKeys, ch->mNumPositionKeys, t, pc[j]);
          const aiVectorKey& k0 = ch->mPositionKeys[k];
          p = Eigen::Vector3d(k0.mValue.x, k0.mValue.y, k0.mValue.z);
          if (k + 1 < ch->mNumPositionKeys && t > k0.mTime) {
            const aiVectorKey& k1 = ch->mPositionKeys[k + 1];
            const double s = (t - k0.mTime) / (k1.mTime - k0.mTime);
            p += s * (Eigen::Vector3d(k1.mValue.x, k1.mValue.y, k1.mValue.z) - p);
          }
        }
      }
      if (!r.coeffs().allFinite() || !p.allFinite()) {
        throw InputError(fmt::format("{}: frame {}: joint '{}' has a non-finite transform", path, i, anim.joints[j].name));
      }
      anim.rotation[i * nj + j] = r;
      anim.translation[i * nj + j] = p;
    }
  }
  return anim;
}

}  // namespace teleomap::io
