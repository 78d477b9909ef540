#include "live_viewer.hpp"

#include <httplib.h>

#include <mutex>
#include <nlohmann/json.hpp>

#include "teleomap/core/json_text.hpp"
#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace teleomap::viewer {

struct LiveViewer::Impl {
  const runtime::StateSnapshot& snapshot;
  kinematics::Model master, slave;
  kinematics::Data master_data, slave_data;
  std::array<int, human::kDrawPoints> draw;
  std::mutex fk_mutex;
  httplib::Server server;
  std::thread thread;
  int port = 0;
  double stream_rate;
  std::atomic<bool> stopping{false};

  Impl(const runtime::StateSnapshot& s, kinematics::Model m, kinematics::Model sl, double rate)
      : snapshot(s), master(std::move(m)), slave(std::move(sl)), master_data(master), slave_data(slave),
        draw(human::drawLinkIndices(master)),
        stream_rate(rate) {}

  std::string state() {
    runtime::CycleRecord r;
    if (!snapshot.read(r)) return R"({"t":null})";
    std::lock_guard<std::mutex> lock(fk_mutex);
    Eigen::VectorXd qh(master.nq()), qs(slave.nq());
    for (int k = 0; k < master.nq(); ++k) qh[k] = r.human[static_cast<size_t>(k)];
    for (int k = 0; k < slave.nq(); ++k) qs[k] = r.command[static_cast<size_t>(k)];
    kinematics::forwardKinematics(master, master_data, qh);
    kinematics::forwardKinematics(slave, slave_data, qs);
    auto pt = [](const Eigen::Vector3d& p) { return nlohmann::json::array({p.x(), p.y(), p.z()}); };
    nlohmann::json human = nlohmann::json::array(), sl = nlohmann::json::array();
    for (const int i : draw) human.push_back(pt(master_data.link_pose[static_cast<size_t>(i)].p));
    for (const auto& pose : slave_data.link_pose) sl.push_back(pt(pose.p));
    nlohmann::json j = {{"t", r.t},
                        {"state", std::string(runtime::toString(r.state))},
                        {"human", human},
                        {"slave", sl},
                        {"q_human", std::vector<double>(qh.data(), qh.data() + qh.size())},
                        {"q_command", std::vector<double>(qs.data(), qs.data() + qs.size())},
                        {"safety", std::string(cycle::toString(r.status.safety))},
                        {"min_distance", r.status.min_distance >= 0 ? nlohmann::json(r.status.min_distance) : nlohmann::json()},
                        {"engaging", r.status.engaging}};
    return jsonText(j);
  }
};

LiveViewer::LiveViewer(const runtime::StateSnapshot& snapshot, kinematics::Model master,
                       kinematics::Model slave, int port, std::string scene_json, double stream_rate)
    : impl_(std::make_unique<Impl>(snapshot, std::move(master), std::move(slave), stream_rate)) {
  Impl& im = *impl_;
  const nlohmann::json scene = nlohmann::json::parse(scene_json);
  // No report data in live mode: the page then connects to /config and /events.
  im.server.Get("/data.js", [](const httplib::Request&, httplib::Response& res) {
    res.set_content("// teleomap serve --viewer: live mode, no recorded report\n", "application/javascript");
  });
  const std::string assets = (dataDir() / "report").string();
  im.server.set_mount_point("/", assets);
  im.server.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
  im.server.Get("/state", [&im](const httplib::Request&, httplib::Response& res) {
    res.set_content(im.state(), "application/json");
  });
  im.server.Get("/config", [&im, scene](const httplib::Request&, httplib::Response& res) {
    nlohmann::json links = nlohmann::json::array();
    double radius = 0.05;
    for (const auto& l : im.slave.links()) {
      links.push_back(l.name);
      if (l.geometry.present) radius = l.geometry.radius;
    }
    res.set_content(jsonText(nlohmann::json{{"title", "teleomap serve: live view"}, {"slave_points", links},
                                   {"slave_radius", radius}, {"scene", scene},
                                   {"human_points", {"shoulder", "elbow", "wrist", "palm"}}}),
                    "application/json");
  });
  im.server.Get("/events", [&im](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider("text/event-stream", [&im](size_t, httplib::DataSink& sink) {
      if (im.stopping) return false;
      const std::string msg = "data: " + im.state() + "\n\n";
      if (!sink.write(msg.data(), msg.size())) return false;
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / im.stream_rate));
      return true;
    });
  });
  if (port < 0 || port > 65535) throw InputError("--viewer: port " + std::to_string(port) + " is outside [0, 65535]");
  if (port == 0) {
    im.port = im.server.bind_to_any_port("127.0.0.1");
  } else {
    im.port = im.server.bind_to_port("127.0.0.1", port) ? port : -1;
  }
  if (im.port <= 0) throw InputError("--viewer: cannot bind 127.0.0.1:" + std::to_string(port));
  im.thread = std::thread([&im] { im.server.listen_after_bind(); });
}

LiveViewer::~LiveViewer() {
  impl_->stopping = true;
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int LiveViewer::port() const { return impl_->port; }

std::string LiveViewer::url() const { return "http://127.0.0.1:" + std::to_string(impl_->port) + "/index.html"; }

std::string LiveViewer::stateJson() { return impl_->state(); }

}  // namespace teleomap::viewer
