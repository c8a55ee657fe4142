/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | suspensionMigration: shear-induced migration of
   \\    /   O peration     | dense non-Brownian suspensions
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as OpenFOAM.

Class
    Foam::functionObjects::suspensionMigration

Description
    Advances the solid fraction of a suspension by the suspension balance
    model (Nott & Brady 1994, Morris & Boulay 1999), closed by the particle
    pressure of the Ness & Sun law of the case's NessSun viscosity model:

    \verbatim
        d phi/dt + div(U phi) = -div(j),   j = M(phi) div(Sigma_p)
        M(phi)  = 2 a^2 f(phi) / (9 etaF),  a = d/2
        Sigma_p = -(3 P / (1 + lambda2 + lambda3)) Q
        Q       = e_f e_f + lambda2 e_g e_g + lambda3 e_v e_v
    \endverbatim

    P(phi, gammaDot) is the law's own (NessSun::particlePressure), so the
    SBM needs no normal-stress fit of its own; below phiDilute (0.25) it is
    taken smoothly to zero with phi, as phi^2 (MigrationLaw.hpp), so that a
    clear fluid holds no particle stress and phi stays non-negative. The flow, gradient and
    vorticity directions e_f, e_g, e_v come from the velocity gradient
    (MigrationLaw.hpp): its best rank-one part; where the flow is not a shear
    (zero gradient, pure extension) Q is isotropic.

    Discretisation, once per time step (or SIMPLE iteration), after the flow
    solve (execute()): implicit Euler in phi at the strain rate of the flow
    just solved. The migration flux through each face is
    j_f = -M_f [(n.A_f.n) snGrad(P) |S_f| + (tangential part of A_f S_f).
    grad(P)_f + P_f div(A)_f . S_f], A = 3Q/(1 + lambda2 + lambda3); the
    nonlinear step is solved by Newton iterations for the change dAlpha,
    \verbatim
        dAlpha/dt + div(F dAlpha) - laplacian(K, P' dAlpha)
            = -(alphaK - alpha0)/dt - div(F alphaK) - div(j(alphaK))
    \endverbatim
    with K = M n.A.n and P' = dP/dphi cell by cell (the exact Jacobian of
    the normal flux), so a step may span many diffusion times of the
    migration. Every solve is a sum of face fluxes and walls carry none: the
    solid volume is conserved to the linear solver's tolerance in every
    iterate. Intermediate iterates are limited cell by cell (maxDeltaPhi,
    and no jump from above phiC to below it, where PQS ~ x^(2/3) has an
    unbounded slope, but from within the tolerance of it); the last is not.
    Where P(phi) has kinks (capped cells: where the cap begins, at the
    yield stress; above phiC) dP/dphi is the larger of the backward and
    forward secants, so that a Newton step does not overshoot them; and
    where the law's P at a cell's new phi has gone more than twice as far
    as the Newton model's P + P' dAlpha (a step across a kink on its
    smaller slope: from the nearly flat P of a capped cell just below phiC
    into the steep PQS), the step ends where the law reaches the model's P
    (bisection along the step). Where the viscosity is capped at
    nuMax, P is the law's at the stress the cap carries, rho nuMax gammaDot
    (NessSun::lawState: at rest at or below the yield stress).

    Coupling: phi is the field the NessSun model reads (phiField); the
    viscosity follows it at the next correct(), phi is written with the case.

    The two sides of each cyclic pair get the antisymmetric part of the
    flow's flux (a solver leaves them opposite to its tolerance only, which
    times phi would create solid where the flow crosses the pair).
    Solvers: simpleFoam as pseudo-time (deltaT: seconds of migration per
    iteration) reaches the steady states of the validation (channel and
    Taylor-Couette tutorials); so does pimpleFoam (deltaT 0) with 20
    pressure correctors, at the same 2 s steps up to 80 channel cells and
    1 s at 160 (see the README).

Usage
    In system/controlDict (libsuspensionViscosityModels loaded too):
    \verbatim
    functions
    {
        migration
        {
            type            suspensionMigration;
            libs            ("libsuspensionMigration.so");
            // phiField     alpha.particles;
            // lambda2      0.8;    // only where NessSunCoeffs does not
            // lambda3      0.5;    // give the ratios (see below)
            // hindrance    RichardsonZaki;  // or MorrisBoulay
            // hindranceExponent 5.1;
            // phiMax       0.64;
            // writeFields  false;  // particleStress, particleFlux
            // deltaT       0;      // [s] per call; 0: the solver's (set it
            //                      // for simpleFoam)
            // nCorrectors 20; tolerance 1e-9; maxDeltaPhi 0.02;  // Newton
            // linearRelTol 1e-4;   // Newton solves' relTol (0: exact;
            //                      // default 1e-4 with ddt steadyState, else 0)
            // phiDilute    0.25;   // P -> 0 with phi below it (0: the law's)
        }
    }
    \endverbatim
    fvSchemes needs div(phi,<phiField>) (e.g. Gauss vanLeer; bounded Gauss
    only where the flow is exactly divergence-free, as its -phi div(phi)
    term is not conservative), and
    fvSolution an asymmetric solver for <phiField> (the Jacobian is not
    symmetric), e.g. PBiCGStab with DILU and a tight tolerance.

    \table
        Property    | Description                                    | Default
        phiField    | the solid fraction (the NessSun model's)       | alpha.particles
        lambda2     | gradient-direction normal stress ratio, (0, 2] | NessSunCoeffs'
        lambda3     | vorticity-direction normal stress ratio, (0, 2]| NessSunCoeffs'
        hindrance   | RichardsonZaki (1-phi)^n or MorrisBoulay (1-phi/phiMax)(1-phi)^(n-1) | RichardsonZaki
        hindranceExponent | n, >= 0                                  | 5.1
        phiMax      | upper bound of phi, (0, 1), above the initial phi | 0.64
        writeFields | write particleStress [Pa] and particleFlux [m/s] | false
        deltaT      | migration time per call [s], 0: the solver's     | 0
        nCorrectors | Newton iterations per call, >= 1                 | 20
        tolerance   | Newton stops when max |dAlpha| is below it       | 1e-9
        linearRelTol | relTol of each Newton iteration's linear solve (inexact Newton; the last to 1e-16/tolerance), [0, 0.1]; 0: every solve to fvSolution's tolerance | 1e-4 with ddt steadyState (simpleFoam), else 0
        maxDeltaPhi | largest change of an intermediate iterate        | 0.02
        phiDilute   | below it P goes to zero with phi, [0, phiC)      | 0.25
    \endtable
    The material (d, rho, nuFluid) and the law come from the case's
    NessSunCoeffs: the run stops if transportModel is not NessSun.

    The normal stress ratios are the material's too: NessSunCoeffs'
    lambda2, lambda3 and their slopes in phi (src/rheology/
    NormalStressRatios.hpp; demShear fit writes them into the coefficients
    file a case #include's there; defaults Morris & Boulay's 0.8 and 0.5).
    Which source is used: NessSunCoeffs' when it sets any of them (the case's
    calibration), else this dictionary's lambda2, lambda3 (constants), else
    the defaults; where both set them they must agree (the same constants),
    else the run stops naming both files. The log says which was used.

SourceFiles
    suspensionMigration.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_suspensionMigration_H
#define functionObjects_suspensionMigration_H

#include "fvMeshFunctionObject.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "MigrationLaw.hpp"
#include "NormalStressRatios.hpp"
#include "fvMatricesFwd.H"
#include "convectionScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    class NessSun;
}

namespace functionObjects
{

class suspensionMigration
:
    public fvMeshFunctionObject
{
    // Private Data

        word phiFieldName_;
        //- lambda2(phi), lambda3(phi): the NessSun model's (the material's
        //- calibration), or this dictionary's constants (resolveRatios)
        suspension::NormalStressRatios ratios_;
        //- Where they came from, for the log
        string ratiosSource_;
        suspension::Hindrance hindrance_;
        scalar hindranceExponent_;
        scalar phiMax_;
        bool writeFields_;
        label nCorrectors_;
        scalar tolerance_;
        //- relTol of the Newton iterations' linear solves but the last (-1:
        //  not given: 1e-4 with a steady solver, else 0)
        //  (inexact Newton: the next residual is the nonlinear one; the
        //  last solve, which decides the solid balance, goes to
        //  1e-16/tolerance; eulerStep)
        scalar linearRelTol_;
        scalar maxDeltaPhi_;
        //- Migration time per call [s] (0: the solver's deltaT); for a
        //  steady solver (simpleFoam), whose iterations are not time
        scalar deltaT_;
        //- Below it the migration's P goes to zero with phi (MigrationLaw.hpp)
        scalar phiDilute_;

        //- The dictionary as read, for messages that name its entries
        dictionary dict_;

        //- Solid volume at the first step [m3], for the log's drift
        scalar solidVolume0_;

        //- Solid in minus out through the open boundaries since the first
        //- step, and in plus out [m3]
        scalar netInflow_;
        scalar throughput_;

        //- Which function object moves each solid fraction field
        //- (key: mesh/field), so that a second one is refused
        static HashTable<word> owners_;

        //- Output fields (writeFields)
        autoPtr<volSymmTensorField> particleStress_;
        autoPtr<volVectorField> particleFlux_;


    // The steps of a call

        //- What a call holds fixed over its Newton iterations: the flow's
        //- flux (flowFlux), each cell's shear frame E (rows e_f, e_g, e_v;
        //- zero where the flow is not a shear), the strain rate, the mobility
        struct Frame
        {
            const viscosityModels::NessSun& law;
            const surfaceScalarField F;
            const volTensorField E;
            const surfaceVectorField nHat;
            const tmp<volScalarField> strainRate;
            const dimensionedScalar mobility; //- 2 a^2/(9 etaF)
            const scalar phiC;

            Frame
            (
                const suspensionMigration& owner,
                const viscosityModels::NessSun& law,
                const volVectorField& U
            );
        };

        //- What each Newton iteration computes anew at the current phi
        struct Iterate
        {
            volScalarField P;        //- the migration's pressure [Pa]
            volScalarField dPdPhi;   //- its slope [Pa]
            volScalarField f;        //- the hindrance
            surfaceScalarField J;    //- the migration flux [m3/s]
            surfaceScalarField K;    //- M n.A.n of its normal part
            //- A = 3Q/(1 + lambda2 + lambda3) at the iterate's phi, and its
            //- face products (once per call where the ratios are constant)
            volSymmTensorField A;
            surfaceVectorField ASf;  //- S_f . A_f
            surfaceScalarField ASn;  //- n.A_f.n |S_f|
            surfaceScalarField divAS;//- div(A)_f . S_f
            bool shaped;             //- A is set for this call
            //- The Jacobian's slope where the ratios vary: dP/dphi + P d
            //- ln(A_gg)/dphi [Pa] (constant ratios: dPdPhi itself)
            volScalarField slope;
            explicit Iterate(const suspensionMigration& owner);
        };

        //- What a call did, for the log
        struct CallResult
        {
            label iterations = 0;
            label pieces = 1;
            label roundedOff = 0;
            scalar change = GREAT;
            scalar solidStart = 0;
            scalar solidIn = 0;
            scalar solidOut = 0;
        };

        //- An unregistered field's IOobject at the current time
        IOobject scratch(const word& n) const;

        //- The flow's flux, the two sides of each cyclic pair made opposite
        tmp<surfaceScalarField> flowFlux() const;

        //- Each cell's shear frame (MigrationLaw.hpp) as the rows of E
        tmp<volTensorField> shearFrames(const volVectorField& U) const;

        //- The iterate's A and its face products at alpha, and where the
        //- ratios vary the Jacobian's slope dP/dphi + P d ln(A_gg)/dphi
        //- (after migrationFluxes has set P and dP/dphi)
        void stressShape
        (
            const Frame& fr,
            const volScalarField& alpha,
            Iterate& it
        ) const;

        //- At start-up: the ratios from the NessSun model's coefficients or
        //- this dictionary, refusing the two where they disagree
        void resolveRatios(const dictionary& dict);

        //- The migration's P of one state: the law's times the dilute factor
        scalar migrationPressure
        (
            const viscosityModels::NessSun& law,
            const scalar phi,
            const scalar gd
        ) const;

        //- P, dP/dphi, the hindrance, the flux J and K at alpha
        void migrationFluxes
        (
            const Frame& fr,
            const volScalarField& alpha,
            Iterate& it
        ) const;

        //- The Jacobian laplacian(K, P' dAlpha) of the normal flux
        tmp<fvScalarMatrix> pressureJacobian
        (
            const Iterate& it,
            volScalarField& dAlpha
        ) const;

        //- An intermediate iterate's value in a cell, limited (maxDeltaPhi,
        //- phiC, zero, the step in P); pLimited: the step in P limited it
        scalar limitedValue
        (
            const Frame& fr,
            const Iterate& it,
            const label celli,
            const scalar old,
            scalar v,
            bool& pLimited
        ) const;

        //- Whether the flow solver is steady (ddt default steadyState)
        bool steadySolver() const;

        //- At start-up: warn where a steady solver relaxes U without the
        //- plugRelaxation fvOption (the plug then crawls)
        void checkPlugRelaxation() const;

        //- The Newton solves' relTol: linearRelTol, or where not given 1e-4
        //- with a steady solver (ddt default steadyState), else 0
        scalar newtonRelTol() const;

        //- A Newton iteration's system for the change dAlpha at alphaK
        //- (alpha0: the step's start)
        tmp<fvScalarMatrix> newtonSystem
        (
            const Frame& fr,
            const Iterate& it,
            const dimensionedScalar& rDeltaT,
            const volScalarField& alphaK,
            const volScalarField& alpha0,
            volScalarField& dAlpha,
            const fv::convectionScheme<scalar>& upwind
        ) const;

        //- alpha = alphaK + dAlpha, limited where not last; returns the
        //- clear cells set to zero
        label takeIterate
        (
            const Frame& fr,
            const Iterate& it,
            const volScalarField& alphaK,
            const volScalarField& dAlpha,
            const bool last,
            volScalarField& alpha
        ) const;

        //- One implicit Euler step of dt by Newton iterations; returns the
        //- last change (iter: the iterations, roundedOff: the clear cells
        //- set to zero)
        scalar eulerStep
        (
            const Frame& fr,
            Iterate& it,
            const scalar dt,
            volScalarField& alpha,
            volScalarField& dAlpha,
            const fv::convectionScheme<scalar>& upwind,
            label& iter,
            label& roundedOff
        ) const;

        //- Add the solid a step of dt carries in and out through the open
        //- boundaries [m3]
        void throughBoundaries
        (
            const surfaceScalarField& F,
            const volScalarField& alpha,
            const scalar dt,
            scalar& in,
            scalar& out
        ) const;

        //- The call's log line (and the balance's bookkeeping), warnings
        void report(const volScalarField& alpha, const CallResult& r);


    // Private Member Functions

        //- The case's NessSun model, or a FatalError saying what it is
        const viscosityModels::NessSun& model() const;

        //- Stop, naming phiMax's entry, unless alpha lies below phiMax
        void checkBelowPhiMax(const volScalarField& alpha) const;

        //- At start-up: refuse a second migration of the same field, a
        //- missing div(phi,<phiField>) scheme or solver entry, a viscosity
        //- model that is not NessSun or reads another (or a uniform) phi
        void checkCase() const;

        //- A FatalIOError unless the model reads this object's phiField as
        //- a field (not a uniform phi); at start-up and at every call
        void checkSameField(const viscosityModels::NessSun& law) const;

        //- The key of owners_: mesh/phiField
        word ownerKey() const;

        //- After a call, at a write time: phi (and the output fields) are
        //- written again, the state after the call
        void publishState(const volScalarField& alpha) const;

        //- A scalar keyword in [lo, hi] (open ends as said)
        scalar readBounded
        (
            const dictionary& dict,
            const word& key,
            const scalar deflt,
            const scalar lo,
            const scalar hi,
            const bool loOpen,
            const bool hiOpen
        ) const;


public:

    TypeName("suspensionMigration");


    // Constructors

        suspensionMigration
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    virtual ~suspensionMigration();


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Advance phi over the time step just solved
        virtual bool execute();

        //- Write the output fields (phi is written by the case)
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
