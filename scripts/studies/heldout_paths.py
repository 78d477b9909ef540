#!/usr/bin/env python3
# Held-out operator paths for choosing synthesis settings without the shipped motions
# (docs/mapping.md, "Choosing the synthesis settings"). Random smooth paths in the operator's
# habitual workspace: a centre drawn as synthesize draws its samples (normal around the middle
# of each range, sd = range / 4, inside the range), about half the joints moving, each as two
# sines of 0.3-1.2 Hz; half the paths small (amplitudes 3-10 % of the range, like the arm swing
# of walking), half large (3-30 %). Each table is run with `teleomap map` on every path and
# scored by what the operator feels (direction cosine, reversed windows, intuitive distance of
# the mapped target path); a pair of tables is compared path by path (mean difference and its
# standard error).
#
# Usage (after the build):
#   heldout_paths.py ROBOT TABLE [TABLE...] [--paths N] [--seed S]
# The first table is the reference of the paired comparisons.
import argparse, concurrent.futures as cf, json, math, os, re, statistics as st, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
cli = os.environ.get('TELEOMAP', os.path.join(here, '../../build/apps/teleomap'))
habitual = os.path.join(here, '../../data/tables/operator_habitual.yaml')
names = ['shoulder_pitch', 'shoulder_yaw', 'upper_arm_roll', 'elbow_pitch', 'forearm_roll', 'wrist_pitch', 'wrist_yaw']


def ranges():
    text = open(habitual).read()
    out = []
    for n in names:
        m = re.search(n + r':\s*\{range:\s*\[([^,]+),([^\]]+)\]', text)
        out.append(tuple(float(eval(v.replace('pi', repr(math.pi)), {})) for v in m.groups()))
    return out


def write_paths(folder, count, seed, rate=60, duration=5.0):
    import random
    rng, rs, files = random.Random(seed), ranges(), []
    for p in range(count):
        centre = []
        for lo, hi in rs:
            while True:
                v = rng.gauss((lo + hi) / 2, (hi - lo) / 4)
                if lo <= v <= hi:
                    break
            centre.append(v)
        moving = [rng.random() < 0.5 for _ in names]
        if not any(moving):
            moving[rng.randrange(len(names))] = True
        top = 0.3 if rng.random() < 0.5 else 0.1
        sines = [[((hi - lo) * rng.uniform(0.03, top), rng.uniform(0.3, 1.2), rng.uniform(0, 2 * math.pi)) for _ in range(2)]
                 if moving[j] else [] for j, (lo, hi) in enumerate(rs)]
        path = os.path.join(folder, f'path_{p:04d}.csv')
        with open(path, 'w') as f:
            f.write(f'# teleomap motion v1\n# name: heldout_{p}\ntime_s,' + ','.join(f'q{i + 1}_rad' for i in range(7)) + '\n')
            for k in range(int(rate * duration)):
                t = k / rate
                q = [min(hi, max(lo, centre[j] + sum(a * math.sin(2 * math.pi * fr * t + ph) for a, fr, ph in sines[j])))
                     for j, (lo, hi) in enumerate(rs)]
                f.write(f'{t:.6f},' + ','.join(f'{v:.9f}' for v in q) + '\n')
        files.append(path)
    return files


def score(robot, table, paths, work):
    def one(i_path):
        i, path = i_path
        out = os.path.join(work, f'{abs(hash(table))}_{i}')
        run = subprocess.run([cli, 'map', path, '--robot', robot, '--table', table, '--out', out, '--quiet', '--repeat', '1'],
                             capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f'teleomap map {path} --robot {robot} --table {table}: exit {run.returncode}: {run.stderr.strip()}')
        m = json.load(open(os.path.join(out, 'metrics.json')))['metrics']['mapped']
        return m['direction_cosine'], m['reversed_share'], m['intuitive_distance']
    with cf.ThreadPoolExecutor(os.cpu_count() or 2) as ex:
        return list(ex.map(one, enumerate(paths)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('robot')
    ap.add_argument('tables', nargs='+')
    ap.add_argument('--paths', type=int, default=300)
    ap.add_argument('--seed', type=int, default=2025)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as work:
        paths = write_paths(work, a.paths, a.seed)
        results = []
        for i, table in enumerate(a.tables):
            r = score(a.robot, table, paths, work)
            results.append(r)
            ok = [x for x in r if None not in x]
            meet = sum(1 for c, rv, d in ok if c >= 0.8 and rv <= 0.05 and d <= 0.35)
            line = (f'{table}: {len(ok)} paths, cosine {st.mean(x[0] for x in ok):.3f}, reversed {100 * st.mean(x[1] for x in ok):.1f} %, '
                    f'intuitive mean {st.mean(x[2] for x in ok):.3f} median {st.median(x[2] for x in ok):.3f}, meet {meet}')
            if i > 0:
                d = [x[2] - y[2] for x, y in zip(r, results[0]) if x[2] is not None and y[2] is not None]
                line += f'; intuitive vs {a.tables[0]}: {st.mean(d):+.4f} +- {st.stdev(d) / math.sqrt(len(d)):.4f} (se)'
            print(line, flush=True)


if __name__ == '__main__':
    sys.exit(main())
