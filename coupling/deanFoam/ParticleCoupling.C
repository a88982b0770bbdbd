/*---------------------------------------------------------------------------*\
    DeanDEM: the OpenFOAM side of the CFD-DEM coupling (ParticleCoupling.H,
    docs/coupling.md).
\*---------------------------------------------------------------------------*/
#include "ParticleCoupling.H"

#include "dem/fluid/SuspensionViscosity.hpp"
#include "dem/init/DuctFlow.hpp"

#include "interpolation.H"
#include "interpolationCellPoint.H"
#include "cellPointWeight.H"
#include "volPointInterpolation.H"
#include "pointFields.H"
#include "zeroGradientFvPatchFields.H"
#include "cyclicPolyPatch.H"
#include "processorCyclicPolyPatch.H"

#include "dem/io/Checkpoint.hpp"
#include "dem/io/SectionCsv.hpp"
#include "dem/parallel/Gather.hpp"
#include "dem/parallel/MpiDecomposition.hpp"
#include "dem/parallel/Slabs.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>

namespace Foam
{
namespace deanDem
{

namespace
{

double secondsSince(const std::chrono::steady_clock::time_point& t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Patch types for the coupling fields: constraint patches (cyclic, processor,
// empty, symmetry, ...) keep their type, every other patch is zeroGradient,
// so that no volume or momentum leaves through a wall while smoothing.
wordList couplingPatchTypes(const fvMesh& mesh)
{
    wordList types(mesh.boundary().size());
    forAll(mesh.boundary(), patchi)
    {
        const word& t = mesh.boundary()[patchi].type();
        types[patchi] = polyPatch::constraintType(t) ? t : word(zeroGradientFvPatchScalarField::typeName);
    }
    return types;
}

const char* modeName(ParticleCoupling::Mode m)
{
    switch (m)
    {
        case ParticleCoupling::Mode::off: return "off";
        case ParticleCoupling::Mode::oneWay: return "oneWay";
        case ParticleCoupling::Mode::twoWay: return "twoWay";
        case ParticleCoupling::Mode::fourWay: return "fourWay";
        case ParticleCoupling::Mode::prescribed: return "prescribed";
    }
    return "?";
}

template<class List>
std::string joined(const List& items)
{
    std::ostringstream os;
    bool first = true;
    for (const auto& w : items)
    {
        os << (first ? "" : ", ") << w;
        first = false;
    }
    return os.str();
}

// A word from a fixed list; anything else is fatal, naming the file, the key
// and the allowed words.
word choice(const dictionary& d, const word& key, const wordList& allowed)
{
    if (!d.found(key))
    {
        FatalIOErrorInFunction(d)
            << "key '" << key << "' is missing (one of: " << joined(allowed).c_str() << ")"
            << exit(FatalIOError);
    }
    const word w = d.get<word>(key);
    if (!allowed.found(w))
    {
        FatalIOErrorInFunction(d)
            << key << " '" << w << "' is not allowed (one of: " << joined(allowed).c_str() << ")"
            << exit(FatalIOError);
    }
    return w;
}

bool onOff(const dictionary& d, const word& key)
{
    return choice(d, key, wordList({"on", "off", "yes", "no"})) == "on"
        || d.get<word>(key) == "yes";
}

} // End anonymous namespace


ParticleCoupling::ParticleCoupling
(
    const fvMesh& mesh,
    const volVectorField& U,
    const volScalarField& p,
    const dimensionedScalar& nu,
    const scalar bulkVelocity
)
:
    mesh_(mesh),
    U_(U),
    p_(p),
    nu_(nu.value()),
    bulkVelocity_(bulkVelocity),
    alpha_
    (
        IOobject("alpha", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh,
        dimensionedScalar("one", dimless, 1),
        couplingPatchTypes(mesh)
    ),
    K_
    (
        IOobject("Kparticles", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar("zero", dimless/dimTime, 0),
        couplingPatchTypes(mesh)
    ),
    S_
    (
        IOobject("fParticles", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh,
        dimensionedVector("zero", dimVelocity/dimTime, Zero),
        couplingPatchTypes(mesh)
    ),
    mass_
    (
        IOobject("massSourceCoupling", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar("zero", dimless/dimTime, 0)
    ),
    divJ_
    (
        IOobject("divSolidFlux", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar("zero", dimless/dimTime, 0)
    ),
    nuMix_
    (
        IOobject("nuMixture", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        nu,
        couplingPatchTypes(mesh)
    ),
    sigmaP_
    (
        IOobject("particleStress", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedSymmTensor("zero", dimVelocity*dimVelocity, Zero),
        couplingPatchTypes(mesh)
    )
{
    const fileName caseDir(mesh.time().globalPath());
    const fileName file(caseDir/"constant"/"demProperties");
    if (!isFile(file))
    {
        alpha_.writeOpt() = IOobject::NO_WRITE;
        S_.writeOpt() = IOobject::NO_WRITE;
        Info<< "deanFoam: no constant/demProperties: fluid only" << nl;
        return;
    }

    IOdictionary demProps
    (
        IOobject("demProperties", mesh.time().constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    if (!demProps.isDict("coupling"))
    {
        FatalIOErrorInFunction(demProps)
            << "deanFoam needs a 'coupling' sub-dictionary in " << file
            << " (mode oneWay | twoWay | fourWay, ...; docs/coupling.md)"
            << exit(FatalIOError);
    }
    read(demProps.subDict("coupling"), file);

    // The coupled pressure corrector (pEqn.H: Rhie-Chow's ddt correction with its alpha
    // weight, the old interstitial flux phi^o/alpha_f^o) is written for the Euler step, or a
    // steady state, where it vanishes; a two-level scheme (backward, CrankNicolson) would need
    // the older time levels of both. Refused rather than run inconsistently.
    for (const word& name : {word("ddt(U)"), word("ddt(alpha,U)")})
    {
        ITstream& is = mesh.ddtScheme(name);
        is.rewind();
        const word scheme(is);
        is.rewind();
        if (scheme != "Euler" && scheme != "steadyState")
        {
            FatalErrorInFunction
                << "ddt scheme '" << scheme << "' for " << name << " in "
                << caseDir/"system"/"fvSchemes" << " (ddtSchemes) is not allowed in a coupled run"
                << " (" << file << " has a coupling section): allowed Euler, steadyState"
                << exit(FatalError);
        }
    }

    // forceDiscretisation face reconstructs the cell velocity from the face balance of the
    // PISO form (pEqn.H); PIMPLE's consistent (SIMPLEC) form changes that balance. Refused here,
    // at start-up, rather than at the first pressure corrector.
    if (faceForces_ && mesh.solutionDict().found("PIMPLE")
        && mesh.solutionDict().subDict("PIMPLE").lookupOrDefault<Switch>("consistent", false))
    {
        FatalErrorInFunction
            << "forceDiscretisation face (" << file << ") needs PIMPLE consistent no in "
            << caseDir/"system"/"fvSolution" << " (the reconstruction is written for the PISO form)"
            << exit(FatalError);
    }

    if (mode_ == Mode::prescribed)
    {
        // Verification only (flow-validation.md 11): alpha, a momentum source
        // and a mass source from the start time's files, no particles.
        const word t(mesh.time().timeName());
        const volScalarField a
        (
            IOobject("alpha", t, mesh, IOobject::MUST_READ, IOobject::NO_WRITE), mesh
        );
        const volVectorField f
        (
            IOobject("fSource", t, mesh, IOobject::MUST_READ, IOobject::NO_WRITE), mesh
        );
        const volScalarField m
        (
            IOobject("massSource", t, mesh, IOobject::MUST_READ, IOobject::NO_WRITE), mesh
        );
        // `==` takes the boundary values too (the exact alpha on the walls).
        alpha_ == a;
        alpha_.oldTime() == a;
        S_ == f;
        mass_ == m;
        S_.writeOpt() = IOobject::NO_WRITE;
        Info<< "deanFoam: coupling prescribed (alpha, fSource, massSource from " << t
            << "/), model " << (modelA_ ? "A" : "B") << ", ddtAlpha "
            << (ddtAlpha_ ? "on" : "off") << ", ddt correction weight "
            << (ddtCorrAlpha_ ? "alpha" : "one") << ", forces at the "
            << (faceForces_ ? "faces" : "cells") << nl;
        return;
    }

    // A restart (a start time after 0) continues the particles of the
    // checkpoint written with the fluid at that time (write()); a fresh start
    // creates them from constant/demProperties.
    const fileName checkpoint(caseDir/mesh.time().timeName()/"particles.ckpt");
    const bool restarting = isFile(checkpoint);
    if (!restarting && mesh.time().value() > 0)
    {
        FatalErrorInFunction
            << "no particle checkpoint " << checkpoint << " for the start time "
            << mesh.time().timeName() << ": a coupled run restarts its particles from the"
            << " checkpoint deanFoam writes at every write time (reconstructPar and"
            << " decomposePar leave it in the case's time directory); start from time 0"
            << " or from a time deanFoam wrote" << exit(FatalError);
    }

    // The particles: the DemCase reader (its errors name the file and key).
    {
        const bool thrA = FatalError.throwExceptions();
        const bool thrB = FatalIOError.throwExceptions();
        std::string message;
        try
        {
            case_ = ::deanDem::readDemCase(caseDir, sim_, !restarting);
            // The energy ledger is not carried through the coupled sub-steps and migrations.
            if (sim_.trackEnergy)
            {
                message = case_.file + ": output.energy: the energy budget is for deanDemRun"
                    " (pure DEM and analytic modes); a coupled run does not keep it: remove it";
            }
            // The slabs of a coupled run are the fluid's subdomains (fluidSlabCuts).
            if (case_.control.balance.interval > 0 || case_.control.slabAxis >= 0)
            {
                message = case_.file + ": decomposition: slabAxis and balance are for deanDemRun;"
                    " a coupled run's slabs are the fluid's subdomains (system/decomposeParDict,"
                    " docs/coupling.md \"Parallel runs\"): remove the decomposition section";
            }
        }
        catch (const dem::Error& e)
        {
            message = e.what();
        }
        FatalError.throwExceptions(thrA);
        FatalIOError.throwExceptions(thrB);
        if (!message.empty())
        {
            FatalErrorInFunction << message.c_str() << exit(FatalError);
        }
    }

    // The sample and the exchange sums are indexed by local particle over a
    // fluid step; the neighbour list's cell-order re-sort would permute the
    // particles in the middle of it. Off in coupled runs (memory locality only).
    // Migrations permute them too: they travel along (carried_).
    sim_.neighbours.sortInterval = 0;
    for (int k = 0; k < nCarried; ++k)
    {
        sim_.attached.push_back(&carried_[k]);
    }

    // Parallel: each processor keeps the particles of its own subdomain (the
    // DEM slabs are the fluid's subdomains, fluidSlabCuts). MPI is already
    // running (OpenFOAM's), the session only hands out the decomposition.
    if (Pstream::parRun())
    {
        const std::vector<double> cuts = fluidSlabCuts();
        int argc = 0;
        char** argv = nullptr;
        session_.reset(new dem::ParallelSession(argc, argv));
        decomposition_ = session_->decomposition(-1, cuts);
        sim_.decomposition = decomposition_.get();
    }

    // Gravity acts in the fluid-force step (with drag, buoyancy and the
    // pressure gradient in one exponential step, stable for dt >> tau_p), not
    // in the contact step: a split would put gravity and drag in different
    // sub-steps and give the wrong terminal velocity once dt > tau_p.
    opt_.gravity = sim_.body.acceleration;
    sim_.body.acceleration = dem::Vec3::Zero();
    // A curved duct (a rotational sector, or a curvedDuct wall entry: a bend with inlet and
    // outlet): the particles step in their local cylindrical frame about its axis.
    opt_.curved = sim_.domain.rotational || case_.curvedDucts.size() == 1;
    opt_.axisPoint = sim_.domain.axisPoint;
    if (case_.curvedDucts.size() == 1)
    {
        const ::deanDem::CurvedDuctWalls& w = case_.curvedDucts.front();
        if (!sim_.domain.rotational)
        {
            opt_.axisPoint = w.centre;
        }
        else if (std::hypot(w.centre.x() - opt_.axisPoint.x(), w.centre.y() - opt_.axisPoint.y()) > 1e-9*w.radius())
        {
            FatalIOErrorInFunction(demProps)
                << "walls." << w.name.c_str() << ".centre must lie on the axis of domain.rotational"
                << " (the x and y of its axisPoint): the duct's curvature and the sector's are one axis"
                << exit(FatalIOError);
        }
    }
    if (opt_.wallCorrection)
    {
        // The section the factors need: the case's one curvedDuct wall entry (about the axis
        // the particles step round, checked above).
        if (case_.curvedDucts.size() != 1)
        {
            FatalIOErrorInFunction(demProps)
                << "coupling." << modeName(mode_) << "Coeffs.wallCorrection faxenBrenner needs the duct's"
                << " section: exactly one walls entry of type curvedDuct (found "
                << label(case_.curvedDucts.size()) << ")" << exit(FatalIOError);
        }
        const ::deanDem::CurvedDuctWalls& w = case_.curvedDucts.front();
        opt_.wallRadius = w.radius();
        opt_.wallWidth = w.width();
        opt_.wallHeight = w.height();
        opt_.wallZ = w.placement().centre.z();
        Info<< "deanFoam: wallCorrection " << dem::fluid::wallCorrectionDescription()
            << ", the walls' resistance to the slip, in the section of walls." << w.name.c_str()
            << ": R " << opt_.wallRadius << " m, " << opt_.wallWidth << " x " << opt_.wallHeight << " m" << nl;
    }
    if (sim_.body.centrifugal.form != dem::Centrifugal::Form::none)
    {
        FatalIOErrorInFunction(demProps)
            << "bodyForces.centrifugal must be none in a coupled run (the fluid"
            << " solver resolves the curved flow)" << exit(FatalIOError);
    }
    {
        std::string message;
        try
        {
            // Without contacts (twoWay; oneWay unless contacts yes) only the fluid forces
            // step, exponentially (stable at any dt / tau_p): the contact guard does not apply.
            sim_.guard.contacts = contacts_;
            if (restarting)
            {
                // Every processor reads the whole (one-process) checkpoint and
                // keeps its slab: it restarts on any processor count.
                dem::loadCheckpoint(sim_, checkpoint);
                sim_.setupRestored();
            }
            else
            {
                ::deanDem::setupSimulation(case_, sim_);
            }
        }
        catch (const dem::Error& e) { message = e.what(); }
        if (!message.empty())
        {
            FatalErrorInFunction << message.c_str() << exit(FatalError);
        }
        if (restarting && mag(sim_.time - mesh.time().value()) > 1e-6*mesh.time().deltaTValue())
        {
            FatalErrorInFunction
                << checkpoint << " holds the particles at t = " << sim_.time
                << " s, not at the start time " << mesh.time().value() << " s"
                << exit(FatalError);
        }
        if (restarting)
        {
            Info<< "deanFoam: particles restarted from " << checkpoint << " (DEM step "
                << label(sim_.step) << ")" << nl;
        }
    }

    // After the particles exist (created or restarted): their sizes are checked against the data.
    setUpInertialLift();

    // DEM sub-steps per fluid step: the two time steps must nest.
    const scalar dtF = mesh.time().deltaTValue();
    const scalar ratio = dtF/sim_.dt;
    subSteps_ = frozen_ ? 1 : max(label(1), label(std::llround(ratio)));
    if (!frozen_ && mag(subSteps_*sim_.dt - dtF) > 1e-9*dtF)
    {
        FatalIOErrorInFunction(demProps)
            << "time.deltaT = " << sim_.dt << " s does not divide the fluid deltaT = "
            << dtF << " s of system/controlDict (ratio " << ratio
            << "; it must be an integer, the DEM sub-steps per fluid step)"
            << exit(FatalIOError);
    }

    if (bandwidth_ > 0)
    {
        // Explicit pseudo-time steps of d f/d tau = laplacian f stay positive
        // (and so bounded) while dtau sum_f(|S_f| delta_f) / V <= 1 in every
        // cell; half of that bound.
        const surfaceScalarField w(mesh.magSf()*mesh.deltaCoeffs());
        const scalarField coeffSum(fvc::surfaceSum(w)().primitiveField());
        const scalar dtauMax = 0.5*gMin(mesh.V().field()/coeffSum);
        const scalar T = 0.25*sqr(bandwidth_);
        nSmooth_ = max(label(1), label(std::ceil(T/dtauMax)));
        dtau_ = T/nSmooth_;
    }

    if (streamwiseAverage_)
    {
        setUpStreamwiseAverage(demProps);
    }

    alpha_.oldTime();
    if (case_.control.writeVtk && Pstream::master())
    {
        vtk_.reset(new dem::VtkSeries(caseDir/"VTK", "particles"));
        if (restarting)
        {
            vtk_->resume(sim_.time);  // keeps the entries up to the restart time
        }
    }

    const scalar tauP = dem::fluid::stokesRelaxationTime
    (
        sim_.materials[sim_.particles.material[0]].density,
        2*sim_.particles.radius[0], rhoF_*nu_
    );
    Info<< "deanFoam: coupling " << modeName(mode_) << ", "
        << returnReduce(label(sim_.particles.nLocal()), sumOp<label>()) << " particles from " << file << nl
        << "    drag " << dem::fluid::dragModelName(opt_.drag)
        << ", Saffman-Mei lift " << (opt_.saffmanMei ? "on" : "off")
        << ", inertial lift " << dem::fluid::inertialLiftModelName(opt_.inertialLift.settings.model)
        << ", model " << (modelA_ ? "A" : "B") << " (Zhou et al. 2010)"
        << ", ddtAlpha " << (ddtAlpha_ ? "on" : solidFlux_ ? "solidFlux (div of the particles' smoothed volume flux)" : "off")
        << ", drag coupling " << (semiImplicit_ ? "semi-implicit" : "explicit")
        << ", interpolation " << interpolation_
        << (alphaAtCell_ ? " (alpha at the particle's cell)" : "")
        << ", forces on the " << (faceForces_ ? "faces (reconstructed)" : "cells (Rhie-Chow)")
        << ", ddt correction weight " << (ddtCorrAlpha_ ? "alpha" : "one")
        << (frozen_ ? ", particles frozen" : "")
        << (sampleKernel_ ? ", fluid velocity kernel-averaged" : "")
        << (opt_.pressureGradient ? "" : ", no pressure-gradient force on the particles (drag / alpha)")
        << (viscousForce_ ? ", viscous force V mu lap U on the particles" : "") << nl
        << "    rho_f = " << rhoF_ << " kg/m^3, mu = " << rhoF_*nu_ << " Pa s"
        << ", gravity " << vector(opt_.gravity.x(), opt_.gravity.y(), opt_.gravity.z()) << " m/s^2" << nl
        << "    fluid dt = " << dtF << " s, DEM dt = " << sim_.dt << " s, "
        << subSteps_ << " DEM sub-steps per fluid step; Stokes tau_p of particle 0 = "
        << tauP << " s, DEM dt / tau_p = " << sim_.dt/tauP
        << (contacts_ ? (mode_ == Mode::oneWay ? "; contacts on in the frozen fluid" : "")
                      : "; no contacts in this mode: the contact time-step guard does not apply")
        << nl
        << "    suspension viscosity ";
    if (suspensionViscosity_)
    {
        Info<< "kriegerDougherty (1 - phi/" << phiMax_ << ")^(-" << intrinsicViscosity_
            << " " << phiMax_ << ") on the kernel-smoothed phi = 1 - alpha, replacing alpha nu" << nl;
    }
    else
    {
        Info<< "none (viscous stress alpha nu)" << nl;
    }
    Info<< "    particle stresslet " << (stresslet_ ? "on (7 mu V_p E per particle, kernel-smoothed, explicit)" : "off") << nl;
    Info<< "    kernel ";
    if (bandwidth_ > 0)
    {
        Info<< "diffusion, bandwidth " << bandwidth_ << " m, pseudo-time b^2/4 in "
            << nSmooth_ << " explicit steps";
    }
    else
    {
        Info<< "none (particle volume in its cell)";
    }
    if (streamwiseAverage_)
    {
        Info<< "; then averaged along the flow over " << lineVolume_.size() << " lines of "
            << returnReduce(mesh.nCells(), sumOp<label>())/lineVolume_.size() << " cells";
    }
    Info<< nl;
    for (const auto& line : case_.summary)
    {
        Info<< "    " << line.c_str() << nl;
    }

    idSums(nTotal_, idSum_, idSquares_);

    // The initial void fraction, so the first fluid step already sees it.
    keepInSlabs();
    locate();
    countCrossings();
    sums_.reset(sim_.particles.nLocal());
    depositVolume();
    alpha_.oldTime() = alpha_;

    // The release state for ParaView and the section plots (a restart's is there already).
    if (!restarting)
    {
        write(true);
    }
}


void ParticleCoupling::setUpInertialLift()
{
    opt_.inertialLift = case_.coupledLift;
    dem::fluid::SectionLift& L = opt_.inertialLift;
    if (!L.active())
    {
        return;
    }
    const std::string where = case_.file + ": coupling." + modeName(mode_) + "Coeffs.inertialLift: ";
    std::string message;
    std::set<std::string> notes;  // one line per distinct a/H accepted by an extension
    try
    {
        // U_m of the lift data: the undisturbed Poiseuille maximum at the bulk velocity the
        // driving force holds (the analytic mode's choice; the curved duct's O(De^2) shift of
        // the maximum is not in the data either).
        L.uMax = dem::DuctProfile(L.width, L.height, bulkVelocity_).centrelineVelocity();
        const double hMin = std::min(L.width, L.height), hMax = std::max(L.width, L.height);
        const double reC = L.uMax*hMin/nu_;
        // The smallest and the largest diameter over all processors (the data's a/H range is an
        // interval); without particles the data's own a/H, so that Re_c and the aspect ratio are
        // checked all the same.
        scalar dMin = GREAT, dMax = -GREAT;
        for (int i = 0; i < sim_.particles.nLocal(); ++i)
        {
            dMin = min(dMin, 2*sim_.particles.radius[i]);
            dMax = max(dMax, 2*sim_.particles.radius[i]);
        }
        reduce(dMin, minOp<scalar>());
        reduce(dMax, maxOp<scalar>());
        std::set<double> sizes;
        if (dMax > 0)
        {
            sizes = {dMin, dMax};
        }
        else
        {
            sizes = {0.5*(L.settings.range.sizeRatioMin + L.settings.range.sizeRatioMax)*hMin};
        }
        for (const double d : sizes)
        {
            const std::string note = dem::fluid::checkLiftRange(L.settings, reC, d/hMin, hMax/hMin);
            if (!note.empty())
            {
                notes.insert(note);
            }
        }
        Info<< "deanFoam: inertial lift " << dem::fluid::inertialLiftModelName(L.settings.model)
            << " (" << L.settings.range.source.c_str() << ") in the section of the curvedDuct walls: R "
            << L.radiusOfCurvature << " m, " << L.width << " x " << L.height << " m, U_m " << L.uMax
            << " m/s (Poiseuille maximum at Ubar " << bulkVelocity_ << " m/s), Re_c " << reC << nl;
        if (L.settings.model == dem::fluid::InertialLiftModel::coefficientMap && L.settings.map.holdOutside)
        {
            Info<< "    outsideMap holdEdge: between the map's outermost points and the walls the edge"
                << " value is used (an assumption named in " << case_.file.c_str() << ")" << nl;
        }
        for (const std::string& n : notes)
        {
            Info<< "    " << n.c_str() << nl;
        }
    }
    catch (const dem::Error& e)
    {
        message = where + e.what();
    }
    if (!message.empty())
    {
        FatalErrorInFunction << message.c_str() << exit(FatalError);
    }
}


void ParticleCoupling::fluidForces(const bool moveParticles, const bool positionsDone, const scalar weight)
{
    std::string message;
    try
    {
        dem::fluid::fluidSubStep(sim_.particles, sim_.materials, sample_, opt_, sim_.dt, moveParticles,
                                 positionsDone, sums_, weight);
    }
    catch (const dem::Error& e)
    {
        message = case_.file + ": coupling." + std::string(modeName(mode_)) + "Coeffs: " + e.what()
            + (opt_.inertialLift.active() && opt_.inertialLift.settings.model == dem::fluid::InertialLiftModel::coefficientMap
               && !opt_.inertialLift.settings.map.holdOutside
               ? "; a particle between the map's outermost points and the walls needs data there, or the named"
                 " assumption coefficientMapCoeffs { outsideMap holdEdge; }"
               : "");
    }
    if (!message.empty())
    {
        FatalErrorInFunction << message.c_str() << " at t = " << sim_.time << " s" << exit(FatalError);
    }
}


void ParticleCoupling::readForceDiscretisation(const dictionary& d)
{
    // Optional, cell unless stated. face: the particles' explicit force enters the fluid as
    // face fluxes, like the pressure gradient, and the cell velocity is reconstructed from the
    // face fluxes (the body-force treatment of Mencinger & Zun 2007, J. Comput. Phys. 221:524,
    // for a force that jumps between neighbouring cells; UEqn.H, pEqn.H).
    faceForces_ =
        d.found("forceDiscretisation")
     && choice(d, "forceDiscretisation", wordList({"cell", "face"})) == "face";
    // Optional, alpha unless stated: the weight of Rhie-Chow's ddt correction (pEqn.H). alpha is
    // the form consistent with the d(alpha U)/dt term (and DPMFoam's); one is the earlier,
    // 1/alpha too strong correction, kept for comparison (docs/coupling.md, "Volume-averaged
    // equations" and "Benchmark against DPMFoam").
    ddtCorrAlpha_ =
        !d.found("ddtCorrWeight")
     || choice(d, "ddtCorrWeight", wordList({"one", "alpha"})) == "alpha";
}


tmp<surfaceScalarField> ParticleCoupling::forceFlux(const volScalarField& rAU) const
{
    // rAU S interpolated to the faces: the same face flux the cell formulation's HbyA carries,
    // so the two formulations differ only in the cell velocity (reconstructed from the face
    // fluxes here, Gauss grad p at the cells there).
    tmp<surfaceScalarField> tphi(fvc::flux(rAU*S_));
    surfaceScalarField::Boundary& bf = tphi.ref().boundaryFieldRef();
    forAll(bf, patchi)
    {
        if (!U_.boundaryField()[patchi].assignable() && !bf[patchi].coupled())
        {
            bf[patchi] = Zero;
        }
    }
    return tphi;
}


void ParticleCoupling::read(const dictionary& coupling, const fileName&)
{
    // coupling { mode <m>; <m>Coeffs { ... } } (conventions.md item 7, the
    // layout the DemCase reader checks): the other modes' Coeffs may stay.
    for (const word& k : coupling.toc())
    {
        if (k != "mode" && !(k.size() > 6 && k.substr(k.size() - 6) == "Coeffs"))
        {
            FatalIOErrorInFunction(coupling)
                << "key '" << k << "' is not allowed (allowed: mode, <mode>Coeffs)"
                << exit(FatalIOError);
        }
    }
    if (coupling.found("mode"))
    {
        const word w = coupling.get<word>("mode");
        if (w == "pureDem" || w == "analytic")
        {
            FatalIOErrorInFunction(coupling)
                << "mode '" << w << "' has no fluid mesh: run it with deanDemRun"
                << " (deanFoam runs oneWay, twoWay, fourWay, prescribed)"
                << exit(FatalIOError);
        }
    }
    const word m = choice(coupling, "mode", wordList({"oneWay", "twoWay", "fourWay", "prescribed"}));
    mode_ = m == "oneWay" ? Mode::oneWay : m == "twoWay" ? Mode::twoWay
          : m == "fourWay" ? Mode::fourWay : Mode::prescribed;
    if (!coupling.isDict(m + "Coeffs"))
    {
        FatalIOErrorInFunction(coupling)
            << "mode " << m << " needs a sub-dictionary " << m << "Coeffs { ... }"
            << " (docs/coupling.md)" << exit(FatalIOError);
    }
    const dictionary& d = coupling.subDict(m + "Coeffs");

    if (mode_ == Mode::prescribed)
    {
        for (const word& k : d.toc())
        {
            if (k != "volumeAveragedModel" && k != "ddtAlpha" && k != "forceDiscretisation"
             && k != "ddtCorrWeight")
            {
                FatalIOErrorInFunction(d)
                    << "key '" << k << "' is not allowed with mode prescribed"
                    << " (allowed: volumeAveragedModel, ddtAlpha, forceDiscretisation, ddtCorrWeight)"
                    << exit(FatalIOError);
            }
        }
        modelA_ = choice(d, "volumeAveragedModel", wordList({"A", "B"})) == "A";
        ddtAlpha_ = onOff(d, "ddtAlpha");
        readForceDiscretisation(d);
        return;
    }

    const wordList keys
    ({
        "fluidDensity", "drag", "saffmanMei", "volumeAveragedModel",
        "ddtAlpha", "semiImplicit", "interpolation", "kernel", "diffusionCoeffs",
        "particlesFrozen", "sampleKernel", "pressureGradientForce", "alphaSampling",
        "suspensionViscosity", "kriegerDoughertyCoeffs", "stresslet", "forceDiscretisation", "ddtCorrWeight",
        "viscousForce", "contacts", "streamwiseAverage", "wallCorrection",
        // read by the DemCase reader (setUpInertialLift)
        "inertialLift", "coefficientTableCoeffs", "coefficientMapCoeffs"
    });
    for (const word& k : d.toc())
    {
        if (!keys.found(k))
        {
            FatalIOErrorInFunction(d)
                << "key '" << k << "' is not allowed (allowed: " << joined(keys).c_str() << ")"
                << exit(FatalIOError);
        }
    }

    if (!d.found("fluidDensity"))
    {
        FatalIOErrorInFunction(d)
            << "key 'fluidDensity' is missing (rho_f, kg/m^3; the solver's pressure"
            << " is kinematic)" << exit(FatalIOError);
    }
    rhoF_ = d.get<scalar>("fluidDensity");
    if (!(rhoF_ > 0))
    {
        FatalIOErrorInFunction(d)
            << "fluidDensity = " << rhoF_ << " is not allowed (must be > 0, kg/m^3)"
            << exit(FatalIOError);
    }
    opt_.rhoF = rhoF_;
    opt_.mu = rhoF_*nu_;

    wordList dragNames;
    for (const std::string& n : dem::fluid::dragModelNames())
    {
        dragNames.append(word(n));
    }
    opt_.drag = dem::fluid::dragModelFromName(choice(d, "drag", dragNames));
    opt_.saffmanMei = onOff(d, "saffmanMei");
    modelA_ = choice(d, "volumeAveragedModel", wordList({"A", "B"})) == "A";
    // Optional, on unless stated: off drops the particles' pressure-gradient force and divides
    // the drag by alpha (Zhou et al. 2010 set I; DPMFoam's form, bench/coupled/goldschmidt).
    // Model A's fluid carries -alpha grad p and relies on the particles taking the rest, so
    // off is allowed with model B only.
    opt_.pressureGradient = !d.found("pressureGradientForce") || onOff(d, "pressureGradientForce");
    if (!opt_.pressureGradient && modelA_)
    {
        FatalIOErrorInFunction(d)
            << "pressureGradientForce off is not allowed with volumeAveragedModel A"
            << " (model A needs the particles' pressure-gradient force; use B)"
            << exit(FatalIOError);
    }
    {
        const word w = choice(d, "ddtAlpha", wordList({"on", "off", "yes", "no", "solidFlux"}));
        solidFlux_ = w == "solidFlux";
        ddtAlpha_ = w == "on" || w == "yes";
    }
    readForceDiscretisation(d);
    semiImplicit_ = onOff(d, "semiImplicit");
    // Optional, off unless stated: the viscous part of the undisturbed-flow force, the
    // particles' share of div tau. It rides on the pressure-gradient force's sample. Model A
    // only: its fluid carries the alpha-weighted stress div(alpha tau) and the particles the
    // rest; model B's fluid here has the same alpha-weighted stress (UEqn.H) and would take the
    // force back with the pressure force's (sums.pressure), losing the particles' share twice.
    viscousForce_ = d.found("viscousForce") && onOff(d, "viscousForce");
    // Optional, oneWay only (fourWay always, twoWay never collides).
    contacts_ = mode_ == Mode::fourWay;
    if (d.found("contacts"))
    {
        if (mode_ != Mode::oneWay)
        {
            FatalIOErrorInFunction(d)
                << "key 'contacts' is for mode oneWay (fourWay always has contacts, twoWay none)"
                << exit(FatalIOError);
        }
        contacts_ = onOff(d, "contacts");
    }
    // Optional, none unless stated; oneWay only (CoupledStep.hpp: the exchange sums keep the
    // unbounded drag coefficient, so nothing of the walls' resistance could go back).
    opt_.wallCorrection =
        d.found("wallCorrection")
     && choice(d, "wallCorrection", wordList({"none", "faxenBrenner"})) == "faxenBrenner";
    if (opt_.wallCorrection && mode_ != Mode::oneWay)
    {
        FatalIOErrorInFunction(d)
            << "wallCorrection faxenBrenner is for mode oneWay (the momentum exchange of twoWay and"
            << " fourWay carries one drag coefficient per particle, not the walls' resistance per"
            << " direction): use none, or mode oneWay" << exit(FatalIOError);
    }
    if (viscousForce_ && !modelA_)
    {
        FatalIOErrorInFunction(d)
            << "viscousForce on is for volumeAveragedModel A (model B returns the particles'"
            << " pressure-gradient force to the fluid, and the viscous force with it, while its"
            << " fluid's stress is alpha-weighted too): use model A or viscousForce off"
            << exit(FatalIOError);
    }
    interpolation_ = choice(d, "interpolation", wordList({"cell", "cellPoint"}));
    if (interpolation_ == "cellPoint" && Pstream::parRun())
    {
        // np 2 differs from serial by 1.3e-2 with cellPoint (docs/coupling.md, "Parallel
        // runs"), against 2e-13 with cell; until that is explained it is not offered.
        FatalIOErrorInFunction(d)
            << "interpolation cellPoint is not allowed in a parallel run (its parallel"
            << " result differs from the serial one, docs/coupling.md): use cell"
            << exit(FatalIOError);
    }
    // Optional: the fluid fraction the drag law sees. interpolated (absent) takes alpha with
    // the interpolation scheme above; cell takes the particle's cell value, as OpenFOAM's
    // ErgunWenYuDrag does (alphac_[p.cell()]; bench/coupled/goldschmidt, the DPMFoam peer).
    alphaAtCell_ =
        d.found("alphaSampling")
     && choice(d, "alphaSampling", wordList({"interpolated", "cell"})) == "cell";
    frozen_ = d.found("particlesFrozen") && onOff(d, "particlesFrozen");
    sampleKernel_ = d.found("sampleKernel") && onOff(d, "sampleKernel");

    // Optional closure, off unless named; its constants have no defaults (physical constants).
    if (d.found("suspensionViscosity"))
    {
        suspensionViscosity_ =
            choice(d, "suspensionViscosity", wordList({"none", "kriegerDougherty"})) == "kriegerDougherty";
    }
    if (suspensionViscosity_)
    {
        if (!d.isDict("kriegerDoughertyCoeffs"))
        {
            FatalIOErrorInFunction(d)
                << "suspensionViscosity kriegerDougherty needs kriegerDoughertyCoeffs"
                << " { phiMax; intrinsicViscosity; } (e.g. 0.64 and 2.5 for spheres)"
                << exit(FatalIOError);
        }
        const dictionary& c = d.subDict("kriegerDoughertyCoeffs");
        for (const word& k : c.toc())
        {
            if (k != "phiMax" && k != "intrinsicViscosity")
            {
                FatalIOErrorInFunction(c)
                    << "key '" << k << "' is not allowed (allowed: phiMax, intrinsicViscosity)"
                    << exit(FatalIOError);
            }
        }
        for (const char* k : {"phiMax", "intrinsicViscosity"})
        {
            if (!c.found(k))
            {
                FatalIOErrorInFunction(c)
                    << "key '" << k << "' is missing (kriegerDoughertyCoeffs needs phiMax"
                    << " in (0, 1] and intrinsicViscosity > 0; no defaults)" << exit(FatalIOError);
            }
        }
        phiMax_ = c.get<scalar>("phiMax");
        intrinsicViscosity_ = c.get<scalar>("intrinsicViscosity");
        if (!(phiMax_ > 0 && phiMax_ <= 1) || !(intrinsicViscosity_ > 0))
        {
            FatalIOErrorInFunction(c)
                << "phiMax = " << phiMax_ << ", intrinsicViscosity = " << intrinsicViscosity_
                << " is not allowed (phiMax in (0, 1], intrinsicViscosity > 0)"
                << exit(FatalIOError);
        }
    }

    stresslet_ = d.found("stresslet") && onOff(d, "stresslet");
    streamwiseAverage_ = d.found("streamwiseAverage") && onOff(d, "streamwiseAverage");
    if (streamwiseAverage_ && stresslet_)
    {
        FatalIOErrorInFunction(d)
            << "streamwiseAverage on is not allowed with stresslet on (the particle stress is"
            << " not averaged along the flow): switch one off" << exit(FatalIOError);
    }
    if (stresslet_ && suspensionViscosity_)
    {
        // Krieger-Dougherty's mu_r already holds Einstein's 2.5 phi (its dilute slope) and
        // replaces the fluid-phase stress the stresslet's 2 mu E V_p part corrects: both
        // would count the particles' viscosity twice.
        FatalIOErrorInFunction(d)
            << "stresslet on and suspensionViscosity kriegerDougherty are alternatives"
            << " (the closure already contains the stresslet's Einstein term): choose one"
            << exit(FatalIOError);
    }
    if (viscousForce_ && suspensionViscosity_)
    {
        // The mixture's stress nu mu_r (grad U + grad U^T) on the fluid already stands for the
        // particles' share of the stress.
        FatalIOErrorInFunction(d)
            << "viscousForce on and suspensionViscosity kriegerDougherty both give the fluid's"
            << " stress to the particles' account: choose one" << exit(FatalIOError);
    }
    if ((stresslet_ || suspensionViscosity_) && mode_ == Mode::oneWay)
    {
        FatalIOErrorInFunction(d)
            << (stresslet_ ? "stresslet on" : "suspensionViscosity kriegerDougherty")
            << " changes the fluid's stress, which mode oneWay does not solve:"
            << " use twoWay or fourWay, or switch it off" << exit(FatalIOError);
    }
    if (stresslet_)
    {
        sigmaP_.writeOpt() = IOobject::AUTO_WRITE;
    }

    const word kernel = choice(d, "kernel", wordList({"diffusion", "none"}));
    if (kernel == "diffusion")
    {
        if (!d.isDict("diffusionCoeffs"))
        {
            FatalIOErrorInFunction(d)
                << "kernel diffusion needs diffusionCoeffs { bandwidth b; } (m)"
                << exit(FatalIOError);
        }
        const dictionary& c = d.subDict("diffusionCoeffs");
        for (const word& k : c.toc())
        {
            if (k != "bandwidth")
            {
                FatalIOErrorInFunction(c)
                    << "key '" << k << "' is not allowed (allowed: bandwidth)"
                    << exit(FatalIOError);
            }
        }
        bandwidth_ = c.get<scalar>("bandwidth");
        if (!(bandwidth_ > 0))
        {
            FatalIOErrorInFunction(c)
                << "bandwidth = " << bandwidth_ << " is not allowed (must be > 0, m)"
                << exit(FatalIOError);
        }
    }
}


point ParticleCoupling::wrapped(label i, dem::Mat3& R) const
{
    const dem::Domain& D = sim_.domain;
    dem::Vec3 x = sim_.particles.position[i];
    R = dem::Mat3::Identity();
    if (D.rotational)
    {
        const dem::Vec3 r = x - D.axisPoint;
        const double phi = std::atan2(r.y(), r.x());
        if (phi < 0 || phi > D.sectorAngle)
        {
            const dem::Transform T = D.rotationAboutAxis(phi < 0 ? D.sectorAngle : -D.sectorAngle);
            x = T.applyPoint(x);
            R = T.rotation;
        }
    }
    for (int k = 0; k < 3; ++k)
    {
        if (D.periodic[k])
        {
            const double L = D.hi[k] - D.lo[k];
            x[k] -= L*std::floor((x[k] - D.lo[k])/L);
        }
    }
    return point(x.x(), x.y(), x.z());
}


std::vector<double> ParticleCoupling::fluidSlabCuts() const
{
    // The DEM's slab coordinate (Slabs::configure's rule: the longest box axis,
    // or the angle about a rotational sector's axis) over this processor's
    // points. Slab subdomains ordered by processor share their cut faces, so
    // processor k's largest coordinate is processor k+1's smallest, bit for
    // bit (the same points); anything else is not a slab decomposition.
    dem::Slabs geom;
    geom.configure(sim_.domain, 1, -1, 0);
    const label nProcs = Pstream::nProcs();
    scalarList lo(nProcs, Zero), hi(nProcs, Zero);
    scalar a = GREAT, b = -GREAT;
    for (const point& q : mesh_.points())
    {
        const scalar c = geom.coordinate(dem::Vec3(q.x(), q.y(), q.z()));
        a = min(a, c);
        b = max(b, c);
    }
    lo[Pstream::myProcNo()] = a;
    hi[Pstream::myProcNo()] = b;
    Pstream::listCombineGather(lo, plusEqOp<scalar>());
    Pstream::listCombineScatter(lo);
    Pstream::listCombineGather(hi, plusEqOp<scalar>());
    Pstream::listCombineScatter(hi);

    const dem::Domain& D = sim_.domain;
    const bool angular = geom.angular();
    const std::string coord = angular
        ? std::string("the angle about the rotational sector's axis")
        : std::string(1, "xyz"[geom.axis()]) + " (the longest axis of the DEM domain)";
    const scalar extent = angular ? D.sectorAngle : D.length()[geom.axis()];
    // Shared faces agree exactly; 1e-9 of the extent only absorbs the last
    // digits of the coordinate's evaluation. The ends of a periodic extent
    // are the domain's (1e-6: the mesh and demProperties repeat the same
    // numbers in different units).
    const scalar tol = 1e-9*extent;
    std::ostringstream why;
    for (label k = 0; k < nProcs; ++k)
    {
        if (!(hi[k] - lo[k] > tol))
        {
            why << "processor " << k << " has no extent along " << coord << "; ";
        }
        if (k > 0 && !(mag(lo[k] - hi[k - 1]) <= tol))
        {
            why << "processor " << k << " starts at " << lo[k] << " but processor " << k - 1
                << " ends at " << hi[k - 1] << "; ";
        }
    }
    if (geom.wraps())
    {
        const scalar s0 = angular ? 0 : D.lo[geom.axis()];
        const scalar s1 = angular ? D.sectorAngle : D.hi[geom.axis()];
        if (!(mag(lo[0] - s0) <= 1e-6*extent) || !(mag(hi[nProcs - 1] - s1) <= 1e-6*extent))
        {
            why << "the processors span [" << lo[0] << ", " << hi[nProcs - 1]
                << "] but the periodic DEM domain spans [" << s0 << ", " << s1 << "]; ";
        }
    }
    if (!why.str().empty())
    {
        std::ostringstream ranges;
        for (label k = 0; k < nProcs; ++k)
        {
            ranges << (k ? ", " : "") << "[" << lo[k] << ", " << hi[k] << "]";
        }
        FatalErrorInFunction
            << "the fluid decomposition (system/decomposeParDict) is not slabs along "
            << coord.c_str() << " ordered by processor, which a coupled parallel run needs"
            << " (each processor owns the particles in its own cells): "
            << why.str().c_str() << "processor ranges " << ranges.str().c_str()
            << (angular ? " rad" : " m") << ". Allowed: "
            << (angular
                ? "angular slabs, method manual with the constant/cellDecomposition that"
                  " scripts/flow/angularDecomposition.py writes from the cell centres"
                : "method simple or hierarchical with n of the processor count along that"
                  " axis and 1 along the others (e.g. n (N 1 1) for x)")
            << " (docs/coupling.md, Parallel)"
            << exit(FatalError);
    }
    std::vector<double> cuts;
    for (label k = 1; k < nProcs; ++k)
    {
        cuts.push_back(0.5*(hi[k - 1] + lo[k]));
    }
    return cuts;
}


void ParticleCoupling::packCarried()
{
    const label n = sim_.particles.nLocal();
    for (auto& c : carried_)
    {
        c.resize(n);
    }
    for (label i = 0; i < n; ++i)
    {
        const double* u = &sample_.u[3*i];
        const double* g = &sample_.gradU[9*i];
        carried_[0][i] = dem::Vec3(u[0], u[1], u[2]);
        carried_[1][i] = dem::Vec3(g[0], g[1], g[2]);
        carried_[2][i] = dem::Vec3(g[3], g[4], g[5]);
        carried_[3][i] = dem::Vec3(g[6], g[7], g[8]);
        carried_[4][i] = dem::fluid::vec3At(sample_.gradP, i);
        carried_[5][i] = dem::Vec3(sample_.eps[i], sums_.beta[i], sample_.angle[i]);
        carried_[6][i] = dem::fluid::vec3At(sums_.betaV, i);
        carried_[7][i] = dem::fluid::vec3At(sums_.pressure, i);
        carried_[8][i] = dem::fluid::vec3At(sums_.lift, i);
        carried_[9][i] = sim_.particles.position[i];
    }
}


void ParticleCoupling::unpackCarried()
{
    const label n = sim_.particles.nLocal();
    const double weight = sums_.weight;
    sample_.resize(n);
    sums_.reset(n);
    sums_.weight = weight;
    auto put = [](std::vector<double>& a, label i, const dem::Vec3& v)
    {
        for (int k = 0; k < 3; ++k) a[3*i + k] = v[k];
    };
    for (label i = 0; i < n; ++i)
    {
        put(sample_.u, i, carried_[0][i]);
        for (int r = 0; r < 3; ++r)
        {
            for (int k = 0; k < 3; ++k)
            {
                sample_.gradU[9*i + 3*r + k] = carried_[1 + r][i][k];
            }
        }
        put(sample_.gradP, i, carried_[4][i]);
        sample_.eps[i] = carried_[5][i][0];
        sums_.beta[i] = carried_[5][i][1];
        sample_.angle[i] = carried_[5][i][2];
        put(sums_.betaV, i, carried_[6][i]);
        put(sums_.pressure, i, carried_[7][i]);
        put(sums_.lift, i, carried_[8][i]);
    }
}


void ParticleCoupling::rotateSample(label i, const dem::Mat3& R)
{
    auto turn = [&](std::vector<double>& a)
    {
        const dem::Vec3 v = R*dem::fluid::vec3At(a, i);
        for (int k = 0; k < 3; ++k) a[3*i + k] = v[k];
    };
    turn(sample_.u);
    turn(sample_.gradP);
    sample_.angle[i] += std::atan2(R(1, 0), R(0, 0));  // R turns about the sector's axis
    turn(sums_.betaV);
    turn(sums_.pressure);
    turn(sums_.lift);
    dem::Mat3 G;
    for (int r = 0; r < 3; ++r)
    {
        for (int c = 0; c < 3; ++c)
        {
            G(r, c) = sample_.gradU[9*i + 3*r + c];
        }
    }
    G = R*G*R.transpose();
    for (int r = 0; r < 3; ++r)
    {
        for (int c = 0; c < 3; ++c)
        {
            sample_.gradU[9*i + 3*r + c] = G(r, c);
        }
    }
}


void ParticleCoupling::followRemaps()
{
    const dem::Domain& D = sim_.domain;
    if (!D.rotational)
    {
        return;  // translations change no vector
    }
    const dem::ParticleStore& P = sim_.particles;
    for (label i = 0; i < P.nLocal(); ++i)
    {
        const dem::Vec3 r0 = carried_[9][i] - D.axisPoint, r1 = P.position[i] - D.axisPoint;
        const double jump = std::atan2(r1.y(), r1.x()) - std::atan2(r0.y(), r0.x());
        // A DEM step moves a particle by far less than half the sector; the
        // seam's remap turns it by the whole sector.
        if (std::abs(jump) > 0.5*D.sectorAngle)
        {
            rotateSample(i, D.rotationAboutAxis(jump > 0 ? D.sectorAngle : -D.sectorAngle).rotation);
        }
    }
}


void ParticleCoupling::keepInSlabs()
{
    const auto* mpi = dynamic_cast<const dem::MpiDecomposition*>(decomposition_.get());
    if (!mpi)
    {
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const dem::ParticleStore& P = sim_.particles;
    const int rank = mpi->rank();
    bool out = false;
    for (label i = 0; i < P.nLocal() && !out; ++i)
    {
        out = !mpi->slabs().inside(rank, P.position[i]);
    }
    if (decomposition_->anyRank(out))
    {
        // The neighbour rebuild that advance() would do later, now: remap through
        // the seams, migrate to the owner, new ghosts and lists. Forces and
        // contact histories travel with the particles; the list is a superset
        // of the contacts either way, so only its build step changes.
        const label n = P.nLocal();
        if (label(sample_.eps.size()) != n) sample_.resize(n);
        if (label(sums_.beta.size()) != n) sums_.reset(n);
        // The rebuild's remap turns the particles past the rotational seam
        // (positions, velocities, spins, contact histories) but not their
        // forces: here, between steps, F(t) is still to be used by the next
        // half-kick, so it turns with them, as do the step's sample and sums.
        // The test is Domain::remap's, so the same particles.
        const dem::Domain& D = sim_.domain;
        if (D.rotational)
        {
            dem::ParticleStore& Pm = sim_.particles;
            for (label i = 0; i < n; ++i)
            {
                const dem::Vec3 r = Pm.position[i] - D.axisPoint;
                const double phi = std::atan2(r.y(), r.x());
                if (phi < 0 || phi > D.sectorAngle)
                {
                    const dem::Mat3 R = D.rotationAboutAxis(phi < 0 ? D.sectorAngle : -D.sectorAngle).rotation;
                    Pm.force[i] = R*Pm.force[i];
                    Pm.torque[i] = R*Pm.torque[i];
                    rotateSample(i, R);
                }
            }
        }
        cellsCurrent_ = false;
        packCarried();
        std::string message;
        try
        {
            sim_.neighbours.rebuild(sim_.particles, sim_.domain, sim_.walls, decomposition_.get(), sim_.attached);
        }
        catch (const dem::Error& e)
        {
            message = e.what();
        }
        if (!message.empty())
        {
            FatalErrorInFunction << message.c_str() << exit(FatalError);
        }
        unpackCarried();
    }
    tLocate_ += secondsSince(t0);
}


void ParticleCoupling::idSums(std::uint64_t& n, std::uint64_t& s, std::uint64_t& q) const
{
    const dem::ParticleStore& P = sim_.particles;
    n = s = q = 0;
    for (label i = 0; i < P.nLocal(); ++i)
    {
        const std::uint64_t id = std::uint64_t(P.id[i]);
        n += 1;
        s += id;
        q += id*id;   // wraps modulo 2^64: still exact and order-independent
    }
    // Over processors as 16-bit chunks in doubles (each chunk sum is an integer far below
    // 2^53, so exact), all twelve in one reduction, recombined modulo 2^64.
    std::uint64_t* v[3] = {&n, &s, &q};
    scalarList c(12);
    for (int m = 0; m < 3; ++m)
    {
        for (int k = 0; k < 4; ++k)
        {
            c[4*m + k] = scalar((*v[m] >> (16*k)) & 0xffffu);
        }
    }
    Pstream::listCombineGather(c, plusEqOp<scalar>());
    Pstream::listCombineScatter(c);
    for (int m = 0; m < 3; ++m)
    {
        *v[m] = 0;
        for (int k = 0; k < 4; ++k)
        {
            *v[m] += std::uint64_t(c[4*m + k]) << (16*k);
        }
    }
}


void ParticleCoupling::checkIds() const
{
    std::uint64_t n = 0, s = 0, q = 0;
    idSums(n, s, q);
    if (n != nTotal_ || s != idSum_ || q != idSquares_)
    {
        FatalErrorInFunction
            << "particles lost or held twice: " << label(n) << " particles (started with " << label(nTotal_)
            << "); the sums of ids and of squared ids (modulo 2^64) differ from the start's"
            << exit(FatalError);
    }
}


void ParticleCoupling::countCrossings()
{
    const auto* mpi = dynamic_cast<const dem::MpiDecomposition*>(decomposition_.get());
    if (!mpi)
    {
        return;
    }
    const dem::ParticleStore& P = sim_.particles;
    const dem::Slabs& S = mpi->slabs();
    const int r = mpi->rank(), last = S.count() - 1;
    const bool first = heldLast_.empty();
    for (label i = 0; i < P.nLocal(); ++i)
    {
        const std::size_t id = std::size_t(P.id[i]);
        if (first || id >= heldLast_.size() || !heldLast_[id])
        {
            if (first)
            {
                continue;
            }
            // It came across the nearer of this slab's two faces.
            const int side =
                mag(S.faceDistance(r, 0, P.position[i])) <= mag(S.faceDistance(r, 1, P.position[i])) ? 0 : 1;
            const bool seam = S.wraps() && ((side == 0 && r == 0) || (side == 1 && r == last));
            ++(seam ? seamArrivals_ : cutArrivals_);
        }
    }
    std::fill(heldLast_.begin(), heldLast_.end(), 0);
    for (label i = 0; i < P.nLocal(); ++i)
    {
        const std::size_t id = std::size_t(P.id[i]);
        if (heldLast_.size() <= id)
        {
            heldLast_.resize(id + 1, 0);
        }
        heldLast_[id] = 1;
    }
    if (heldLast_.empty())
    {
        heldLast_.push_back(0);  // counted once: later arrivals are arrivals
    }
}


void ParticleCoupling::locate()
{
    const auto t0 = std::chrono::steady_clock::now();
    const dem::ParticleStore& P = sim_.particles;
    const label n = P.nLocal();
    cell_.assign(n, -1);
    const auto* mpi = dynamic_cast<const dem::MpiDecomposition*>(decomposition_.get());
    // Round-off at a processor face: the cut and the mesh face agree to the last
    // digits of the coordinate, so a particle that close to the face may be in
    // neither side's cells by pointInCell; it takes the nearest cell here.
    const scalar faceTol = 1e-9*mag(mesh_.bounds().span());
    if (!tets_)
    {
        tets_.reset(new CellTets(mesh_));
    }
    CellTets& tets = *tets_;
    for (label i = 0; i < n; ++i)
    {
        const std::size_t id = std::size_t(P.id[i]);
        if (hint_.size() <= id)
        {
            hint_.resize(id + 1, -1);
        }
        dem::Mat3 R;
        const point x = wrapped(i, R);
        label c = -1;
        // Previous cell, then its neighbours, then the octree search
        // (tets.inside is mesh_.pointInCell's CELL_TETS test, CellTets.H).
        const label h = hint_[id];
        if (h >= 0 && tets.inside(x, h))
        {
            c = h;
        }
        else if (h >= 0)
        {
            for (const label nb : mesh_.cellCells()[h])
            {
                if (tets.inside(x, nb))
                {
                    c = nb;
                    break;
                }
            }
        }
        if (c < 0)
        {
            c = mesh_.findCell(x);
        }
        if (c < 0 && mpi)
        {
            const dem::Vec3 xd(x.x(), x.y(), x.z());
            const int r = mpi->rank();
            const dem::Slabs& S = mpi->slabs();
            const bool nearFace =
                (S.neighbour(r, 0) >= 0 && mag(S.faceDistance(r, 0, xd)) <= faceTol)
             || (S.neighbour(r, 1) >= 0 && mag(S.faceDistance(r, 1, xd)) <= faceTol);
            if (nearFace)
            {
                c = mesh_.findNearestCell(x);
                ++nNearest_;
            }
        }
        if (c < 0)
        {
            FatalErrorInFunction
                << "particle " << label(P.id[i]) << " at "
                << vector(P.position[i].x(), P.position[i].y(), P.position[i].z())
                << " is in no cell of the fluid mesh"
                << (mpi ? " of processor " + std::to_string(Pstream::myProcNo()) + ", whose slab holds it" : std::string()).c_str()
                << " (it left the fluid domain; twoWay has no particle-wall contacts, fourWay has)"
                << exit(FatalError);
        }
        hint_[id] = c;
        cell_[i] = c;
    }
    cellsCurrent_ = true;
    tLocate_ += secondsSince(t0);
}


void ParticleCoupling::sampleFluid(const vectorField& meanPressureForce)
{
    const auto t0 = std::chrono::steady_clock::now();
    const label n = sim_.particles.nLocal();
    // grad U feeds the lift only (dem/fluid/FluidForces.hpp): without lift it is not computed
    // or sampled (a quarter of the sampling cost with cellPoint, whose every interpolate call
    // searches the particle's tet again).
    const bool needGradU = opt_.saffmanMei || stresslet_;
    // Mode oneWay: the fluid and the driving force do not change, so its fields are computed at
    // the first step and kept (frozenU_ ...); they were most of a frozen run's cost.
    const bool frozenFluid = mode_ == Mode::oneWay;
    const bool cached = frozenFluid && frozenU_.valid();
    // (Not needed: no field at all, rather than a zero field allocated every
    // step; every use below is behind needGradU / needGradP.)
    tmp<volTensorField> tgradU;
    if (needGradU)
    {
        tgradU = cached ? tmp<volTensorField>(frozenGradU_()) : fvc::grad(U_);
    }
    // The whole kinematic pressure gradient: the periodic part the solver
    // keeps in p and the mean part the driving force stands in for (without
    // it a fixed bed in model B would not carry the bed's pressure drop).
    // Only with the pressure-gradient force (it is the only user; a tenth of the coupling's
    // cost on the Goldschmidt scene when computed for nothing).
    const bool needGradP = opt_.pressureGradient;
    tmp<volVectorField> tgradp;
    if (needGradP && cached)
    {
        tgradp = tmp<volVectorField>(frozenGradp_());
    }
    else if (needGradP)
    {
        // With the forces on the faces the particles take the pressure gradient the fluid
        // sees, reconstructed from the face normal gradients.
        tgradp = faceForces_ ? fvc::reconstruct(fvc::snGrad(p_)*mesh_.magSf()) : fvc::grad(p_);
        tgradp.ref().primitiveFieldRef() -= meanPressureForce;
        if (viscousForce_)
        {
            // grad p - nu lap U: the particle's force -V rho_f (this) is then the undisturbed
            // flow's V (-grad p + mu lap u) (the laplacian form of div tau, the fluid's
            // divergence-free part).
            tgradp.ref() -= fvc::laplacian(dimensionedScalar("nu", dimViscosity, nu_), U_);
        }
        // The wall values, which cellPoint's point interpolation takes for the wall points, as
        // the adjacent cells': the driving force was taken off the cells only, and the Gauss
        // gradient's wall value drops the wall-normal part (zero-gradient p).
        volVectorField::Boundary& bf = tgradp.ref().boundaryFieldRef();
        forAll(bf, patchi)
        {
            if (!bf[patchi].coupled())
            {
                bf[patchi] = bf[patchi].patchInternalField();
            }
        }
    }
    // sampleKernel: the velocity the particles see is U averaged with the
    // deposition kernel, so a particle larger than the cells does not sample
    // the fluid its own drag slowed in its cell (docs/coupling.md, "How wide").
    // U keeps its own boundary conditions here (no-slip walls pull the
    // average towards zero near them, as the kernel average of U does).
    tmp<volVectorField> tUs;
    if (cached)
    {
        tUs = tmp<volVectorField>(frozenU_());
    }
    else
    {
        tUs = tmp<volVectorField>(new volVectorField("Ukernel", U_));
        if (sampleKernel_)
        {
            smooth(tUs.ref());
        }
    }
    const volVectorField& Us = tUs();
    // alpha not when it is taken at the particle's cell (alphaSampling cell).
    const bool needAlpha = !alphaAtCell_;
    // cellPoint: the particle's tet and barycentric weights once for all fields
    // (CellTets.H: cellPointWeight's tet and weights from the cached tets), the
    // fields' point values by volPointInterpolation as interpolationCellPoint
    // takes them; interpolationCellPoint::interpolate(cpw)'s sum. Other schemes:
    // OpenFOAM's interpolation classes.
    const bool cellPoint = interpolation_ == "cellPoint";
    autoPtr<interpolation<vector>> iU, iP;
    autoPtr<interpolation<tensor>> iG;
    autoPtr<interpolation<scalar>> iA;
    tmp<pointVectorField> pU, pP;
    tmp<pointTensorField> pG;
    tmp<pointScalarField> pA;
    if (cellPoint)
    {
        if (!tets_)
        {
            tets_.reset(new CellTets(mesh_));
        }
        const volPointInterpolation& vpi = volPointInterpolation::New(mesh_);
        if (cached)
        {
            pU = tmp<pointVectorField>(frozenPU_());
            if (needGradU) pG = tmp<pointTensorField>(frozenPG_());
            if (needGradP) pP = tmp<pointVectorField>(frozenPP_());
        }
        else
        {
            pU = vpi.interpolate(Us);
            if (needGradU) pG = vpi.interpolate(tgradU());
            if (needGradP) pP = vpi.interpolate(tgradp());
        }
        if (needAlpha) pA = vpi.interpolate(alpha_);
    }
    else
    {
        iU = interpolation<vector>::New(interpolation_, Us);
        if (needGradU) iG = interpolation<tensor>::New(interpolation_, tgradU());
        if (needGradP) iP = interpolation<vector>::New(interpolation_, tgradp());
        if (needAlpha) iA = interpolation<scalar>::New(interpolation_, alpha_);
    }
    if (frozenFluid && !cached)
    {
        frozenU_.reset(new volVectorField(Us));
        if (needGradU) frozenGradU_.reset(new volTensorField(tgradU()));
        if (needGradP) frozenGradp_.reset(new volVectorField(tgradp()));
        if (cellPoint)
        {
            frozenPU_.reset(new pointVectorField(pU()));
            if (needGradU) frozenPG_.reset(new pointTensorField(pG()));
            if (needGradP) frozenPP_.reset(new pointVectorField(pP()));
        }
    }

    // Every local particle is in this processor's cells (locate): sampled
    // here, nothing to exchange.
    sample_.resize(n);
    for (label i = 0; i < n; ++i)
    {
        dem::Mat3 R;
        const point x = wrapped(i, R);
        const label c = cell_[i];
        vector u, gp(Zero);
        tensor g(Zero);
        scalar a = alpha_[c];
        if (cellPoint)
        {
            const CellPointSample cs = tets_->weights(x, c);
            u = CellTets::interpolate(cs, Us.primitiveField(), pU().primitiveField());
            if (needGradU) g = CellTets::interpolate(cs, tgradU().primitiveField(), pG().primitiveField());
            if (needGradP) gp = CellTets::interpolate(cs, tgradp().primitiveField(), pP().primitiveField());
            if (needAlpha) a = CellTets::interpolate(cs, alpha_.primitiveField(), pA().primitiveField());
        }
        else
        {
            u = iU->interpolate(x, c);
            if (needGradU) g = iG->interpolate(x, c);
            if (needGradP) gp = iP->interpolate(x, c);
            if (needAlpha) a = iA->interpolate(x, c);
        }
        // Sampled in the wrapped frame: rotate back into the particle's.
        const dem::Vec3 ud = R.transpose()*dem::Vec3(u.x(), u.y(), u.z());
        const dem::Vec3 gpd = R.transpose()*dem::Vec3(gp.x(), gp.y(), gp.z());
        dem::Mat3 G;
        for (int r = 0; r < 3; ++r)
        {
            for (int col = 0; col < 3; ++col)
            {
                // OpenFOAM's grad(U)_ij = d u_j / d x_i.
                G(r, col) = g(col, r);
            }
        }
        G = R.transpose()*G*R;
        for (int k = 0; k < 3; ++k)
        {
            sample_.u[3*i + k] = ud[k];
            sample_.gradP[3*i + k] = gpd[k];
            for (int col = 0; col < 3; ++col)
            {
                // dem order du_r/dx_c
                sample_.gradU[9*i + 3*k + col] = G(k, col);
            }
        }
        // The smoothed fraction is positive (depositVolume checks); the drag
        // laws need eps in (0, 1].
        sample_.eps[i] = min(max(a, SMALL), 1.0);
        // The angle (about a sector's axis) the vectors hold at: fluidSubStep turns them with
        // the particle over the sub-steps (CoupledStep.hpp, curved).
        if (opt_.curved)
        {
            const dem::Vec3 d = sim_.particles.position[i] - opt_.axisPoint;
            sample_.angle[i] = std::atan2(d.y(), d.x());
        }
    }
    tExchange_ += secondsSince(t0);
}


void ParticleCoupling::evolve(const vectorField& meanPressureForce)
{
    if (mode_ == Mode::prescribed)
    {
        return;
    }
    ++nSteps_;
    keepInSlabs();
    if (!cellsCurrent_)
    {
        locate();
    }
    sampleFluid(meanPressureForce);

    const auto t0 = std::chrono::steady_clock::now();
    dem::ParticleStore& P = sim_.particles;
    sums_.reset(P.nLocal());
    const double weight = frozen_ ? 1.0 : 1.0/subSteps_;
    const bool move = !frozen_;
    // A frozen bed: the forces do not change over the step, one evaluation.
    for (label s = 0; s < (frozen_ ? 1 : subSteps_); ++s)
    {
        if (contacts_ && move)
        {
            // Contacts and walls (velocity Verlet), then the fluid forces. A
            // rebuild in advance() may migrate particles: the sample and sums
            // go with them.
            const bool carry = sim_.distributed();
            const std::uint64_t rebuilds = carry ? decomposition_->stats().rebuilds : 0;
            // Read back only after a migration (unpackCarried) or a seam's remap
            // (followRemaps, rotational domains): a serial straight run needs no copy.
            if (carry || sim_.domain.rotational)
            {
                packCarried();
            }
            {
                std::string message;
                try { sim_.advance(); }
                catch (const dem::Error& e) { message = e.what(); }
                if (!message.empty())
                {
                    FatalErrorInFunction << message.c_str() << exit(FatalError);
                }
            }
            if (carry && decomposition_->stats().rebuilds != rebuilds)
            {
                unpackCarried();
            }
            followRemaps();
            fluidForces(true, true, weight);
        }
        else
        {
            fluidForces(move, false, weight);
            if (move)
            {
                std::vector<int> crossing;
                std::vector<dem::Transform> maps;
                sim_.domain.remap(P, crossing, maps);
                for (std::size_t i = 0; i < crossing.size(); ++i)
                {
                    if (crossing[i] >= 0)
                    {
                        rotateSample(label(i), maps[crossing[i]].rotation);
                    }
                }
            }
            sim_.time += sim_.dt;
            ++sim_.step;
        }
    }
    tDem_ += secondsSince(t0);
    if (move)
    {
        cellsCurrent_ = false;
    }

    // A frozen bed's volume fraction and drag coefficients do not change:
    // deposited and smoothed once (the kernel is most of the exchange cost).
    const bool fixedBed = frozen_ && staticDone_;
    // oneWay with a drag law that does not use alpha (Schiller-Naumann) and the pressure-gradient
    // force on (off divides the drag by alpha, CoupledStep.hpp): nothing in the step reads alpha
    // (the fluid is frozen, the lift and pressure forces do not take it), so it is deposited for
    // the written fields only (steadyTolerance, whose writeNow would come between deposits, is
    // refused with oneWay); the kernel was 85 % of a denseSpiral step.
    const bool alphaIdle =
        mode_ == Mode::oneWay && opt_.drag == dem::fluid::DragModel::schillerNaumann
     && opt_.pressureGradient && !mesh_.time().writeTime();
    if (!fixedBed && !alphaIdle)
    {
        keepInSlabs();
        if (!cellsCurrent_)
        {
            locate();
        }
        depositVolume();
    }
    checkIds();
    countCrossings();
    depositMomentum(fixedBed);
    staticDone_ = frozen_;
}


void ParticleCoupling::depositVolume()
{
    const auto t0 = std::chrono::steady_clock::now();
    const dem::ParticleStore& P = sim_.particles;
    const scalarField& V = mesh_.V().field();
    volScalarField solid
    (
        IOobject("solidFraction", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("zero", dimless, 0),
        couplingPatchTypes(mesh_)
    );
    // ddtAlpha solidFlux: d(alpha)/dt = -d(alpha_s)/dt = div J, J = K * sum V_p v_p (the
    // particles' continuity through the same kernel as alpha). div J replaces the change of the
    // deposits, which is zero while a particle stays in its cell and a whole cell's worth when it
    // crosses a face. A frozen bed does not move: div J stays 0.
    const bool flux = solidFlux_ && !frozen_;
    tmp<volVectorField> tJ;
    if (flux)
    {
        tJ = tmp<volVectorField>
        (
            new volVectorField
            (
                IOobject("solidFlux", mesh_.time().timeName(), mesh_),
                mesh_,
                dimensionedVector("zero", dimVelocity, Zero),
                couplingPatchTypes(mesh_)
            )
        );
    }
    scalarField& s = solid.primitiveFieldRef();
    for (label i = 0; i < P.nLocal(); ++i)
    {
        const label c = cell_[i];
        const scalar vc = 4.0/3.0*constant::mathematical::pi*pow3(P.radius[i])/V[c];
        s[c] += vc;
        if (flux)
        {
            dem::Mat3 R;
            wrapped(i, R);
            const dem::Vec3 v = R*P.velocity[i];
            tJ.ref().primitiveFieldRef()[c] += vc*vector(v.x(), v.y(), v.z());
        }
    }
    smooth(solid);
    if (flux)
    {
        volVectorField& J = tJ.ref();
        smooth(J);
        surfaceScalarField phiJ(fvc::interpolate(J) & mesh_.Sf());
        // No particle volume crosses a wall (the DEM's walls hold the particles): only
        // coupled (cyclic, processor) faces carry J, so sum V div J = 0 (to round-off) and the
        // closed domain's pressure equation stays compatible.
        forAll(phiJ.boundaryField(), patchi)
        {
            if (!phiJ.boundaryField()[patchi].coupled())
            {
                phiJ.boundaryFieldRef()[patchi] = 0;
            }
        }
        divJ_.primitiveFieldRef() = fvc::div(phiJ)().primitiveField();
    }
    alpha_.primitiveFieldRef() = 1 - solid.primitiveField();
    alpha_.correctBoundaryConditions();
    alphaTime_ = mesh_.time().value();
    const scalar aMin = gMin(alpha_.primitiveField());
    if (!(aMin > 0))
    {
        FatalErrorInFunction
            << "fluid fraction " << aMin << " <= 0 in a cell after smoothing: the"
            << " particles are denser than the cells can hold; widen"
            << " coupling.diffusionCoeffs.bandwidth (now " << bandwidth_ << " m)"
            << exit(FatalError);
    }
    updateMixtureViscosity();
    tExchange_ += secondsSince(t0);
}


void ParticleCoupling::updateMixtureViscosity()
{
    if (!suspensionViscosity_)
    {
        return;
    }
    const scalarField& a = alpha_.primitiveField();
    scalarField& n = nuMix_.primitiveFieldRef();
    forAll(a, celli)
    {
        const scalar phi = 1 - a[celli];
        if (!(phi < phiMax_))
        {
            FatalErrorInFunction
                << "solid fraction " << phi << " in cell " << celli << " at "
                << mesh_.C()[celli] << " reaches kriegerDoughertyCoeffs.phiMax = " << phiMax_
                << " (the Krieger-Dougherty viscosity diverges there; widen the kernel"
                << " or check the packing)" << exit(FatalError);
        }
        n[celli] = nu_*dem::fluid::kriegerDoughertyRelativeViscosity(max(phi, 0.0), phiMax_, intrinsicViscosity_);
    }
    nuMix_.correctBoundaryConditions();
}


void ParticleCoupling::depositMomentum(bool keepK)
{
    const auto t0 = std::chrono::steady_clock::now();
    if (!keepK)
    {
        K_.primitiveFieldRef() = 0;
    }
    S_.primitiveFieldRef() = Zero;
    if (mode_ == Mode::oneWay)
    {
        // No exchange: the fields stay zero (smoothing them would cost two kernels a step).
        S_.correctBoundaryConditions();
        K_.correctBoundaryConditions();
        tExchange_ += secondsSince(t0);
        return;
    }
    // The particles' reaction on the fluid (twoWay, fourWay).
    {
        const scalarField& V = mesh_.V().field();
        scalarField& K = K_.primitiveFieldRef();
        vectorField& S = S_.primitiveFieldRef();
        const scalar w = sums_.weight;
        for (label i = 0; i < sim_.particles.nLocal(); ++i)
        {
            const label c = cell_[i];
            // Force on the fluid per unit cell volume and fluid density
            // (kinematic, as the momentum equation): minus that on the particle.
            const scalar inv = 1.0/(rhoF_*V[c]*w);
            const scalar beta = sums_.beta[i];
            // The sums are in the particle's frame, the cell in the sector's:
            // a particle past the rotational seam (until the next rebuild
            // remaps it) is turned by wrapped()'s rotation, as when sampled.
            dem::Mat3 R;
            wrapped(i, R);
            auto inCell = [&R](const std::vector<double>& a, label j)
            {
                const dem::Vec3 v = R*dem::fluid::vec3At(a, j);
                return vector(v.x(), v.y(), v.z());
            };
            const vector betaV(inCell(sums_.betaV, i));
            const vector u(inCell(sample_.u, i));
            const vector lift(inCell(sums_.lift, i));
            const vector fp(inCell(sums_.pressure, i));
            // The drag's reaction beta (v_bar - u_p), u_p the fluid velocity
            // sampled at the particle; semi-implicit adds K (U^n - U^(n+1))
            // below (deferred correction): the same source once U settles,
            // with the stiff part implicit.
            S[c] += (betaV - beta*u)*inv;
            if (semiImplicit_ && !keepK)
            {
                K[c] += beta*inv;
            }
            S[c] -= lift*inv;
            if (!modelA_)
            {
                // Model B: the fluid's -grad p carries no eps, so the reaction
                // of the pressure-gradient force on the particles comes back.
                S[c] -= fp*inv;
            }
        }
    }
    S_.correctBoundaryConditions();
    if (!keepK)
    {
        K_.correctBoundaryConditions();
        smooth(K_);
    }
    smooth(S_);
    if (stresslet_)
    {
        // Each particle's stress 7 mu V_p E (dem/fluid/SuspensionViscosity.hpp), E from the
        // grad U sampled at the start of the step, per unit cell volume and fluid density.
        symmTensorField& sig = sigmaP_.primitiveFieldRef();
        sig = Zero;
        const scalarField& V = mesh_.V().field();
        for (label i = 0; i < sim_.particles.nLocal(); ++i)
        {
            dem::Mat3 G;
            for (int r = 0; r < 3; ++r)
            {
                for (int c = 0; c < 3; ++c)
                {
                    G(r, c) = sample_.gradU[9*i + 3*r + c];
                }
            }
            // In the cell's frame, as the momentum sums above.
            dem::Mat3 R;
            wrapped(i, R);
            G = R*G*R.transpose();
            const dem::Mat3 P = dem::fluid::pointParticleStress(rhoF_*nu_, sim_.particles.radius[i], G);
            const label c = cell_[i];
            const scalar inv = 1.0/(rhoF_*V[c]);
            sig[c] += inv*symmTensor(P(0, 0), P(0, 1), P(0, 2), P(1, 1), P(1, 2), P(2, 2));
        }
        smooth(sigmaP_);
    }
    // K U^n explicit against -fvm::Sp(K, U) implicit in UEqn.H. Taking the
    // fluid's own U in the kernel's cells for the whole drag, K (v_p - U),
    // would be a different spatial discretisation from the explicit
    // scheme's beta (v_p - u_p) once the kernel is wider than a cell: the
    // two differed by 11 % in the mean particle velocity of coupledDuct, and
    // by 8 % at a quarter of the time step; now within 0.9 % (docs/coupling.md).
    if (semiImplicit_)
    {
        S_.primitiveFieldRef() += K_.primitiveField()*U_.primitiveField();
        S_.correctBoundaryConditions();
    }
    tExchange_ += secondsSince(t0);
}


template<class Type>
void ParticleCoupling::smooth(GeometricField<Type, fvPatchField, volMesh>& f) const
{
    f.correctBoundaryConditions();
    for (label k = 0; bandwidth_ > 0 && k < nSmooth_; ++k)
    {
        // Explicit step of the Gauss Laplacian as face fluxes, summed per cell
        // (fvc::surfaceIntegrate): each internal face's flux leaves one cell
        // and enters the other, zeroGradient walls carry none.
        tmp<GeometricField<Type, fvsPatchField, surfaceMesh>> tflux
        (
            fvc::snGrad(f, "snGrad(couplingKernel)")*mesh_.magSf()
        );
        if (std::is_same<Type, scalar>::value)
        {
            // The two halves of a cyclic pair compute their fluxes apart; with a
            // rotational transform their geometry differs in the last digits,
            // which left 1e-12 of the volume unaccounted for after a few dozen
            // steps. One flux per face pair, antisymmetric, conserves to round-off.
            auto& bf = tflux.ref().boundaryFieldRef();
            forAll(mesh_.boundary(), patchi)
            {
                const polyPatch& pp = mesh_.boundaryMesh()[patchi];
                if (!isA<cyclicPolyPatch>(pp) || !refCast<const cyclicPolyPatch>(pp).owner())
                {
                    continue;
                }
                const label nbr = refCast<const cyclicPolyPatch>(pp).neighbPatchID();
                Field<Type>& a = bf[patchi];
                Field<Type>& b = bf[nbr];
                forAll(a, facei)
                {
                    const Type m = 0.5*(a[facei] - b[facei]);
                    a[facei] = m;
                    b[facei] = -m;
                }
            }
            // The same for a cyclic split between processors (processorCyclic:
            // the two halves are on different processors), with the other
            // half's fluxes sent over; face i of one side is face i of the
            // other, and b - a is exactly -(a - b), so the pair stays opposite.
            if (Pstream::parRun())
            {
                PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
                forAll(mesh_.boundary(), patchi)
                {
                    const polyPatch& pp = mesh_.boundaryMesh()[patchi];
                    if (isA<processorCyclicPolyPatch>(pp))
                    {
                        UOPstream to(refCast<const processorCyclicPolyPatch>(pp).neighbProcNo(), bufs);
                        to << static_cast<const Field<Type>&>(bf[patchi]);
                    }
                }
                bufs.finishedSends();
                forAll(mesh_.boundary(), patchi)
                {
                    const polyPatch& pp = mesh_.boundaryMesh()[patchi];
                    if (isA<processorCyclicPolyPatch>(pp))
                    {
                        UIPstream from(refCast<const processorCyclicPolyPatch>(pp).neighbProcNo(), bufs);
                        const Field<Type> other(from);
                        Field<Type>& a = bf[patchi];
                        forAll(a, facei)
                        {
                            a[facei] = 0.5*(a[facei] - other[facei]);
                        }
                    }
                }
            }
        }
        f.primitiveFieldRef() += dtau_*fvc::surfaceIntegrate(tflux())().primitiveField();
        f.correctBoundaryConditions();
    }
    if (streamwiseAverage_)
    {
        averageAlongFlow(f);
    }
}


void ParticleCoupling::setUpStreamwiseAverage(const dictionary& demProps)
{
    const dem::Domain& D = sim_.domain;
    int axis = -1;
    int nPeriodic = 0;
    for (int k = 0; k < 3; ++k)
    {
        if (D.periodic[k])
        {
            axis = k;
            ++nPeriodic;
        }
    }
    if (!D.rotational && nPeriodic != 1)
    {
        FatalIOErrorInFunction(demProps)
            << "coupling." << modeName(mode_) << "Coeffs.streamwiseAverage on needs a domain"
            << " periodic along the flow: domain.rotational, or exactly one periodic axis (this"
            << " domain has " << nPeriodic << ")" << exit(FatalIOError);
    }
    // Each cell's cross-section coordinates (r and z about the sector's axis, or the two
    // non-periodic coordinates), rounded to 1e-6 of the smallest cell's size: the cells of a
    // line in a mesh swept along the flow agree to round-off.
    const vectorField& C = mesh_.C().primitiveField();
    const scalar tol = 1e-6*Foam::cbrt(gMin(mesh_.V().field()));
    const label n = mesh_.nCells();
    List<Pair<scalar>> key(n);
    toLocal_.setSize(n, tensor::I);
    forAll(C, c)
    {
        if (D.rotational)
        {
            const scalar dx = C[c].x() - D.axisPoint.x(), dy = C[c].y() - D.axisPoint.y();
            const scalar r = std::hypot(dx, dy);
            const vector er(dx/r, dy/r, 0);
            const vector et(-er.y(), er.x(), 0);
            toLocal_[c] = tensor(er, et, vector(0, 0, 1));
            key[c] = Pair<scalar>(std::round(r/tol), std::round(C[c].z()/tol));
        }
        else
        {
            const int a = (axis + 1) % 3, b = (axis + 2) % 3;
            key[c] = Pair<scalar>(std::round(C[c][a]/tol), std::round(C[c][b]/tol));
        }
    }
    // The lines over all processors: every processor's keys, one sorted list everywhere.
    std::map<std::pair<scalar, scalar>, label> lines;
    {
        List<List<Pair<scalar>>> all(Pstream::nProcs());
        std::set<std::pair<scalar, scalar>> mine;
        forAll(key, c)
        {
            mine.insert(std::make_pair(key[c].first(), key[c].second()));
        }
        List<Pair<scalar>>& own = all[Pstream::myProcNo()];
        own.setSize(label(mine.size()));
        label i = 0;
        for (const auto& k : mine)
        {
            own[i++] = Pair<scalar>(k.first, k.second);
        }
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        for (const auto& l : all)
        {
            for (const auto& k : l)
            {
                lines[std::make_pair(k.first(), k.second())] = 0;
            }
        }
        label j = 0;
        for (auto& kv : lines)
        {
            kv.second = j++;
        }
    }
    const label nLines = label(lines.size());
    lineOf_.setSize(n);
    lineVolume_.setSize(nLines, 0);
    labelList count(nLines, 0);
    const scalarField& V = mesh_.V().field();
    forAll(key, c)
    {
        lineOf_[c] = lines.at(std::make_pair(key[c].first(), key[c].second()));
        lineVolume_[lineOf_[c]] += V[c];
        ++count[lineOf_[c]];
    }
    Pstream::listCombineGather(lineVolume_, plusEqOp<scalar>());
    Pstream::listCombineScatter(lineVolume_);
    Pstream::listCombineGather(count, plusEqOp<label>());
    Pstream::listCombineScatter(count);
    // A mesh not swept along the flow has lines of unequal length (or one line per cell):
    // its "average along the flow" would not be one.
    if (gMin(count) != gMax(count) || gMax(count) < 2)
    {
        FatalIOErrorInFunction(demProps)
            << "coupling." << modeName(mode_) << "Coeffs.streamwiseAverage on needs a mesh swept"
            << " along the flow with at least two cells along it (every cross-section position"
            << " the same number): the lines of cells here hold " << gMin(count) << " to "
            << gMax(count) << " cells" << exit(FatalIOError);
    }
}


template<class Type>
void ParticleCoupling::averageAlongFlow(GeometricField<Type, fvPatchField, volMesh>& f) const
{
    Field<Type>& v = f.primitiveFieldRef();
    const scalarField& V = mesh_.V().field();
    Field<Type> sum(lineVolume_.size(), Zero);
    forAll(v, c)
    {
        sum[lineOf_[c]] += V[c]*transform(toLocal_[c], v[c]);
    }
    Pstream::listCombineGather(sum, plusEqOp<Type>());
    Pstream::listCombineScatter(sum);
    forAll(v, c)
    {
        v[c] = transform(toLocal_[c].T(), sum[lineOf_[c]]/lineVolume_[lineOf_[c]]);
    }
    f.correctBoundaryConditions();
}


scalar ParticleCoupling::solidVolumeInCells() const
{
    return gSum((1 - alpha_.primitiveField())*mesh_.V().field());
}


scalar ParticleCoupling::particleVolume() const
{
    scalar v = 0;
    for (label i = 0; i < sim_.particles.nLocal(); ++i)
    {
        v += 4.0/3.0*constant::mathematical::pi*pow3(sim_.particles.radius[i]);
    }
    return returnReduce(v, sumOp<scalar>());
}


void ParticleCoupling::printStats(Ostream& os) const
{
    if (mode_ == Mode::prescribed)
    {
        return;
    }
    const dem::ParticleStore& P = sim_.particles;
    const dem::Domain& D = sim_.domain;
    const scalar vCells = solidVolumeInCells();
    const scalar vP = particleVolume();
    label nSeam = 0;
    vector vSum(Zero);
    labelList owned(Pstream::nProcs(), Zero);
    owned[Pstream::myProcNo()] = P.nLocal();
    for (label i = 0; i < P.nLocal(); ++i)
    {
        // In the sector's frame: a particle past the rotational seam until the
        // next rebuild is turned back, so the mean does not depend on when
        // the remaps happened (parallel runs remap at other steps).
        dem::Mat3 R;
        wrapped(i, R);
        const dem::Vec3 v = R*P.velocity[i];
        vSum += vector(v.x(), v.y(), v.z());
        if (D.rotational)
        {
            const dem::Vec3 r = P.position[i] - D.axisPoint;
            const double rho = std::hypot(r.x(), r.y());
            const double phi = std::atan2(r.y(), r.x());
            if (rho*std::min(std::abs(phi), std::abs(D.sectorAngle - phi)) < P.radius[i])
            {
                ++nSeam;
            }
        }
    }
    Pstream::listCombineGather(owned, plusEqOp<label>());
    Pstream::listCombineScatter(owned);
    reduce(nSeam, sumOp<label>());
    reduce(vSum, sumOp<vector>());
    const label nNearest = returnReduce(nNearest_, sumOp<label>());
    const vector vMean = vSum/max(scalar(nTotal_), scalar(1));
    const label nSeamArrivals = returnReduce(seamArrivals_, sumOp<label>());
    const label nCutArrivals = returnReduce(cutArrivals_, sumOp<label>());
    os  << "coupling: sum (1-alpha) V = " << vCells << " m^3, sum V_p = " << vP
        << " m^3, relative difference " << (vCells - vP)/max(vP, VSMALL)
        << ", min alpha = " << gMin(alpha_.primitiveField())
        << ", on seams " << nSeam << ", owned per processor (" << joined(owned).c_str() << ")"
        << ", mean v_p = " << vMean
        << ", nearest-cell fallbacks " << nNearest
        << ", changed processor across a seam " << nSeamArrivals
        << ", across a processor cut " << nCutArrivals
        << (mode_ == Mode::oneWay && alphaTime_ < mesh_.time().value() - 0.5*mesh_.time().deltaTValue()
            ? ", alpha (and its sums) of t = " + std::string(Foam::name(alphaTime_))
              + " (oneWay: deposited at write times)"
            : std::string()).c_str()
        << endl;
}


void ParticleCoupling::writeOutputs(const dem::Simulation& all, const bool checkpoint)
{
    if (vtk_)
    {
        vtk_->write(all);
    }
    const fileName dir(mesh_.time().globalPath()/mesh_.time().timeName());
    if (checkpoint)
    {
        mkDir(dir);
        dem::saveCheckpoint(all, dir/"particles.ckpt");
    }
    // A curved duct (one curvedDuct walls entry): the particles' section coordinates,
    // the analytic mode's postProcessing/section/<t>.csv (scripts/plot_focusing.py).
    if (case_.curvedDucts.size() == 1)
    {
        const ::deanDem::CurvedDuctWalls& w = case_.curvedDucts.front();
        const fileName sec(mesh_.time().globalPath()/"postProcessing"/"section");
        mkDir(sec);
        dem::writeSectionCsv(sec/(mesh_.time().timeName() + ".csv"), all.particles, w.placement(), w.radius(),
                             sim_.time);
    }
}


void ParticleCoupling::write(const bool initial)
{
    if (!active() || mode_ == Mode::prescribed)
    {
        return;
    }
    // The whole system on the master (collective in parallel): the VTK output
    // and the checkpoint of the particles in this time's directory, in the
    // one-process format (dem/io/Checkpoint.hpp, written atomically), so a
    // restart reads it on any processor count. The initial state gets no
    // checkpoint: a run from that time creates the particles from
    // constant/demProperties, as edited since.
    std::string message;
    try
    {
        dem::Simulation gathered;
        const bool whole = !sim_.distributed() || dem::gatherSimulation(sim_, gathered);
        const dem::Simulation& all = sim_.distributed() ? gathered : sim_;
        if (whole && Pstream::master())
        {
            writeOutputs(all, !initial);
        }
    }
    catch (const dem::Error& e) { message = e.what(); }
    if (!message.empty())
    {
        FatalErrorInFunction << message.c_str() << exit(FatalError);
    }
}


void ParticleCoupling::report(Ostream& os) const
{
    if (!active() || nSteps_ == 0)
    {
        return;
    }
    const scalar total = tFluid_ + tDem_ + tLocate_ + tExchange_;
    auto line = [&](const char* name, scalar t)
    {
        os  << "    " << name << t/nSteps_*1e3 << " ms/step  ("
            << 100*t/max(total, VSMALL) << " %)" << nl;
    };
    os  << "deanFoam: coupled cost per fluid step over " << nSteps_ << " steps ("
        << label(nTotal_) << " particles, " << subSteps_ << " DEM sub-steps):" << nl;
    line("fluid    ", tFluid_);
    line("DEM      ", tDem_);
    line("locate   ", tLocate_);
    line("exchange ", tExchange_);
}

} // End namespace deanDem
} // End namespace Foam
