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
    Times viscosityModel::correct() of NessSun against OpenFOAM's own
    CrossPowerLaw on the case's mesh, in one run, and prints both and the
    ratio. The velocity is a non-uniform shear flow and the solid fraction
    varies from cell to cell (0.45 to 0.65, across phiC), so that every
    branch of the law is exercised.

Usage
    benchViscosityModels [-repeat N]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "viscosityModel.H"
#include "clockTime.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addOption("repeat", "N", "calls of correct() per model (default 20)");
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

    dictionary nessSun;
    nessSun.add("transportModel", word("NessSun"));
    dictionary c1;
    c1.add("d", 1e-4);
    c1.add("rho", 1000.0);
    c1.add("kn", 1.0);
    c1.add("nuFluid", 1e-6);
    nessSun.add("NessSunCoeffs", c1);

    dictionary cross;
    cross.add("transportModel", word("CrossPowerLaw"));
    dictionary c2;
    c2.add("nu0", dimensionedScalar("nu0", dimViscosity, 1e-3));
    c2.add("nuInf", dimensionedScalar("nuInf", dimViscosity, 1e-6));
    c2.add("m", dimensionedScalar("m", dimTime, 1.0));
    c2.add("n", dimensionedScalar("n", dimless, 0.5));
    cross.add("CrossPowerLawCoeffs", c2);

    auto timeModel = [&](const dictionary& d, const word& name)
    {
        autoPtr<viscosityModel> model
        (
            viscosityModel::New("nu", d, U, phi)
        );
        model->correct();  // warm up
        scalar best = GREAT, total = 0;
        for (label k = 0; k < repeat; ++k)
        {
            clockTime t;
            model->correct();
            const scalar s = t.elapsedTime();
            best = min(best, s);
            total += s;
        }
        Info<< "  " << name << ": best " << 1e3*best << " ms, mean "
            << 1e3*total/repeat << " ms per correct(), "
            << 1e9*best/mesh.nCells() << " ns per cell" << endl;
        return best;
    };

    Info<< nl << "viscosityModel::correct() on " << mesh.nCells() << " cells, best of "
        << repeat << " calls" << endl;
    const scalar tCross = timeModel(cross, "CrossPowerLaw");
    const scalar tNess = timeModel(nessSun, "NessSun      ");
    Info<< "  ratio NessSun/CrossPowerLaw: " << tNess/tCross << nl << endl;

    return 0;
}
