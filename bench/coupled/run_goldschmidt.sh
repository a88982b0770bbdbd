#!/usr/bin/env bash
# Coupled CFD-DEM benchmark against OpenFOAM's own DPMFoam, in one invocation (issue 6,
# performance): the Goldschmidt tutorial of OpenFOAM v1912 (lagrangian/DPMFoam/Goldschmidt,
# Debian package openfoam-examples: 24 750 glass beads of 2.5 mm, 2 x 30 x 90 cells, Hertzian
# pair springs, Ergun-Wen-Yu drag, semi-implicit coupling) and the same scene in deanFoam
# (bench/coupled/goldschmidt: same blockMeshDict, same lattice, fluid, inlet, dt, contact law).
#
#   bash bench/coupled/run_goldschmidt.sh [nSteps=200]
#
# Prints s per fluid step and particle-substeps/s of both (process CPU time, OpenFOAM's
# ExecutionTime, first step excluded: start-up, injection, first octree), deanFoam's split
# (fluid / DEM / locate / exchange), the ratio, and the accuracy check: the mean particle
# velocity of both runs over the same simulated time, within 5 % of g t (bench/coupled/
# goldschmidt_compare.py says why), with DPMFoam's own change when its U.air sampling goes
# from cellPoint to cell (a third run, DPMFoam again) printed beside it as context.
# Work directory: $GOLDSCHMIDT_WORK (default /tmp/deandem-goldschmidt), wiped first.
# A benchmark, not a test: timings on a loaded machine are not figures.
set -eo pipefail
nSteps=${1:-200}
[[ "$nSteps" =~ ^[0-9]+$ ]] && [ "$nSteps" -ge 3 ] || { echo "run_goldschmidt.sh: nSteps '$nSteps' must be an integer >= 3" >&2; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
export DEANDEM_REPO=$(cd "$here/../.." && pwd)
. "$DEANDEM_REPO/scripts/flow/caseFunctions"     # WM_PROJECT_DIR, deanFoamExe, runStep

tutorial=/usr/share/doc/openfoam-examples/examples/lagrangian/DPMFoam/Goldschmidt
if [ ! -d "$tutorial" ]; then
    echo "Installing openfoam-examples (the DPMFoam tutorial) with apt"
    apt-get install -y openfoam-examples >/dev/null
fi
[ -d "$tutorial" ] || { echo "run_goldschmidt.sh: $tutorial missing after installing openfoam-examples" >&2; exit 1; }
command -v DPMFoam >/dev/null || { echo "run_goldschmidt.sh: DPMFoam not on PATH (Debian package openfoam)" >&2; exit 1; }

dt=2e-5                                               # the tutorial's deltaT (both runs)
endTime=$(/usr/bin/python3 -c "print('%g' % ($nSteps*$dt))")
work=${GOLDSCHMIDT_WORK:-/tmp/deandem-goldschmidt}
rm -rf "$work"; mkdir -p "$work"

setEnd()    # setEnd controlDict: endTime for nSteps, no field output but at the end
{
    sed -i -e "s/^endTime .*/endTime         $endTime;/" \
           -e "s/^writeControl .*/writeControl    timeStep;/" \
           -e "s/^writeInterval .*/writeInterval   $nSteps;/" "$1"
}

# (a) DPMFoam, the tutorial as shipped but for endTime, the write interval and the positions
# shifted by 1 um in x, as our lattice (bench/coupled/goldschmidt/constant/demProperties): the
# tutorial's x = 0 column lies exactly on the face between the two x cells, where round-off in
# each code's point location decides the cell (DPMFoam's own result moves by 5.4 % of g t
# between the shipped and the shifted positions; docs/coupling.md).
cp -r "$tutorial" "$work/dpm"
(
    cd "$work/dpm"
    gunzip -f constant/kinematicCloudPositions.gz
    /usr/bin/python3 - constant/kinematicCloudPositions <<'PY'
import re, sys
f = sys.argv[1]
s = open(f).read()
s, n = re.subn(r"^\(([-+0-9.eE]+) ([-+0-9.eE]+ [-+0-9.eE]+)\)$",
               lambda m: "(%.10g %s)" % (float(m.group(1)) + 1e-6, m.group(2)), s, flags=re.M)
if n != 24750:
    sys.exit("run_goldschmidt.sh: %s: shifted %d positions, expected 24750" % (f, n))
open(f, "w").write(s)
PY
    setEnd system/controlDict
    runStep blockMesh blockMesh
    runStep DPMFoam DPMFoam
)

# (a') The same DPMFoam run with U.air sampled by `cell` instead of the tutorial's `cellPoint`:
# how far DPMFoam moves under a discretisation choice of its own, printed as context for the
# accuracy check (goldschmidt_compare.py). Its timing is not used.
cp -r "$work/dpm" "$work/dpmCell"
(
    cd "$work/dpmCell"
    rm -rf log.* [1-9]* 0.[0-9]*
    sed -i 's/^\( *U\.air  *\)cellPoint;/\1cell;/' constant/kinematicCloudProperties
    grep -q "^ *U\.air  *cell;" constant/kinematicCloudProperties \
        || { echo "run_goldschmidt.sh: could not set U.air cell in $work/dpmCell" >&2; exit 1; }
    runStep blockMesh blockMesh
    runStep DPMFoam DPMFoam
)

# (b) deanFoam on the equal scene: our case files, the tutorial's blockMeshDict.
cp -r "$here/goldschmidt" "$work/dean"
(
    cd "$work/dean"
    cp "$tutorial/system/blockMeshDict" system/blockMeshDict
    setEnd system/controlDict
    runStep blockMesh blockMesh
    runStep deanFoam "$deanFoamExe"
)

# (c), (d): timings, split, ratio and the accuracy check.
/usr/bin/python3 "$here/goldschmidt_compare.py" "$work/dpm/log.DPMFoam" "$work/dean/log.deanFoam" \
    --peer-variant "$work/dpmCell/log.DPMFoam" --load "$(cut -d' ' -f1-3 /proc/loadavg)"
