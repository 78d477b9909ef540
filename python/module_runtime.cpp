// The Python module, runtime: the datagrams of `teleomap serve`, the sender's session, the
// robot's command receiver and the authenticator.
#include "module_common.hpp"

#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/runtime/robot_protocol.hpp"
#include "teleomap/runtime/server_stream.hpp"
#include "teleomap/runtime/session.hpp"

namespace teleomap_python {

namespace {

// ---- runtime: the datagrams of `teleomap serve` (docs/runtime.md)
namespace tr = teleomap::runtime;

std::span<const std::uint8_t> bytesOf(const py::bytes& b) {
  char* data = nullptr;
  Py_ssize_t size = 0;
  PyBytes_AsStringAndSize(b.ptr(), &data, &size);
  return {reinterpret_cast<const std::uint8_t*>(data), static_cast<std::size_t>(size)};
}

py::bytes encodeAngles(std::uint64_t seq, double t, const std::vector<double>& q, bool binary) {
  if (q.empty() || q.size() > tr::kMaxAngles) {
    throw teleomap::InputError("encode_angles: 1.." + std::to_string(tr::kMaxAngles) +
                               " angles, got " + std::to_string(q.size()));
  }
  std::array<std::uint8_t, tr::kMaxDatagram> buf{};
  const std::size_t n =
      binary ? tr::encodeBinaryAngles(seq, t, q, buf)
             : tr::encodeJsonAngles(seq, t, q, std::span<char>(reinterpret_cast<char*>(buf.data()), buf.size()));
  if (n == 0) throw teleomap::InputError("encode_angles: the datagram does not fit 1400 bytes");
  return py::bytes(reinterpret_cast<const char*>(buf.data()), n);
}

py::dict decodeInput(const py::bytes& datagram) {
  tr::InputMessage msg;
  const tr::DecodeError e = tr::decodeInput(bytesOf(datagram), msg);
  if (e != tr::DecodeError::None) {
    throw teleomap::InputError("decode_input: " + std::string(tr::toString(e)));
  }
  static constexpr const char* kKinds[] = {"angles", "status", "clutch", "unclutch", "hello", "welcome"};
  py::dict d;
  d["type"] = kKinds[static_cast<int>(msg.kind)];
  d["seq"] = msg.seq;
  d["t"] = msg.t;
  d["q"] = std::vector<double>(msg.q.begin(), msg.q.begin() + msg.count);
  if (msg.has_grip) d["grip"] = msg.grip;
  return d;
}

// The sender's side of a session (docs/runtime.md, "Sessions and replay"): hello, welcome, then
// every datagram sealed with the session key and numbered from 1.
// The 32 pre-shared bytes, or None; anything else names the argument.
std::optional<tr::AuthKey> optionalKey(const py::object& key, const char* what) {
  if (key.is_none()) return std::nullopt;
  if (!py::isinstance<py::bytes>(key)) {
    throw py::type_error(std::string(what) + ": key must be 32 bytes or None, got " +
                         std::string(py::str(py::type::of(key).attr("__name__"))));
  }
  const auto b = bytesOf(key.cast<py::bytes>());
  tr::AuthKey k{};
  if (b.size() != k.size()) {
    throw teleomap::InputError(std::string(what) + ": key: expected 32 bytes, got " + std::to_string(b.size()));
  }
  std::copy(b.begin(), b.end(), k.begin());
  return k;
}

class PySessionClient {
 public:
  explicit PySessionClient(const py::object& key) : client_(optionalKey(key, "SessionClient")) {}
  py::bytes hello() {
    std::array<std::uint8_t, 256> buf{};
    const std::size_t n = client_.hello(buf);
    return py::bytes(reinterpret_cast<const char*>(buf.data()), n);
  }
  bool acceptWelcome(const py::bytes& datagram) { return client_.acceptWelcome(bytesOf(datagram)); }
  bool established() const { return client_.established(); }
  std::uint64_t nextSeq() { return client_.nextSeq(); }
  py::bytes seal(const py::bytes& payload) const {
    std::array<std::uint8_t, tr::kMaxRobotDatagram + tr::kAuthTagBytes> buf{};
    const std::size_t n = client_.seal(bytesOf(payload), buf);
    if (n == 0) throw teleomap::InputError("seal: the payload is larger than 4096 bytes");
    return py::bytes(reinterpret_cast<const char*>(buf.data()), n);
  }
  py::object open(const py::bytes& datagram) const {
    std::span<const std::uint8_t> payload;
    if (!client_.open(bytesOf(datagram), payload)) return py::none();
    return py::bytes(reinterpret_cast<const char*>(payload.data()), payload.size());
  }

 private:
  tr::SessionClient client_;
};

// The robot's side of the command stream (docs/runtime.md, "Command datagrams"): the tag under
// the key of the command session the datagram names, each datagram once and in order, and never
// one of an older server run than the newest heard.
class PyCommandReceiver {
 public:
  PyCommandReceiver(const py::object& key, double max_age)
      : receiver_(optionalKey(key, "CommandReceiver"), checkAge(max_age)) {}
  py::tuple accept(const py::bytes& datagram, const py::object& now) {
    double t = 0.0;
    if (now.is_none()) {
      t = tr::unixSeconds();
    } else {
      if (!PyNumber_Check(now.ptr()) || py::isinstance<py::bool_>(now)) {
        throw py::type_error("CommandReceiver.accept: now must be a Unix time [s] or None, got " +
                             std::string(py::str(py::type::of(now).attr("__name__"))));
      }
      t = now.cast<double>();
      if (!std::isfinite(t) || t < 0.0) throw teleomap::InputError("CommandReceiver.accept: now must be a Unix time >= 0 [s]");
    }
    tr::StreamHeader h;
    const tr::StreamVerdict v = receiver_.accept(bytesOf(datagram), t, h);
    const bool taken = v == tr::StreamVerdict::Accepted || v == tr::StreamVerdict::NewSession;
    py::object payload = py::none();
    if (taken) payload = py::bytes(reinterpret_cast<const char*>(h.payload.data()), h.payload.size());
    return py::make_tuple(std::string(tr::toString(v)), payload);
  }
  std::uint64_t count(const std::string& verdict) const {
    for (std::size_t i = 0; i < tr::kStreamVerdictCount; ++i) {
      const auto v = static_cast<tr::StreamVerdict>(i);
      if (tr::toString(v) == verdict) return receiver_.count(v);
    }
    throw teleomap::InputError("CommandReceiver.count: unknown verdict '" + verdict + "'");
  }

 private:
  static double checkAge(double max_age) {
    if (!(max_age >= 0.0 && std::isfinite(max_age))) throw teleomap::InputError("CommandReceiver: max_age must be >= 0 [s]");
    return max_age;
  }
  tr::CommandReceiver receiver_;
};

class PyAuthenticator {
 public:
  explicit PyAuthenticator(const py::bytes& key) : auth_(toKey(key)) {}
  py::bytes sign(const py::bytes& payload) const {
    std::array<std::uint8_t, tr::kMaxDatagram + tr::kAuthTagBytes> buf{};
    const std::size_t n = auth_.sign(bytesOf(payload), buf);
    if (n == 0) throw teleomap::InputError("sign: the payload is larger than 1400 bytes");
    return py::bytes(reinterpret_cast<const char*>(buf.data()), n);
  }
  py::object verify(const py::bytes& datagram) const {
    std::span<const std::uint8_t> payload;
    if (!auth_.verify(bytesOf(datagram), payload)) return py::none();
    return py::bytes(reinterpret_cast<const char*>(payload.data()), payload.size());
  }

 private:
  static tr::AuthKey toKey(const py::bytes& key) {
    const auto b = bytesOf(key);
    tr::AuthKey k{};
    if (b.size() != k.size()) {
      throw teleomap::InputError("Authenticator: the key has " + std::to_string(b.size()) +
                                 " bytes, expected 32");
    }
    std::copy(b.begin(), b.end(), k.begin());
    return k;
  }
  tr::Authenticator auth_;
};

}  // namespace

void bindRuntime(py::module_& m) {
  // ---- runtime
  m.def("encode_angles", &encodeAngles, py::arg("seq"), py::arg("t"), py::arg("q"),
        py::arg("binary").noconvert() = true,
        "An input datagram for `teleomap serve`: sequence number, sender time t [s], angles q "
        "[rad] (1..16), in the binary (TMA1) or the JSON form; no authentication tag.");
  m.def("decode_input", &decodeInput, py::arg("datagram"),
        "An input datagram (without its tag) as serve decodes it: {'type', 'seq', 't' [s], 'q' "
        "[rad]}; InputError naming the reason (malformed, truncated, not_finite, ...).");
  m.def("load_auth_key", [](const std::string& path) {
          const tr::AuthKey k = tr::loadAuthKey(path);
          return py::bytes(reinterpret_cast<const char*>(k.data()), k.size());
        }, py::arg("path"), "A key file of 64 hexadecimal characters to its 32 bytes.");
  py::class_<PySessionClient>(m, "SessionClient",
                              "The sender's side of a serve session: send hello(), pass the answer to "
                              "accept_welcome(), then seal() every datagram numbered with next_seq().")
      .def(py::init<const py::object&>(), py::arg("key") = py::none(), "key: the 32 pre-shared bytes, or None")
      .def("hello", &PySessionClient::hello, "A new hello datagram (a fresh nonce), tagged with the key.")
      .def("accept_welcome", &PySessionClient::acceptWelcome, py::arg("datagram"),
           "True when the datagram is the valid welcome answering the last hello.")
      .def_property_readonly("established", &PySessionClient::established)
      .def("next_seq", &PySessionClient::nextSeq, "The session's next sequence number (1, 2, ...).")
      .def("seal", &PySessionClient::seal, py::arg("payload"), "payload + its tag under the session key.")
      .def("open", &PySessionClient::open, py::arg("datagram"),
           "The payload of a datagram from serve tagged with the session key, else None.");
  py::class_<PyCommandReceiver>(m, "CommandReceiver",
                                "The robot's check of serve's commands (no robot session): the tag under the "
                                "named command session's key, each once and in order, no older server run.")
      .def(py::init<const py::object&, double>(), py::arg("key") = py::none(), py::arg("max_age") = 0.0,
           "key: the 32 pre-shared bytes, or None; max_age [s]: 0 = no clock check")
      .def("accept", &PyCommandReceiver::accept, py::arg("datagram"), py::arg("now") = py::none(),
           "(verdict, payload): verdict accepted, new_session, bad_auth, malformed, replayed, old_session "
           "or stale; payload (the JSON without the tag) when taken, else None. now: Unix time [s].")
      .def("count", &PyCommandReceiver::count, py::arg("verdict"), "Datagrams judged so far with that verdict.");
  py::class_<PyAuthenticator>(m, "Authenticator",
                              "Pre-shared-key datagram authentication (libsodium crypto_auth).")
      .def(py::init<const py::bytes&>(), py::arg("key"))
      .def("sign", &PyAuthenticator::sign, py::arg("payload"), "payload + its 32-byte tag.")
      .def("verify", &PyAuthenticator::verify, py::arg("datagram"),
           "The payload when the trailing tag is valid, else None.");
}

}  // namespace teleomap_python
