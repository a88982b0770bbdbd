#!/bin/bash
# Flow-validation item 9 (Bhagat, Kuntaegowdanahalli & Papautsky 2008, Lab Chip 8:1906): in a
# 100 (radial) x 50 um spiral channel at De = 0.47, 7.32 um beads focus in one stream near the
# inner wall within 5 loops, 1.9 um beads do not focus. Here: coupling mode analytic (Poiseuille +
# first-order Dean field, dem/fluid/DeanFlow.hpp) in a curved duct of constant radius, the lift
# from our aspect-ratio-2 map (tools/liftDns/data, MAP_BLOCK: Re_c 6.66, a/H 0.146), both bead
# sizes in one run, released on jittered lattices across the section.
#
# Scene (docs/lift-dns.md "Aspect ratio 2: Bhagat 2008"): the paper's flow rate and loop radii
# could not be read here; R = 3 mm is assumed (stated, not Bhagat's number) and U follows from
# De = Re sqrt(D_h / 2R) = 0.47: D_h = 66.67 um, Re = 4.459, U_mean = 0.066882 m/s (Q = 20.1
# uL/min), U_m = 1.9918 U_mean = 0.13322 m/s (White 1991 Eq. 3-48/3-49, aspect ratio 2), Re_c =
# rho U_m H / mu = 6.661 with H = 50 um. Water (1000 kg/m^3, 1e-3 Pa s), polystyrene beads
# (1050 kg/m^3) under gravity (settling 1.5 um/s for 7.32 um: < 2.1 um over the run).
# Length: 5 loops of R = 3 mm = 94.25 mm of channel, END_TIME = 94.25 mm / U_mean = 1.409 s (the
# mean fluid residence time; a bead at the focus moves at 0.64 U_m = 1.27 U_mean, so it has
# travelled more than 5 loops by then: the criterion is checked at the end of 5 loops of
# residence, the later and easier of the two; docs/lift-dns.md).
# The 1.9 um beads (a/H = 0.038, below the map's 0.146 +- 1 %) get the same map under Di Carlo
# 2009's F_L = f_L rho U_m^2 a^4 / H^2 (`sizeRatioExtension a4Scaling`, the stated assumption);
# between the map's outer points (x_s 0.875, x_t 0.75) and the wall the edge value is held
# (`outsideMap holdEdge`, stated). The deanDemRun log prints both.
#
# PASS CRITERION (fixed before the first run, 2026-12-22):
#   7.32 um: every bead ends with s <= -20 um (within the inner 30 % of the width, the inner wall
#            at s = -50 um) and the band of their s (max - min) is <= 14.64 um (two diameters);
#   1.9 um:  their s spreads over at least half the width (max - min >= 50 um): not focused.
# Both must hold for "spiral sorting: PASS".
# LIFT = map (default): the inertialLift block from MAP_BLOCK; none: no inertial lift (the
# negative control: the 7.32 um beads must then fail).
# Usage: spiralSorting.sh DEANDEMRUN WORK_DIR MAP_BLOCK [END_TIME [LIFT [SIZE]]]
#   SIZE = ci (default): 80 beads of each size (9 um lattices, 2 cells along the flow; ~3 CPU s);
#   full: 160 of 7.32 um (4 cells along the flow) and 640 of 1.9 um (4.5 um lattice).
# The assumed radius, for the sensitivity study of docs/lift-dns.md: SPIRAL_RADIUS (m, default
# 3e-3) and SPIRAL_MEAN_VELOCITY (m/s, default 0.066882, De = 0.47 at 3 mm) move the sector, the
# bead lattices and the flow together; END_TIME and MAP_BLOCK (its Re_c range must hold the
# run's) are the caller's. SPIRAL_WALL_CORRECTION (none, the default, or faxenBrenner): the walls'
# resistance to the beads' migration (dem/fluid/WallMobility.hpp).
set -uo pipefail
run=$1 work=$2 block=$3 endTime=${4:-1.409} lift=${5:-map} size=${6:-ci}
case $size in
    ci)   bigHiY=0.028e-3 smallSpacing=9e-6 smallJitter=0.1 ;;
    full) bigHiY=0.046e-3 smallSpacing=4.5e-6 smallJitter=0.1 ;;
    *) echo "spiralSorting.sh: SIZE must be ci or full, got '$size'"; exit 2 ;;
esac
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
rm -rf "$work"; mkdir -p "$work/constant"
R=${SPIRAL_RADIUS:-3e-3}
U=${SPIRAL_MEAN_VELOCITY:-0.066882}
wall=${SPIRAL_WALL_CORRECTION:-none}
# the sector and the lattices at radius R: radial R -+ 50 um (lattices R -+ 45 um), the sector's
# bounding box in y scaled with the outer radius (0.43 mm at R = 3 mm)
read -r rIn rOut lIn lOut yHi <<<"$(awk -v R="$R" 'BEGIN { printf "%.6g %.6g %.6g %.6g %.6g", R - 50e-6, R + 50e-6, R - 45e-6, R + 45e-6, 0.43e-3 * (R + 50e-6) / 3.05e-3 }')"
liftBlock() {
    if [ "$lift" = none ]; then echo "        inertialLift none;"; return; fi
    # the block with the two stated assumptions added inside its Coeffs dictionary
    grep -v '^//' "$block" | sed 's|^\( *\)source\(.*\)$|\1source\2\n\1outsideMap holdEdge;\n\1sizeRatioExtension a4Scaling;|'
}
{
cat <<EOT
FoamFile { version 2.0; format ascii; class dictionary; object demProperties; }
contactModel hertzMindlinTsuji;
hertzMindlinTsujiCoeffs { normalForce tensionAllowed; tangentialDamping seed; }
materials { bead { density 1050; youngsModulus 1e7; poissonRatio 0.3; } }
interactions { bead-bead { restitution 0.5; friction 0.3; } }
// 8-degree sector about the z axis (0.42 mm of channel at 3 mm: phi < 1 %), centreline radius $R,
// radial $rIn .. $rOut m, z -25 .. 25 um
domain { lo ($rIn 0 -25e-6); hi ($rOut $yHi 25e-6); rotational { sectorAngle 8; axisPoint (0 0 0); } }
bodyForces { gravity (0 0 -9.81); centrifugal none; }
coupling
{
    mode analytic;
    analyticCoeffs
    {
        duct curved; centre (0 0 0); radiusOfCurvature $R;
        width 100e-6; height 50e-6; meanVelocity $U; fluidDensity 1000; viscosity 1e-3;
        drag schillerNaumann; undisturbedFlowForce yes; buoyancy yes; saffmanMei no;
        wallCorrection $wall;
EOT
liftBlock
cat <<EOT
    }
}
particles
{
    // Cartesian blocks near theta = 0 (at y <= 0.1 mm the radius exceeds x by at most y^2/2x = 1.7 um),
    // cell centres at s = -40.5 .. 40.5 um (10), t = -13.5 .. 13.5 um (4), 2 along the flow: 80 each
    // (within the map: |s|/(W/2) <= 0.81 < 0.875, |t|/(H/2) <= 0.54 < 0.75).
    big
    {
        type lattice; material bead;
        latticeCoeffs { lo ($lIn 0.01e-3 -18e-6); hi ($lOut $bigHiY 18e-6); spacing 9e-6; diameter 7.32e-6; jitter 0.08; seed 3; }
        velocity uniform; uniformCoeffs { value (0 0 0); }
    }
    small
    {
        type lattice; material bead;
        latticeCoeffs { lo ($lIn 0.06e-3 -18e-6); hi ($lOut 0.078e-3 18e-6); spacing $smallSpacing; diameter 1.9e-6; jitter $smallJitter; seed 5; }
        velocity uniform; uniformCoeffs { value (0 0 0); }
    }
}
neighbourSearch { skin 1e-7; }
time { deltaT 1e-4; endTime $endTime; timeStepGuard { fraction 0.2; referenceVelocity 0; } }
output { writeInterval 0.1; vtk no; progressInterval 5000; }
EOT
} > "$work/constant/demProperties"
"$run" -case "$work" > "$work/log" 2>&1 || { echo "run failed:"; tail -5 "$work/log"; echo "spiral sorting: FAIL"; exit 1; }
grep -E "^inertial lift: a/H|^Inertial lift: outsideMap|Analytic field" "$work/log"
# the last write (file names are times: sort them as numbers, not as text)
last=$(for g in "$work"/postProcessing/section/*.csv; do basename "$g" .csv; done | sort -g | tail -1)
f="$work/postProcessing/section/$last.csv"
echo "section at t = $last s: $f"
awk -F, 'NR > 2 {
        big = ($2 > 5e-6); s = $3 * 1e6;
        if (big) { nb++; if (nb == 1 || s < bmin) bmin = s; if (nb == 1 || s > bmax) bmax = s; if (s > -20) out++; bs += s }
        else     { ns++; if (ns == 1 || s < smin) smin = s; if (ns == 1 || s > smax) smax = s; ss += s }
    } END {
        if (nb == 0 || ns == 0) { print "no beads of one size"; print "spiral sorting: FAIL"; exit }
        printf "7.32 um: %d beads, s from %.2f to %.2f um (band %.2f um, mean %.2f), %d outside s <= -20 um\n", nb, bmin, bmax, bmax - bmin, bs / nb, out;
        printf "1.9 um:  %d beads, s from %.2f to %.2f um (spread %.2f um, mean %.2f)\n", ns, smin, smax, smax - smin, ss / ns;
        okB = (out == 0 && bmax - bmin <= 14.64); okS = (smax - smin >= 50);
        printf "7.32 um focused near the inner wall: %s; 1.9 um not focused: %s\n", okB ? "yes" : "no", okS ? "yes" : "no";
        print (okB && okS ? "spiral sorting: PASS" : "spiral sorting: FAIL")
    }' "$f"
