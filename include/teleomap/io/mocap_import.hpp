#pragma once
// Motion-capture recordings (skeleton animations) to the seven arm angles.
#include <string>

#include "teleomap/human/motion_clip.hpp"
#include "teleomap/io/motion_source.hpp"

namespace teleomap::io {

/// A .bvh (our own parser) or any skeleton animation Assimp reads (.fbx, .dae, .glb ...), to the
/// arm angles of the right-arm model. Throws InputError naming the file and line or frame.
human::MotionClip loadMocapMotion(const std::string& path, const io::MotionLoadOptions& options = {},
                                  ExtractionReport* report = nullptr);

}  // namespace teleomap::io
