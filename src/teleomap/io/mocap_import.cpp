#include "teleomap/io/mocap_import.hpp"

#include "teleomap/core/error.hpp"

namespace teleomap::io {

human::MotionClip loadMocapMotion(const std::string& path, const human::MotionLoadOptions&) {
  throw InputError(path + ": recordings are not supported yet");
}

}  // namespace teleomap::io
