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
    benchViscosityModels

Description
    Times viscosityModel::correct() of NessSun and of the five classic
    phi-laws against OpenFOAM's own CrossPowerLaw on the case's mesh, in one
    run, and prints each with ns per cell and the ratio to CrossPowerLaw;
    beside them, the parts of NessSun's update: OpenFOAM's strainRate()
    (fvc::grad with its temporaries) and the law alone (evaluateNessSun over
    the cells' phi and rate, evaluateNessSunStress as the model calls it). The velocity is a
    non-uniform shear flow and the solid fraction varies from cell to cell
    (0.45 to 0.65, across phiC), so that every branch of the law is
    exercised; the classic laws cap above their maximum packing.

Usage
    benchViscosityModels [-repeat N]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "viscosityModel.H"
#include "clockTime.H"
#include "NessSunLaw.hpp"

#include <functional>

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addOption("repeat", "N", "calls of correct() per model (default 20)");
    argList::addOption
    (
        "profile", "MODEL",
        "only call MODEL's correct() -repeat times (to run under perf)"
    );
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const label repeat = args.getOrDefault<label>("repeat", 20);

    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    );
    const volVectorField& C = mesh.C();
    // shear rates spanning decades: U = (exp(10 y/Ly) sin(z), 0, 0)
    const scalar Ly = gMax(C.primitiveField().component(1)) + SMALL;
    forAll(U, i)
    {
        U[i] = vector(::exp(10*C[i].y()/Ly)*::sin(C[i].z()/Ly), 0, 0);
    }
    U.correctBoundaryConditions();
    surfaceScalarField phi("phi", fvc::flux(U));

    volScalarField alpha
    (
        IOobject("alpha.particles", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar("alpha", dimless, 0.55)
    );
    forAll(alpha, i)
    {
        alpha[i] = 0.45 + 0.2*scalar(i % 1000)/999;
    }
    alpha.correctBoundaryConditions();

    // NessSun with the defaults of Table I; the material of a 0.1 mm sphere
    // in water with a soft contact (etaHat of order 1e-3)
    const scalar d = 1e-4, rho = 1000, kn = 1, nuF = 1e-6;
    dictionary nessSun;
    nessSun.add("transportModel", word("NessSun"));
    dictionary c1;
    c1.add("d", d);
    c1.add("rho", rho);
    c1.add("kn", kn);
    c1.add("nuFluid", nuF);
    nessSun.add("NessSunCoeffs", c1);

    dictionary cross;
    cross.add("transportModel", word("CrossPowerLaw"));
    dictionary c2;
    c2.add("nu0", dimensionedScalar("nu0", dimViscosity, 1e-3));
    c2.add("nuInf", dimensionedScalar("nuInf", dimViscosity, 1e-6));
    c2.add("m", dimensionedScalar("m", dimTime, 1.0));
    c2.add("n", dimensionedScalar("n", dimless, 0.5));
    cross.add("CrossPowerLawCoeffs", c2);

    auto classic = [&](const word& model)
    {
        dictionary t;
        t.add("transportModel", model);
        dictionary c;
        c.add("nuFluid", nuF);
        c.add("aboveMaxPacking", word("cap"));
        t.add(word(model + "Coeffs"), c);
        return t;
    };

    // best and mean of `repeat` calls of f, after one call to warm up
    auto timeIt = [&](const std::function<void()>& f, const word& name)
    {
        f();
        scalar best = GREAT, total = 0;
        for (label k = 0; k < repeat; ++k)
        {
            clockTime t;
            f();
            const scalar s = t.elapsedTime();
            best = min(best, s);
            total += s;
        }
        Info<< "  " << name.c_str() << ": best " << 1e3*best << " ms, mean "
            << 1e3*total/repeat << " ms, " << 1e9*best/mesh.nCells()
            << " ns per cell";
        return best;
    };

    auto timeModel = [&](const dictionary& dict, const word& name)
    {
        autoPtr<viscosityModel> model(viscosityModel::New("nu", dict, U, phi));
        return timeIt([&]() { model->correct(); }, name);
    };

    if (args.found("profile"))
    {
        const word m(args.get<word>("profile"));
        const dictionary dict
        (
            m == "NessSun" ? nessSun : m == "CrossPowerLaw" ? cross : classic(m)
        );
        timeModel(dict, m);
        Info<< endl;
        return 0;
    }

    Info<< nl << "viscosityModel::correct() on " << mesh.nCells()
        << " cells, best of " << repeat << " calls" << endl;
    const scalar tCross = timeModel(cross, "CrossPowerLaw          ");
    Info<< endl;
    auto ratio = [&](const scalar t)
    {
        Info<< ", " << t/tCross << " x CrossPowerLaw" << endl;
    };
    ratio(timeModel(nessSun, "NessSun                "));
    for
    (
        const word m
      : {"KriegerDougherty", "MaronPierce", "Eilers", "MorrisBoulay",
         "BoyerGuazzelliPouliquen"}
    )
    {
        ratio(timeModel(classic(m), m + word(string(23 - m.size(), ' '))));
    }

    // The parts of NessSun's update
    Info<< "parts:" << endl;
    {
        autoPtr<viscosityModel> model(viscosityModel::New("nu", cross, U, phi));
        ratio
        (
            timeIt
            (
                [&]() { tmp<volScalarField> sr(model->strainRate()); },
                "OpenFOAM strainRate()  "
            )
        );
    }
    {
        suspension::NessSunCoefficients c;
        suspension::SuspensionMaterial mat;
        mat.d = d; mat.rho = rho; mat.kn = kn; mat.etaF = rho*nuF;
        const suspension::NessSunLaw law(c, mat);
        const scalar t0 = law.timeScale(), etaHat = law.etaHat();
        // the cells' dimensionless rates, from OpenFOAM's strainRate()
        autoPtr<viscosityModel> model(viscosityModel::New("nu", cross, U, phi));
        const scalarField gHat(model->strainRate()().primitiveField()*t0);
        scalarField sigma(gHat.size());
        ratio
        (
            timeIt
            (
                [&]()
                {
                    forAll(gHat, i)
                    {
                        sigma[i] = suspension::evaluateNessSunStress
                        (
                            c, alpha[i], max(gHat[i], 1e-30), etaHat
                        ).sigmaHat;
                    }
                },
                "NessSun law alone      "
            )
        );
        Info<< "  (checksum " << gSum(sigma) << ")" << nl << endl;
    }

    return 0;
}
