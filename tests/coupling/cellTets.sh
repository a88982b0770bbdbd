#!/bin/bash
# coupling.cellTets: a warped, skewed 5 x 4 x 3 block (non-planar faces) for testCellTets.C.
# Usage: cellTets.sh TEST_EXE WORK_DIR   (WM_PROJECT_DIR set)
set -euo pipefail
exe=$1; work=$2
rm -rf "$work"; mkdir -p "$work/system" "$work/constant"
cd "$work"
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
vertices ((0 0 0) (1 0.15 0) (1.25 1 0.2) (0 0.85 0) (0.1 0 1) (1 -0.1 1.3) (1.1 1.2 1) (-0.15 1 0.9));
blocks (hex (0 1 2 3 4 5 6 7) (5 4 3) simpleGrading (1 2 0.5));
edges ();
boundary ( walls { type wall; faces ((0 3 2 1) (4 5 6 7) (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); } );
D
blockMesh > log.blockMesh 2>&1 || { echo "cell tets: blockMesh failed"; tail log.blockMesh; exit 1; }
"$exe" > log.cellTets 2>&1 || true
grep "^cell tets\|differ" log.cellTets || tail -20 log.cellTets
