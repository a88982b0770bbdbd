/*---------------------------------------------------------------------------*\
    coupling.cellTets: coupling/deanFoam/CellTets.H against the OpenFOAM code
    it replaces, on the case given by -case (cellTets.sh: a warped, skewed
    block, so faces are not planar and the tet decomposition is not the
    cells' face planes).

    For random points in and around every cell (its bounding box grown by a
    fifth, so many points fall in neighbours or outside):
      - CellTets::inside(p, c) == polyMesh::pointInCell(p, c) (CELL_TETS),
        every point, no tolerance (same tets, same expressions);
      - for the points inside: the same tet (face vertices identical) and
        weights within 1e-12 of cellPointWeight's (round-off: our build may
        contract multiply-adds that Debian's libOpenFOAM does not; weights
        are O(1), so 1e-12 is ~1e4 ulp), and CellTets::interpolate equal to
        interpolationCellPoint::interpolate to 1e-12 relative on a linear
        field (which cellPoint reproduces).
    Prints "cell tets: PASS" or the first failures.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "CellTets.H"
#include "cellPointWeight.H"
#include "interpolationCellPoint.H"
#include "volPointInterpolation.H"
#include "Random.H"

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    Foam::deanDem::CellTets tets(mesh);
    Random rnd(20261214);

    // A linear field: its cellPoint interpolation at any point is exact
    // away from boundaries, and both paths must agree everywhere anyway.
    volScalarField f
    (
        IOobject("f", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("zero", dimless, 0)
    );
    const vectorField& C = mesh.C().primitiveField();
    f.primitiveFieldRef() = 1 + C.component(0) + 2*C.component(1) - 3*C.component(2);
    f.correctBoundaryConditions();
    interpolationCellPoint<scalar> fi(f);
    const pointScalarField fp(volPointInterpolation::New(mesh).interpolate(f));

    label nTested = 0, nInside = 0, nBadInside = 0, nBadTet = 0, nBadWeight = 0, nBadValue = 0;
    scalar maxW = 0, maxV = 0;
    forAll(mesh.cells(), celli)
    {
        const boundBox bb(mesh.cells()[celli].points(mesh.faces(), mesh.points()), false);
        const vector grow = 0.2*bb.span();
        for (label k = 0; k < 40; ++k)
        {
            const vector r(rnd.sample01<scalar>(), rnd.sample01<scalar>(), rnd.sample01<scalar>());
            const point p = bb.min() - grow + cmptMultiply(r, bb.span() + 2*grow);
            ++nTested;
            const bool ref = mesh.pointInCell(p, celli);
            if (tets.inside(p, celli) != ref)
            {
                if (nBadInside++ < 5) Info<< "inside differs: cell " << celli << " point " << p << " pointInCell " << ref << nl;
                continue;
            }
            if (!ref) continue;
            ++nInside;
            const cellPointWeight cpw(mesh, p, celli);
            const Foam::deanDem::CellPointSample s = tets.weights(p, celli);
            if (s.fv != cpw.faceVertices())
            {
                if (nBadTet++ < 5) Info<< "tet differs: cell " << celli << " point " << p << nl;
                continue;
            }
            scalar dw = 0;
            for (direction j = 0; j < 4; ++j) dw = max(dw, mag(s.w[j] - cpw.weights()[j]));
            maxW = max(maxW, dw);
            if (dw > 1e-12 && nBadWeight++ < 5) Info<< "weights differ by " << dw << " in cell " << celli << nl;
            const scalar a = Foam::deanDem::CellTets::interpolate(s, f.primitiveField(), fp.primitiveField());
            const scalar b = fi.interpolate(cpw);
            const scalar dv = mag(a - b)/max(mag(b), SMALL);
            maxV = max(maxV, dv);
            if (dv > 1e-12 && nBadValue++ < 5) Info<< "value differs by " << dv << " in cell " << celli << nl;
        }
    }
    Info<< "cell tets: " << nTested << " points, " << nInside << " inside their cell; inside() differs "
        << nBadInside << ", tet differs " << nBadTet << ", max weight difference " << maxW
        << ", max relative value difference " << maxV << nl;
    // not vacuous: a good share of the points must be inside (about a fifth are, the box
    // grown by a fifth each side and a skewed cell filling part of its box)
    const bool ok = nInside > nTested/10 && nBadInside == 0 && nBadTet == 0 && nBadWeight == 0 && nBadValue == 0;
    Info<< "cell tets: " << (ok ? "PASS" : "FAIL") << endl;
    return ok ? 0 : 1;
}
