#!/usr/bin/env python3
# The study behind the pairwise rows (docs/mapping.md, "What the fit can and cannot do"): the
# targets the synthesis computes (the fit samples, and the targets along the shipped motions),
# an additive fit of the same basis, and the same with one bilinear term per pair of master
# joints; direction cosine / reversed windows / intuitive distance on every shipped motion.
# No derivative term here (the synthesis has one), so the numbers are below the shipped tables'.
# Usage: python3 scripts/studies/pairwise_terms.py [lingxi5|ur5|jaco2] (after the build; numpy).
import sys, os, numpy as np, itertools
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, '../../build/python'))
import teleomap as tm
robot = sys.argv[1] if len(sys.argv)>1 else 'lingxi5'
tips={'lingxi5':'tool_link','ur5':'tool0','jaco2':'tool_link'}
H = tm.load_human_arm(); S = tm.load_robot(robot)
hp, hs = H.link_index('palm'), H.link_index('shoulder'); tip=S.link_index(tips[robot])
hab = np.array([[-2.0,np.pi/2],[-np.pi/4,np.pi/2],[-np.pi/3,np.pi/2],[0,2.618],[0,2.967],[-1.047,1.047],[-0.349,0.524]])
mocap=os.path.join(here,'../../data/mocap')
names=['wrist_wrestling','lucky_cat','kite']+sorted(os.path.join(mocap,f) for f in os.listdir(mocap) if f.endswith('.bvh'))
motions=[tm.load_motion(m) for m in names]
hl,hh=np.array(H.lower_limits),np.array(H.upper_limits)
paths=[np.clip(np.array(m.q),np.maximum(hab[:,0],hl),np.minimum(hab[:,1],hh)) for m in motions]
cache=os.path.join(os.environ.get('TMPDIR','/tmp'),f'teleomap_pairwise_{robot}.npz')
if not os.path.exists(cache):
    r=tm.synthesize_table(robot, samples=int(os.environ.get('N','6000')), keep_samples=True, probe_paths=paths)
    np.savez(cache, QH=r['sample_master'], QS=r['sample_slave'], *r['probe_targets'])
z=np.load(cache); QH,QS=z['QH'],z['QS']; probes=[z[f'arr_{i}'] for i in range(len(paths))]
lo,hi=np.array(S.lower_limits),np.array(S.upper_limits)
def palm(q): F=H.fk(q); return F[hp][:3,3]-F[hs][:3,3]
def tool(q): return S.fk(q)[tip][:3,3]
def dircos(P,T,w):
    c=[]
    for i in range(len(P)-w):
        dp=P[i+w]-P[i]; dt=T[i+w]-T[i]
        if np.linalg.norm(dp)<0.002: continue
        nt=np.linalg.norm(dt); c.append(dp@dt/(np.linalg.norm(dp)*nt) if nt>1e-12 else 0)
    c=np.array(c); return c.mean(), (c<0).mean()
def intuitive(P,T):
    X=P-P.mean(0); Y=T-T.mean(0); X/=np.sqrt((X**2).sum(1).mean()); Y/=np.sqrt((Y**2).sum(1).mean())
    c=(X*Y).sum()/len(X); return np.sqrt(max(0,1-max(0,c)**2))
Ps=[np.array([palm(q) for q in m.q]) for m in motions]
def report(label, slave_paths):
    out=[]; ok=0
    for m,P,qs,nm in zip(motions,Ps,slave_paths,names):
        T=np.array([tool(np.clip(q,lo,hi)) for q in qs]); w=max(1,int(round(0.05*m.rate)))
        c,r=dircos(P,T,w); i=intuitive(P,T); c13='13_26' in nm
        g= c>=(0.6 if c13 else 0.8) and r<=(0.15 if c13 else 0.05) and i<=0.35; ok+=g
        out.append(f'{c:.2f}/{r*100:.0f}/{i:.2f}{"*" if g else " "}')
    print(f'{label:28s} ok={ok} '+' '.join(out), flush=True)
report('oracle targets', probes)
# features
K=int(os.environ.get('K','3')); K2=int(os.environ.get('K2','2'))
def hats(x,a,b,k):
    t=np.clip((x-a)/(b-a),0,1)*k; m=np.minimum(np.floor(t).astype(int),k-1); f=t-m
    W=np.zeros((len(x),k+1)); W[np.arange(len(x)),m]=1-f; W[np.arange(len(x)),m+1]=f; return W
def feats(Q,pairs):
    cols=[np.ones((len(Q),1))]
    W={j:hats(Q[:,j],hab[j,0],hab[j,1],K)[:,1:] for j in range(7)}
    W2={j:hats(Q[:,j],hab[j,0],hab[j,1],K2)[:,1:] for j in range(7)}
    for j in range(7): cols.append(W[j])
    for a,b in pairs:
        cols.append((W2[a][:,:,None]*W2[b][:,None,:]).reshape(len(Q),-1))
    return np.hstack(cols)
# tool-space weights: J at target
Js=np.array([S.jacobians(q)[tip][:3] for q in QS])
def fit(pairs, wj=0.05):
    A=feats(QH,pairs); n,p=A.shape; ns=QS.shape[1]
    # unknown theta (p, ns); residual tool = J (A theta - qs) -> vectorise
    M=np.zeros((p*ns,p*ns)); v=np.zeros(p*ns)
    for i in range(n):
        a=A[i]; J=Js[i]; G=(1-wj)*J.T@J + wj*np.eye(ns)
        M+=np.kron(G,np.outer(a,a)); v+=np.kron(G@QS[i],a)
    M+=1e-6*n*np.eye(p*ns)
    th=np.linalg.solve(M,v).reshape(ns,p).T
    return th
for label,pairs in [('additive',[]),('pairs q1-q4',list(itertools.combinations(range(4),2))),('pairs all',list(itertools.combinations(range(7),2)))]:
    th=fit(pairs)
    res=[feats(p,pairs)@th for p in paths]
    report(label+f' ({feats(QH[:2],pairs).shape[1]} par)',res)
