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
    testStrainRate

Description
    Checks that the strain rate a suspension viscosity model computes into
    its own fields (suspensionViscosityModel::updateStrainRate, the Gauss
    linear gradient face by face) is OpenFOAM's own,
    viscosityModel::strainRate() = sqrt(2)|symm(fvc::grad(U))|, in every cell
    and on every boundary face of the case's mesh, whatever its patches
    (walls, zeroGradient, symmetry, cyclic, wedge, empty, processor).

    The velocity is a smooth non-linear field, so that no gradient scheme is
    exact and every face's interpolation matters; its boundary values come
    from the case's 0/U conditions. The model is the case's
    constant/transportProperties. With a gradScheme other than Gauss linear
    the model calls fvc::grad itself, and the check holds trivially.

    Exit status 0 when max |difference| <= tol max|strainRate| (tol default
    0: bit for bit), 1 otherwise.

Usage
    testStrainRate [-tol 0]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "suspensionViscosityModel.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Check a suspension model's own strain rate against OpenFOAM's"
    );
    argList::addOption
    (
        "tol", "scalar", "relative tolerance (default 0: bit for bit)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalar tol = args.getOrDefault<scalar>("tol", 0);

    volVectorField U
    (
        IOobject
        (
            "U", runTime.timeName(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        ),
        mesh
    );
    // A flow with a full, varying gradient tensor, from the mesh's own size
    const boundBox& bb = mesh.bounds();
    const scalar L = bb.mag();
    forAll(U, i)
    {
        const vector x = (mesh.C()[i] - bb.min())/L;
        U[i] = vector
        (
            Foam::sin(3*x.y()) + x.z()*x.z(),
            Foam::exp(x.x())*x.z(),
            Foam::cos(2*x.x() + x.y())
        );
    }
    U.correctBoundaryConditions();
    surfaceScalarField phi("phi", fvc::flux(U));

    volScalarField alpha
    (
        IOobject
        (
            "alpha.particles", runTime.timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar("alpha", dimless, 0.5)
    );

    IOdictionary transportDict
    (
        IOobject
        (
            "transportProperties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    autoPtr<viscosityModel> model
    (
        viscosityModel::New("nu", transportDict, U, phi)
    );
    const auto* sPtr =
        dynamic_cast<const viscosityModels::suspensionViscosityModel*>
        (
            model.get()
        );
    if (!sPtr)
    {
        FatalErrorInFunction
            << "transportModel " << model->type()
            << " is not a suspension viscosity model" << exit(FatalError);
    }

    // twice: the second call reuses the model's fields
    model->correct();
    model->correct();
    const volScalarField& own = sPtr->lastStrainRate();
    const tmp<volScalarField> tref(model->strainRate());
    const volScalarField& ref = tref();

    scalar maxDiff = 0, maxRate = 0;
    label nCompared = 0, nDifferent = 0;
    auto cmp = [&](const scalar a, const scalar b)
    {
        maxDiff = max(maxDiff, mag(a - b));
        maxRate = max(maxRate, mag(b));
        ++nCompared;
        if (a != b)
        {
            ++nDifferent;
        }
    };
    forAll(ref, i)
    {
        cmp(own[i], ref[i]);
    }
    if (nDifferent)
    {
        Pout<< "cells: " << nDifferent << " of " << ref.size()
            << " values differ" << endl;
    }
    forAll(ref.boundaryField(), patchi)
    {
        const fvPatchScalarField& r = ref.boundaryField()[patchi];
        const fvPatchScalarField& o = own.boundaryField()[patchi];
        if (r.size() != o.size())
        {
            FatalErrorInFunction
                << "patch " << r.patch().name() << ": " << o.size()
                << " values against OpenFOAM's " << r.size()
                << exit(FatalError);
        }
        const label before = nDifferent;
        forAll(r, facei)
        {
            cmp(o[facei], r[facei]);
        }
        if (nDifferent > before)
        {
            Pout<< "patch " << r.patch().name() << " (" << r.patch().type()
                << "): " << nDifferent - before << " of " << r.size()
                << " values differ" << endl;
        }
    }
    reduce(maxDiff, maxOp<scalar>());
    reduce(maxRate, maxOp<scalar>());
    reduce(nCompared, sumOp<label>());
    reduce(nDifferent, sumOp<label>());

    word patchTypes;
    for (const fvPatch& p : mesh.boundary())
    {
        patchTypes += (patchTypes.empty() ? "" : " ") + p.type();
    }
    Info<< "grad(U) scheme:";
    {
        const ITstream& is = mesh.gradScheme("grad(" + U.name() + ')');
        forAll(is, k)
        {
            Info<< ' ' << is[k];
        }
    }
    Info<< nl << "patch types: " << patchTypes.c_str() << nl
        << nCompared << " values (cells and boundary faces), "
        << nDifferent << " not bit for bit equal; max |difference| "
        << maxDiff << " of max strain rate " << maxRate << " 1/s" << endl;

    const bool ok = maxRate > 0 && maxDiff <= tol*maxRate;
    Info<< nl << (ok ? "PASS" : "FAIL") << nl << endl;
    // The exit status must come from a FatalError: OpenFOAM's argList
    // destructor ends the process with status 0 whatever main returns
    if (!ok)
    {
        FatalErrorInFunction
            << "the strain rates differ (see above)" << exit(FatalError);
    }
    return 0;
}


// ************************************************************************* //
