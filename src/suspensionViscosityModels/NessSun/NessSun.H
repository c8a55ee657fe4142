/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | suspensionViscosityModels: viscosity models for
   \\    /   O peration     | dense non-Brownian suspensions
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as OpenFOAM.

Class
    Foam::viscosityModels::NessSun

Description
    Viscosity of a dense non-Brownian, density-matched suspension from the
    constitutive law of Ness & Sun (Section V, eqs. 6-9, Table I), across the
    viscous, inertial, quasistatic, intermediate and soft-viscous regimes:

    \verbatim
        nu = sigma_xy(phi, gammaDot)/(rho gammaDot)
        sigma_xy = mu(K) P,   K = I_V + alphaK I_I^2
        P d/kn = blend of PHard (phi < phiC), PQS (phi >= phiC) and PSoft
    \endverbatim

    with gammaDot = sqrt(2)|symm(grad U)|, regularised as described in
    suspensionViscosityModel. The law itself is the plain C++ of
    src/rheology/NessSunLaw.hpp (the one copy every part of the project uses).

    Above phiC the law has a yield stress mu0 PQS kn/d, so nu -> infinity as
    gammaDot -> 0: set nuMax (and/or shearRateMin) for flows with plugs.

Usage
    In constant/transportProperties:
    \verbatim
    transportModel  NessSun;

    NessSunCoeffs
    {
        d           1e-4;       // particle diameter [m]
        rho         1000;       // particle = fluid density [kg/m3]
        kn          1e3;        // contact stiffness [kg/s2 = N/m]
        nuFluid     1e-5;       // fluid kinematic viscosity [m2/s]
        // optional, defaults from Table I:
        phiC        0.585;
        // #include "nessSunCoeffs"  (a file written by demShear fit)
    }
    \endverbatim

    In a phase of interFoam (VOF), constant/transportProperties:
    \verbatim
    phases (suspension air);
    suspension
    {
        transportModel  NessSun;
        NessSunCoeffs   { d 1e-4; kn 0.2; nuFluid 1e-3; phi 0.59; nuMax 10; }
        rho             1000;   // the suspension's density, also the law's
    }
    air { transportModel Newtonian; nu 1.48e-05; rho 1; }
    sigma 0;
    \endverbatim
    The law is the suspension phase's own: its nu is evaluated from the
    mixture's strain rate in every cell (interFoam mixes mu = alpha rho1 nu1
    + (1 - alpha) rho2 nu2), and its solid fraction phi (or phiField) is the
    particles' fraction of the suspension, not of the cell (alpha.suspension
    is the VOF fraction). rho may be left out of NessSunCoeffs there; the
    phase's rho is used. See tutorials/slumpFlow.

    \table
        Property     | Description                              | Required | Default
        d            | particle diameter [m]                    | yes      |
        rho          | density of particles and fluid [kg/m3]; in a VOF phase the phase's rho | yes (no in a phase with rho) |
        kn           | normal contact stiffness [kg/s2]         | yes      |
        nuFluid      | fluid kinematic viscosity [m2/s]         | yes      |
        phiC         | critical solid fraction, in (0, 1)       | no       | 0.585
        alphaHardC   | hard contact prefactor                   | no       | 0.021
        alphaQS      | quasistatic prefactor                    | no       | 0.25
        alphaSoftC   | soft contact prefactor                   | no       | 0.099
        alphaHardF   | hard fluid prefactor                     | no       | 0.02
        alphaSoftF   | soft fluid prefactor                     | no       | 0.55
        betaHardC    | exponent of abs(phi - phiC)              | no       | -2
        betaQS       | exponent of abs(phi - phiC)              | no       | 2/3
        betaSoftC    | exponent of abs(phi - phiC)              | no       | 0
        betaHardF    | exponent of abs(phi - phiC)              | no       | -2
        betaSoftF    | exponent of abs(phi - phiC)              | no       | 0
        stressRatioLaw | NessSun (eq. 9) or Trulsson            | no       | NessSun
        alphaK       | weight of I_I^2 in K                     | no       | 0.3
        mu0, mu1, mu2 | coefficients of eq. 9                   | no       | 0.38 1.2 0.5
        muT1, muT2, KT0 | coefficients of the Trulsson law      | no       | 0.38 1.0 0.3
        lambda2, lambda3 | normal stress ratios Sigma_gg/Sigma_ff, Sigma_vv/Sigma_ff at phiC, in (0, 2] (src/rheology/NormalStressRatios.hpp; used by suspensionMigration) | no | 0.8 0.5
        lambda2SlopeBelow, lambda3SlopeBelow | their slopes d lambda/d phi below phiC | no | 0 0
        lambda2SlopeAbove, lambda3SlopeAbove | their slopes above phiC | no | 0 0
        lambdaPhiMin, lambdaPhiMax | outside this range of phi the ratios are held, in [0, 1] | no | 0 1
        writeFields  | write particlePressure [Pa], stressRatio, viscousNumber, inertialNumber, Stokes, regime (where nu is capped: at the stress rho nuMax gammaDot) | no | false
    \endtable
    and the common keywords of suspensionViscosityModel (phiField,
    shearRateMin, nuMax, nuRelax).

    The regime field numbers: 0 viscous, 1 inertial, 2 quasistatic,
    3 intermediate, 4 soft viscous.

SourceFiles
    NessSun.C

\*---------------------------------------------------------------------------*/

#ifndef NessSun_H
#define NessSun_H

#include "suspensionViscosityModel.H"
#include "NessSunLaw.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

class NessSun;

/*---------------------------------------------------------------------------*\
                       Class NessSunInstance Declaration
\*---------------------------------------------------------------------------*/

//- How other parts of a case find the NessSun model in use: the model
//  registers one of these, named NessSunInstance::registryName, on its
//  mesh. The suspensionMigration function object takes the material and the
//  law from it, so a case states its coefficients once (transportProperties).
class NessSunInstance
:
    public regIOobject
{
    const NessSun& model_;

public:

    TypeName("NessSunInstance");

    //- The name it is registered under
    static const word registryName;

    NessSunInstance(const IOobject& io, const NessSun& model)
    :
        regIOobject(io),
        model_(model)
    {}

    const NessSun& model() const
    {
        return model_;
    }

    //- Nothing to write: the model's dictionary is the case's
    virtual bool writeData(Ostream&) const
    {
        return true;
    }
};


/*---------------------------------------------------------------------------*\
                           Class NessSun Declaration
\*---------------------------------------------------------------------------*/

class NessSun
:
    public suspensionViscosityModel
{
    // Private Data

        //- The law, for this material
        suspension::NessSunLaw law_;

        //- Registered so that function objects find the model
        autoPtr<NessSunInstance> instance_;

        //- Extra output fields (when writeFields)
        tmp<volScalarField> particlePressure_;
        tmp<volScalarField> stressRatio_;
        tmp<volScalarField> viscousNumber_;
        tmp<volScalarField> inertialNumber_;
        tmp<volScalarField> Stokes_;
        tmp<volScalarField> regime_;


    // Private Member Functions

        //- Read d, rho, kn and the law's coefficients
        virtual void readModelCoeffs();

        //- rho of NessSunCoeffs, or of the enclosing (VOF phase) dictionary;
        //  both given and different is a FatalIOError
        scalar readDensity() const;

        //- Compute nu (and the extra fields)
        virtual void calcNu();

        //- The law's kinematic viscosity [m2/s], before the nuMax cap, at
        //  the dimensionless stress sigmaHat and rate gHat > 0
        scalar lawNu(const scalar sigmaHat, const scalar gHat) const
        {
            return sigmaHat*law_.nuScale()/gHat;
        }

        //- The law's dimensionless rate at which it carries the stress tau
        //  [Pa] at solid fraction a (the floor at or below the yield
        //  stress: at rest), found from the rate gd [1/s] (the flow's)
        scalar rateHatAtStress
        (
            const scalar a,
            const scalar tau,
            const scalar gd
        ) const;

        //- The law's state (evaluateNessSunStress, or with full the whole
        //  state of evaluateNessSun) in a cell of solid
        //  fraction a and strain rate gd [1/s], the one the written fields
        //  are evaluated at, and its dimensionless rate gHat. Where the
        //  law's viscosity is below nuMax: at the flow's rate,
        //  effectiveShearRate(gd) t0. Where nu is capped, the cap lets a plug
        //  creep at tau/(rho nuMax): that rate is the regularisation's, but
        //  the stress tau = rho nuMax gd is the momentum balance's, so the
        //  state is the law's at that stress (at rest at or below the yield
        //  stress). So P does not depend on nuMax in a plug. capped: whether
        //  the cell is capped.
        suspension::NessSunState lawState
        (
            const scalar a,
            const scalar gd,
            scalar& gHat,
            bool& capped,
            const bool full = false
        ) const;


public:

    //- Runtime type information
    TypeName("NessSun");


    // Constructors

        //- Construct from components
        NessSun
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~NessSun() = default;


    // Member Functions

        //- The law in use
        const suspension::NessSunLaw& law() const
        {
            return law_;
        }

        //- The solid fraction field the model reads
        const volScalarField& solidFractionField() const
        {
            return solidFraction();
        }

        //- The particle pressure P [Pa] of the law at the current solid
        //  fraction and strain rate (at lawState's rate: the flow's, or
        //  where nu is capped at nuMax the law's rate at the cap's stress),
        //  in the cells and on the boundary faces; and
        //  dP/dphi at fixed sr [Pa] (so at fixed stress where capped), the
        //  forward secant over dPhi or half the distance to phiC, whichever
        //  is smaller (the slope of PQS grows without bound at phiC), or
        //  where P(phi) has kinks (capped cells, above phiC) the larger of
        //  the forward and backward secants. sr: the
        //  strain rate, strainRate(), which a caller evaluating P several
        //  times for one flow computes once.
        void particlePressure
        (
            volScalarField& P,
            volScalarField& dPdPhi,
            const volScalarField& sr,
            const scalar dPhi = 1e-4
        ) const;

        //- The particle pressure P [Pa] that particlePressure gives a cell
        //  of solid fraction a and strain rate gd [1/s]
        scalar particlePressure(const scalar a, const scalar gd) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
