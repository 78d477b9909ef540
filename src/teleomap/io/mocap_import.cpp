#include "teleomap/io/mocap_import.hpp"

#include <algorithm>
#include <filesystem>

#include "teleomap/core/error.hpp"
#include "teleomap/io/skeleton_animation.hpp"

namespace teleomap::io {

human::MotionClip loadMocapMotion(const std::string& path, const io::MotionLoadOptions& options,
                                  ExtractionReport* report) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const SkeletonAnimation anim = ext == ".bvh" ? readBvhFile(path) : readWithAssimp(path);
  return extractArmMotion(anim, options, report);
}

}  // namespace teleomap::io
