"""Stream a recording to `teleomap serve` as a suit bridge would, and print the commands it sends
back (a robot driver's side). Start the server first, e.g.

    build/apps/teleomap serve udp --listen 127.0.0.1:47001 --send 127.0.0.1:47002 [--key KEY]
    PYTHONPATH=build/python python3 examples/python/stream_to_serve.py kite [--key KEY]

Datagrams: binary angles (docs/runtime.md) in a session (hello, welcome; numbered from 1), tagged
with the session key when --key names the shared key file.
"""
import argparse
import json
import socket
import sys
import time

import teleomap


def open_session(sock, server, key, timeout=5.0):
    """Hello until a valid welcome arrives (every 100 ms, up to `timeout` s)."""
    session = teleomap.SessionClient(key)
    sock.settimeout(0.1)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        sock.sendto(session.hello(), server)
        try:
            while not session.accept_welcome(sock.recv(65536)):
                pass
            sock.settimeout(None)
            return session
        except socket.timeout:
            continue
    raise teleomap.InputError(f"no welcome from {server[0]}:{server[1]} (is serve running with the same key?)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("motion", nargs="?", default="kite")
    ap.add_argument("--server", default="127.0.0.1:47001", help="where serve listens, HOST:PORT")
    ap.add_argument("--commands", default="127.0.0.1:47002", help="where serve sends, HOST:PORT")
    ap.add_argument("--key", help="pre-shared key file (64 hex characters)")
    ap.add_argument("--seconds", type=float, default=0.0, help="stop after this long; 0 = the clip")
    a = ap.parse_args()

    motion = teleomap.load_motion(a.motion)
    key = teleomap.load_auth_key(a.key) if a.key else None
    host, port = a.server.rsplit(":", 1)
    chost, cport = a.commands.rsplit(":", 1)
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    session = open_session(tx, (host, int(port)), key)
    # Commands go to the robot, tagged with the robot's session key, or (no robot stream open)
    # with the key of the server run's command session: this side, a stand-in for a robot's driver
    # without a session, checks the latter (each command once, in order, no older server run).
    checker = teleomap.CommandReceiver(key)
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind((chost, int(cport)))
    rx.setblocking(False)
    duration = a.seconds or motion.time[-1]
    received, last = 0, None
    t0 = time.monotonic()
    i = 0
    while True:
        now = time.monotonic() - t0
        if now > duration:
            break
        while i < len(motion) and motion.time[i] <= now:  # the frames that are due
            datagram = teleomap.encode_angles(session.next_seq(), now, motion.q[i].tolist())
            tx.sendto(session.seal(datagram), (host, int(port)))
            i += 1
        try:
            while True:
                data = rx.recv(65536)
                verdict, payload = checker.accept(data)
                if payload is None:
                    print(f"a command refused ({verdict}): ignored", file=sys.stderr)
                    continue
                last = json.loads(payload)
                received += 1
        except BlockingIOError:
            pass
        time.sleep(0.002)
    print(f"sent {i} frames, received {received} commands")
    if last:
        print(f"last command: state {last['state']}, q {[round(v, 4) for v in last['q']]}, safety {last['safety']}")


if __name__ == "__main__":
    try:
        main()
    except teleomap.InputError as e:
        print(f"stream_to_serve: error: {e}", file=sys.stderr)
        sys.exit(2)
