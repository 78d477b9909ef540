// The Python module `teleomap` (pybind11): models, motions and the joint-group mapper with numpy
// arrays in and out. Errors are teleomap.InputError (a ValueError) with the C++ message, which
// names the file, line or key as the CLI does. Long calls release the GIL.
// The classes and functions are bound stage by stage, one file each (module_<stage>.cpp), in
// the order the module always had (the stubs and docstrings list them so).
#include "module_common.hpp"

#include "teleomap/core/data_paths.hpp"

PYBIND11_MODULE(teleomap, m) {
  namespace py = pybind11;
  using namespace teleomap_python;
  m.doc() =
      "teleomap: joint-space motion mapping from a human arm (7 angles) to a robot arm.\n"
      "Angles in radians, lengths in metres, times in seconds, rates in Hz.";
  // InputError, and the filesystem errors of paths the caller gave, as teleomap.InputError. The
  // message is decoded with backslashreplace: it may quote a non-UTF-8 path or value, which
  // pybind11's own translator turned into an empty message.
  static py::exception<teleomap::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    const auto raise = [](const std::string& text) {
      PyObject* msg = PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "backslashreplace");
      PyErr_SetObject(input_error.ptr(), msg);
      Py_XDECREF(msg);
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const teleomap::InputError& e) {
      raise(e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      raise(e.path1().string() + ": " + e.code().message());
    }
  });
  m.attr("__version__") = "0.1.0";
  m.def("data_dir", [] { return teleomap::dataDir().string(); },
        "The data folder the library uses (built-in robots, tables, motions, scenarios).");

  bindKinematics(m);
  bindIo(m);
  bindMapping(m);
  bindSafety(m);
  bindSim(m);
  bindRuntime(m);
}
