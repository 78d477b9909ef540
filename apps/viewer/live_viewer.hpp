#pragma once
// The live viewer of `teleomap serve --viewer PORT`: a small HTTP server on 127.0.0.1 that serves
// the report's page (data/report/index.html: without report data it switches to live mode) and
// streams the loop's newest state as server-sent events. It reads the loop's seqlock snapshot from its own threads and computes the arm poses
// there, so the control loop does no extra work for it.
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "teleomap/kinematics/model.hpp"
#include "teleomap/runtime/control_loop.hpp"

namespace teleomap::viewer {

class LiveViewer {
 public:
  /// Binds 127.0.0.1:port (0 = any free port) or throws InputError.
  /// `scene_json`: the scene as the page draws it (JSON array), "[]" for none.
  LiveViewer(const runtime::StateSnapshot& snapshot, kinematics::Model master, kinematics::Model slave,
             int port, std::string scene_json = "[]", double stream_rate = 25.0);
  ~LiveViewer();
  int port() const;
  /// The address of the page, as printed by `serve` (the page is the report's index.html).
  std::string url() const;
  /// The state as the page receives it (one JSON object).
  std::string stateJson();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace teleomap::viewer
