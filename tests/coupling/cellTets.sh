#!/bin/bash
# coupling.cellTets: a warped, skewed 5 x 4 x 3 block (non-planar faces) for testCellTets.C,
# twice: at unit scale (CellTets against OpenFOAM's pointInCell and cellPointWeight) and
# scaled by 1e-5 (cells of ~2.5 um, where OpenFOAM's absolute degeneracy test bites;
# CellTets against the exact interpolation of a linear field, testCellTets.C -umScale).
# Usage: cellTets.sh TEST_EXE WORK_DIR   (WM_PROJECT_DIR set)
set -euo pipefail
exe=$1; work=$2
rm -rf "$work"
rc=0
for scale in 1 1e-5; do
case_dir="$work/scale$scale"
mkdir -p "$case_dir/system" "$case_dir/constant"
cd "$case_dir"
cat > system/controlDict <<'D'
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application none; startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1;
writeControl timeStep; writeInterval 1;
D
cat > system/fvSchemes <<'D'
FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; } divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
D
cat > system/fvSolution <<'D'
FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
D
cat > system/blockMeshDict <<'D'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale SCALE;
vertices ((0 0 0) (1 0.15 0) (1.25 1 0.2) (0 0.85 0) (0.1 0 1) (1 -0.1 1.3) (1.1 1.2 1) (-0.15 1 0.9));
blocks (hex (0 1 2 3 4 5 6 7) (5 4 3) simpleGrading (1 2 0.5));
edges ();
boundary ( walls { type wall; faces ((0 3 2 1) (4 5 6 7) (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); } );
D
sed -i "s/^scale SCALE;/scale $scale;/" system/blockMeshDict
blockMesh > log.blockMesh 2>&1 || { echo "cell tets: blockMesh failed (scale $scale)"; tail log.blockMesh; exit 1; }
opt=""; [ "$scale" = 1 ] || opt="-umScale"
echo "== scale $scale $opt"
# the executable's exit code is not reliable (libPstream's exit handling returns 0):
# the verdict is its PASS line
"$exe" $opt > log.cellTets 2>&1 || true
grep -q "^cell tets: PASS" log.cellTets || rc=1
grep "^cell tets\|differ\|not reproduced" log.cellTets || tail -20 log.cellTets
done
# ctest matches this line (PASS_REGULAR_EXPRESSION)
[ $rc = 0 ] && echo "cell tets: both scales PASS"
exit $rc
