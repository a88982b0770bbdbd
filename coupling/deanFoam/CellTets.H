/*---------------------------------------------------------------------------*\
    deanFoam: the tetrahedra of OpenFOAM's cell decomposition, cached per cell
    for the particle coupling's point location and cellPoint sampling.

    OpenFOAM's own calls rebuild the cell's tets on every call:
    polyMesh::pointInCell (CELL_TETS) walks polyMeshTetDecomposition::findTet,
    assembling each tet from the mesh and normalising its four face normals for
    tetrahedron::inside, and cellPointWeight allocates the cell's
    List<tetIndices> and inverts each tet's matrix for pointToBarycentric. On
    the Goldschmidt benchmark (bench/coupled) these were the largest part of
    the coupling's cost (perf: findTet alone a fifth of the run).

    Here each visited cell's tets are assembled once (the mesh is static:
    a moving or changing mesh is a FatalError), in the same order (the cell's
    faces, then tetPti = 1 .. nPoints - 2, as findTet and cellTetIndices) and
    with the same expressions (the unit normal S/(|S| + VSMALL) against SMALL;
    the barycentric inverse of tetrahedron::pointToBarycentric and
    cellPointWeight's tolerance test), so the cell found and the weights are
    OpenFOAM's to round-off wherever OpenFOAM's tets are not degenerate
    (|det| >= SMALL: hex cells above about 12.6 um). A point in no
    tet of the cell (within the tolerance) takes the nearest tet, as
    cellPointWeight's fallback does.

    One intended difference: the degenerate tet. pointToBarycentric calls a
    tet degenerate when its determinant (six times its volume) is below the
    ABSOLUTE SMALL = 1e-15 m^3 and returns weights 1/4 each; cellPointWeight
    then accepts that tet (its own test, |det|/V_cell > tol, is relative) and
    samples the mean of the tet's four values. A hex cell's tets have
    |det| ~ V_cell/2, so every cell under about (12.6 um)^3 is "degenerate" by
    that test: on coupledDuct's 12.5 x 11.6 x 12.5 um cells (det ~ 9e-16)
    OpenFOAM's own cellPointWeight gives 1/4 weights everywhere. Here the degeneracy test is
    cellPointWeight's relative one, |det|/V_cell > tol, for both the inverse
    and the skip, so um cells interpolate like mm cells. (Barycentric
    interpolation on a tet reproduces a linear field from its nodal values
    exactly; tests/coupling/testCellTets.C checks that on a um-scaled mesh,
    and the match with OpenFOAM on the unit-scale one.) A tet that is
    degenerate by the relative test (flat, zero volume) is skipped in the
    search and, if it is the nearest one, gets 1/4 weights as in OpenFOAM.
\*---------------------------------------------------------------------------*/

#ifndef deanDemCellTets_H
#define deanDemCellTets_H

#include "fvCFD.H"
#include "cellPointWeight.H"
#include "polyMeshTetDecomposition.H"

#include <vector>

namespace Foam
{
namespace deanDem
{

// The cellPoint weights of one point: the cell value's weight w[0] and those of
// the tet's three face points fv (interpolationCellPoint::interpolate(cpw)).
struct CellPointSample
{
    label cell = -1;
    barycentric w;
    triFace fv;
};

class CellTets
{
    struct Tet
    {
        vector n[4];      // tetrahedron::inside's unit normals Sa .. Sd
        point b, c;       // and its plane base points (b_ for 0, 2, 3; c_ for 1)
        tensor invT;      // pointToBarycentric's inverse (zero when degenerate)
        bool regular;     // |det|/V_cell > cellPointWeight::tol (see above)
        point d;
        triFace tri;      // tetIndices::faceTriIs
    };

    const polyMesh& mesh_;
    std::vector<label> start_;  // first tet of each cell in tets_, -1: not built yet
    std::vector<label> count_;
    std::vector<Tet> tets_;

    void build(label celli)
    {
        const cell& cFaces = mesh_.cells()[celli];
        const scalar cellVolume = mesh_.cellVolumes()[celli];
        start_[celli] = label(tets_.size());
        label n = 0;
        for (const label facei : cFaces)
        {
            const face& f = mesh_.faces()[facei];
            for (label tetPti = 1; tetPti < f.size() - 1; ++tetPti)
            {
                const tetIndices tetIs(celli, facei, tetPti);
                const tetPointRef t = tetIs.tet(mesh_);
                Tet T;
                const vector S[4] = {t.Sa(), t.Sb(), t.Sc(), t.Sd()};
                for (int k = 0; k < 4; ++k)
                {
                    T.n[k] = S[k];
                    T.n[k] /= (Foam::mag(T.n[k]) + VSMALL);
                }
                T.b = t.b();
                T.c = t.c();
                const vector e0(t.a() - t.d());
                const vector e1(t.b() - t.d());
                const vector e2(t.c() - t.d());
                const tensor m
                (
                    e0.x(), e1.x(), e2.x(),
                    e0.y(), e1.y(), e2.y(),
                    e0.z(), e1.z(), e2.z()
                );
                const scalar detT = det(m);
                // cellPointWeight's own (relative) test, not pointToBarycentric's
                // absolute |det| < SMALL (header comment).
                T.regular = Foam::mag(detT/cellVolume) > cellPointWeight::tol;
                T.invT = T.regular ? inv(m, detT) : tensor(Zero);
                T.d = t.d();
                T.tri = tetIs.faceTriIs(mesh_);
                tets_.push_back(T);
                ++n;
            }
        }
        count_[celli] = n;
    }

    const Tet* cellTets(label celli, label& n)
    {
        // The cache is the mesh's at its first use: a mesh that moves or
        // changes would leave it stale (wrong cells, wrong weights).
        if (mesh_.moving() || mesh_.changing())
        {
            FatalErrorInFunction
                << "deanFoam's particle coupling caches the cell tetrahedra of a"
                << " static mesh (CellTets.H), but mesh " << mesh_.name()
                << " is " << (mesh_.moving() ? "moving" : "changing topology")
                << " at time " << mesh_.time().timeName()
                << ". Only static meshes are supported." << exit(FatalError);
        }
        if (start_[celli] < 0)
        {
            build(celli);
        }
        n = count_[celli];
        return tets_.data() + start_[celli];
    }

public:

    explicit CellTets(const polyMesh& mesh)
    :
        mesh_(mesh),
        start_(mesh.nCells(), -1),
        count_(mesh.nCells(), 0)
    {}

    // polyMesh::pointInCell(p, celli) in its default CELL_TETS mode.
    bool inside(const point& p, label celli)
    {
        label n;
        const Tet* T = cellTets(celli, n);
        for (label i = 0; i < n; ++i)
        {
            const Tet& t = T[i];
            if
            (
                !(((p - t.b) & t.n[0]) > SMALL)
             && !(((p - t.c) & t.n[1]) > SMALL)
             && !(((p - t.b) & t.n[2]) > SMALL)
             && !(((p - t.b) & t.n[3]) > SMALL)
            )
            {
                return true;
            }
        }
        return false;
    }

    // cellPointWeight(mesh, p, celli): the same tet and weights (but for the
    // degenerate tet, header comment).
    CellPointSample weights(const point& p, label celli)
    {
        CellPointSample s;
        s.cell = celli;
        label n;
        const Tet* T = cellTets(celli, n);
        const scalar tol = cellPointWeight::tol;
        for (label i = 0; i < n; ++i)
        {
            const Tet& t = T[i];
            if (!t.regular)
            {
                continue;
            }
            const vector res = t.invT & (p - t.d);
            const scalar u = res.x(), v = res.y(), w = res.z();
            if ((u + tol > 0) && (v + tol > 0) && (w + tol > 0) && (u + v + w < 1 + tol))
            {
                s.w = barycentric(u, v, w, 1 - cmptSum(res));
                s.fv = t.tri;
                return s;
            }
        }
        // In no tet: the nearest one (first of equals), its barycentric
        // coordinates whatever their sign, as cellPointWeight's fallback.
        const point& a = mesh_.cellCentres()[celli];
        scalar minDist = VGREAT;
        label nearest = 0;
        for (label i = 0; i < n; ++i)
        {
            const scalar dist = tetPointRef(a, T[i].b, T[i].c, T[i].d).nearestPoint(p).distance();
            if (dist < minDist)
            {
                minDist = dist;
                nearest = i;
            }
        }
        const Tet& t = T[nearest];
        if (t.regular)
        {
            const vector res = t.invT & (p - t.d);
            s.w = barycentric(res.x(), res.y(), res.z(), 1 - cmptSum(res));
        }
        else
        {
            s.w = barycentric(0.25, 0.25, 0.25, 0.25);
        }
        s.fv = t.tri;
        return s;
    }

    // interpolationCellPoint<Type>::interpolate(cpw), given the cell field and
    // its volPointInterpolation.
    template<class Type>
    static Type interpolate
    (
        const CellPointSample& s,
        const Field<Type>& cellValues,
        const Field<Type>& pointValues
    )
    {
        Type t = cellValues[s.cell]*s.w[0];
        t += pointValues[s.fv[0]]*s.w[1];
        t += pointValues[s.fv[1]]*s.w[2];
        t += pointValues[s.fv[2]]*s.w[3];
        return t;
    }
};

} // End namespace deanDem
} // End namespace Foam

#endif
