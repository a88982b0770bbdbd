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
        field (both paths must agree, whatever the field's point values);
      - for the points inside: with exact nodal values of a linear field f
        (f at the cell centre and at the mesh points), CellTets::interpolate
        equals f(p) to 1e-12 (relative to f's range over the mesh). The
        analytic reference: barycentric (P1) interpolation on a tet is exact
        for linear functions, and cellPoint is that interpolation on the
        tet (cell centre, face triangle). Round-off: weights O(1) from
        inv(T) (p - d), ~1e-15; 1e-12 leaves ~1e3 ulp.
    With -umScale (cellTets.sh's second case: the same block scaled by 1e-5,
    cells of ~2.5 um): OpenFOAM's pointToBarycentric calls every tet
    degenerate there (|det| < SMALL absolute, asserted, so the case tests
    that regime) and cellPointWeight gives 1/4 weights; CellTets uses the
    relative test (CellTets.H) and is checked against the exact linear
    interpolation above and pointInCell, not against cellPointWeight's
    weights (their error on the linear field is printed, for the record).
    And a mesh flagged moving is refused with CellTets' FatalError.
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
    argList::addBoolOption
    (
        "umScale",
        "um cells: compare with the exact linear interpolation, not cellPointWeight"
    );
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const bool umScale = args.found("umScale");
    Foam::deanDem::CellTets tets(mesh);
    Random rnd(20261214);

    // A linear field, its point values by volPointInterpolation as
    // interpolationCellPoint takes them (inverse-distance weights: not exact
    // for a linear field on this skewed mesh, but both paths must agree).
    volScalarField f
    (
        IOobject("f", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("zero", dimless, 0)
    );
    // In the mesh's length scale L, so f varies by O(1) across the mesh at any
    // scale (on the um mesh a field in metres would vary by 1e-5 only, and a
    // wrong weight would hide under the 1e-12).
    const scalar L = mag(mesh.bounds().span());
    const point x0 = mesh.bounds().min();
    const vector grad(1/L, 2/L, -3/L);
    auto fExact = [&](const point& x) { return 1 + (grad & (x - x0)); };
    const vectorField& C = mesh.C().primitiveField();
    f.primitiveFieldRef() = 1 + ((C - x0) & grad);
    f.correctBoundaryConditions();
    interpolationCellPoint<scalar> fi(f);
    const pointScalarField fp(volPointInterpolation::New(mesh).interpolate(f));
    // The exact nodal values: f at the cell centres (the tets' apex) and points.
    const scalarField fcExact(1 + ((mesh.cellCentres() - x0) & grad));
    const scalarField fpExact(1 + ((mesh.points() - x0) & grad));
    // range of f over the mesh: the scale of the exact-interpolation error
    const scalar fRange = mag(grad)*L;

    // The regime: on the um mesh every tet must be degenerate by OpenFOAM's
    // absolute test (else the case would not test CellTets' relative one); on
    // the mm mesh none.
    label nTets = 0, nAbsDegenerate = 0;
    forAll(mesh.cells(), celli)
    {
        for (const tetIndices& tetIs : polyMeshTetDecomposition::cellTetIndices(mesh, celli))
        {
            barycentric bary;
            ++nTets;
            if (mag(tetIs.tet(mesh).pointToBarycentric(mesh.cellCentres()[celli], bary)) < SMALL) ++nAbsDegenerate;
        }
    }
    Info<< "cell tets: " << nTets << " tets, " << nAbsDegenerate
        << " with |det| < SMALL (OpenFOAM's degenerate)" << nl;
    const bool regimeOk = umScale ? (nAbsDegenerate == nTets) : (nAbsDegenerate == 0);
    if (!regimeOk) Info<< "cell tets: the mesh is not in the regime this case tests (-umScale " << umScale << ")" << nl;

    label nTested = 0, nInside = 0, nBadInside = 0, nBadTet = 0, nBadWeight = 0, nBadValue = 0;
    label nBadExact = 0;
    scalar maxW = 0, maxV = 0, maxE = 0, maxEFoam = 0;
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
            // exact linear interpolation (header comment), both meshes
            const scalar e = mag(Foam::deanDem::CellTets::interpolate(s, fcExact, fpExact) - fExact(p))/fRange;
            maxE = max(maxE, e);
            if (e > 1e-12 && nBadExact++ < 5) Info<< "linear field not reproduced: error " << e << " in cell " << celli << " point " << p << nl;
            {
                const barycentric& wf = cpw.weights();
                const triFace& tf = cpw.faceVertices();
                const scalar vf = fcExact[celli]*wf[0] + fpExact[tf[0]]*wf[1] + fpExact[tf[1]]*wf[2] + fpExact[tf[2]]*wf[3];
                maxEFoam = max(maxEFoam, mag(vf - fExact(p))/fRange);
            }
            if (umScale) continue;  // cellPointWeight is degenerate there (header comment)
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
        << ", max relative value difference " << maxV << nl
        << "cell tets: linear field, exact nodal values: max error " << maxE
        << " (CellTets), " << maxEFoam << " (OpenFOAM's cellPointWeight), relative to f's range" << nl;
    // not vacuous: a good share of the points must be inside (about a fifth are, the box
    // grown by a fifth each side and a skewed cell filling part of its box)
    // A moving mesh is refused (CellTets.H caches a static mesh's tets): the
    // FatalError, thrown here, names the cause.
    bool refusedMoving = false;
    mesh.moving(true);
    FatalError.throwExceptions();
    try
    {
        tets.inside(mesh.C()[0], 0);
    }
    catch (const Foam::error& e)
    {
        refusedMoving = e.message().find("static mesh") != std::string::npos;
        Info<< "cell tets: the FatalError: " << e.message().c_str() << nl;
    }
    FatalError.dontThrowExceptions();
    mesh.moving(false);
    Info<< "cell tets: moving mesh refused with the static-mesh FatalError: " << refusedMoving << nl;
    const bool ok = refusedMoving && regimeOk && nInside > nTested/10 && nBadInside == 0 && nBadTet == 0
        && nBadWeight == 0 && nBadValue == 0 && nBadExact == 0;
    Info<< "cell tets: " << (ok ? "PASS" : "FAIL") << endl;
    return ok ? 0 : 1;
}
