/*---------------------------------------------------------------------------*\
    DeanDEM: the OpenFOAM side of the in-process CFD-DEM coupling of deanFoam.

    The particles are a dem::Simulation set up from constant/demProperties by
    the DemCase reader; the `coupling` sub-dictionary of the same file,
    coupling { mode <m>; <m>Coeffs { ... } } (the layout of the DemCase reader,
    which runs pureDem and analytic itself), chooses (docs/coupling.md):

      mode            oneWay | twoWay | fourWay | prescribed; in <m>Coeffs:
                      oneWay: the fluid is frozen (not solved) and gets nothing
                      back; twoWay: momentum and volume go back, particles do
                      not collide; fourWay: twoWay plus contacts (DEM step).
      contacts        yes | no (oneWay only, optional, no): the particles also
                      collide (the DEM's contact step) in the frozen fluid:
                      the cell-cell interactions without the fluid's response,
                      between oneWay and fourWay (docs/coupling.md).
      fluidDensity    rho_f, kg/m^3 (the solver's pressure is kinematic)
      drag            schillerNaumann | diFelice | beetstra (dem/fluid)
      saffmanMei      yes | no (Saffman 1965 / Mei 1992 shear lift)
      inertialLift    none | coefficientTable | coefficientMap (optional, none),
                      with its <model>Coeffs as in the analytic mode
                      (docs/demProperties.md; read by the DemCase reader): the
                      shear-gradient and wall lift of the duct's lift data, at
                      the particle's (s, t) in the section of the case's
                      curvedDuct walls, with U_m the Poiseuille maximum of the
                      driving force's bulk velocity Ubar; its reaction goes
                      to the fluid like the Saffman-Mei lift's.
      volumeAveragedModel  A | B   (Zhou, Kuang, Chu & Yu 2010, J. Fluid
                      Mech. 661:482, their sets II and I): A: the fluid feels
                      -eps grad p and the particles the pressure-gradient force;
                      B: the fluid feels -grad p and takes back every fluid
                      force on the particles, the pressure-gradient force too.
      ddtAlpha        on | off | solidFlux: d(eps)/dt in continuity and eps in
                      ddt(eps U) (off: eps ddt(U) and no d(eps)/dt, a known
                      stabiliser). solidFlux (particle modes): d(eps)/dt from
                      the particles' own continuity, d(eps)/dt = div J with J
                      the kernel-smoothed volume flux sum V_p v_p (as alpha is
                      the smoothed sum V_p), and d(eps U)/dt written
                      eps dU/dt + U div J: the same term without the jump of
                      a deposit that moves by a cell when its particle crosses
                      a face (the kick of docs/coupling.md "Hindered
                      settling"); J has no flux through walls; 0 for a
                      frozen bed.
      semiImplicit    on | off: the drag's reaction beta (v_p - u_p) (u_p
                      sampled at the particle at the start of the step) plus,
                      semi-implicit, K (U^n - U^(n+1)) with fvm::Sp(K, U):
                      stable for K dt >> 1, the explicit source once U
                      settles; off: explicit (kept for comparison).
      viscousForce    on | off (optional, off): the particles also feel
                      V mu lap(U), the viscous part of the undisturbed flow's
                      force (Maxey & Riley 1983, Phys. Fluids 26:883: m_f Du/Dt
                      = V (-grad p + mu lap u); Zhou et al. 2010's f_visc). In a
                      curved duct it is the Dean flow's driving imbalance
                      (grad p - rho w^2/r), which -V grad p alone misses.
                      Model A only (its fluid's stress is alpha-weighted and
                      the particles take the rest; refused with model B and
                      with suspensionViscosity kriegerDougherty).
      wallCorrection  none | faxenBrenner (optional, none; oneWay only): the
                      walls' resistance to the particles' slip, normal (Brenner
                      1961) and parallel (Faxen 1923) to each wall of the case's
                      one curvedDuct section, superposed (dem/fluid/
                      WallMobility.hpp). oneWay only: the exchange of twoWay and
                      fourWay carries a scalar drag coefficient per particle.
      interpolation   cell | cellPoint (OpenFOAM's interpolation classes)
      kernel          diffusion | none; diffusionCoeffs { bandwidth b; } (m)
                      Sun & Xiao (2015), Int. J. Multiphase Flow 72:149: the
                      particle volume deposited in its cell is diffused for a
                      pseudo-time b^2/4; on an unbounded uniform mesh
                      a Gaussian kernel exp(-r^2/b^2); the same kernel smooths
                      the momentum source. Conservative to round-off: the
                      face fluxes of fvc::laplacian cancel pairwise, walls are
                      zero-gradient, cyclic and processor faces are internal.
      streamwiseAverage on | off (optional, off): after the kernel, alpha
                      and the exchange fields (K, S, J; the sampled U with
                      sampleKernel) are averaged over each line of
                      cells along the flow, i.e. the averaging volume spans
                      the periodic length (a rotational sector's angle, or the
                      one periodic axis of a box; the mesh must be swept along
                      it). For streamwise-developed flow whose particles are
                      near the cell size: a particle's own kernel-sized alpha
                      dip, advected through the shear, drives a displacement
                      flow (alpha-weighted continuity) of order
                      shear x kernel x (1 - alpha) that it then samples; in the
                      spiral section that was 7-10 times the Dean flow
                      (docs/coupling.md, "Four-way coupling in the spiral
                      section"). Volume is conserved; the stresslet is refused
                      with it.
      particlesFrozen yes | no (optional, no: a fixed bed for Ergun tests)
      sampleKernel    yes | no (optional, no): the particles sample U
                      averaged with the same kernel (particles larger than
                      cells otherwise see the fluid their own drag slowed)
      suspensionViscosity  none | kriegerDougherty (optional, none):
                      kriegerDougherty replaces the fluid-phase viscous stress
                      alpha nu (grad U + grad U^T) by the mixture's,
                      nu mu_r(1 - alpha) (grad U + grad U^T), Krieger &
                      Dougherty (1959), Trans. Soc. Rheol. 3:137, with
                      kriegerDoughertyCoeffs { phiMax; intrinsicViscosity; }
                      (both required). A closure: point particles that follow
                      a shear flow carry no stress (docs/coupling.md).
      stresslet       on | off (optional, off): each particle deposits, kernel-
                      smoothed, the stress 7 mu V_p E (its stresslet (20/3) pi
                      mu a^3 E, Batchelor 1970, JFM 41:545, and the 2 mu E V_p
                      the fluid's alpha-weighted stress misses over its
                      volume), E the strain rate sampled at it; the fluid gets
                      div of it, explicit: Einstein's 1 + 2.5 phi when dilute.

    mode prescribed (verification, flow-validation.md 11) takes no particles:
    alpha, the momentum source fSource [m/s^2] and the continuity source
    massSource [1/s] are read from the start time's directory.

    Parallel runs (docs/coupling.md, "Parallel"): each processor owns the
    particles inside its own subdomain's cells and steps only those, with
    ghosts of its neighbours' for the fourWay contacts (dem/parallel's slab
    decomposition, MpiDecomposition). The DEM slabs are the fluid's
    subdomains: at start-up the slab coordinate (the box's longest axis, or
    the angle about a rotational sector's axis) of every processor's mesh
    points gives the cuts, and a fluid decomposition that is not slabs along
    it, ordered by processor, stops the run naming system/decomposeParDict.
    Each processor locates, samples and deposits its own particles in its
    own mesh, with no reduction over processors; a particle within round-off
    of a processor face takes the nearest cell. A particle that left its slab
    between two neighbour rebuilds (up to skin/2) would be outside its
    processor's cells: before locating, such a particle forces a rebuild
    (its migration), with the step's samples and force sums migrating along.
    The smoothing crosses processor and cyclic patches like any Laplacian,
    so the particle volume is conserved across them.

    Restart: write() saves the particles with the fluid at its write times
    (<case>/<time>/particles.ckpt, one-process format); a run started from a
    later time (startFrom latestTime) reads it on every processor and each
    keeps its slab, so N processors restart on M.

\*---------------------------------------------------------------------------*/
#ifndef DeanDEM_ParticleCoupling_H
#define DeanDEM_ParticleCoupling_H

#include "fvCFD.H"
#include "pointFields.H"

#include "dem/Simulation.hpp"
#include "dem/fluid/CoupledStep.hpp"
#include "dem/io/VtkWriter.hpp"
#include "dem/parallel/Parallel.hpp"
#include "demCase/DemCase.H"
#include "CellTets.H"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace deanDem
{

class ParticleCoupling
{
public:
    enum class Mode { off, oneWay, twoWay, fourWay, prescribed };

    //- Off (fluid only, equations unchanged) when constant/demProperties
    //  does not exist; otherwise reads it and the coupling dictionary.
    //  bulkVelocity: the driving force's target Ubar (the inertial lift's
    //  velocity scale).
    ParticleCoupling(const fvMesh& mesh, const volVectorField& U, const volScalarField& p, const dimensionedScalar& nu,
                     scalar bulkVelocity);

    bool active() const { return mode_ != Mode::off; }
    //- oneWay: the fluid is frozen.
    bool solveFluid() const { return mode_ != Mode::oneWay; }
    bool modelA() const { return modelA_; }
    //- forceDiscretisation face: the particles' explicit force and the pressure gradient enter
    //  the cell velocity as face fluxes, reconstructed (UEqn.H, pEqn.H); cell (default): both at
    //  the cell centres, Rhie-Chow on the faces.
    bool faceForces() const { return faceForces_; }
    //- ddtCorrWeight alpha (default): Rhie-Chow's ddt correction weighted by the fluid
    //  fraction of the time derivative (pEqn.H); one: unweighted, the earlier form.
    bool ddtCorrAlphaWeighted() const { return ddtCorrAlpha_; }
    bool ddtAlpha() const { return ddtAlpha_; }
    //- ddtAlpha solidFlux: d(alpha)/dt = div J (UEqn.H, pEqn.H), ddtAlpha() then false.
    bool solidFluxDdt() const { return solidFlux_; }
    const volScalarField& solidFluxDivergence() const { return divJ_; }

    //- One fluid step of the particles: sample U, grad U, grad p at them,
    //  sub-cycle the DEM over the step, then deposit volume and momentum.
    //  meanPressureForce: the driving body force per cell [m/s^2], minus the
    //  mean pressure gradient a periodic section replaces by a force; the
    //  particles' pressure-gradient force takes it with grad p.
    void evolve(const vectorField& meanPressureForce);

    //- Fluid volume fraction (smoothed) and its face interpolate.
    const volScalarField& alpha() const { return alpha_; }
    //- Momentum source: explicit part S [m/s^2] and implicit coefficient K
    //  [1/s], the fluid equation gets S - fvm::Sp(K, U).
    const volVectorField& explicitSource() const { return S_; }
    const volScalarField& implicitCoeff() const { return K_; }
    //- forceDiscretisation face: the explicit source as a face flux, flux(rAU S) [m^3/s]
    //  (interstitial), zero on patches where U is fixed (the flux there is U_b . S_b, as
    //  constrainHbyA makes it for HbyA).
    tmp<surfaceScalarField> forceFlux(const volScalarField& rAU) const;
    //- Suspension viscosity closure on: the viscous term is
    //  div(nuMix (grad U + grad U^T)) with nuMix = nu mu_r(1 - alpha) [m^2/s].
    bool suspensionViscosity() const { return suspensionViscosity_; }
    const volScalarField& mixtureViscosity() const { return nuMix_; }
    //- Particle stress (stresslet on) [m^2/s^2, kinematic]: the fluid gets
    //  fvc::div of it.
    bool stresslet() const { return stresslet_; }
    const volSymmTensorField& particleStress() const { return sigmaP_; }
    //- Mass source of continuity, d(alpha)/dt + div(phi) = m [1/s]: zero
    //  but in mode prescribed (the manufactured-solution test).
    const volScalarField& massSource() const { return mass_; }

    //- At the fluid's write times: the particles gathered on the master,
    //  VTK and the checkpoint <case>/<time>/particles.ckpt (dem/io format,
    //  atomic), which a run started from that time reads on any processor
    //  count (a start time after 0 without one is fatal).
    //  initial: the start of a fresh run (VTK and section only, no checkpoint).
    void write(bool initial = false);
    //- Cost split (fluid, DEM, locate, exchange) per step, at the end.
    void addFluidSeconds(scalar s) { tFluid_ += s; }
    void report(Ostream& os) const;

    //- Diagnostics: sum (1 - alpha) V over all cells and sum V_p.
    scalar solidVolumeInCells() const;
    scalar particleVolume() const;
    //- One line per step: volume balance, min alpha, particles within one
    //  radius of a periodic seam, particles owned per processor, mean
    //  particle velocity in the sector's frame (the parallel-vs-serial test
    //  reads it), the
    //  nearest-cell fallbacks and the particles that changed processor so
    //  far across a seam and across a processor cut.
    void printStats(Ostream& os) const;

private:
    const fvMesh& mesh_;
    const volVectorField& U_;
    const volScalarField& p_;
    Mode mode_ = Mode::off;
    scalar rhoF_ = 0;
    scalar nu_ = 0;
    scalar bulkVelocity_ = 0;     // the driving force's Ubar
    bool modelA_ = true;
    bool faceForces_ = false;     // forceDiscretisation face
    bool ddtCorrAlpha_ = true;    // ddtCorrWeight alpha (the default)
    bool ddtAlpha_ = true;
    bool solidFlux_ = false;      // ddtAlpha solidFlux
    bool semiImplicit_ = true;
    bool viscousForce_ = false;   // viscousForce on: V mu lap U on the particles
    bool contacts_ = false;       // the DEM's contact step runs (fourWay; oneWay with contacts yes)
    bool frozen_ = false;
    bool sampleKernel_ = false;
    bool suspensionViscosity_ = false;
    scalar phiMax_ = 0;           // Krieger-Dougherty maximum packing fraction
    scalar intrinsicViscosity_ = 0;  // Krieger-Dougherty [eta]
    bool stresslet_ = false;
    word interpolation_;
    bool alphaAtCell_ = false;    // alphaSampling cell: the drag's alpha is the particle's cell value
    scalar bandwidth_ = 0;
    bool streamwiseAverage_ = false;  // the kernel extended over the periodic length of the flow
    labelList lineOf_;            // streamwiseAverage: line (index) of each local cell
    scalarField lineVolume_;      // the lines' volumes, summed over processors
    List<tensor> toLocal_;        // per cell: Cartesian -> (e_r, e_theta, e_z) (sector), or I
    label subSteps_ = 1;
    dem::fluid::CoupledStepOptions opt_;

    dem::Simulation sim_;
    ::deanDem::DemCase case_;
    std::unique_ptr<dem::VtkSeries> vtk_;

    label nSmooth_ = 0;           // pseudo-time steps of the kernel
    scalar dtau_ = 0;             // their length, m^2
    std::vector<label> hint_;     // last cell by particle id (locate's first guess)
    std::vector<label> cell_;     // cell of each local particle in this processor's mesh
    // cell_ holds the particles as they are now: set by locate(), cleared when they move or
    // migrate; the step's first locate() is skipped while it holds (the last step's
    // deposit located the same positions).
    bool cellsCurrent_ = false;
    std::unique_ptr<CellTets> tets_;  // the mesh's tets, cached (locate, cellPoint sampling)
    label nNearest_ = 0;          // located by the nearest-cell fallback (round-off at a face)
    // Parallel runs: the DEM's slab decomposition (this processor's particles).
    std::unique_ptr<dem::ParallelSession> session_;
    std::unique_ptr<dem::Decomposition> decomposition_;
    // The particle count and the sums of ids and squared ids at the start: every step
    // checks them (no particle lost or held twice by the processors).
    // Particle count and id sums over all processors at the start (checkIds); the sums wrap
    // modulo 2^64, exact and independent of the order of summation at any size.
    std::uint64_t nTotal_ = 0, idSum_ = 0, idSquares_ = 0;
    //- Sums of (count, id, id^2) modulo 2^64 over this processor's particles and all others.
    void idSums(std::uint64_t& n, std::uint64_t& s, std::uint64_t& q) const;
    std::vector<char> heldLast_;  // by id: this processor held it at the last count
    label seamArrivals_ = 0, cutArrivals_ = 0;
    // sample_ and sums_ as per-particle vectors while the DEM may migrate particles.
    // The last one holds the position when packed (followRemaps).
    static constexpr int nCarried = 10;
    std::vector<dem::Vec3> carried_[nCarried];
    dem::fluid::FluidSampleArrays sample_;
    dem::fluid::ExchangeSums sums_;

    // Mode oneWay: the frozen fluid's sampled fields, built at the first step and kept (U as
    // sampled, grad U, grad p and, with cellPoint, their point values); alpha changes with the
    // particles and is interpolated every step.
    autoPtr<volVectorField> frozenU_, frozenGradp_;
    autoPtr<volTensorField> frozenGradU_;
    autoPtr<pointVectorField> frozenPU_, frozenPP_;
    autoPtr<pointTensorField> frozenPG_;

    volScalarField alpha_;
    volScalarField K_;
    volVectorField S_;
    volScalarField mass_;
    volScalarField divJ_;         // ddtAlpha solidFlux: div of the smoothed particle volume flux [1/s]
    volScalarField nuMix_;        // mixture kinematic viscosity (closure on)
    volSymmTensorField sigmaP_;   // particle stress (stresslet on)

    scalar tFluid_ = 0, tDem_ = 0, tLocate_ = 0, tExchange_ = 0;
    label nSteps_ = 0;
    bool staticDone_ = false;     // frozen bed: alpha and K deposited
    scalar alphaTime_ = -1;       // time of the last deposit of alpha (oneWay: write times only)

    void read(const dictionary& dict, const fileName& file);
    //- On the master, of the gathered system: VTK, the checkpoint (unless not asked for) and,
    //  in a curved duct, postProcessing/section/<time>.csv.
    void writeOutputs(const dem::Simulation& all, bool checkpoint);
    //- The optional keys forceDiscretisation (cell | face, cell when absent) and
    //  ddtCorrWeight (one | alpha, alpha when absent).
    void readForceDiscretisation(const dictionary& d);
    //- The inertial lift of the case (DemCase's coupledLift): U_m from the bulk velocity, the
    //  lift data's range checked against every particle size (fatal outside it).
    void setUpInertialLift();
    //- fluidSubStep with its errors (a particle outside the lift data) fatal.
    void fluidForces(bool moveParticles, bool positionsDone, scalar weight);
    //- Parallel: the slab cuts from the processor meshes, checked (fatal
    //  naming system/decomposeParDict if the subdomains are not slabs).
    std::vector<double> fluidSlabCuts() const;
    //- Parallel: a rebuild (migration) if any local is outside its slab;
    //  the step's samples and sums migrate with their particles.
    void keepInSlabs();
    void packCarried();
    void unpackCarried();
    //- The sample and sums of particle i are vectors in its frame: a
    //  rotational seam's remap turns the particle by R, and them with it.
    void rotateSample(label i, const dem::Mat3& R);
    //- After DEM steps whose rebuilds may have remapped particles through
    //  the rotational seam: rotates the samples of those that were (their
    //  angle jumped by the sector since packCarried).
    void followRemaps();
    //- Fatal if the particle count or the id sums changed.
    void checkIds() const;
    //- Parallel: counts the particles that arrived on this processor since
    //  the last call, across a periodic seam or a processor cut.
    void countCrossings();
    //- Locates every local particle in this processor's mesh (previous cell
    //  as the hint); fatal if one is in no cell.
    void locate();
    void sampleFluid(const vectorField& meanPressureForce);
    void depositVolume();
    //- nuMix from alpha (closure on); fatal naming the cell if 1 - alpha
    //  reaches phiMax.
    void updateMixtureViscosity();
    //- keepK: K unchanged (a frozen bed after its first step).
    void depositMomentum(bool keepK);
    template<class Type>
    void smooth(GeometricField<Type, fvPatchField, volMesh>& f) const;
    //- streamwiseAverage on: the lines of cells along the flow (equal
    //  (r, z) about a rotational sector's axis, or equal cross-section
    //  coordinates of a box periodic along one axis), over all processors.
    void setUpStreamwiseAverage(const dictionary& demProps);
    //- Replaces f in every cell by the volume average of its line; vectors
    //  and tensors in the local (e_r, e_theta, e_z) frame of a sector.
    template<class Type>
    void averageAlongFlow(GeometricField<Type, fvPatchField, volMesh>& f) const;
    //- Position mapped into the sector/box of the DEM domain for locating,
    //  and the rotation that maps it (vectors sampled there are rotated back).
    point wrapped(label i, dem::Mat3& R) const;
};

} // End namespace deanDem
} // End namespace Foam

#endif
