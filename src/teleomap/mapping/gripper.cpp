#include "teleomap/mapping/gripper.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "teleomap/core/error.hpp"

namespace teleomap::mapping {

std::string_view toString(GripMode m) {
  switch (m) {
    case GripMode::None: return "none";
    case GripMode::Follow: return "follow";
    case GripMode::Engaging: return "engaging";
    case GripMode::HoldNoSource: return "hold_no_source";
    case GripMode::HoldClutch: return "hold_clutch";
    case GripMode::HoldStopped: return "hold_stopped";
  }
  return "unknown";
}

void validateGripperSpec(const GripperSpec& s, const std::string& where) {
  if (s.type != "prismatic" && s.type != "revolute") {
    throw InputError(fmt::format("{}: gripper type '{}': give prismatic or revolute", where, s.type));
  }
  for (const auto& [name, v] : {std::pair<const char*, double>{"closed", s.closed}, {"open", s.open},
                                {"lower", s.lower}, {"upper", s.upper}, {"initial", s.initial}}) {
    if (!std::isfinite(v)) throw InputError(fmt::format("{}: gripper {} must be a finite number", where, name));
  }
  if (s.closed == s.open) throw InputError(fmt::format("{}: gripper closed and open must differ", where));
  if (!(s.lower < s.upper)) throw InputError(fmt::format("{}: gripper limits: lower {} must be below upper {}", where, s.lower, s.upper));
  for (const auto& [name, v] : {std::pair<const char*, double>{"closed", s.closed}, {"open", s.open}, {"initial", s.initial}}) {
    if (v < s.lower || v > s.upper) {
      throw InputError(fmt::format("{}: gripper {} {} is outside the limits [{}, {}]", where, name, v, s.lower, s.upper));
    }
  }
  if (!(s.speed > 0.0 && std::isfinite(s.speed))) throw InputError(fmt::format("{}: gripper speed must be > 0", where));
  if (!(s.engage_time > 0.0 && std::isfinite(s.engage_time))) {
    throw InputError(fmt::format("{}: gripper engage_time must be > 0 s", where));
  }
}

Gripper::Gripper(const GripperSpec& spec) : spec_(spec) {
  if (spec_.present()) validateGripperSpec(spec_, "gripper '" + spec_.joint + "'");
  reset(spec_.initial);
}

void Gripper::reset(double position) noexcept {
  command_ = std::clamp(position, spec_.lower, spec_.upper);
  ramping_ = false;
}

void Gripper::engage() noexcept {
  ramping_ = true;
  ramp_start_ = command_;
  ramp_elapsed_ = 0.0;
}

double Gripper::positionFor(double aperture) const noexcept {
  const double a = std::clamp(aperture, 0.0, 1.0);
  return std::clamp(spec_.closed + a * (spec_.open - spec_.closed), spec_.lower, spec_.upper);
}

GripStep Gripper::hold() noexcept {
  GripStep s;
  s.command = s.target = command_;
  s.mode = present() ? GripMode::HoldStopped : GripMode::None;
  return s;
}

GripStep Gripper::step(double aperture, double dt) noexcept {
  GripStep s;
  if (!present()) return s;
  const bool have = aperture >= 0.0;  // false for NaN too
  if (clutched_ || !have) {
    // Holding does not consume the engage ramp: it runs when the aperture returns.
    s.command = s.target = command_;
    s.mode = clutched_ ? GripMode::HoldClutch : GripMode::HoldNoSource;
    if (have) s.aperture = std::min(aperture, 1.0);
    return s;
  }
  s.aperture = std::min(aperture, 1.0);
  s.target = positionFor(s.aperture);
  double goal = s.target;
  s.mode = GripMode::Follow;
  if (ramping_) {
    // A smooth blend from the held position to the operator's (zero speed at both ends), under
    // the speed limit as well.
    ramp_elapsed_ += std::max(dt, 0.0);
    const double u = std::clamp(ramp_elapsed_ / spec_.engage_time, 0.0, 1.0);
    const double w = u * u * (3.0 - 2.0 * u);
    goal = ramp_start_ + w * (s.target - ramp_start_);
    s.mode = GripMode::Engaging;
    if (u >= 1.0) ramping_ = false;
  }
  const double max_step = spec_.speed * std::max(dt, 0.0);
  const double delta = goal - command_;
  if (std::abs(delta) > max_step) {
    command_ += std::copysign(max_step, delta);
    s.speed_limited = true;
  } else {
    command_ = goal;
  }
  command_ = std::clamp(command_, spec_.lower, spec_.upper);
  s.command = command_;
  return s;
}

}  // namespace teleomap::mapping
