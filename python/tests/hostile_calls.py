"""Hostile arguments for every public function and method of the teleomap module (issue 22:
`write_report([None], dir)` crashed the interpreter, `Mapper.update(None, .01)` raised
RuntimeError, `SimRun.write('file/sub')` a raw filesystem error).

Run as a script, it executes every case in this one process and prints one JSON line per case
(its id before it runs, so that a crash names the case that caused it); test_bad_input.py runs it
in a child interpreter and judges the lines.

A case is (id, code, names): `code` is evaluated with the fixtures below in scope; it must raise
teleomap.InputError or TypeError, and the message must contain one of `names` (the argument's
name, or the value it was given: a path, a key). With names None the call may also return (the
value is allowed, e.g. encode_angles of a NaN, which tests serve's not_finite rejection), but it
must not crash or raise anything else.
"""
import json
import math
import os
import sys
import tempfile

import numpy as np

NAN = float("nan")
INF = float("inf")
NOT_UTF8 = b"caf\xe9"           # bytes where a str belongs: pybind11 passes them on as they are
SURROGATE = "caf\udce9"         # a str that is not valid Unicode text (os.fsdecode of latin-1)
MISSING = "/nonexistent/teleomap/x"


def cases(tmp):
    """The cases; `tmp` is a scratch folder with a plain file `a_file` in it."""
    a_file = os.path.join(tmp, "a_file")
    under_file = os.path.join(a_file, "sub")
    c = []

    def add(id_, code, *names):
        c.append((id_, code, list(names)))

    def may_return(id_, code):
        c.append((id_, code, None))

    # ---- models
    for bad, why in [("None", "none"), ("3", "int"), ("NOT_UTF8 + b'.urdf'", "not_utf8"), ("SURROGATE", "surrogate"),
                     ("MISSING", "missing"), ("''", "empty")]:
        add(f"load_robot.name_or_path.{why}", f"tm.load_robot({bad})", "name_or_path", MISSING, "caf\\xe9", "empty name")
    add("load_robot.base_link.none", "tm.load_robot('lingxi5', base_link=None)", "base_link")
    add("load_robot.base_link.unknown", "tm.load_robot('lingxi5', base_link='nope')", "nope")
    add("load_robot.tip_link.unknown", "tm.load_robot('lingxi5', tip_link='nope')", "nope")
    add("load_robot.tip_link.not_utf8", "tm.load_robot('lingxi5', tip_link=NOT_UTF8)", "caf", "tip")
    for bad in ["NAN", "INF", "-1.0", "0.0", "'x'", "None"]:
        add(f"load_robot.length_scale.{bad}", f"tm.load_robot('lingxi5', length_scale={bad})", "length_scale", "scale")
    for bad in ["NAN", "INF", "0.5", "'x'", "None"]:
        add(f"load_human_arm.stature.{bad}", f"tm.load_human_arm(stature={bad})", "stature")
    add("load_human_arm.urdf.missing", "tm.load_human_arm(urdf=MISSING)", MISSING)
    add("load_human_arm.urdf.none", "tm.load_human_arm(urdf=None)", "urdf")
    for bad, why in [("None", "none"), ("np.zeros(3)", "short"), ("np.zeros((2, 5))", "2d"), ("'abc'", "str"),
                     ("[NAN] * 5", "nan"), ("np.full(5, INF)", "inf"), ("[[0] * 5]", "nested")]:
        add(f"Model.fk.q.{why}", f"slave.fk({bad})", "q")
        add(f"Model.jacobians.q.{why}", f"slave.jacobians({bad})", "q")
    add("Model.link_index.name.none", "slave.link_index(None)", "name")
    add("Model.link_index.name.surrogate", "slave.link_index(SURROGATE)", "name")

    # ---- motions
    for bad, why in [("None", "none"), ("MISSING", "missing"), ("NOT_UTF8 + b'.csv'", "not_utf8"),
                     ("SURROGATE", "surrogate"), ("a_file", "not_a_motion"), ("12", "int")]:
        add(f"load_motion.name_or_path.{why}", f"tm.load_motion({bad})", "name_or_path", MISSING, "caf\\xe9", "a_file")
    for key, bad in [("rate", "NAN"), ("rate", "-1.0"), ("rate", "INF"), ("rate", "'fast'"), ("stature", "NAN"),
                     ("stature", "3.0"), ("units", "'parsec'"), ("units", "NOT_UTF8"), ("up_axis", "'w'"),
                     ("calibration_frame", "-5"), ("calibration_frame", "NAN"), ("calibration_pose", "MISSING"),
                     ("torso_reference", "'hips'"), ("calibration_file", "MISSING"), ("joints", "['a', 'b']"),
                     ("joints", "[None] * 4"), ("left_arm", "'yes'"), ("degrees", "None")]:
        add(f"load_motion.{key}.{bad}", f"tm.load_motion(cmu_bvh, {key}={bad})", key, key.replace("_", " "),
            key.replace("_", "-"), "parsec", "caf", "'w'", "hips", MISSING, "joint")

    # ---- tables, habitual workspaces, synthesis
    add("load_table.name_or_path.missing", "tm.load_table(MISSING, slave)", MISSING)
    add("load_table.name_or_path.not_utf8", "tm.load_table(NOT_UTF8, slave)", "caf")
    add("load_table.slave.none", "tm.load_table('lingxi5_table1', None)", "slave")
    add("load_table.slave.str", "tm.load_table('lingxi5_table1', 'lingxi5')", "slave")
    for bad, why, names in [("'name: [a\\n'", "malformed", ["t.yaml"]),
                            ("'name: t\\nname: u\\nrows: [{master: 1, slave: 1, k: 1}]\\n'", "duplicate", ["t.yaml:2"]),
                            ("b'name: caf\\xe9\\nrows: [{master: 1, slave: 1, k: 1}]\\n'", "not_utf8", ["t.yaml:1"]),
                            ("'rows: [{master: 1, slave: 1, k: .nan}]\\n'", "nan", ["t.yaml:1"]),
                            ("None", "none", ["yaml"])]:
        add(f"load_table_from_string.yaml.{why}", f"tm.load_table_from_string({bad}, 't.yaml', slave)", *names)
    add("load_table_from_string.source_name.none", "tm.load_table_from_string('rows: []', None, slave)", "source_name")
    add("load_habitual.name_or_path.missing", "tm.load_habitual(MISSING)", MISSING)
    add("load_habitual.master.str", "tm.load_habitual('lingxi5_habitual', master='x')", "master")
    for key, bad in [("robot", "MISSING"), ("robot", "None"), ("samples", "-1"), ("samples", "0"), ("segments", "0"),
                     ("scale", "NAN"), ("margin", "NAN"), ("margin", "-1.0"), ("min_contribution", "NAN"),
                     ("natural_share", "2.0"), ("natural_share", "NAN"), ("seed", "-1"), ("tip", "'nope'"),
                     ("habitual", "MISSING"), ("probe_paths", "[np.zeros((3, 6))]"), ("probe_paths", "[np.full((2, 7), NAN)]"),
                     ("probe_paths", "None"), ("keep_samples", "'x'")]:
        small = "" if key == "samples" else ", samples=50"
        add(f"synthesize_table.{key}.{bad}", f"tm.synthesize_table('lingxi5'{small}, {key}={bad})", key,
            key.replace("_", " "), MISSING, "nope", "probe")

    # ---- the mapper
    for key, bad in [("velocity_fraction", "NAN"), ("velocity_fraction", "0.0"), ("velocity_fraction", "2.0"),
                     ("engage_fraction", "NAN"), ("engage_fraction", "-1.0"), ("max_dt", "NAN"), ("max_dt", "0.0"),
                     ("position_margin", "NAN"), ("position_margin", "-0.1"), ("catchup_time", "NAN"), ("catchup_lag", "0.0"), ("catchup_lag", "NAN"),
                     ("engage_time", "-1.0"), ("limiter", "'x'"), ("beyond_habitual", "'x'"), ("habitual", "'x'"),
                     ("clamp_to_habitual", "'x'")]:
        add(f"Mapper.{key}.{bad}", f"tm.Mapper(table, human, slave, {key}={bad})", key, key.replace("_", " "))
    add("Mapper.tool_link.unknown", "tm.Mapper(table, human, slave, tool_link='nope')", "tool_link", "nope")
    add("Mapper.tool_link.none", "tm.Mapper(table, human, slave, tool_link=None)", "tool_link")
    add("Mapper.table.none", "tm.Mapper(None, human, slave)", "table")
    add("Mapper.master.slave_swapped", "tm.Mapper(table, slave, human)", "master", "slave", "joint")
    for bad, why in [("None", "none"), ("np.zeros(3)", "short"), ("'abc'", "str"), ("np.full(5, NAN)", "nan"),
                     ("np.zeros((5, 2))", "2d")]:
        add(f"Mapper.engage.q_slave.{why}", f"mapper.engage({bad})", "q_slave", "slave")
    for bad, why in [("None", "none"), ("np.zeros(3)", "short"), ("'abc'", "str"), ("[None] * 7", "nones"),
                     ("np.zeros((7, 2))", "2d"), ("object()", "object"), ("np.zeros(7, dtype=np.float32)[:3]", "f32short")]:
        add(f"Mapper.update.q_human.{why}", f"mapper.update({bad}, 0.01)", "q_human", "master")
    for bad in ["NAN", "-0.01", "INF", "None", "'x'"]:
        add(f"Mapper.update.dt.{bad}", f"mapper.update(np.zeros(7), {bad})", "dt")
        add(f"Mapper.update_into.dt.{bad}", f"mapper.update_into(np.zeros(7), {bad}, np.zeros(5))", "dt")
        add(f"Mapper.map_batch.dt0.{bad}", f"mapper.map_batch(np.zeros((2, 7)), np.arange(2.0), {bad})", "dt0")
    for bad, why in [("None", "none"), ("[0.0] * 7", "list"), ("np.zeros(7, dtype=np.float32)", "f32"), ("np.zeros(6)", "short")]:
        add(f"Mapper.update_into.q_human.{why}", f"mapper.update_into({bad}, 0.01, np.zeros(5))", "q_human")
    for bad, why in [("None", "none"), ("np.zeros(4)", "short"), ("np.zeros(5)[::2]", "strided"), ("np.zeros(5, dtype=int)", "int")]:
        add(f"Mapper.update_into.out.{why}", f"mapper.update_into(np.zeros(7), 0.01, {bad})", "out")
    for bad, why in [("None", "none"), ("np.zeros((2, 6))", "shape"), ("np.zeros(7)", "1d"), ("'abc'", "str")]:
        add(f"Mapper.map_batch.q.{why}", f"mapper.map_batch({bad}, np.arange(2.0), 0.01)", "q")
    for bad, why in [("None", "none"), ("np.arange(3.0)", "length"), ("np.array([0.0, NAN])", "nan"),
                     ("np.array([1.0, 0.0])", "decreasing")]:
        add(f"Mapper.map_batch.time.{why}", f"mapper.map_batch(np.zeros((2, 7)), {bad}, 0.01)", "time")
    for bad, why in [("np.zeros((2, 4))", "shape"), ("np.zeros((2, 5), dtype=np.float32)", "f32"), ("'x'", "str")]:
        add(f"Mapper.map_batch.out.{why}", f"mapper.map_batch(np.zeros((2, 7)), np.arange(2.0), 0.01, {bad})", "out")

    # ---- safety
    for bad, why, names in [("'kappa: [1'", "malformed", ["safety"]), ("'kappa: 4\\nkappa: 8\\n'", "duplicate", ["safety:2"]),
                            ("b'kappa: 4 # caf\\xe9\\n'", "not_utf8", ["safety:1"]), ("'kappa: .nan\\n'", "nan", ["kappa"]),
                            ("'kapa: 4\\n'", "unknown", ["kapa"]), ("None", "none", ["safety_yaml"]),
                            ("'- 1\\n'", "list", ["safety"])]:
        add(f"SensorRig.safety_yaml.{why}", f"tm.SensorRig(slave, {bad})", *names)
        add(f"ProximitySimulator.safety_yaml.{why}", f"tm.ProximitySimulator(rig, {bad})", *names)
        add(f"SafetyFilter.safety_yaml.{why}", f"tm.SafetyFilter(rig, {bad})", *names)
    add("SensorRig.model.none", "tm.SensorRig(None)", "model")
    add("ProximitySimulator.rig.none", "tm.ProximitySimulator(None)", "rig")
    add("SafetyFilter.rig.model", "tm.SafetyFilter(slave)", "rig")
    add("load_scene.name_or_path.missing", "tm.load_scene(MISSING)", MISSING)
    add("load_scene.name_or_path.not_utf8", "tm.load_scene(NOT_UTF8)", "caf")
    add("load_scene.name_or_path.none", "tm.load_scene(None)", "name_or_path")
    for bad, why in [("None", "none"), ("np.zeros(3)", "short"), ("np.full(5, NAN)", "nan")]:
        add(f"ProximitySimulator.read.q.{why}", f"prox.read({bad}, scene)", "q")
        add(f"SafetyFilter.reset.q.{why}", f"flt.reset({bad})", "q")
        add(f"SafetyFilter.update.previous_command.{why}", f"flt.update({bad}, np.zeros(5), dist, 0.01)", "previous_command")
        add(f"SafetyFilter.update.target.{why}", f"flt.update(np.zeros(5), {bad}, dist, 0.01)", "target")
    add("ProximitySimulator.read.scene.none", "prox.read(np.zeros(5), None)", "scene")
    for bad in ["NAN", "INF", "None"]:
        add(f"ProximitySimulator.read.t.{bad}", f"prox.read(np.zeros(5), scene, {bad})", "t")
    for bad in ["NAN", "-0.01", "0.0", "INF", "None"]:
        add(f"SafetyFilter.update.dt.{bad}", f"flt.update(np.zeros(5), np.zeros(5), dist, {bad})", "dt")
    for bad, why in [("None", "none"), ("np.zeros(3)", "short"), ("'abc'", "str")]:
        add(f"SafetyFilter.update.distance.{why}", f"flt.update(np.zeros(5), np.zeros(5), {bad}, 0.01)", "distance")
    for bad, why in [("np.ones(3, dtype=bool)", "short"), ("'abc'", "str")]:
        add(f"SafetyFilter.update.valid.{why}", f"flt.update(np.zeros(5), np.zeros(5), dist, 0.01, {bad})", "valid")

    # ---- sim
    for bad, why in [("MISSING", "missing"), ("None", "none"), ("NOT_UTF8", "not_utf8"), ("a_file", "not_yaml")]:
        add(f"run_scenario.name_or_path.{why}", f"tm.run_scenario({bad})", "name_or_path", MISSING, "caf", "a_file")
    add("run_scenario.name_or_path.duplicate", f"tm.run_scenario({os.path.join(tmp, 'dup.yaml')!r})", "dup.yaml:3")
    add("run_scenario.name_or_path.latin1", f"tm.run_scenario({os.path.join(tmp, 'latin1.yaml')!r})", "latin1.yaml:2")
    # (An existing file as the report's folder belongs to the output writer's own tests.)
    for bad, why in [(repr(under_file), "under_a_file"), ("None", "none"), ("''", "empty"),
                     ("'/proc/teleomap_x'", "unwritable")]:
        add(f"SimRun.write.dir.{why}", f"run.write({bad})", "dir", a_file, "''", "/proc")
        add(f"write_report.dir.{why}", f"tm.write_report([run], {bad})", "dir", a_file, "''", "/proc")
    add("SimRun.write.dir.a_file", "run.write(a_file)", "dir", a_file)
    for bad, why in [("[None]", "none_item"), ("None", "none"), ("[run, None]", "second_none"), ("[1]", "int_item"),
                     ("[]", "empty"), ("run", "not_a_list")]:
        add(f"write_report.runs.{why}", f"tm.write_report({bad}, os.path.join(tmp, 'r_{why}'))", "runs")
    add("write_report.title.none", "tm.write_report([run], os.path.join(tmp, 'r_t'), title=None)", "title")
    add("write_report.title.not_utf8", "tm.write_report([run], os.path.join(tmp, 'r_t8'), title=NOT_UTF8)", "title")

    # ---- runtime
    # A NaN angle or time is representable on the wire: encode_angles makes such datagrams to test
    # serve's `not_finite` rejection (test_bad_datagrams_name_the_reason).
    may_return("encode_angles.t.NAN", "tm.encode_angles(1, NAN, [0.0] * 7)")
    may_return("encode_angles.q.NAN", "tm.encode_angles(1, 0.0, [NAN] * 7)")
    # A folder named by non-UTF-8 bytes is a valid Linux path.
    may_return("SimRun.write.dir.not_utf8", "run.write(os.path.join(tmp.encode(), NOT_UTF8))")
    for key, bad in [("seq", "-1"), ("seq", "None"), ("seq", "2**64"), ("t", "None"), ("q", "[]"),
                     ("q", "[0.0] * 17"), ("q", "None"), ("q", "'abc'"), ("binary", "'x'")]:
        args = {"seq": "1", "t": "0.0", "q": "[0.0] * 7", "binary": "True"}
        args[key] = bad
        add(f"encode_angles.{key}.{bad}", "tm.encode_angles(" + ", ".join(f"{k}={v}" for k, v in args.items()) + ")",
            key, "angles")
    for bad, why in [("None", "none"), ("'abc'", "str"), ("b''", "empty"), ("b'{'", "brace"), ("b'\\xff' * 2000", "long")]:
        add(f"decode_input.datagram.{why}", f"tm.decode_input({bad})", "datagram", "decode_input")
    for bad, why in [("MISSING", "missing"), ("a_file", "short"), ("tmp", "folder"), ("'/dev/null'", "dev_null"), ("None", "none")]:
        add(f"load_auth_key.path.{why}", f"tm.load_auth_key({bad})", "path", MISSING, a_file, tmp, "/dev/null", "key")
    for bad, why in [("b'x' * 31", "short"), ("'x' * 32", "str"), ("3", "int")]:
        add(f"SessionClient.key.{why}", f"tm.SessionClient({bad})", "key")
        add(f"CommandReceiver.key.{why}", f"tm.CommandReceiver({bad})", "key")
        add(f"Authenticator.key.{why}", f"tm.Authenticator({bad})", "key")
    add("Authenticator.key.none", "tm.Authenticator(None)", "key")
    for bad in ["NAN", "-1.0", "'x'"]:
        add(f"CommandReceiver.max_age.{bad}", f"tm.CommandReceiver(None, {bad})", "max_age")
        add(f"CommandReceiver.accept.now.{bad}", f"receiver.accept(b'{{}}', {bad})", "now")
    for bad, why in [("None", "none"), ("'abc'", "str"), ("3", "int")]:
        add(f"SessionClient.accept_welcome.datagram.{why}", f"client.accept_welcome({bad})", "datagram")
        add(f"SessionClient.seal.payload.{why}", f"client.seal({bad})", "payload")
        add(f"SessionClient.open.datagram.{why}", f"client.open({bad})", "datagram")
        add(f"CommandReceiver.accept.datagram.{why}", f"receiver.accept({bad})", "datagram")
        add(f"Authenticator.sign.payload.{why}", f"auth.sign({bad})", "payload")
        add(f"Authenticator.verify.datagram.{why}", f"auth.verify({bad})", "datagram")
    add("SessionClient.seal.payload.long", "client.seal(b'x' * 5000)", "payload")
    add("Authenticator.sign.payload.long", "auth.sign(b'x' * 2000)", "payload")
    for bad in ["None", "'dancing'", "NOT_UTF8"]:
        add(f"CommandReceiver.count.verdict.{bad}", f"receiver.count({bad})", "verdict")
    return c


def main():
    import teleomap as tm

    tmp = tempfile.mkdtemp(prefix="teleomap_hostile_")
    with open(os.path.join(tmp, "a_file"), "w") as f:
        f.write("not a folder, not a motion\n")
    with open(os.path.join(tmp, "dup.yaml"), "w") as f:
        f.write("motion: still\nduration: 0.2\nduration: 0.3\n")
    with open(os.path.join(tmp, "latin1.yaml"), "wb") as f:
        f.write(b"motion: still\ndescription: caf\xe9\n")
    slave = tm.load_robot("lingxi5")
    human = tm.load_human_arm()
    table = tm.load_table("lingxi5_table1", slave)
    mapper = tm.Mapper(table, human, slave)
    rig = tm.SensorRig(slave)
    prox = tm.ProximitySimulator(rig)
    flt = tm.SafetyFilter(rig)
    scene = tm.load_scene("fig8b_wall")
    dist = np.full(rig.num_sensors, INF)
    run = tm.run_scenario(os.path.join(os.path.dirname(os.path.abspath(__file__)), "still_short.yaml"))
    client = tm.SessionClient(None)
    receiver = tm.CommandReceiver(None)
    auth = tm.Authenticator(b"k" * 32)
    cmu_bvh = os.path.join(tm.data_dir(), "mocap", "cmu_141_16_wave_hello.bvh")
    scope = dict(globals(), tm=tm, cmu_bvh=cmu_bvh, slave=slave, human=human, table=table, mapper=mapper, rig=rig, prox=prox,
                 flt=flt, scene=scene, dist=dist, run=run, client=client, receiver=receiver, auth=auth, tmp=tmp,
                 a_file=os.path.join(tmp, "a_file"), np=np, os=os)
    only = set(sys.argv[1:])
    for id_, code, names in cases(tmp):
        if only and id_ not in only:
            continue
        print(json.dumps({"id": id_, "started": True}), flush=True)
        result = {"id": id_, "code": code, "names": names}
        try:
            eval(code, scope)
            result["outcome"] = "returned"
        except BaseException as e:  # noqa: B902 - every kind is judged by the test
            result["outcome"] = type(e).__module__ + "." + type(e).__qualname__
            msg = str(e)
            result["message"] = msg
            result["is_input_error"] = isinstance(e, tm.InputError)
            result["is_type_error"] = isinstance(e, TypeError) and not isinstance(e, tm.InputError)
        print(json.dumps(result), flush=True)


if __name__ == "__main__":
    main()
