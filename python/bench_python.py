"""The Python module's speed against the same C++ code in the same run (issue 14's targets:
map_batch at least 1,000,000 frames/s; update from Python under 1 us over the C++ call).
The C++ call's time is map_batch's per frame: the same update() in a C++ loop.
Run: PYTHONPATH=build/python /usr/bin/python3 python/bench_python.py"""
import time

import numpy as np

import teleomap


def best_of(repeats, fn):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


motion = teleomap.load_motion("cmu_141_16_wave_hello")
master, slave = teleomap.load_human_arm(), teleomap.load_robot("lingxi5")
mapper = teleomap.Mapper(teleomap.load_table("lingxi5_table1", slave), master, slave,
                         teleomap.load_habitual("lingxi5_habitual", master, slave))
dt0 = 1.0 / motion.rate
mapper.engage(mapper.update(motion.q[0], dt0)[1])
q = np.ascontiguousarray(np.tile(motion.q, (200, 1)))
t = np.arange(len(q)) * dt0
out = np.empty((len(q), slave.nq))
batch = best_of(5, lambda: mapper.map_batch(q, t, dt0, out=out)) / len(q)
print(f"map_batch      {1e-6 / batch:8.2f} M frames/s  ({batch * 1e9:.0f} ns/frame, {len(q)} frames)")

rows = list(q[:100000])
target = np.empty(slave.nq)
update_into = mapper.update_into
update = mapper.update


def loop_into():
    for row in rows:
        update_into(row, dt0, target)


def loop_update():
    for row in rows:
        update(row, dt0)


def loop_empty():
    for row in rows:
        pass


empty = best_of(3, loop_empty) / len(rows)
for name, fn in (("update_into", loop_into), ("update", loop_update)):
    per = best_of(3, fn) / len(rows) - empty
    print(f"{name:14s} {per * 1e9:8.0f} ns/call, {(per - batch) * 1e9:.0f} ns over the C++ call")
