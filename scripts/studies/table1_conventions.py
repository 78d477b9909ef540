#!/usr/bin/env python3
# Usage: python3 scripts/studies/table1_conventions.py  (after the build; about 3 minutes)
# Does any reading of the Lingxi's zero pose and joint signs make the paper's Table 1 follow the
# operator? Table 1's 11 rows exactly; the slave's free conventions varied: sign of each pitch
# joint (shoulder, elbow, wrist), zero offsets of shoulder and elbow. Metric: mapped direction
# cosine (teleomap map ... metrics.json) on the paper's motions.
import itertools, json, subprocess, os, math, sys
rows = [
 (1,2,1,0,0,'elbow_above_shoulder',None),(1,3,-2,0,0,'elbow_below_shoulder',None),(2,1,1,0,0,None,None),
 (3,1,-0.9,0,0,None,'[0, pi/4]'),(3,2,-0.374,1,0,None,'[0, pi/4]'),(3,1,-0.374,-0.707,0.785,None,'[pi/4, pi/2]'),
 (3,2,-0.9,0.707,0.785,None,'[pi/4, pi/2]'),(4,3,1,0,0,None,None),(5,5,1,0,0,None,None),(6,4,2,0,0,None,None),(7,1,0.127,0,0,None,None)]
names = {1:'base_yaw',2:'shoulder_pitch',3:'elbow_pitch',4:'wrist_pitch',5:'wrist_roll'}
cli = os.environ.get('TELEOMAP', os.path.join(os.path.dirname(__file__), '../../build/apps/teleomap'))
res = []
offs = [-math.pi/2, -math.pi/4, 0.0, math.pi/4, math.pi/2]
for s2, s3, s4, o2, o3 in itertools.product([1,-1],[1,-1],[1,-1], offs, offs):
    sign = {1:1, 2:s2, 3:s3, 4:s4, 5:1}
    off = {2:o2, 3:o3}
    y = ['name: study', 'slave_offset: {' + ', '.join(f'{names[i]}: {v}' for i, v in off.items()) + '}', 'rows:']
    for (m,sl,k,d,q0,cond,rng) in rows:
        k2, d2 = k*sign[sl], d*sign[sl]
        e = f'  - {{master: {m}, slave: {sl}, k: {k2}, d: {d2}, q0: {q0}'
        if cond: e += f', condition: {cond}'
        if rng: e += f', range: {rng}'
        y.append(e + '}')
    path = '/tmp/teleomap_study_t.yaml'
    open(path,'w').write('\n'.join(y)+'\n')
    out = {}
    for mo in ['wrist_wrestling','lucky_cat','kite']:
        subprocess.run([cli,'map',mo,'--table',path,'--out','/tmp/teleomap_study_o','--quiet','--repeat','1'],check=True,capture_output=True)
        j = json.load(open('/tmp/teleomap_study_o/metrics.json'))
        out[mo] = (j['metrics']['mapped']['direction_cosine'], j['metrics']['mapped']['intuitive_distance'])
    res.append(((s2,s3,s4,o2,o3), out))
res.sort(key=lambda r: -min(v[0] for v in r[1].values()))
for conv, out in res[:8]:
    print(conv, {k:(round(v[0],3), round(v[1],3)) for k,v in out.items()})
lit = [r for r in res if r[0]==(1,1,1,0.0,0.0)][0]; print('literal', lit[1])
doc = [r for r in res if r[0]==(1,1,1,0.0,-math.pi/2)][0]; print('elbow zero -pi/2 (lingxi5_table1)', doc[1])
print('combinations', len(res), 'with kite cosine >= 0.8:', sum(1 for r in res if r[1]['kite'][0] >= 0.8),
      'with all three >= 0.8:', sum(1 for r in res if min(v[0] for v in r[1].values()) >= 0.8))
