#include "DrivingForce.H"
#include "evaluateCoupled.H"
#include "IFstream.H"
#include "OFstream.H"

#include <limits>

namespace Foam
{
namespace deanDem
{

namespace
{

vector unitVector(const dictionary& d, const word& key)
{
    const vector v = d.get<vector>(key);
    if (mag(v) < VSMALL)
    {
        FatalIOErrorInFunction(d)
            << key << " = " << v << " is not allowed (must be a non-zero vector)"
            << exit(FatalIOError);
    }
    return v/mag(v);
}

scalar positive(const dictionary& d, const word& key, const char* what)
{
    const scalar v = d.get<scalar>(key);
    if (!(v > 0))
    {
        FatalIOErrorInFunction(d)
            << key << " = " << v << " is not allowed (must be > 0; " << what << ")"
            << exit(FatalIOError);
    }
    return v;
}

} // End anonymous namespace


DrivingForce::DrivingForce(const volVectorField& U, const dictionary& parent)
:
    mesh_(U.mesh()),
    kind_(Kind::straight),
    Ubar_(0),
    relaxation_(1),
    axis_(0, 0, 1),
    origin_(Zero),
    R0_(1),
    direction_(1, 0, 0),
    G_(0),
    dG_(0),
    we_(U.mesh().nCells(), Zero),
    w_(U.mesh().nCells(), 1.0),
    sumWV_(0),
    u1_
    (
        // Written with the fields: it is state (see write()).
        IOobject
        (
            "Uresponse", U.time().timeName(), U.mesh(),
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        U           // same patch types (walls, cyclics) as U
    ),
    a_(0)
{
    const fvMesh& mesh = mesh_;
    u1_ = dimensionedVector(U.dimensions(), Zero);
    // Restart: the response of the last step, if it was written. The solve
    // of u1 depends on the u1 it starts from, the previous step's: a vector
    // equation is solved component by component, and across a rotational
    // cyclic (or processorCyclic) patch the other components of the
    // neighbour value enter the source explicitly, from the field at entry
    // (fvMatrix::solveSegregated, addBoundarySource). Started from zero
    // instead, the first restarted step of coupledDuct had G off by 8e-5
    // and the mean particle velocity 1.8e-5 after the next step.
    IOobject u1Header
    (
        "Uresponse", U.time().timeName(), U.mesh(),
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (u1Header.typeHeaderOk<volVectorField>(true))
    {
        u1_ == volVectorField(u1Header, U.mesh());
        evaluateCoupled(u1_);   // as decomposePar left them: evaluateCoupled.H
        Info<< "drivingForce: response field Uresponse read from "
            << U.time().timeName() << endl;
    }
    const dictionary& d = parent.subDict("drivingForce");

    const word type = d.get<word>("type");
    if (type == "none")
    {
        kind_ = Kind::none;
    }
    else if (type == "straight")
    {
        kind_ = Kind::straight;
    }
    else if (type == "azimuthal")
    {
        kind_ = Kind::azimuthal;
    }
    else
    {
        FatalIOErrorInFunction(d)
            << "type '" << type << "' is not allowed (one of: none, straight, azimuthal)"
            << exit(FatalIOError);
    }

    Ubar_ = positive(d, "Ubar", "target bulk velocity, m/s");
    relaxation_ = d.getOrDefault<scalar>("relaxation", 1.0);
    if (!(relaxation_ > 0 && relaxation_ <= 1))
    {
        FatalIOErrorInFunction(d)
            << "relaxation = " << relaxation_
            << " is not allowed (must be in (0, 1])" << exit(FatalIOError);
    }
    G_ = d.getOrDefault<scalar>("initialGradient", 0.0);

    // Keys that belong to the other kind are errors, not silently ignored.
    const wordList straightKeys{"direction"};
    const wordList azimuthalKeys{"axis", "origin", "R0"};
    for (const word& k : d.toc())
    {
        const bool ok =
            k == "type" || k == "Ubar" || k == "relaxation" || k == "initialGradient"
         || (kind_ == Kind::straight && straightKeys.found(k))
         || (kind_ == Kind::azimuthal && azimuthalKeys.found(k));
        if (!ok)
        {
            FatalIOErrorInFunction(d)
                << "key '" << k << "' is not allowed for type " << type
                << " (allowed: type Ubar relaxation initialGradient "
                << (kind_ == Kind::straight ? "direction"
                  : kind_ == Kind::azimuthal ? "axis origin R0" : "")
                << ")" << exit(FatalIOError);
        }
    }

    const vectorField& C = mesh.C().primitiveField();
    if (kind_ == Kind::none)
    {
        we_ = vector::zero;
        w_ = 1.0;
        G_ = 0;
    }
    else if (kind_ == Kind::straight)
    {
        direction_ = unitVector(d, "direction");
        we_ = direction_;
        w_ = 1.0;
    }
    else
    {
        axis_ = unitVector(d, "axis");
        origin_ = d.get<point>("origin");
        R0_ = positive(d, "R0", "reference radius of the gradient, m");
        forAll(C, celli)
        {
            const vector x = C[celli] - origin_;
            const vector rVec = x - (x & axis_)*axis_;
            const scalar r = mag(rVec);
            if (r < SMALL*R0_)
            {
                FatalIOErrorInFunction(d)
                    << "cell " << celli << " at " << C[celli]
                    << " lies on the axis (origin " << origin_ << ", axis " << axis_
                    << "): the azimuthal force (R0/r) is singular there"
                    << exit(FatalIOError);
            }
            w_[celli] = R0_/r;
            we_[celli] = w_[celli]*((axis_ ^ rVec)/r);
        }
    }
    sumWV_ = gSum(w_*mesh.V().field());

    // Restart: the gradient reached at the start time, if it was written.
    IFstream is(mesh.time().timePath()/"uniform"/"drivingForce");
    if (is.good())
    {
        dictionary props(is);
        G_ = props.get<scalar>("gradient");
        dG_ = 0;
        Info<< "drivingForce: gradient " << G_ << " read from "
            << is.name() << endl;
    }
}


tmp<volVectorField::Internal> DrivingForce::source()
{
    G_ += dG_;
    dG_ = 0;
    tmp<volVectorField::Internal> tS
    (
        new volVectorField::Internal
        (
            IOobject("drivingForce", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedVector(dimVelocity/dimTime, Zero)
        )
    );
    tS.ref().field() = G_*we_;
    return tS;
}


scalar DrivingForce::bulkVelocity(const volVectorField& U) const
{
    const scalarField& V = mesh_.V().field();
    return gSum((we_ & U.primitiveField())*V)/sumWV_;
}


volVectorField& DrivingForce::response()
{
    // Zero history: op u1 = w e is the response to a source change alone.
    // The old time made first: fvm::ddt would otherwise make it a copy of u1,
    // zero only at a start from zero (a restart reads u1).
    u1_.oldTime();
    volVectorField* f = &u1_;
    for (label i = 0; i < u1_.nOldTimes(); ++i)
    {
        f = &f->oldTime();
        *f = dimensionedVector(f->dimensions(), Zero);
    }
    return u1_;
}


void DrivingForce::updateResponse(fvVectorMatrix& op)
{
    if (kind_ == Kind::none)
    {
        return;
    }
    volVectorField::Internal src
    (
        IOobject("drivingForceUnit", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedVector(dimVelocity/dimTime, Zero)
    );
    src.field() = we_;
    fvVectorMatrix eqn(op == src);
    // The operator (ddt + diffusion) is symmetric: PCG/DIC, to a relative
    // tolerance of 1e-3 only: u1 scales the Newton step on the flow rate; its
    // error changes the convergence rate, not the converged flow (dG -> 0
    // there whatever u1 is). fvSolution may override with a "Uresponse" entry.
    dictionary controls;
    if (mesh_.solutionDict().subDict("solvers").found("Uresponse"))
    {
        controls = mesh_.solverDict("Uresponse");
    }
    else
    {
        controls.add("solver", word("PCG"));
        controls.add("preconditioner", word("DIC"));
        controls.add("tolerance", 0.0);
        controls.add("relTol", 1e-3);
    }
    eqn.solve(controls);
    a_ = bulkVelocity(u1_);
    if (!(a_ > 0))
    {
        FatalErrorInFunction
            << "the momentum operator's response to the driving force has"
            << " bulk velocity " << a_ << " (must be > 0)" << exit(FatalError);
    }
}


void DrivingForce::correct(volVectorField& U)
{
    if (kind_ == Kind::none)
    {
        return;
    }
    const scalar ub = bulkVelocity(U);
    dG_ = relaxation_*(Ubar_ - ub)/a_;

    U.primitiveFieldRef() += dG_*u1_.primitiveField();
    U.correctBoundaryConditions();
}


void DrivingForce::write() const
{
    const fileName dir(mesh_.time().timePath()/"uniform");
    mkDir(dir);
    OFstream os(dir/"drivingForce");
    // All the digits whatever writePrecision is: a restart continues the run
    // only if it reads back the G the run held.
    os.precision(std::numeric_limits<scalar>::max_digits10);
    os  << "// written by deanFoam: driving gradient at R0 [m/s^2]" << nl
        << "gradient " << G_ + dG_ << ";" << nl;
}


void DrivingForce::report(Ostream& os) const
{
    if (kind_ == Kind::none)
    {
        os  << "drivingForce: none (inlet/outlet duct), velocity scale";
    }
    else if (kind_ == Kind::straight)
    {
        os  << "drivingForce: straight, f = G e, e = " << direction_;
    }
    else
    {
        os  << "drivingForce: azimuthal, f = G (R0/r) e_theta, axis " << axis_
            << " through " << origin_ << ", R0 = " << R0_;
    }
    os  << ", target Ubar = " << Ubar_ << " m/s, relaxation " << relaxation_
        << ", initial G = " << G_ << nl;
}

} // End namespace deanDem
} // End namespace Foam
