#include "teleomap/sim/serve_log.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/runtime/control_loop.hpp"

namespace teleomap::sim {

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double number(const std::string& cell, const std::string& where) {
  double v = 0;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (r.ec != std::errc() || r.ptr != cell.data() + cell.size() || !std::isfinite(v)) {
    throw InputError(where + ": '" + cell + "' is not a finite number");
  }
  return v;
}

cycle::SafetyLevel level(const std::string& s, const std::string& where) {
  if (s == "free") return cycle::SafetyLevel::Free;
  if (s == "caution") return cycle::SafetyLevel::Caution;
  if (s == "stop") return cycle::SafetyLevel::Stop;
  if (s == "partly_blind") return cycle::SafetyLevel::PartlyBlind;
  if (s == "blind") return cycle::SafetyLevel::Blind;
  throw InputError(where + ": safety '" + s + "' is not free, caution, stop, partly_blind or blind");
}

// The loop's states, as the log writes them (runtime::toString(LoopState)).
runtime::LoopState loopState(const std::string& s, const std::string& where) {
  using runtime::LoopState;
  std::string known;
  for (LoopState st : {LoopState::Waiting, LoopState::Active, LoopState::Stopping, LoopState::Holding,
                       LoopState::RobotStopping, LoopState::RobotHolding}) {
    if (s == runtime::toString(st)) return st;
    known += (known.empty() ? "" : ", ") + std::string(runtime::toString(st));
  }
  throw InputError(where + ": state '" + s + "' is not one of the loop's states (" + known + ")");
}

// The 0/1 columns (engaging, clamped, limited).
bool flag(const std::string& s, const char* column, const std::string& where) {
  if (s == "1") return true;
  if (s == "0") return false;
  throw InputError(where + ": " + column + " '" + s + "' is neither 0 nor 1");
}

// The slowed column: joint numbers 1..nq joined by '+', each once, increasing; empty for none.
std::uint32_t slowedJoints(const std::string& s, int nq, const std::string& where) {
  std::uint32_t mask = 0;
  int last = 0;
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t end = s.find('+', i);
    if (end == std::string::npos) end = s.size();
    const std::string item = s.substr(i, end - i);
    int j = 0;
    const auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), j);
    if (item.empty() || ec != std::errc{} || p != item.data() + item.size() || j <= last || j > std::min(nq, 32)) {
      throw InputError(where + ": slowed '" + s + "' is not increasing joint numbers 1.." +
                       std::to_string(std::min(nq, 32)) + " joined by '+'");
    }
    mask |= std::uint32_t{1} << (j - 1);
    last = j;
    if (end == s.size()) break;
    i = end + 1;
    if (i == s.size()) throw InputError(where + ": slowed '" + s + "' ends with '+'");
  }
  return mask;
}

}  // namespace

SimResult readServeLog(const std::filesystem::path& log, const std::string& robot, double stature) {
  std::ifstream in(log);
  if (!in) throw InputError(log.string() + ": cannot open the serve log");
  const kinematics::Model master = human::loadHumanArm(stature);
  const kinematics::Model slave = kinematics::loadUrdfModel(kinematics::resolveRobot(robot));
  kinematics::Data md(master), sd(slave);
  const mapping::RobotProfile profile = mapping::loadRobotProfile(robot, slave);
  const int tool = slave.linkIndex(profile.tip_link);
  const int nq = slave.nq();
  SimResult r;
  r.scenario.name = log.stem().string();
  r.scenario.description = "teleomap serve log " + log.string();
  r.scenario.source = log.string();
  r.motion_source = log.string();
  r.method = "serve log";
  for (const auto& l : slave.links()) r.slave_link_names.push_back(l.name);
  for (int k = 0; k < nq; ++k) r.slave_joint_names.push_back(slave.coordinateName(k));
  std::string line;
  int lineno = 0;
  bool header_seen = false;
  const std::array<int, human::kDrawPoints> draw = human::drawLinkIndices(master);
  std::size_t columns = 2 + 7 + static_cast<std::size_t>(nq) + 5;
  bool grip_columns = false;  // grip,grip_mode,aperture (logs from before the gripper lack them)
  bool map_columns = false;   // map1..mapN after them (logs from before issue 21 lack them)
  bool slowed_column = false;  // slowed after them (older logs lack it)
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::string where = log.string() + ": line " + std::to_string(lineno);
    const auto cells = splitCsv(line);
    if (!header_seen) {
      if (cells.size() >= columns + 3 && cells[columns] == "grip") {
        grip_columns = true;
        columns += 3;
        if (cells.size() >= columns + static_cast<std::size_t>(nq) && cells[columns] == "map1") {
          map_columns = true;
          columns += static_cast<std::size_t>(nq);
          if (cells.size() == columns + 1 && cells[columns] == "slowed") {
            slowed_column = true;
            columns += 1;
          }
        }
      }
      if (cells.size() != columns || cells[0] != "t" || cells[1] != "state") {
        throw InputError(where + ": not a serve log header for a " + std::to_string(nq) +
                         "-joint slave (expected " + std::to_string(columns) + " columns t,state,qh1..)");
      }
      header_seen = true;
      continue;
    }
    if (cells.size() != columns) {
      throw InputError(where + ": " + std::to_string(cells.size()) + " columns, expected " + std::to_string(columns));
    }
    const double t = number(cells[0], where);
    if (!r.time.empty() && !(t > r.time.back())) throw InputError(where + ": time does not increase");
    (void)loopState(cells[1], where);  // checked, not used: the report reads safety and flags
    human::ArmAngles qh;
    for (int k = 0; k < 7; ++k) qh[k] = number(cells[static_cast<size_t>(2 + k)], where);
    Eigen::VectorXd cmd(nq);
    for (int k = 0; k < nq; ++k) cmd[k] = number(cells[static_cast<size_t>(9 + k)], where);
    cycle::PipelineStatus st;
    const std::size_t base = static_cast<std::size_t>(9 + nq);
    st.safety = level(cells[base], where);
    st.min_distance = cells[base + 1].empty() ? -1.0 : number(cells[base + 1], where);
    st.engaging = flag(cells[base + 2], "engaging", where);
    st.clamped = flag(cells[base + 3], "clamped", where);
    st.limited = flag(cells[base + 4], "limited", where);
    if (grip_columns) {
      const std::string& mode = cells[base + 6];
      bool known = false;
      for (auto m : {mapping::GripMode::None, mapping::GripMode::Follow, mapping::GripMode::Engaging,
                     mapping::GripMode::HoldNoSource, mapping::GripMode::HoldClutch, mapping::GripMode::HoldStopped}) {
        if (mode == mapping::toString(m)) st.grip.mode = m, known = true;
      }
      if (!known) throw InputError(where + ": grip_mode '" + mode + "' is not one of the gripper's modes");
      if (st.grip.mode != mapping::GripMode::None) st.grip.command = st.grip.target = number(cells[base + 5], where);
      st.grip.aperture = cells[base + 7].empty() ? -1.0 : number(cells[base + 7], where);
    }
    kinematics::forwardKinematics(master, md, qh);
    kinematics::forwardKinematics(slave, sd, cmd);
    r.time.push_back(t);
    r.human.push_back(qh);
    recordArmPoses(r, md, draw, sd, tool);
    r.target.push_back(cmd);
    r.command.push_back(cmd);
    if (map_columns) {
      Eigen::VectorXd q(nq);
      const std::size_t first = static_cast<std::size_t>(9 + nq + 8);
      for (int k = 0; k < nq; ++k) q[k] = number(cells[first + static_cast<std::size_t>(k)], where);
      r.mapped.push_back(std::move(q));
    }
    if (slowed_column) st.slowed_joints = slowedJoints(cells[columns - 1], nq, where);
    r.status.push_back(st);
  }
  if (!header_seen) throw InputError(log.string() + ": empty serve log");
  if (grip_columns) {
    r.gripper = profile.gripper;
    r.grip_source = "the serve session's operator datagrams or recording";
  }
  if (r.time.empty()) throw InputError(log.string() + ": the log has a header but no cycles");
  r.scenario.rate = r.time.size() > 1 ? (static_cast<double>(r.time.size()) - 1) / (r.time.back() - r.time.front()) : 0.0;
  r.metrics.frames = static_cast<int>(r.time.size());
  for (const auto& st : r.status) r.metrics.clamped_frames += st.clamped;
  // Logs without map columns hold commands only: their mapped path is the commanded one.
  computeRunMetrics(r, slave, profile, {});
  // The log says "limited" without telling position from velocity: those shares are unknown.
  r.metrics.run.position_limited_share.reset();
  r.metrics.run.velocity_limited_share.reset();
  return r;
}

}  // namespace teleomap::sim
