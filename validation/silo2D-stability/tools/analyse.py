import sys, re, os, glob
d = sys.argv[1]
def load(f):
    rows=[]
    for l in open(f):
        if l.startswith('#'): continue
        s=l.split()
        try: rows.append([float(x) for x in s[:3]])
        except: pass
    return rows
o = load(d+'/postProcessing/outflow/0/surfaceFieldValue.dat')
t = load(d+'/postProcessing/topflow/0/surfaceFieldValue.dat')
k = 1500/0.001
q=[r[1]*k for r in o]; to=[r[0] for r in o]
im=max(range(len(q)),key=lambda i:q[i])
print(f"{os.path.basename(d)}: t_end {to[-1]:.4f}  max Q {q[im]:.1f} kg/s/m at t={to[im]:.4f}")
a=0.0
while a<to[-1]:
    sel=[q[i] for i in range(len(q)) if a<=to[i]<a+0.005]
    selt=[r[1]*k for r in t if a<=r[0]<a+0.005]
    if sel: print(f"  [{a:.3f},{a+0.005:.3f}) Q mean {sum(sel)/len(sel):6.2f} min {min(sel):6.2f} max {max(sel):6.2f}  top grain flux mean {sum(selt)/max(len(selt),1):7.3f} max {max(selt):7.3f}")
    a+=0.005
def integ(rows):
    s=0; prev=0
    for r in rows: s+=r[1]*k*(r[0]-prev); prev=r[0]
    return s
print(f"  mass out orifice {integ(o)*1e3:.2f} g/m ; through top {integ(t)*1e3:.3f} g/m (initial inventory {1500*0.04*0.1*1e3:.0f} g/m)")
def readfield(f):
    s=open(f).read()
    m=re.search(r'internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(',s)
    if not m:
        m2=re.search(r'internalField\s+uniform\s+([-\d.eE+]+)',s); return [float(m2.group(1))]
    n=int(m.group(1)); return [float(x) for x in s[m.end():].split(None,n)[:n]]
for td in sorted([x for x in glob.glob(d+'/[0-9]*') if re.fullmatch(r'[0-9.e-]+',os.path.basename(x))], key=lambda x: float(os.path.basename(x))):
    if os.path.basename(td)=='0' or not os.path.exists(td+'/p'): continue
    p=readfield(td+'/p'); al=readfield(td+'/alpha.grains')
    # grains in top 10 mm
    print(f"  t={os.path.basename(td)}: p [{min(p):.0f}, {max(p):.0f}] Pa; alpha max {max(al):.4f}; grain area {sum(al)*1e-6*1e4:.2f} cm2 (init 40)")
lg=open(d+'/log.solver').read()
ex=re.findall(r'ExecutionTime = ([\d.]+) s  ClockTime = (\d+)',lg)
if ex: print("  exec/clock", ex[-1])
dts=[float(x) for x in re.findall(r'deltaT = (\S+)',lg)]
if dts: print(f"  deltaT min {min(dts):.2e} final {dts[-1]:.2e}; nsteps {len(dts)}")
for l in lg.splitlines()[-40:]:
    if 'FOAM FATAL' in l or 'error' in l.lower() and 'continuity' not in l: print("  ",l)
