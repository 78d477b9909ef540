"""The Python module against the C++ CLI on the same inputs (run by CTest as python_pytest, with
PYTHONPATH=<build>/python and TELEOMAP_CLI=<build>/apps/teleomap)."""
import csv
import json
import math
import os
import subprocess

import numpy as np
import pytest

import teleomap

CLI = os.environ["TELEOMAP_CLI"]


def cli(*args, cwd=None):
    return subprocess.run([CLI, *args], capture_output=True, text=True, cwd=cwd)


def quat_to_matrix(x, y, z, w):
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


@pytest.mark.parametrize("robot", ["lingxi5", "ur5", "human_right_arm"])
def test_fk_equals_cli(robot):
    model = teleomap.load_robot(robot)
    rng = np.random.default_rng(7)
    lo = np.where(np.isfinite(model.lower_limits), model.lower_limits, -math.pi)
    hi = np.where(np.isfinite(model.upper_limits), model.upper_limits, math.pi)
    for _ in range(3):
        q = rng.uniform(lo, hi)
        frames = model.fk(q)
        assert frames.shape == (len(model.link_names), 4, 4)
        out = cli("fk", robot, "--q", ",".join(repr(float(v)) for v in q), "--json")
        assert out.returncode == 0, out.stderr
        links = json.loads(out.stdout)["links"]
        assert [l["name"] for l in links] == model.link_names
        for T, link in zip(frames, links):
            # The same code and a round-tripping JSON: positions bit for bit.
            assert T[:3, 3].tolist() == link["position"]
            np.testing.assert_allclose(T[:3, :3], quat_to_matrix(*link["quaternion_xyzw"]), atol=1e-12)
            np.testing.assert_array_equal(T[3], [0, 0, 0, 1])


def test_jacobians_match_finite_differences_of_fk():
    model = teleomap.load_robot("lingxi5")
    q = np.array([0.3, -0.4, 0.8, 0.2, -0.6])
    J = model.jacobians(q)
    assert J.shape == (len(model.link_names), 6, model.nq)
    h = 1e-6
    for k in range(model.nq):
        dq = np.zeros(model.nq)
        dq[k] = h
        dp = (model.fk(q + dq)[:, :3, 3] - model.fk(q - dq)[:, :3, 3]) / (2 * h)
        np.testing.assert_allclose(J[:, :3, k], dp, atol=1e-8)
    assert np.abs(J[-1]).max() > 0.1  # the tip moves


def test_motion_builtin_and_csv_agree(tmp_path):
    kite = teleomap.load_motion("kite")
    assert kite.q.shape == (len(kite), 7) and kite.time.shape == (len(kite),)
    assert kite.time[0] == 0 and np.all(np.diff(kite.time) > 0) and kite.rate > 0
    path = tmp_path / "kite.csv"
    out = cli("convert", "kite", "--out", str(path))
    assert out.returncode == 0, out.stderr
    again = teleomap.load_motion(str(path))
    assert again.q.shape == kite.q.shape
    np.testing.assert_allclose(again.q, kite.q, rtol=0, atol=1e-8)
    assert teleomap.load_motion("kite", rate=50.0).rate == 50.0
    assert "kite" in teleomap.builtin_motions()


def read_slave_csv(path, nq):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    cols = [i for i, h in enumerate(header) if h.endswith("_rad") and not h.startswith("human_")]
    assert len(cols) == nq
    flags = header.index("flags")
    return (np.array([[float(r[c]) for c in cols] for r in body]),
            np.array([int(r[flags]) for r in body], dtype=np.uint32))


def mapped_like_cli(motion, start_at_mapped=True):
    """teleomap map's sequence (mapping/clip_runner.cpp): engage at the first frame's mapped pose."""
    master = teleomap.load_human_arm()
    slave = teleomap.load_robot("lingxi5")
    table = teleomap.load_table("lingxi5_table1", slave)
    habitual = teleomap.load_habitual("lingxi5_habitual", master, slave)
    mapper = teleomap.Mapper(table, master, slave, habitual)
    dt0 = 1.0 / max(motion.rate, 1.0)
    _, mapped, _ = mapper.update(motion.q[0], dt0)
    mapper.engage(mapped)
    return mapper, dt0


@pytest.mark.parametrize("name", ["kite", "wrist_wrestling", "cmu_141_16_wave_hello"])
def test_map_batch_equals_cli(tmp_path, name):
    motion = teleomap.load_motion(name)
    mapper, dt0 = mapped_like_cli(motion)
    target, flags = mapper.map_batch(motion.q, motion.time, dt0)
    out = cli("map", name, "--out", str(tmp_path), "--repeat", "1", "--quiet")
    assert out.returncode == 0, out.stderr
    cli_target, cli_flags = read_slave_csv(tmp_path / "slave.csv", target.shape[1])
    assert target.shape == cli_target.shape == (len(motion), 5)
    # The CSV keeps 9 significant digits; the flags are exact.
    np.testing.assert_allclose(target, cli_target, rtol=1e-8, atol=1e-9)
    np.testing.assert_array_equal(flags, cli_flags)


def test_map_batch_is_bit_identical_to_update_calls():
    motion = teleomap.load_motion("lucky_cat")
    a, dt0 = mapped_like_cli(motion)
    b, _ = mapped_like_cli(motion)
    batch, flags = a.map_batch(motion.q, motion.time, dt0)
    target = np.empty(5)
    for i in range(len(motion)):
        dt = dt0 if i == 0 else motion.time[i] - motion.time[i - 1]
        f = b.update_into(motion.q[i], dt, target)
        assert f == flags[i]
        assert np.array_equal(target, batch[i])  # bit for bit
    # update() returns the same target as update_into().
    c, _ = mapped_like_cli(motion)
    t, _, f = c.update(motion.q[0], dt0)
    assert np.array_equal(t, batch[0]) and f == flags[0]


def test_map_batch_writes_into_out_without_copy():
    motion = teleomap.load_motion("kite")
    mapper, dt0 = mapped_like_cli(motion)
    out = np.full((len(motion), 5), np.nan)
    target, flags = mapper.map_batch(motion.q, motion.time, dt0, out=out)
    assert target is out and np.shares_memory(target, out)
    assert np.isfinite(out).all()
    assert flags.dtype == np.uint32 and flags.shape == (len(motion),)
    with pytest.raises(teleomap.InputError, match="out must be"):
        mapper.map_batch(motion.q, motion.time, dt0, out=np.empty((len(motion), 4)))
    with pytest.raises(teleomap.InputError, match="out must be"):
        mapper.map_batch(motion.q, motion.time, dt0, out=np.empty((5, len(motion))).T)


def test_clutch_holds_the_target():
    motion = teleomap.load_motion("wrist_wrestling")
    mapper, dt0 = mapped_like_cli(motion)
    mapper.map_batch(motion.q[:50], motion.time[:50], dt0)
    held, _, _ = mapper.update(motion.q[50], dt0)
    mapper.clutch()
    for i in range(51, 120):
        t, _, f = mapper.update(motion.q[i], dt0)
        assert np.array_equal(t, held) and f & teleomap.MapFlag.CLUTCHED
    mapper.release()
    _, _, f = mapper.update(motion.q[120], dt0)
    assert not f & teleomap.MapFlag.CLUTCHED


def cli_error(*args):
    out = cli(*args)
    assert out.returncode == 2, (out.returncode, out.stderr)
    prefix = "teleomap: error: "
    assert out.stderr.startswith(prefix), out.stderr
    return out.stderr[len(prefix):].strip()


def test_errors_carry_the_cli_messages(tmp_path):
    with pytest.raises(teleomap.InputError) as e:
        teleomap.load_motion("no_such_motion")
    assert str(e.value) == cli_error("motion", "no_such_motion")
    assert isinstance(e.value, ValueError)

    bad_urdf = tmp_path / "bad.urdf"
    bad_urdf.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'>")
    with pytest.raises(teleomap.InputError) as e:
        teleomap.load_robot(str(bad_urdf))
    assert str(bad_urdf) in str(e.value)
    assert str(e.value) == cli_error("fk", str(bad_urdf))

    bad_csv = tmp_path / "bad.csv"
    bad_csv.write_text("time_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,q7_rad\n"
                       "0,0,0,0,0,0,0,0\n0.01,0,0,zero,0,0,0,0\n")
    with pytest.raises(teleomap.InputError) as e:
        teleomap.load_motion(str(bad_csv))
    assert str(bad_csv) in str(e.value)
    assert str(e.value) == cli_error("motion", str(bad_csv))

    slave = teleomap.load_robot("lingxi5")
    bad_table = tmp_path / "bad.yaml"
    bad_table.write_text("name: bad\nmaster_joints: [q1]\nslave_joints: [no_such_joint]\nrows: []\n")
    with pytest.raises(teleomap.InputError) as e:
        teleomap.load_table(str(bad_table), slave)
    assert str(bad_table) in str(e.value)

    with pytest.raises(teleomap.InputError, match="expected 5 values, got 3"):
        slave.fk(np.zeros(3))
    with pytest.raises(teleomap.InputError, match=r"shape \(N, 7\)"):
        mapper, dt0 = mapped_like_cli(teleomap.load_motion("kite"))
        mapper.map_batch(np.zeros((4, 6)), np.arange(4.0), dt0)


def test_installed_data_dir_is_the_one_in_use():
    assert os.path.isdir(os.path.join(teleomap.data_dir(), "robots"))


def test_update_into_takes_float64_arrays_in_place_only():
    motion = teleomap.load_motion("kite")
    mapper, dt0 = mapped_like_cli(motion)
    out = np.empty(5)
    with pytest.raises(teleomap.InputError, match="float64"):
        mapper.update_into(motion.q[0].astype(np.float32), dt0, out)
    with pytest.raises(teleomap.InputError, match="C-contiguous"):
        mapper.update_into(motion.q[:, 0], dt0, out)  # a strided column of the (N, 7) array
    readonly = np.empty(5)
    readonly.flags.writeable = False
    with pytest.raises(teleomap.InputError, match="writeable"):
        mapper.update_into(motion.q[0], dt0, readonly)
    with pytest.raises(teleomap.InputError, match="expected 5 values, got 4"):
        mapper.update_into(motion.q[0], dt0, np.empty(4))
    with pytest.raises(teleomap.InputError, match="expected 7 values, got 6"):
        mapper.update_into(motion.q[0][:6], dt0, out)
