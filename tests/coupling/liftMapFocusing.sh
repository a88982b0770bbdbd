#!/bin/bash
# Flow-validation item 8 end to end through deanDemRun with our own lift data: neutrally buoyant
# spheres in a straight square duct (analytic mode), released across the section, driven only by
# drag and the inertial-lift map computed by tools/liftDns (MAP_BLOCK, a coefficientMap block for
# Re_c = 50 from tools/liftDns/data/). DIAMETER must give the block's a/H with H = 60 um (9e-6 for
# the H = 40 map's 0.15, 10e-6 for the H = 24 map's 1/6; deanDemRun refuses a mismatch).
# Item 8 (Di Carlo et al. 2007, PNAS 104:18892): they focus at the four face-centred positions,
# 0.6 +- 0.05 of the half-width from the centre (flow-validation.md item 8: the tolerance).
# H = 60 um, water, U_m = 0.8333 m/s (Re_c = rho U_m H / mu = 50; U_mean = U_m / 2.09626, White
# 1991 Eq. 3-48/3-49). tau_p = 4.5e-6 s (9 um), dt = 1e-4 s (the exponential integrator is exact
# in the drag relaxation; the lift changes over ~1 um, 1e-3 um per step). Lateral drift ~ f_L x 20
# mm/s: the particles reach the ring near 0.6 within ~0.1 s and then move along it to the face
# centres (the slower second stage, where the lift along the ring is 0.004-0.017): END_TIME,
# default 2 s. With the H = 40 map all 36 are on the face centres at 0.5 s already (ctest runs
# 2 s, ~2 CPU s); with the H = 24 map they end on the diagonals and at (0.37, 0.55) instead
# (docs/lift-dns.md says why).
# PASS: every particle ends with its larger |offset| / (H/2) within 0.6 +- 0.05
# and its smaller one below 0.1 (on a face-centre line).
# Usage: liftMapFocusing.sh DEANDEMRUN WORK_DIR MAP_BLOCK [DIAMETER [END_TIME]]
set -uo pipefail
run=$1 work=$2 block=$3 diameter=${4:-10e-6} endTime=${5:-2}
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
rm -rf "$work"; mkdir -p "$work/constant"
{
cat <<EOT
FoamFile { version 2.0; format ascii; class dictionary; object demProperties; }
contactModel hertzMindlinTsuji;
hertzMindlinTsujiCoeffs { normalForce tensionAllowed; tangentialDamping seed; }
materials { bead { density 1000; youngsModulus 1e7; poissonRatio 0.3; } }
interactions { bead-bead { restitution 0.5; friction 0.3; } }
domain { lo (0 0 0); hi (60e-6 1e-3 60e-6); periodic (y); }
bodyForces { gravity (0 0 0); centrifugal none; }
coupling
{
    mode analytic;
    analyticCoeffs
    {
        duct straight; centre (30e-6 0 30e-6); streamAxis y; widthAxis x;
        width 60e-6; height 60e-6; meanVelocity 0.397534; fluidDensity 1000; viscosity 1e-3;
        drag schillerNaumann; undisturbedFlowForce yes; buoyancy yes; saffmanMei no;
EOT
grep -v '^//' "$block"
cat <<EOT
    }
}
particles
{
    beads
    {
        type lattice; material bead;
        latticeCoeffs { lo (12e-6 0 12e-6); hi (48e-6 48e-6 48e-6); spacing 12e-6; diameter $diameter; jitter 0.08; seed 3; }
        velocity uniform; uniformCoeffs { value (0 0 0); }
    }
}
neighbourSearch { skin 1e-7; }
time { deltaT 1e-4; endTime $endTime; timeStepGuard { fraction 0.2; referenceVelocity 0; } }
output { writeInterval 0.5; vtk no; progressInterval 5000; }
EOT
} > "$work/constant/demProperties"
"$run" -case "$work" > "$work/log" 2>&1 || { echo "run failed:"; tail -5 "$work/log"; echo "lift map focusing: FAIL"; exit 1; }
# the last write (file names are times: sort them as numbers, not as text)
last=$(for g in "$work"/postProcessing/section/*.csv; do basename "$g" .csv; done | sort -g | tail -1)
f="$work/postProcessing/section/$last.csv"
awk -F, -v h=30e-6 'NR > 2 {
        s = ($3 < 0 ? -$3 : $3) / h; t = ($4 < 0 ? -$4 : $4) / h;
        big = (s > t ? s : t); small = (s > t ? t : s); n++; sum += big;
        if (big > 0.55 && big < 0.65 && small < 0.1) ok++;
        else if (bad < 5) { printf "  off: s %.3f t %.3f\n", s, t; bad++ }
        if (big > mx) mx = big; if (mn == "" || big < mn) mn = big
    } END {
        printf "%d particles: larger offset / (H/2) mean %.4f, range %.4f .. %.4f; %d at a face-centred focus\n", n, sum / n, mn, mx, ok;
        print (n > 0 && ok == n ? "lift map focusing: PASS" : "lift map focusing: FAIL")
    }' "$f"
