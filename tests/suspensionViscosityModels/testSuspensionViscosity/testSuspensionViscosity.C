/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | suspensionViscosityModels: viscosity models for
   \\    /   O peration     | dense non-Brownian suspensions
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as OpenFOAM.

Application
    testSuspensionViscosity

Description
    Checks libsuspensionViscosityModels inside OpenFOAM. On the case's mesh
    it imposes homogeneous simple shear U = (G y, 0, 0) at a list of rates G
    (inside and on every boundary face, so that Gauss-linear gradients are
    exact), with a different solid fraction in every cell, builds the
    transport model through OpenFOAM's run-time selection
    (singlePhaseTransportModel, transportProperties, libs in controlDict), and
    compares nu in every cell with the plain C++ law called directly with
    coefficients parsed here from the same dictionary.

    With -reread it then rewrites constant/transportProperties with a changed
    coefficient (phiC for NessSun, phiMax for the phi-laws), re-reads it as a
    running solver does on modification, and checks that the viscosity now
    follows the new coefficient.

    Exit status 0 when every cell agrees within -tol (relative), 1 otherwise.

Usage
    testSuspensionViscosity [-tol 1e-12] [-reread] [-readAlpha]
        [-phiRange "(0.4 0.64)"] [-uniformPhi 0.55]

    -readAlpha: do not create the solid fraction here; the model must read
    it from the time directory (and register it).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "OFstream.H"

#include "NessSunLaw.hpp"
#include "ClassicLaws.hpp"

#include <functional>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- The value of a scalar entry, also when written "key [dims] value;" (the
//- last number of the entry)
scalar get(const dictionary& d, const word& key, scalar deflt)
{
    const entry* e = d.findEntry(key, keyType::LITERAL);
    if (!e || !e->isStream())
    {
        return deflt;
    }
    const ITstream& is = e->stream();
    scalar v = deflt;
    forAll(is, i)
    {
        if (is[i].isNumber())
        {
            v = is[i].number();
        }
    }
    return v;
}

//- nu = nuFluid eta_r(phi) of a classic law, and its phiMax
template<class Params>
std::function<scalar(scalar, scalar)> classicLaw
(
    const Params& p,
    double (*etaR)(const Params&, double),
    const scalar nuF,
    scalar& phiLimit
)
{
    phiLimit = p.phiMax;
    return [p, etaR, nuF](scalar phi, scalar) { return nuF*etaR(p, phi); };
}


//- With aboveMaxPacking cap, nu is nuMax where the law diverges
std::function<scalar(scalar, scalar)> withCap
(
    const dictionary& c,
    const std::function<scalar(scalar, scalar)>& law
)
{
    if (c.getOrDefault<word>("aboveMaxPacking", "error") != "cap")
    {
        return law;
    }
    const scalar nuMax = get(c, "nuMax", 1e300);
    return [law, nuMax](scalar phi, scalar gd)
    {
        const scalar nu = law(phi, gd);
        return std::isfinite(nu) ? std::min(nu, nuMax) : nuMax;
    };
}


//- The expected nu(phi, gammaDot) for the model named in the dictionary,
//- from the plain C++ law; also returns the law's time scale (1 for
//- rate-independent laws) so that rates can be given as gammaDotHat
std::function<scalar(scalar, scalar)> expectedNu
(
    const dictionary& transport,
    scalar& timeScale,
    scalar& phiLimit
)
{
    // Tolerant parsing: when the dictionary is bad on purpose, the model
    // (not this reference) must be the one that reports it
    const word model(transport.get<word>("transportModel"));
    const dictionary& c = transport.optionalSubDict(model + "Coeffs");
    const scalar nuF = get(c, "nuFluid", 1);
    timeScale = 1;
    phiLimit = 1;

    if (model == "NessSun")
    {
        suspension::NessSunCoefficients k;
        suspension::SuspensionMaterial m;
        m.d = get(c, "d", 1);
        // NessSunCoeffs rho, else the enclosing (VOF phase) dictionary's
        m.rho = get(c, "rho", get(transport, "rho", 1));
        m.kn = get(c, "kn", 1);
        m.etaF = m.rho*nuF;
        if (!(m.d > 0 && m.rho > 0 && m.kn > 0 && nuF > 0))
        {
            // bad on purpose: the model reports it
            return [](scalar, scalar) { return scalar(0); };
        }
        k.phiC = get(c, "phiC", k.phiC);
        k.alphaHardC = get(c, "alphaHardC", k.alphaHardC);
        k.alphaQS = get(c, "alphaQS", k.alphaQS);
        k.alphaSoftC = get(c, "alphaSoftC", k.alphaSoftC);
        k.alphaHardF = get(c, "alphaHardF", k.alphaHardF);
        k.alphaSoftF = get(c, "alphaSoftF", k.alphaSoftF);
        k.betaHardC = get(c, "betaHardC", k.betaHardC);
        k.betaQS = get(c, "betaQS", k.betaQS);
        k.betaSoftC = get(c, "betaSoftC", k.betaSoftC);
        k.betaHardF = get(c, "betaHardF", k.betaHardF);
        k.betaSoftF = get(c, "betaSoftF", k.betaSoftF);
        k.stressRatio.alphaK = get(c, "alphaK", k.stressRatio.alphaK);
        k.stressRatio.mu0 = get(c, "mu0", k.stressRatio.mu0);
        k.stressRatio.mu1 = get(c, "mu1", k.stressRatio.mu1);
        k.stressRatio.mu2 = get(c, "mu2", k.stressRatio.mu2);
        k.stressRatio.muT1 = get(c, "muT1", k.stressRatio.muT1);
        k.stressRatio.muT2 = get(c, "muT2", k.stressRatio.muT2);
        k.stressRatio.KT0 = get(c, "KT0", k.stressRatio.KT0);
        suspension::parseStressRatioLaw
        (
            c.getOrDefault<word>("stressRatioLaw", "NessSun"),
            k.stressRatio.law
        );
        const suspension::NessSunLaw law(k, m);
        timeScale = law.timeScale();
        return [law, m](scalar phi, scalar gd)
        {
            return law.shearStress(phi, gd)/(m.rho*gd);
        };
    }
    if (model == "KriegerDougherty")
    {
        suspension::KriegerDoughertyParams p;
        p.phiMax = get(c, "phiMax", p.phiMax);
        p.intrinsicViscosity = get(c, "intrinsicViscosity", p.intrinsicViscosity);
        return withCap(c, classicLaw(p, &suspension::krieger, nuF, phiLimit));
    }
    if (model == "MaronPierce")
    {
        suspension::MaronPierceParams p;
        p.phiMax = get(c, "phiMax", p.phiMax);
        return withCap(c, classicLaw(p, &suspension::maronPierce, nuF, phiLimit));
    }
    if (model == "Eilers")
    {
        suspension::EilersParams p;
        p.phiMax = get(c, "phiMax", p.phiMax);
        p.B = get(c, "B", p.B);
        return withCap(c, classicLaw(p, &suspension::eilers, nuF, phiLimit));
    }
    if (model == "MorrisBoulay")
    {
        suspension::MorrisBoulayParams p;
        p.phiMax = get(c, "phiMax", p.phiMax);
        p.Ks = get(c, "Ks", p.Ks);
        return withCap(c, classicLaw(p, &suspension::morrisBoulay, nuF, phiLimit));
    }
    if (model == "BoyerGuazzelliPouliquen")
    {
        suspension::BoyerGuazzelliPouliquenParams p;
        p.phiMax = get(c, "phiMax", p.phiMax);
        p.mu1 = get(c, "mu1", p.mu1);
        p.mu2 = get(c, "mu2", p.mu2);
        p.J0 = get(c, "J0", p.J0);
        return withCap(c, classicLaw(p, &suspension::boyerGuazzelliPouliquen, nuF, phiLimit));
    }
    // Unknown model: OpenFOAM's run-time selection reports it
    return [](scalar, scalar) { return scalar(0); };
}


//- Impose U = (G y, 0, 0) everywhere, boundary faces included
void imposeShear(volVectorField& U, const scalar G)
{
    const fvMesh& mesh = U.mesh();
    U.primitiveFieldRef() = vector(1, 0, 0)*G*mesh.C().primitiveField().component(1);
    forAll(U.boundaryField(), patchi)
    {
        U.boundaryFieldRef()[patchi] ==
            vector(1, 0, 0)*G*mesh.C().boundaryField()[patchi].component(1);
    }
}


//- Compare nu with the expected law at every cell; returns the worst
//- relative error
scalar compare
(
    const volScalarField& nu,
    const volScalarField& alpha,
    const volScalarField& sr,
    const std::function<scalar(scalar, scalar)>& nuLaw,
    const scalar G,
    const scalar uniformPhi
)
{
    scalar worst = 0;
    forAll(nu, celli)
    {
        const scalar a = uniformPhi >= 0 ? uniformPhi : alpha[celli];
        const scalar expected = nuLaw(a, G);
        const scalar err = mag(nu[celli] - expected)/mag(expected);
        worst = max(worst, err);
        // the strain rate OpenFOAM computed must be G in every cell
        worst = max(worst, mag(sr[celli] - G)/G);
    }
    return worst;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Check suspension viscosity models against the plain C++ law"
        " under imposed homogeneous shear"
    );
    argList::addOption("tol", "scalar", "relative tolerance (default 1e-12)");
    argList::addOption
    (
        "phiRange", "(min max)",
        "solid fractions spread over the cells (default: 0.4 to 0.97 of"
        " the model's limit)"
    );
    argList::addBoolOption("reread", "also test re-reading the dictionary");
    argList::addOption
    (
        "uniformPhi", "scalar",
        "the case gives this uniform phi (keyword phi): expect the law at"
        " it, while the registered alpha.particles differs from cell to cell"
    );
    argList::addBoolOption
    (
        "readAlpha",
        "let the model read the solid fraction from the time directory"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalar tol = args.getOrDefault<scalar>("tol", 1e-12);
    const scalar uniformPhi = args.getOrDefault<scalar>("uniformPhi", -1);

    volVectorField U
    (
        IOobject
        (
            "U", runTime.timeName(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        ),
        mesh
    );
    imposeShear(U, 1);
    surfaceScalarField phi("phi", fvc::flux(U));

    // Peek at the dictionary to know the model's limits before building it
    IOdictionary transportDict
    (
        IOobject
        (
            "transportProperties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    scalar t0 = 1, phiLimit = 1;
    expectedNu(transportDict, t0, phiLimit);

    // A different solid fraction in every cell, spread over phiRange
    scalarList range(2);
    range[0] = 0.4;
    range[1] = 0.97*min(phiLimit, 0.66);
    args.readIfPresent("phiRange", range);

    autoPtr<volScalarField> alphaPtr;
    if (!args.found("readAlpha"))
    {
        alphaPtr.reset
        (
            new volScalarField
            (
                IOobject
                (
                    "alpha.particles", runTime.timeName(), mesh,
                    IOobject::NO_READ, IOobject::NO_WRITE
                ),
                mesh,
                dimensionedScalar("alpha", dimless, range[0])
            )
        );
        scalarField& a = alphaPtr->primitiveFieldRef();
        forAll(a, i)
        {
            a[i] = range[0] + (range[1] - range[0])*i/max(a.size() - 1, 1);
        }
        alphaPtr->correctBoundaryConditions();
    }

    singlePhaseTransportModel laminarTransport(U, phi);

    const volScalarField& alpha =
        mesh.lookupObject<volScalarField>("alpha.particles");
    Info<< "Solid fraction from " << gMin(alpha.primitiveField()) << " to "
        << gMax(alpha.primitiveField()) << " over " << mesh.nCells()
        << " cells" << endl;

    // Rates as gammaDot t0: spans every regime of the NessSun law
    const scalarList gHats({1e-9, 1e-7, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.5});

    auto runAll = [&](const word& label)
    {
        scalar t0Now = 1, limitNow = 1;
        const auto nuLaw = expectedNu(laminarTransport, t0Now, limitNow);
        scalar worst = 0;
        for (const scalar gHat : gHats)
        {
            const scalar G = gHat/t0Now;
            imposeShear(U, G);
            laminarTransport.correct();
            const volScalarField nu(laminarTransport.nu());
            const volScalarField sr
            (
                Foam::sqrt(2.0)*mag(symm(fvc::grad(U)))
            );
            const scalar err = compare(nu, alpha, sr, nuLaw, G, uniformPhi);
            Info<< label << ": gammaDot " << G << " 1/s (gammaDotHat "
                << gHat << "): max relative error " << err << endl;
            worst = max(worst, err);
        }
        return worst;
    };

    scalar worst = runAll("first read");
    bool ok = worst <= tol;

    if (args.found("reread"))
    {
        // What the model gives now, at one rate
        imposeShear(U, 1e-3/t0);
        laminarTransport.correct();
        const scalarField nuBefore(laminarTransport.nu()().primitiveField());

        dictionary modified(laminarTransport);
        const word model(modified.get<word>("transportModel"));
        dictionary& coeffs = modified.subDict(model + "Coeffs");
        const word key(model == "NessSun" ? "phiC" : "phiMax");
        const scalar newValue = (model == "NessSun" ? 0.6 : 0.97*phiLimit + 0.03);
        coeffs.set(key, newValue);

        {
            OFstream os(laminarTransport.objectPath());
            laminarTransport.writeHeader(os);
            modified.writeEntries(os);
        }
        Info<< "Rewrote " << laminarTransport.objectPath() << " with " << key
            << " " << newValue << "; re-reading" << endl;

        laminarTransport.read();

        imposeShear(U, 1e-3/t0);
        laminarTransport.correct();
        const scalar change =
            gMax(mag(laminarTransport.nu()().primitiveField() - nuBefore)
           /nuBefore);
        Info<< "Largest relative change of nu after the re-read: " << change
            << endl;
        if (change < 1e-3)
        {
            Info<< "FAIL: the re-read coefficient was not picked up" << endl;
            ok = false;
        }
        const scalar worst2 = runAll("after re-read");
        ok = ok && worst2 <= tol;
        worst = max(worst, worst2);
    }

    // every rank decides on the worst cell of all
    reduce(worst, maxOp<scalar>());
    reduce(ok, andOp<bool>());
    Info<< nl << (ok ? "PASS" : "FAIL") << ": worst relative error " << worst
        << " (tolerance " << tol << ")" << nl << endl;

    // The exit status must come from a FatalError: OpenFOAM's argList
    // destructor ends the process with status 0 whatever main returns
    if (!ok)
    {
        FatalErrorInFunction
            << "the check failed (see above)" << exit(FatalError);
    }
    return 0;
}


// ************************************************************************* //
