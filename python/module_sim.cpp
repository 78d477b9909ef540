// The Python module, sim: a scenario's run through the serve pipeline, its files and the report.
#include "module_common.hpp"

#include "teleomap/cycle/pipeline.hpp"
#include "teleomap/sim/report_writer.hpp"
#include "teleomap/sim/scenario.hpp"
#include "teleomap/sim/sim_runner.hpp"

namespace teleomap_python {

namespace {

// ---- sim: a scenario's run, its arrays, and the metrics exactly as `teleomap sim` writes them
namespace ts = teleomap::sim;

struct PySimRun {
  ts::SimResult result;
  py::dict metrics;
};

// The metrics.json, cycles.csv and alarms.jsonl of `teleomap sim` into `dir`.
void writeSimFiles(const PySimRun& run, const std::string& dir) {
  if (dir.empty()) throw teleomap::InputError("SimRun.write: dir is empty");
  py::gil_scoped_release release;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw teleomap::InputError("SimRun.write: dir '" + dir + "': cannot create the folder (" +
                               (ec ? ec.message() : std::string("a file is in the way")) + ")");
  }
  ts::writeSimOutputs(run.result, dir);
}

PySimRun runScenario(const std::string& name_or_path) {
  PySimRun run;
  std::string metrics_text;
  {
    py::gil_scoped_release release;
    run.result = ts::runScenario(ts::loadScenario(name_or_path));
    // The dict is the library's own metrics.json, so it has every field the CLI writes.
    std::string tmpl = (std::filesystem::temp_directory_path() / "teleomap-py-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("cannot create a temporary folder");
    ts::writeSimOutputs(run.result, tmpl);
    std::ifstream in(std::filesystem::path(tmpl) / "metrics.json");
    std::ostringstream ss;
    ss << in.rdbuf();
    metrics_text = ss.str();
    std::error_code ec;
    std::filesystem::remove_all(tmpl, ec);
  }
  run.metrics = py::module_::import("json").attr("loads")(metrics_text);
  return run;
}

}  // namespace

void bindSim(py::module_& m) {
  // ---- sim
  py::class_<PySimRun>(m, "SimRun", "One scenario's run through the serve pipeline.")
      .def_property_readonly("name", [](const PySimRun& r) { return r.result.scenario.name; })
      .def_property_readonly("motion", [](const PySimRun& r) { return r.result.motion_source; })
      .def_readonly("metrics", &PySimRun::metrics,
                    "The metrics as `teleomap sim` writes them to metrics.json (a dict).")
      .def_property_readonly("time", [](const PySimRun& r) {
             return py::array_t<double>(static_cast<py::ssize_t>(r.result.time.size()),
                                        r.result.time.data());
           }, "(N,) [s] cycle times.")
      .def_property_readonly("human", [](const PySimRun& r) { return rowsArray(r.result.human, 7); },
                             "(N, 7) [rad] master angles per cycle.")
      .def_property_readonly("target", [](const PySimRun& r) {
             return rowsArray(r.result.target, r.result.target.empty() ? 0 : r.result.target[0].size());
           }, "(N, nq) [rad] the mapper's output per cycle.")
      .def_property_readonly("command", [](const PySimRun& r) {
             return rowsArray(r.result.command, r.result.command.empty() ? 0 : r.result.command[0].size());
           }, "(N, nq) [rad] the command after the safety filter.")
      .def_property_readonly("hand", [](const PySimRun& r) { return rowsArray(r.result.hand, 3); },
                             "(N, 3) [m] the operator's palm.")
      .def_property_readonly("ee", [](const PySimRun& r) { return rowsArray(r.result.ee, 3); },
                             "(N, 3) [m] the slave's end effector at the command.")
      .def_property_readonly("safety", [](const PySimRun& r) {
             std::vector<std::string> levels;
             for (const auto& st : r.result.status) levels.emplace_back(teleomap::cycle::toString(st.safety));
             return levels;
           }, "Safety level per cycle: free, caution or stop.")
      .def_property_readonly("alarms", [](const PySimRun& r) {
             py::list out;
             for (const ts::AlarmRecord& a : r.result.alarms) {
               py::dict d;
               d["t"] = a.t;
               d["level"] = a.level;
               d["event"] = a.event;
               d["sensor"] = a.sensor;
               d["link"] = a.link;
               d["distance"] = a.distance;
               d["human_place"] = a.human_place;
               out.append(d);
             }
             return out;
           }, "Alarm events: t [s], level, event (raise/clear), sensor, link, distance [m], human_place.")
      .def("write", &writeSimFiles, py::arg("dir"),
           "Write cycles.csv, alarms.jsonl and metrics.json into dir, as `teleomap sim` does.");
  m.def("run_scenario", &runScenario, py::arg("name_or_path"),
        "Run a scenario file or built-in name (see builtin_scenarios()); the GIL is released.");
  m.def("builtin_scenarios", &ts::builtinScenarioNames, "The built-in scenario names.");
  m.def("write_report", [](const std::vector<const PySimRun*>& runs, const std::string& dir,
                           const std::string& title) {
          std::vector<ts::SimResult> results;
          // None converts to a null pointer (it crashed the interpreter: issue 22, item 10).
          for (std::size_t i = 0; i < runs.size(); ++i) {
            if (runs[i] == nullptr) {
              throw py::type_error("write_report: runs[" + std::to_string(i) + "] is None, expected a SimRun (run_scenario())");
            }
            results.push_back(runs[i]->result);
          }
          if (results.empty()) throw teleomap::InputError("write_report: runs is empty (give at least one SimRun)");
          if (dir.empty()) throw teleomap::InputError("write_report: dir is empty");
          if (PyObject* t = PyUnicode_DecodeUTF8(title.data(), static_cast<Py_ssize_t>(title.size()), "strict")) {
            Py_DECREF(t);
          } else {  // bytes that are not UTF-8: the report's JSON cannot hold them
            PyErr_Clear();
            throw teleomap::InputError("write_report: title is not UTF-8 text");
          }
          ts::ReportOptions o;
          o.title = title;
          py::gil_scoped_release release;
          ts::writeReport(results, dir, o);
        }, py::arg("runs"), py::arg("dir"), py::arg("title") = "teleomap report",
        "The offline HTML report of some runs into dir (index.html opens offline).");
}

}  // namespace teleomap_python
