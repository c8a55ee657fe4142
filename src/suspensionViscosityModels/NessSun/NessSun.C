/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | suspensionViscosityModels: viscosity models for
   \\    /   O peration     | dense non-Brownian suspensions
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as OpenFOAM.

\*---------------------------------------------------------------------------*/

#include "NessSun.H"
#include "NessSunSchema.hpp"
#include "FlowCurve.hpp"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(NessSun, 0);
    defineTypeNameAndDebug(NessSunInstance, 0);
    const word NessSunInstance::registryName("NessSunInstance");

    addToRunTimeSelectionTable
    (
        viscosityModel,
        NessSun,
        dictionary
    );
}
}

namespace
{
    // Smallest gammaDotHat the law is evaluated at: keeps every term away
    // from denormals when the strain rate is exactly zero. At this rate every
    // regime is deep in its gammaDotHat -> 0 limit.
    const Foam::scalar gammaDotHatFloor = 1e-30;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::viscosityModels::NessSun::readDensity() const
{
    // In a phase of a VOF solver (interFoam: phases (suspension air);
    // suspension { transportModel NessSun; NessSunCoeffs {...} rho 1000; })
    // the phase's own rho is the suspension's density, and the law converts
    // its stress to nu with the same one: NessSunCoeffs may leave rho out
    // there, and where both are given they must agree.
    const dictionary& outer = viscosityProperties_;
    const entry* phaseRho = outer.findEntry("rho", keyType::LITERAL);
    if (!phaseRho || phaseRho->isDict())
    {
        return readCoeff("rho", dimDensity, 0, VGREAT, true, false);
    }
    const scalar outerRho = dimensionedScalar("rho", dimDensity, outer).value();
    const scalar rho = readCoeff("rho", dimDensity, 0, VGREAT, true, false, outerRho);
    if (mag(rho - outerRho) > 1e-12*outerRho)
    {
        FatalIOErrorInFunction(coeffs_)
            << "rho " << rho << " in " << coeffs_.name() << " differs from rho "
            << outerRho << " of " << outer.name() << " (line "
            << phaseRho->startLineNumber() << ")" << nl
            << "    The law's density is the suspension's: give it once (the"
            << " phase's rho), or the same value in both" << nl
            << exit(FatalIOError);
    }
    return rho;
}


void Foam::viscosityModels::NessSun::readModelCoeffs()
{
    suspension::NessSunCoefficients c;
    suspension::SuspensionMaterial m;

    m.d = readCoeff("d", dimLength, 0, VGREAT, true, false);
    m.rho = readDensity();
    m.kn = readCoeff("kn", dimMass/sqr(dimTime), 0, VGREAT, true, false);
    m.etaF = m.rho*nuFluid_;

    // Every coefficient of the law by its keyword, range and default, from
    // the one table of src/rheology/NessSunSchema.hpp
    for (const suspension::CoefficientSpec& k : suspension::nessSunSchema())
    {
        const bool loInf = std::isinf(k.lo), hiInf = std::isinf(k.hi);
        k.ref(c) = readCoeff
        (
            k.key, dimless,
            loInf ? -VGREAT : k.lo, hiInf ? VGREAT : k.hi,
            !loInf && k.loOpen, !hiInf && k.hiOpen,
            k.get(c)
        );
    }

    suspension::StressRatioParams& sr = c.stressRatio;
    noteKeyword("stressRatioLaw");
    const word lawName
    (
        coeffs_.getOrDefault<word>("stressRatioLaw", "NessSun")
    );
    if (!suspension::parseStressRatioLaw(lawName, sr.law))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Unknown stressRatioLaw " << lawName << " in "
            << coeffs_.name() << nl
            << "    Allowed: NessSun (eq. 9, default), Trulsson" << nl
            << exit(FatalIOError);
    }
    const std::string relation = suspension::coefficientRelations(c);
    if (!relation.empty())
    {
        FatalIOErrorInFunction(coeffs_)
            << relation << " in " << coeffs_.name() << exit(FatalIOError);
    }

    law_.set(c, m);
    checkIncludedFiles();

    Info<< type() << ": d " << m.d << " m, rho " << m.rho << " kg/m3, kn "
        << m.kn << " N/m, etaF " << m.etaF << " Pa s; etaHat "
        << law_.etaHat() << ", time scale " << law_.timeScale()
        << " s, phiC " << c.phiC << ", stress ratio law "
        << suspension::name(sr.law) << endl;
    {
        wordList keys({"d", "rho", "kn"});
        for (const suspension::CoefficientSpec& k : suspension::nessSunSchema())
        {
            keys.append(k.key);
        }
        reportSources(keys);
    }

    if (writeFields_ && !particlePressure_.valid())
    {
        particlePressure_ = newOutputField("particlePressure", dimPressure);
        stressRatio_ = newOutputField("stressRatio", dimless);
        viscousNumber_ = newOutputField("viscousNumber", dimless);
        inertialNumber_ = newOutputField("inertialNumber", dimless);
        Stokes_ = newOutputField("Stokes", dimless);
        regime_ = newOutputField("regime", dimless);
    }
}


void Foam::viscosityModels::NessSun::calcNu()
{
    const volScalarField& alpha = solidFraction();
    checkSolidFraction(alpha, 1, "solid fractions are below 1");

    const suspension::NessSunCoefficients& c = law_.coefficients();
    const scalar t0 = law_.timeScale();
    const scalar etaHat = law_.etaHat();
    const scalar stressScale = law_.stressScale();

    updateNu
    (
        [&](const scalar a, const scalar gd)
        {
            const scalar gHat = max(gd*t0, gammaDotHatFloor);
            return lawNu
            (
                suspension::evaluateNessSunStress(c, a, gHat, etaHat).sigmaHat,
                gHat
            );
        }
    );

    // The extra fields, every update while writeFields is on: a run can end
    // and write at any iteration (residualControl's writeAndEnd), so fields
    // updated only at scheduled write times would be written stale (as 0)
    if (writeFields_ && particlePressure_.valid())
    {
        // the strain rate updateNu has just computed
        const volScalarField& sr = strainRate_;

        auto fill = [&](const scalar a, const scalar gd, const label i,
                        scalarField& P, scalarField& mu, scalarField& IV,
                        scalarField& II, scalarField& St, scalarField& reg)
        {
            scalar gHat;
            bool capped;
            const suspension::NessSunState s =
                lawState(a, gd, gHat, capped, true);
            P[i] = s.PHat*stressScale;
            mu[i] = s.mu;
            IV[i] = s.IV;
            II[i] = s.II;
            St[i] = s.St;
            reg[i] = static_cast<int>(s.regime);
        };

        volScalarField& P = particlePressure_.ref();
        volScalarField& mu = stressRatio_.ref();
        volScalarField& IV = viscousNumber_.ref();
        volScalarField& II = inertialNumber_.ref();
        volScalarField& St = Stokes_.ref();
        volScalarField& reg = regime_.ref();

        forAll(alpha, celli)
        {
            fill
            (
                alpha[celli], sr[celli], celli,
                P.primitiveFieldRef(), mu.primitiveFieldRef(),
                IV.primitiveFieldRef(), II.primitiveFieldRef(),
                St.primitiveFieldRef(), reg.primitiveFieldRef()
            );
        }
        forAll(alpha.boundaryField(), patchi)
        {
            const fvPatchScalarField& ap = alpha.boundaryField()[patchi];
            const fvPatchScalarField& srp = sr.boundaryField()[patchi];
            forAll(ap, facei)
            {
                fill
                (
                    ap[facei], srp[facei], facei,
                    P.boundaryFieldRef()[patchi],
                    mu.boundaryFieldRef()[patchi],
                    IV.boundaryFieldRef()[patchi],
                    II.boundaryFieldRef()[patchi],
                    St.boundaryFieldRef()[patchi],
                    reg.boundaryFieldRef()[patchi]
                );
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::NessSun::NessSun
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    suspensionViscosityModel(name, viscosityProperties, U, phi)
{
    read(viscosityProperties);
    calcNu();
    restoreWrittenNu();
    instance_.reset
    (
        new NessSunInstance
        (
            IOobject
            (
                NessSunInstance::registryName,
                U.mesh().time().timeName(),
                U.mesh(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                true
            ),
            *this
        )
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::viscosityModels::NessSun::rateHatAtStress
(
    const scalar a,
    const scalar tau,
    const scalar gd
) const
{
    const scalar t0 = law_.timeScale();
    scalar rate = 0;
    try
    {
        rate = suspension::shearRateForStress
        (
            law_, a, tau, 1e-11, effectiveShearRate(gd)
        );
    }
    catch (const std::exception& e)
    {
        // only for a state that is no flow's any more (an infinite or NaN
        // stress or rate: a diverged solution)
        FatalErrorInFunction
            << type() << ": no rate of the law carries the stress " << tau
            << " Pa at " << solidFraction().name() << " = " << a
            << " (strain rate " << gd << " 1/s): " << e.what() << nl
            << "    the flow has diverged" << exit(FatalError);
    }
    return max(rate*t0, gammaDotHatFloor);
}


suspension::NessSunState Foam::viscosityModels::NessSun::lawState
(
    const scalar a,
    const scalar gd,
    scalar& gHat,
    bool& capped,
    const bool full
) const
{
    const suspension::NessSunCoefficients& c = law_.coefficients();
    const auto evaluate =
        full ? suspension::evaluateNessSun : suspension::evaluateNessSunStress;
    gHat = max(effectiveShearRate(gd)*law_.timeScale(), gammaDotHatFloor);
    const suspension::NessSunState s = evaluate(c, a, gHat, law_.etaHat());
    capped = lawNu(s.sigmaHat, gHat) >= nuMax_;
    if (!capped)
    {
        return s;
    }
    // capped: the stress is the cap's, rho nuMax gd [Pa]
    gHat = rateHatAtStress
    (
        a, nuMax_*gHat/law_.nuScale()*law_.stressScale(), gd
    );
    return evaluate(c, a, gHat, law_.etaHat());
}


Foam::scalar Foam::viscosityModels::NessSun::particlePressure
(
    const scalar a,
    const scalar gd
) const
{
    scalar gHat;
    bool capped;
    return lawState(a, gd, gHat, capped).PHat*law_.stressScale();
}


void Foam::viscosityModels::NessSun::particlePressure
(
    volScalarField& P,
    volScalarField& dPdPhi,
    const volScalarField& sr,
    const scalar dPhi
) const
{
    const volScalarField& alpha = solidFraction();
    const suspension::NessSunCoefficients& c = law_.coefficients();
    const scalar stressScale = law_.stressScale();

    // P along phi at the flow's rate: the law's state is lawState's (at the
    // cap's stress where capped), decided again at phi + h, so that the
    // slope is one of the function the caller's Newton iterations see.
    // Below phiC and below the cap that function is smooth, and the slope is
    // the forward secant. It has kinks where the cap begins (at fixed
    // stress P rises far less steeply with phi than at fixed rate) and at
    // the yield stress, and PQS ~ x^(2/3) above phiC is concave with an
    // unbounded slope at phiC: a Newton step on the smaller slope of a kink
    // overshoots to the other side and the iterations can cycle. So in a
    // cell capped at phi or phi + h, or above phiC, the slope is the larger
    // of the backward and forward secants (an overestimate only damps the
    // step). h is at most half the distance to phiC so that both stay on
    // phi's side.
    auto pressureHat = [&](const scalar a, const scalar gd, bool& capped)
    {
        scalar gHat;
        return lawState(a, gd, gHat, capped).PHat;
    };
    auto eval = [&](const scalar a, const scalar gd, scalar& p, scalar& dp)
    {
        bool capped, cappedUp, cappedDown;
        const scalar pHat = pressureHat(a, gd, capped);
        const scalar x = mag(a - c.phiC);
        const scalar h = x > 0 ? min(dPhi, 0.5*x) : dPhi;
        scalar slope = (pressureHat(a + h, gd, cappedUp) - pHat)/h;
        const scalar hb = min(h, 0.5*a);  // and stays at phi >= 0
        if ((capped || cappedUp || a >= c.phiC) && hb > 0)
        {
            slope = max(slope, (pHat - pressureHat(a - hb, gd, cappedDown))/hb);
        }
        p = pHat*stressScale;
        dp = max(slope, scalar(0))*stressScale;
    };

    scalarField& PI = P.primitiveFieldRef();
    scalarField& dPI = dPdPhi.primitiveFieldRef();
    forAll(alpha, celli)
    {
        eval(alpha[celli], sr[celli], PI[celli], dPI[celli]);
    }
    forAll(alpha.boundaryField(), patchi)
    {
        const fvPatchScalarField& ap = alpha.boundaryField()[patchi];
        const fvPatchScalarField& srp = sr.boundaryField()[patchi];
        fvPatchScalarField& Pp = P.boundaryFieldRef()[patchi];
        fvPatchScalarField& dPp = dPdPhi.boundaryFieldRef()[patchi];
        forAll(ap, facei)
        {
            eval(ap[facei], srp[facei], Pp[facei], dPp[facei]);
        }
    }
}


// ************************************************************************* //
