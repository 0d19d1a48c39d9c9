#!/bin/bash
#------------------------------------------------------------------------------
# Single runs of the main tutorial's silo (tutorials/cylinderBottomDisk/axi,
# row 1 of Table I) that probe what the formulations' mesh series do not
# show: meshes finer than the series', other time steps, longer runs, and
# one change at a time to the empty-annulus formulation (issue 24).  Each
# probe is the tutorial's Allrun with the options below, in
# runs/probe-NAME (git-ignored); `report` writes probes.md from the runs.
#
#   validation/formulations/probes.sh NAME ...   run these probes
#   validation/formulations/probes.sh all        run every probe (about
#                                                40 min on 2 cores)
#   validation/formulations/probes.sh list       the probes and options
#   validation/formulations/probes.sh report     probes.md from the runs
#------------------------------------------------------------------------------
here=$(cd "${0%/*}" && pwd)
top=$(cd "$here/../.." && pwd)
. "$top/etc/bashrc"
runs=$here/runs

Q12="-Qair 2e-4"
OPEN="-top open -Qair 0"
B="-dilatancyCoeffs b=0.29"
EA="-emptyAnnulus 1.5"
AN="$B $EA"
FVS="-set system/fvSolution"
TIGHT="$FVS solvers/pfFinal/tolerance=1e-12 $FVS solvers/pfFinal/relTol=0 $FVS 'solvers/\"U.*\"/tolerance=1e-12' $FVS 'solvers/\"U.*\"/relTol=1e-8'"
OLDPF="$FVS solvers/pfFinal/tolerance=1e-3 $FVS solvers/pfFinal/relTol=1e-3"
# The scheme before the steady state was freed of the time step: the
# Rhie-Chow weight deltaT/rho (rhieChowCourant 0), U's tolerance 1e-5 and
# the rate law's linearisation dividing its target (implicitRateForm
# target)
OLDDT="$FVS PIMPLE/rhieChowCourant=0 $FVS 'solvers/\"U.*\"/tolerance=1e-5' -dilatancyCoeffs implicitRateForm=target"
# name | options of the tutorial's Allrun | what it probes
PROBES="
rate-12-r0.125|$Q12 -refine 0.125|default, finer mesh
rate-12-r0.0625|$Q12 -refine 0.0625|default, finer mesh
rate-12-r0.03125|$Q12 -refine 0.03125|default, finer mesh
rate-open-r0.125|$OPEN -refine 0.125|default open top, finer mesh
rate-open-r0.0625|$OPEN -refine 0.0625|default open top, finer mesh
rate-12-r0.25-co0.1|$Q12 -maxCo 0.1|default mesh, half the time step
rate-12-r0.25-co0.05|$Q12 -maxCo 0.05|default mesh, a quarter of it
rate-12-r0.25-co0.025|$Q12 -maxCo 0.025|default mesh, an eighth of the time step
rate-12-r0.125-co0.4|$Q12 -refine 0.125 -maxCo 0.4|refine 0.125, twice the time step
rate-12-r0.125-co0.1|$Q12 -refine 0.125 -maxCo 0.1|refine 0.125, half the time step
rate-12-r0.0625-co0.4|$Q12 -refine 0.0625 -maxCo 0.4|refine 0.0625, twice the time step
rate-12-r0.25-long|$Q12 -endTime 0.3 -steadyStop enabled=no|default mesh run to 0.3 s
rate-12-r0.0625-co0.1|$Q12 -refine 0.0625 -maxCo 0.1|refine 0.0625, half the time step
rate-12-r0.25-co0.05-long|$Q12 -maxCo 0.05 -endTime 0.3 -steadyStop enabled=no|default mesh, a quarter of the time step, run to 0.3 s
rate-12-r0.125-long|$Q12 -refine 0.125 -endTime 0.3 -steadyStop enabled=no|refine 0.125 run to 0.3 s
rate-12-r0.0625-long|$Q12 -refine 0.0625 -endTime 0.3 -steadyStop enabled=no|refine 0.0625 run to 0.3 s
nl1d-rate-12-r0.25|$Q12 -dilatancyCoeffs nonlocalLength=5.38e-4|default with I filtered over d
nl1d-rate-12-r0.125|$Q12 -dilatancyCoeffs nonlocalLength=5.38e-4 -refine 0.125|default with I filtered over d
nl1d-rate-12-r0.0625|$Q12 -dilatancyCoeffs nonlocalLength=5.38e-4 -refine 0.0625|default with I filtered over d
tanPsi02-rate-12-r0.125|$Q12 -dilatancyCoeffs tanPsiMax=0.2 -refine 0.125|default with the dilatancy clip halved
tanPsi02-rate-12-r0.0625|$Q12 -dilatancyCoeffs tanPsiMax=0.2 -refine 0.0625|default with the dilatancy clip halved
phiMin04-rate-12-r0.125|$Q12 -dilatancyCoeffs phiMin=0.4 -refine 0.125|default with phiMin 0.4
phiMin04-rate-12-r0.0625|$Q12 -dilatancyCoeffs phiMin=0.4 -refine 0.0625|default with phiMin 0.4
gasPhib-rate-12-r0.125|$Q12 -dilatancyCoeffs localPermeability=no -refine 0.125|default, the gas seeing phib
gasPhib-rate-12-r0.0625|$Q12 -dilatancyCoeffs localPermeability=no -refine 0.0625|default, the gas seeing phib
explicit-rate-12-r0.25|$Q12 -dilatancyCoeffs implicitRate=no|default, the rate explicit in the packing
explicit-rate-12-r0.25-co0.1|$Q12 -dilatancyCoeffs implicitRate=no -maxCo 0.1|the same, half the time step
explicit-rate-12-r0.25-co0.05|$Q12 -dilatancyCoeffs implicitRate=no -maxCo 0.05|the same, a quarter of the time step
explicit-rate-12-r0.25-co0.025|$Q12 -dilatancyCoeffs implicitRate=no -maxCo 0.025|the same, an eighth of the time step
explicit-rate-12-r0.125|$Q12 -dilatancyCoeffs implicitRate=no -refine 0.125|the same, refine 0.125
explicit-rate-12-r0.125-co0.1|$Q12 -dilatancyCoeffs implicitRate=no -refine 0.125 -maxCo 0.1|the same, refine 0.125, half the time step
explicit-rate-12-r0.0625|$Q12 -dilatancyCoeffs implicitRate=no -refine 0.0625|the same, refine 0.0625
dt-open-co0.2|$OPEN|time step: open top, maxCo 0.2
dt-open-co0.05|$OPEN -maxCo 0.05|time step: open top, maxCo 0.05
dt-nosource-co0.2|$Q12 -dilatancyCoeffs poreGasSource=no|time step: no pore-gas source of the dilation, maxCo 0.2
dt-nosource-co0.05|$Q12 -dilatancyCoeffs poreGasSource=no -maxCo 0.05|the same, maxCo 0.05
dt-lag30-co0.2|$Q12 -dilatancyCoeffs dilatationRelaxationTime=0.03|time step: lag 30 ms, maxCo 0.2
dt-lag30-co0.05|$Q12 -dilatancyCoeffs dilatationRelaxationTime=0.03 -maxCo 0.05|the same, maxCo 0.05
dt-darcy-co0.2|$Q12 -gasModel Darcy|time step: Darcy's law, maxCo 0.2
dt-darcy-co0.05|$Q12 -gasModel Darcy -maxCo 0.05|the same, maxCo 0.05
dt-vanLeer-co0.2|$Q12 -set system/fvSchemes 'interpolationSchemes/interpolate(packing)=vanLeer phi'|time step: vanLeer faces for the packing, maxCo 0.2
dt-vanLeer-co0.05|$Q12 -set system/fvSchemes 'interpolationSchemes/interpolate(packing)=vanLeer phi' -maxCo 0.05|the same, maxCo 0.05
dt-r2-co0.2|$Q12 -refine 2|time step on the uniform dx 2 mm mesh, maxCo 0.2
dt-r2-co0.05|$Q12 -refine 2 -maxCo 0.05|the same, maxCo 0.05
dt-r1-co0.2|$Q12 -refine 1|time step, refine 1 mm, maxCo 0.2
dt-r1-co0.05|$Q12 -refine 1 -maxCo 0.05|the same, maxCo 0.05
dt-r1-outer3-co0.2|$Q12 -refine 1 $FVS PIMPLE/nOuterCorrectors=3|time step, refine 1 mm, 3 outer correctors, maxCo 0.2
dt-r1-outer3-co0.05|$Q12 -refine 1 $FVS PIMPLE/nOuterCorrectors=3 -maxCo 0.05|the same, maxCo 0.05
tight-co0.4|$Q12 -maxCo 0.4 $TIGHT|time step, pf and U solved to 1e-12, maxCo 0.4
tight-co0.2|$Q12 $TIGHT|the same, maxCo 0.2
tight-co0.1|$Q12 -maxCo 0.1 $TIGHT|the same, maxCo 0.1
tight-co0.05|$Q12 -maxCo 0.05 $TIGHT|the same, maxCo 0.05
tight-co0.025|$Q12 -maxCo 0.025 $TIGHT|the same, maxCo 0.025
oldpf-co0.2|$Q12 $OLDPF|the pfFinal of before (tolerance 1e-3, relTol 1e-3), maxCo 0.2
oldpf-co0.05|$Q12 -maxCo 0.05 $OLDPF|the same, maxCo 0.05
rc-co0.05|$Q12 -maxCo 0.05 $FVS PIMPLE/rhieChowCourant=0.2|rhieChowCourant 0.2, maxCo 0.05
rc-co0.025|$Q12 -maxCo 0.025 $FVS PIMPLE/rhieChowCourant=0.2|rhieChowCourant 0.2, maxCo 0.025
rc08-r0.25|$Q12 $FVS PIMPLE/rhieChowCourant=0.8|rhieChowCourant 0.8 (four times the step's Rhie-Chow weight), maxCo 0.2
rc08-r0.125|$Q12 -refine 0.125 $FVS PIMPLE/rhieChowCourant=0.8|the same, refine 0.125
rc08-r0.0625|$Q12 -refine 0.0625 $FVS PIMPLE/rhieChowCourant=0.8|the same, refine 0.0625
paper-rc-co0.025|$Q12 -model paper -maxCo 0.025 $FVS PIMPLE/rhieChowCourant=0.2|the paper's continuum, rhieChowCourant 0.2, maxCo 0.025
paper-12-r0.25|$Q12 -model paper|the paper's incompressible continuum
paper-12-r0.125|$Q12 -model paper -refine 0.125|the paper's continuum, finer mesh
paper-12-r0.0625|$Q12 -model paper -refine 0.0625|the paper's continuum, finer mesh
paper-12-r0.125-co0.1|$Q12 -model paper -refine 0.125 -maxCo 0.1|the paper's continuum, half the time step
paper-12-r0.25-co0.1|$Q12 -model paper -maxCo 0.1|the paper's continuum, default mesh, half the time step
paper-12-r0.25-co0.05|$Q12 -model paper -maxCo 0.05|the paper's continuum, default mesh, a quarter of the time step
paper-12-r0.25-co0.025|$Q12 -model paper -maxCo 0.025|the paper's continuum, default mesh, an eighth of the time step
paper-12-r0.125-co0.05|$Q12 -model paper -refine 0.125 -maxCo 0.05|the paper's continuum, a quarter of the time step
annulus-12-r0.05045|$Q12 $AN -refine 0.05045|annulus, the rim in 8 cells
annulus-12-noslip-r0.2018|$Q12 $AN -refine 0.2018 -set 0/U boundaryField/orificeRim/type=noSlip|annulus, rim noSlip
annulus-12-noslip-r0.1009|$Q12 $AN -refine 0.1009 -set 0/U boundaryField/orificeRim/type=noSlip|annulus, rim noSlip
norim-12-r0.4035|$Q12 -dilatancyCoeffs b=0.29 -refine 0.4035|b 0.29 without the annulus
norim-12-r0.2018|$Q12 -dilatancyCoeffs b=0.29 -refine 0.2018|b 0.29 without the annulus
norim-12-r0.1009|$Q12 -dilatancyCoeffs b=0.29 -refine 0.1009|b 0.29 without the annulus
lag30-12-r0.4035|$Q12 $B,dilatationRelaxationTime=0.03 $EA -refine 0.4035|annulus, lag 30 ms
lag30-12-r0.2018|$Q12 $B,dilatationRelaxationTime=0.03 $EA -refine 0.2018|annulus, lag 30 ms
lag30-12-r0.1009|$Q12 $B,dilatationRelaxationTime=0.03 $EA -refine 0.1009|annulus, lag 30 ms
nl1d-12-r0.4035|$Q12 $B,nonlocalLength=5.38e-4 $EA -refine 0.4035|annulus, I filtered over d
nl1d-12-r0.2018|$Q12 $B,nonlocalLength=5.38e-4 $EA -refine 0.2018|annulus, I filtered over d
nl1d-12-r0.1009|$Q12 $B,nonlocalLength=5.38e-4 $EA -refine 0.1009|annulus, I filtered over d
nl2mm-12-r0.4035|$Q12 $B,nonlocalLength=2e-3 $EA -refine 0.4035|annulus, I filtered over 2 mm
nl2mm-12-r0.2018|$Q12 $B,nonlocalLength=2e-3 $EA -refine 0.2018|annulus, I filtered over 2 mm
nl2mm-12-r0.1009|$Q12 $B,nonlocalLength=2e-3 $EA -refine 0.1009|annulus, I filtered over 2 mm
nl2mm-open-r0.4035|$OPEN $B,nonlocalLength=2e-3 $EA -refine 0.4035|annulus open top, I filtered over 2 mm
nl2mm-open-r0.2018|$OPEN $B,nonlocalLength=2e-3 $EA -refine 0.2018|annulus open top, I filtered over 2 mm
nl2mm-open-r0.1009|$OPEN $B,nonlocalLength=2e-3 $EA -refine 0.1009|annulus open top, I filtered over 2 mm
phiMin45-12-r0.4035|$Q12 $B,phiMin=0.45 $EA -refine 0.4035|annulus, phiMin 0.45
phiMin45-12-r0.2018|$Q12 $B,phiMin=0.45 $EA -refine 0.2018|annulus, phiMin 0.45
phiMin45-12-r0.1009|$Q12 $B,phiMin=0.45 $EA -refine 0.1009|annulus, phiMin 0.45
darcy-12-r0.4035|$Q12 $AN -gasModel Darcy -refine 0.4035|annulus, Darcy's law
darcy-12-r0.2018|$Q12 $AN -gasModel Darcy -refine 0.2018|annulus, Darcy's law
darcy-12-r0.1009|$Q12 $AN -gasModel Darcy -refine 0.1009|annulus, Darcy's law
before-co0.2|$Q12 $OLDDT|the scheme before, with today's code: maxCo 0.2
before-co0.05|$Q12 $OLDDT -maxCo 0.05|the same, maxCo 0.05
steady-co0.2|$Q12 -dilatancyCoeffs b=0.8 $FVS 'solvers/"U.*"/tolerance=1e-5'|rhieChowCourant 0.2 over the orifice too and implicitRateForm lag, U's tolerance still 1e-5: maxCo 0.2
steady-co0.1|$Q12 -dilatancyCoeffs b=0.8 -maxCo 0.1 $FVS 'solvers/"U.*"/tolerance=1e-5'|the same, maxCo 0.1
steady-co0.05|$Q12 -dilatancyCoeffs b=0.8 -maxCo 0.05 $FVS 'solvers/"U.*"/tolerance=1e-5'|the same, maxCo 0.05
steady-co0.025|$Q12 -dilatancyCoeffs b=0.8 -maxCo 0.025 $FVS 'solvers/"U.*"/tolerance=1e-5'|the same, maxCo 0.025
steady-r1-co0.2|$Q12 -dilatancyCoeffs b=0.8 -refine 1 $FVS 'solvers/"U.*"/tolerance=1e-5'|the same, refine 1 mm, maxCo 0.2
steady-r1-co0.05|$Q12 -dilatancyCoeffs b=0.8 -refine 1 -maxCo 0.05 $FVS 'solvers/"U.*"/tolerance=1e-5'|the same, refine 1 mm, maxCo 0.05
steadyU-co0.2|$Q12 -dilatancyCoeffs b=0.8 $FVS 'solvers/"U.*"/tolerance=1e-12'|today's template at b 0.8 (U to relTol 1e-3 in every step, tolerance 1e-12; the -set is the template's value): maxCo 0.2
steadyU-co0.05|$Q12 -dilatancyCoeffs b=0.8 -maxCo 0.05 $FVS 'solvers/"U.*"/tolerance=1e-12'|the same, maxCo 0.05
steadyU-co0.025|$Q12 -dilatancyCoeffs b=0.8 -maxCo 0.025 $FVS 'solvers/"U.*"/tolerance=1e-12'|the same, maxCo 0.025
tut-co0.05|$Q12 -maxCo 0.05|the main tutorial as it is (b 0.9, today's template), maxCo 0.05
tut-co0.025|$Q12 -maxCo 0.025|the same, maxCo 0.025
steadyU-paper-co0.2|$Q12 -model paper|the paper's continuum, today's template (steady state free of the time step): maxCo 0.2
steadyU-paper-co0.05|$Q12 -model paper -maxCo 0.05|the same, maxCo 0.05
steadyU-paper-co0.025|$Q12 -model paper -maxCo 0.025|the same, maxCo 0.025
steady-paper-co0.2|$Q12 -model paper $FVS 'solvers/"U.*"/tolerance=1e-5'|the paper's continuum, rhieChowCourant 0.2 over the orifice too, U's tolerance still 1e-5: maxCo 0.2
steady-paper-co0.05|$Q12 -model paper -maxCo 0.05 $FVS 'solvers/"U.*"/tolerance=1e-5'|the same, maxCo 0.05
steady-paper-co0.025|$Q12 -model paper -maxCo 0.025 $FVS 'solvers/"U.*"/tolerance=1e-5'|the same, maxCo 0.025
"

probe_line() { echo "$PROBES" | grep "^$1|"; }

run_probe()
{
    local line opts case
    local name=$1
    line=$(probe_line "$1") || { echo "probes.sh: unknown probe '$1' (try list)" 1>&2; return 2; }
    opts=$(echo "$line" | cut -d'|' -f2)
    case=$runs/probe-$1
    rm -rf "$case"; mkdir -p "$runs"
    cp -r "$top/tutorials/cylinderBottomDisk/axi" "$case"
    # -set FILE ENTRY=VALUE (repeatable): foamDictionary -set (or -add, for
    # a new entry) in the prepared case's FILE, e.g. -set system/fvSolution
    # PIMPLE/nOuterCorrectors=3; options are split as the shell splits
    # words, so a VALUE with a space is quoted
    local sets=() rest=() w
    eval "set -- $opts"
    while [ $# -gt 0 ]
    do
        if [ "$1" = -set ]; then sets+=("$2" "$3"); shift 3
        else rest+=("$1"); shift; fi
    done
    (
        cd "$case" || exit 1
        ./Allrun -prepare -mesher blockMesh "${rest[@]}" > log.Allrun 2>&1 || exit 1
        set -- "${sets[@]}"
        while [ $# -gt 0 ]
        do
            w=$2
            foamDictionary -entry "${w%%=*}" -set "${w#*=}" "$1" \
                > /dev/null 2>&1 || foamDictionary -entry "${w%%=*}" \
                -add "${w#*=}" "$1" > /dev/null || exit 1
            shift 2
        done
        granularDarcyFoam > log.granularDarcyFoam 2>&1
    )
    echo "$name: $(grep -h '^Q  ' "$case/postProcessing/orificeMassFlow/0/steadyFlow.dat" 2>/dev/null)"
}

report()
{
    {
        echo "# Probes (generated by probes.sh report)"
        echo
        echo "Single runs of row 1 (axi wedge, dx 2 mm), each the main tutorial's Allrun with the options shown (\`probes.sh list\`); Q is orificeMassFlow's steady Q at its steady stop, or, for a run with the stop off, the mean Q_i of its last 0.05 s, against Eq. (23) at 12 L/min and Eq. (1) with the top open."
        echo
        echo "The column pf says how the case solved the pore pressure: \`every step\` with the template's pfFinal of today (tolerance 1e-9), \`frozen\` with the tolerance 1e-3 of before, under which most steps solved nothing (README, \"The pore pressure that was not solved\"); a probe's own -set entries are in its options."
        echo
        echo "The column scheme says whether the case's steady state is free of the time step (\`steady\`: rhieChowCourant 0.2 over the orifice's faces too, U solved to its relTol in every step, the rate law's linearisation in the lag's weight) or is the scheme \`before\`, whose steady Q fell with the time step (README, \"The steady state and the time step\"). The probes run before that change keep their options as they were run, at the default b of then, 0.8; rerun now, they take today's template and b 0.9."
        echo
        echo "| probe | options | what it probes | Q [g/s] | against the model | steady stop | pf | scheme |"
        echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
        echo "$PROBES" | while IFS='|' read -r name opts what
        do
            [ -n "$name" ] || continue
            f=$runs/probe-$name/postProcessing/orificeMassFlow/0/steadyFlow.dat
            if [ -f "$f" ]
            then
                /usr/bin/python3 - "$f" "$name" "$opts" "$what" <<'EOF'
import sys
f, name, opts, what = sys.argv[1:]
d = {}
for l in open(f):
    if l.startswith("#") or not l.strip():
        continue
    k, v = l.split()[:2]
    d[k] = v
q = float(d["Q"])
stop = d.get("steadyStop", "")
if "enabled=no" in opts:
    # run to its end time: the mean Q_i of the last 0.05 s
    import numpy as np
    a = np.loadtxt(f.replace("steadyFlow.dat", "orificeMassFlow.dat"),
                   comments="#")
    t, qi = a[:, 0], a[:, 1]
    q = qi[t > t.max() - 0.05].mean()
    stop = "off: mean Q_i of %.2f-%.2f s" % (t.max() - 0.05, t.max())
ref = float(d["Q0Model"] if "-top open" in opts else d["QModel"])
import re
fvs = open(f.split("/postProcessing/")[0] + "/system/fvSolution").read()
m = re.search(r"pfFinal\s*\{[^}]*?tolerance\s+([0-9.e+-]+)", fvs)
pf = "frozen" if m and float(m.group(1)) >= 1e-4 else "every step"
# the scheme: "steady" when the steady state is free of the time step
# (rhieChowCourant > 0, which now covers the orifice; U solved to its
# relTol in every step; the rate law's lag form), else "before"
case = f.split("/postProcessing/")[0]
gp = open(case + "/constant/granularProperties").read()
mu = re.search(r'"U\.\*"\s*\{[^}]*?tolerance\s+([0-9.e+-]+)', fvs)
mr = re.search(r"rhieChowCourant\s+([0-9.e+-]+)", fvs)
log = open(case + "/log.granularDarcyFoam").read()
steady = (mr and float(mr.group(1)) > 0 and mu and float(mu.group(1)) < 1e-8
          and "implicitRateForm target" not in gp
          and ("and the pressure-given patches" in log
               # the steady* probes ran with the orifice's Rhie-Chow term
               # before the solver's log line said so
               or name.startswith("steady")))
print("| %s | `%s` | %s | %.2f | %+.1f %% | %s | %s | %s |"
      % (name, opts.strip(), what, 1e3*q, 100*(q/ref - 1), stop, pf,
         "steady" if steady else "before"))
EOF
            else
                echo "| $name | \`$opts\` | $what | not run | | | | |"
            fi
        done
    } > "$here/probes.md"
    echo "wrote $here/probes.md"
}

case "$1" in
list) echo "$PROBES" | sed '/^$/d' | tr '|' '\t' ;;
report) report ;;
all) for n in $(echo "$PROBES" | cut -d'|' -f1); do run_probe "$n"; done ;;
"") sed -n '2,/^#---/p' "$0" | sed '$d'; exit 2 ;;
*) for n in "$@"; do run_probe "$n" || exit $?; done ;;
esac
