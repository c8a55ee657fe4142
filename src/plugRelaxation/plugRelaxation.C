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

#include "plugRelaxation.H"
#include "fvMatrices.H"
#include "surfaceInterpolate.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "IOdictionary.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(plugRelaxation, 0);
    addToRunTimeSelectionTable(option, plugRelaxation, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fv::plugRelaxation::checkViscosityField() const
{
    if (!mesh_.foundObject<volScalarField>(nuName_))
    {
        FatalIOErrorInFunction(coeffs_)
            << "plugRelaxation " << name_ << ": there is no viscosity field '"
            << nuName_ << "' (keyword nu in " << coeffs_.name() << ")." << nl
            << "    Allowed: the name of the case's kinematic viscosity field"
            << " (nu for singlePhaseTransportModel's viscosity models)" << nl
            << exit(FatalIOError);
    }
}


Foam::tmp<Foam::scalarField> Foam::fv::plugRelaxation::excessDiagonal() const
{
    checkViscosityField();
    const volScalarField& nu = mesh_.lookupObject<volScalarField>(nuName_);
    const surfaceScalarField nuf(fvc::interpolate(nu));
    const surfaceScalarField& dc = mesh_.nonOrthDeltaCoeffs();
    const surfaceScalarField& magSf = mesh_.magSf();
    const scalar nuB = nuRelaxMax_;

    auto excess = [nuB](const scalar nuFace, const scalar area, const scalar d)
    {
        return (nuFace - min(nuFace, nuB))*area*d;
    };

    tmp<scalarField> tDelta(new scalarField(mesh_.nCells(), Zero));
    scalarField& delta = tDelta.ref();

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    forAll(own, facei)
    {
        const scalar w = excess(nuf[facei], magSf[facei], dc[facei]);
        delta[own[facei]] += w;
        delta[nei[facei]] += w;
    }

    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& p = mesh_.boundary()[patchi];
        if (!p.coupled())
        {
            continue;
        }
        const labelUList& fc = p.faceCells();
        const scalarField& nup = nuf.boundaryField()[patchi];
        const scalarField& dcp = dc.boundaryField()[patchi];
        const scalarField& ap = magSf.boundaryField()[patchi];
        forAll(fc, facei)
        {
            delta[fc[facei]] += excess(nup[facei], ap[facei], dcp[facei]);
        }
    }

    return tDelta;
}


void Foam::fv::plugRelaxation::addExcessBoundary
(
    const fvMatrix<vector>& eqn,
    const scalar a,
    scalarField& taken
) const
{
    // Non-coupled faces: relax() adds cmptMax|iC|/a and takes back
    // cmptMin(iC) (a wedge's iC is large in the components normal to x
    // only, so even at a -> 1 the x component gets a pseudo-inertia of
    // nu |S|/delta there); the viscous share above nuRelaxMax goes.
    const volScalarField& nu = mesh_.lookupObject<volScalarField>(nuName_);
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& p = mesh_.boundary()[patchi];
        const vectorField& iC = eqn.internalCoeffs()[patchi];
        if (p.coupled() || !iC.size())
        {
            continue;
        }
        const scalarField& nup = nu.boundaryField()[patchi];
        const labelUList& fc = p.faceCells();
        forAll(fc, facei)
        {
            const scalar nuF = nup[facei];
            if (nuF > nuRelaxMax_)
            {
                const scalar share = 1 - nuRelaxMax_/nuF;
                taken[fc[facei]] += share*
                (
                    cmptMax(cmptMag(iC[facei]))/a - cmptMin(iC[facei])
                );
            }
        }
    }
}


Foam::scalar Foam::fv::plugRelaxation::suspendingFluidViscosity() const
{
    // transportProperties as singlePhaseTransportModel registers it: the
    // suspension models' <transportModel>Coeffs hold nuFluid
    const word tp("transportProperties");
    if (mesh_.foundObject<IOdictionary>(tp))
    {
        const dictionary& dict = mesh_.lookupObject<IOdictionary>(tp);
        const word model(dict.lookupOrDefault<word>("transportModel", word::null));
        const dictionary* cPtr = dict.findDict(model + "Coeffs");
        if (cPtr && cPtr->found("nuFluid"))
        {
            return cPtr->get<scalar>("nuFluid");
        }
    }
    FatalIOErrorInFunction(coeffs_)
        << "plugRelaxation " << name_ << ": no entry 'nuRelaxMax' in "
        << coeffs_.name() << ", and no nuFluid of a suspension viscosity"
        << " model in constant/transportProperties to take it from." << nl
        << "    Give the viscosity [m2/s] above which a cell relaxes as if"
        << " its viscosity were nuRelaxMax, e.g.  nuRelaxMax 1e-6;" << nl
        << exit(FatalIOError);
    return 0;
}


void Foam::fv::plugRelaxation::checkCoupling() const
{
    // Only where the momentum equation is relaxed. Measured
    // (tutorials/channel, plug variant): with SIMPLE's own
    // pressure-velocity coupling (consistent no) the pseudo-inertia taken
    // back is what kept it stable, and the run diverges; SIMPLEC's
    // (consistent yes) converges.
    bool relaxed = false;
    for (const word& f : fieldNames_)
    {
        relaxed = relaxed || mesh_.relaxEquation(f);
    }
    if (!relaxed)
    {
        return;
    }
    for (const word algorithm : {"SIMPLE", "PIMPLE"})
    {
        const dictionary* dPtr = mesh_.solutionDict().findDict(algorithm);
        if (dPtr && !dPtr->lookupOrDefault<bool>("consistent", false))
        {
            FatalIOErrorInFunction(*dPtr)
                << "plugRelaxation " << name_ << " needs SIMPLEC: "
                << "'consistent' is off in " << dPtr->name() << "." << nl
                << "    Allowed: consistent yes; (with SIMPLE's own coupling"
                << " the pseudo-inertia this option takes back is what keeps"
                << " the pressure-velocity iteration stable)" << nl
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::plugRelaxation::plugRelaxation
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, dict, mesh),
    nuName_("nu"),
    nuRelaxMax_(0),
    nApplied_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::fv::plugRelaxation::constrain
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    const volVectorField& U = eqn.psi();
    const word relaxName
    (
        U.select(mesh_.data::lookupOrDefault<bool>("finalIteration", false))
    );
    if (!mesh_.relaxEquation(relaxName))
    {
        return;
    }
    const scalar a = mesh_.equationRelaxationFactor(relaxName);
    if (!(a > 0 && a <= 1))
    {
        return;
    }

    // the share of relax()'s pseudo-inertia that the viscosity above
    // nuRelaxMax contributes, taken back from diagonal and source
    scalarField taken(((1 - a)/a)*excessDiagonal());
    addExcessBoundary(eqn, a, taken);

    // never below the unrelaxed diagonal: relax() made D' = (D0 + sum_b
    // cmptMax|iC|)/a - sum_b cmptMin(iC) over non-coupled faces where the
    // matrix was dominant, so this D0 bounds the true one from above
    scalarField& D = eqn.diag();
    scalarField D0(a*D);
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& p = mesh_.boundary()[patchi];
        const vectorField& iC = eqn.internalCoeffs()[patchi];
        const labelUList& fc = p.faceCells();
        forAll(fc, facei)
        {
            // coupled: relax() added component 0 of iC before the division
            // and took it back after
            D0[fc[facei]] += p.coupled()
              ? -(1 - a)*iC[facei].x()
              : a*cmptMin(iC[facei]) - cmptMax(cmptMag(iC[facei]));
        }
    }
    forAll(taken, celli)
    {
        taken[celli] = max(min(taken[celli], D[celli] - D0[celli]), scalar(0));
    }

    D -= taken;
    eqn.source() -= taken*U.primitiveField();

    if (nApplied_++ == 0)
    {
        label nCells = 0;
        forAll(taken, celli)
        {
            nCells += (taken[celli] > 0);
        }
        Info<< type() << " " << name_ << ": " << U.name() << " relaxed by "
            << a << " with the pseudo-inertia of nu above " << nuRelaxMax_
            << " m2/s taken back in "
            << returnReduce(nCells, sumOp<label>())
            << " cells" << endl;
    }
}


bool Foam::fv::plugRelaxation::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }

    fieldNames_ = coeffs_.lookupOrDefault<wordList>("fields", wordList(1, "U"));
    applied_.setSize(fieldNames_.size(), false);
    nuName_ = coeffs_.lookupOrDefault<word>("nu", "nu");

    if (coeffs_.found("nuRelaxMax", keyType::LITERAL))
    {
        nuRelaxMax_ = coeffs_.get<scalar>("nuRelaxMax");
        if (!(nuRelaxMax_ > 0))
        {
            FatalIOErrorInFunction(coeffs_)
                << "Entry 'nuRelaxMax' = " << nuRelaxMax_ << " in dictionary "
                << coeffs_.name() << " is out of range." << nl
                << "    Allowed: nuRelaxMax in (0, inf) [m2/s]" << nl
                << exit(FatalIOError);
        }
    }
    else
    {
        nuRelaxMax_ = suspendingFluidViscosity();
    }

    checkCoupling();
    checkViscosityField();

    Info<< "    " << type() << " " << name_ << ": the relaxation of "
        << fieldNames_ << " adds no pseudo-inertia for viscosity above "
        << nuRelaxMax_ << " m2/s" << endl;

    return true;
}


// ************************************************************************* //
