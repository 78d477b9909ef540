#include "teleomap/human/motion_clip.hpp"

#include <fmt/core.h>

#include <cmath>

#include "teleomap/core/error.hpp"

namespace teleomap::human {

void validateMotionClip(const MotionClip& clip, const std::string& where) {
  if (clip.q.empty()) throw InputError(where + ": the motion has no frames");
  if (clip.time.size() != clip.q.size()) {
    throw InputError(fmt::format("{}: {} timestamps for {} frames", where, clip.time.size(), clip.q.size()));
  }
  if (!clip.reference_hand.empty() && clip.reference_hand.size() != clip.q.size()) {
    throw InputError(fmt::format("{}: {} reference hand points for {} frames", where,
                                 clip.reference_hand.size(), clip.q.size()));
  }
  if (!clip.grip.empty() && clip.grip.size() != clip.q.size()) {
    throw InputError(fmt::format("{}: {} grip values for {} frames", where, clip.grip.size(), clip.q.size()));
  }
  if (!std::isfinite(clip.rate) || clip.rate < 0) throw InputError(where + ": the frame rate is not a finite positive number");
  if (clip.rate > kMaxFrameRate) {
    throw InputError(fmt::format("{}: frame rate {:.6g} Hz is above {:.0f} Hz (frame time too short)", where,
                                 clip.rate, kMaxFrameRate));
  }
  if (clip.time.front() != 0.0) throw InputError(where + ": frame 0: time must be 0");
  for (size_t i = 0; i < clip.q.size(); ++i) {
    if (!clip.q[i].allFinite()) throw InputError(fmt::format("{}: frame {}: an angle is not finite", where, i));
    if (!std::isfinite(clip.time[i])) throw InputError(fmt::format("{}: frame {}: time is not finite", where, i));
    if (i > 0 && !(clip.time[i] > clip.time[i - 1])) {
      throw InputError(fmt::format("{}: frame {}: time does not increase", where, i));
    }
    if (!clip.reference_hand.empty() && !clip.reference_hand[i].allFinite()) {
      throw InputError(fmt::format("{}: frame {}: the reference hand point is not finite", where, i));
    }
    if (!clip.grip.empty() && !(clip.grip[i] >= 0.0 && clip.grip[i] <= 1.0)) {
      throw InputError(fmt::format("{}: frame {}: grip {} is not in [0, 1]", where, i, clip.grip[i]));
    }
  }
}

}  // namespace teleomap::human
