#!/usr/bin/env python3
# Writes data/robots/jaco2.urdf from Kinova's classic DH table (JACO2 6 DOF, curved wrist).
import math
D1,D2,D3,D4,D5,D6,e2=0.2755,0.4100,0.2073,0.0741,0.0741,0.1600,0.0098
aa=math.pi/6; sa=math.sin(aa); s2a=math.sin(2*aa)
d4b=D3+sa/s2a*D4; d5b=sa/s2a*D4+sa/s2a*D5; d6b=sa/s2a*D5+D6
# classic DH rows: alpha, a, d ; theta_DH = sign*q + offset
rows=[(math.pi/2,0,D1,-1,0.0),(math.pi,D2,0,1,-math.pi/2),(math.pi/2,0,-e2,1,math.pi/2),
      (2*aa,0,-d4b,1,0.0),(2*aa,0,-d5b,1,-math.pi),(math.pi,0,-d6b,1,math.pi/2)]
lim=[(-2*math.pi,2*math.pi),(0.820,5.463),(0.332,5.952),(-2*math.pi,2*math.pi),(-2*math.pi,2*math.pi),(-2*math.pi,2*math.pi)]
vel=[0.628,0.628,0.628,0.837,0.837,0.837]
eff=[40,80,40,20,20,20]
# collision cylinders in the child link of joint i (link_i), along the segment to the next origin
def fmt(x): return f"{x:.15g}" if abs(x)>1e-12 else "0"
out=[]
out.append('<?xml version="1.0"?>')
out.append('''<!--
  Kinova JACO2 6-DOF (curved wrist, j2n6s300 class), a wheelchair-mounted assistive arm, written
  from Kinova's published classic DH table (JACO2 6 DOF advanced specification guide):
    D1 = 0.2755, D2 = 0.4100, D3 = 0.2073, D4 = D5 = 0.0741, D6 = 0.1600, e2 = 0.0098 m,
    wrist bend aa = 30 deg: d4b = D3 + sa/s2a D4, d5b = sa/s2a (D4 + D5), d6b = sa/s2a D5 + D6;
    rows (alpha, a, d): (pi/2, 0, D1) (pi, D2, 0) (pi/2, 0, -e2) (2aa, 0, -d4b) (2aa, 0, -d5b) (pi, 0, -d6b);
    Kinova's joint angles q to DH angles: -q1, q2 - 90, q3 + 90, q4, q5 - 180, q6 + 90 deg.
  Each joint rotates about the z axis of DH frame i-1; the fixed part of each DH row (with the
  angle offset) is the next joint's origin. So the joint values here are Kinova's own angles.
  Limits: joints 2 and 3 as Kinova's (47-313 and 19-341 deg); joints 1, 4, 5, 6 turn without end
  on the real arm and are bounded to +-2 pi here (ASSUMPTION: every tool needs finite limits).
  Velocities: 36 deg/s (joints 1-3) and 48 deg/s (4-6), Kinova's maximum joint speeds.
  Collision cylinders (radius ~ 4 cm) along the links: ASSUMED from the arm's outer shape; the
  gripper's fingers are not modelled (the tool point is the DH end frame, D6 past the wrist).
-->''')
out.append('<robot name="jaco2">')
out.append('  <link name="base_link">\n    <collision><origin xyz="0 0 0.078" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.156"/></geometry></collision>\n  </link>')
parent='base_link'
origin=(0.0,0.0,0.0,0.0,0.0,0.0)  # xyz rpy of joint 1 in base
names=['link_1','link_2','link_3','link_4','link_5','link_6']
cyl={  # link index -> (axis vector in link frame of next origin) computed below
}
for i,(al,a,d,sg,off) in enumerate(rows):
    j=i+1
    x,y,z,r,p,yw=origin
    out.append(f'  <joint name="joint_{j}" type="revolute">\n    <parent link="{parent}"/>\n    <child link="{names[i]}"/>\n    <origin xyz="{fmt(x)} {fmt(y)} {fmt(z)}" rpy="{fmt(r)} {fmt(p)} {fmt(yw)}"/>\n    <axis xyz="0 0 {sg}"/>\n    <limit lower="{lim[i][0]:.4f}" upper="{lim[i][1]:.4f}" velocity="{vel[i]}" effort="{eff[i]}"/>\n  </joint>')
    # next origin in this link's frame: Rz(off) Tz(d) Tx(a) Rx(al)
    nx=a*math.cos(off); ny=a*math.sin(off); nz=d
    L=math.sqrt(nx*nx+ny*ny+nz*nz)
    rad=[0.045,0.045,0.04,0.04,0.035,0.035][i]
    if L>0.03:
        # cylinder along (nx,ny,nz): rotate z to that vector
        ux,uy,uz=nx/L,ny/L,nz/L
        pitch=math.acos(max(-1,min(1,uz))); yaw=math.atan2(uy,ux)
        geom=f'\n    <collision><origin xyz="{fmt(nx/2)} {fmt(ny/2)} {fmt(nz/2)}" rpy="0 {fmt(pitch)} {fmt(yaw)}"/><geometry><cylinder radius="{rad}" length="{L:.12g}"/></geometry></collision>\n  '
    else:
        geom=''
    out.append(f'  <link name="{names[i]}">{geom}</link>')
    origin=(nx,ny,nz,al,0.0,off)
    parent=names[i]
x,y,z,r,p,yw=origin
out.append(f'  <joint name="tool_fixed" type="fixed">\n    <parent link="link_6"/>\n    <child link="tool_link"/>\n    <origin xyz="{fmt(x)} {fmt(y)} {fmt(z)}" rpy="{fmt(r)} {fmt(p)} {fmt(yw)}"/>\n  </joint>')
out.append('  <link name="tool_link"/>')
out.append('</robot>')
open(__import__('os').path.join(__import__('os').path.dirname(__file__), '../../data/robots/jaco2.urdf'),'w').write('\n'.join(out)+'\n')
