"""Single-frame jumps of the mapped target on the development recordings (issue 21): frames where
some slave joint of the mapped target moves faster than --mapped-speed, and frames where some of
the operator's angles move faster than --input-speed (the shoulder's decomposition changing
branch), per shipped arm, on a part of the split of heldout_recordings.py.

  python3 scripts/studies/target_jumps.py [--part tuning|heldout] [--tool-goal-iterations N]

Needs the Python module built (build/python) and ../shared/mocap; missing clips are skipped.
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "build", "python"))
sys.path.insert(0, HERE)

import heldout_recordings as split  # noqa: E402
import teleomap as t  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--part", choices=["tuning", "heldout"], default="tuning")
    ap.add_argument("--tool-goal-iterations", type=int, default=2)
    ap.add_argument("--mapped-speed", type=float, default=30.0, help="[rad/s] a faster mapped joint is a jump")
    ap.add_argument("--input-speed", type=float, default=50.0, help="[rad/s] a faster operator angle is a jump")
    a = ap.parse_args()
    human = t.load_human_arm()
    for robot in ["lingxi5", "ur5", "jaco2"]:
        slave = t.load_robot(robot)
        table = t.load_table(robot + "_synth", slave)
        habitual = t.load_habitual(robot + "_habitual")
        mapped_jumps = input_jumps = frames = 0
        for clip, left in split.SPLIT[a.part]:
            path = os.path.join(split.SHARED, clip)
            if not os.path.exists(path):
                print(f"skipped (missing): {path}", file=sys.stderr)
                continue
            motion = t.load_motion(path, left_arm=left)
            q = np.asarray(motion.q)
            dt = 1.0 / motion.rate
            mapper = t.Mapper(table, human, slave, habitual, tool_goal_iterations=a.tool_goal_iterations)
            mapper.engage(np.asarray(mapper.update(q[0], dt)[1]))
            previous = None
            for k in range(len(q)):
                mapped = np.asarray(mapper.update(q[k], dt)[1]).copy()
                if previous is not None:
                    mapped_jumps += np.max(np.abs(mapped - previous)) > a.mapped_speed * dt
                    input_jumps += np.max(np.abs(q[k] - q[k - 1])) > a.input_speed * dt
                previous = mapped
                frames += 1
        print(f"{robot:8s} mapped target faster than {a.mapped_speed:g} rad/s: {mapped_jumps} frames; "
              f"operator's angles faster than {a.input_speed:g} rad/s: {input_jumps}; of {frames}")


if __name__ == "__main__":
    main()
