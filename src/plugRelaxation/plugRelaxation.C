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
#include "solutionControl.H"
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
    const scalar nuB = bound_;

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
            if (nuF > bound_)
            {
                const scalar share = 1 - bound_/nuF;
                taken[fc[facei]] += share*
                (
                    cmptMax(cmptMag(iC[facei]))/a - cmptMin(iC[facei])
                );
            }
        }
    }
}


Foam::scalar Foam::fv::plugRelaxation::seriesViscosity() const
{
    // V/sum(V_i/nu_i): the viscosity of the cells as layers in series under
    // one stress, dominated by the sheared ones (a plug's cells add little)
    const volScalarField& nu = mesh_.lookupObject<volScalarField>(nuName_);
    const scalarField& V = mesh_.V().field();
    return gSum(V)/gSum(V/nu.primitiveField());
}


void Foam::fv::plugRelaxation::checkCoupling() const
{
    // Only where the momentum equation is relaxed. Measured
    // (tutorials/channel, plug variant): with SIMPLE's own
    // pressure-velocity coupling (consistent no) the pseudo-inertia taken
    // back is what kept it stable, and the run diverges; SIMPLEC's
    // (consistent yes) converges.
    //
    // The solver's own algorithm (its solutionControl, registered before
    // the fvOptions are built): a case for both simpleFoam and pimpleFoam
    // has both dictionaries, and only the one its solver reads counts.
    // Without a control (a utility), every algorithm dictionary present.
    const solutionControl* control =
        mesh_.findObject<solutionControl>(solutionControl::typeName);
    List<dictionary> algorithms;
    if (control)
    {
        algorithms.append(control->dict());
    }
    else
    {
        for (const word algorithm : {"SIMPLE", "PIMPLE"})
        {
            const dictionary* dPtr = mesh_.solutionDict().findDict(algorithm);
            if (dPtr) algorithms.append(*dPtr);
        }
    }
    for (const dictionary& d : algorithms)
    {
        // which equations the algorithm relaxes (constrain() acts on the
        // same): SIMPLE the field's; PIMPLE its final iteration's (the
        // field's Final entry), and the field's in the outer iterations
        // before it
        const bool pimple = d.dictName() == "PIMPLE";
        const bool outer = d.lookupOrDefault<label>("nOuterCorrectors", 1) > 1;
        bool relaxed = false;
        for (const word& f : fieldNames_)
        {
            relaxed = relaxed
                || (pimple && mesh_.relaxEquation(f + "Final"))
                || ((!pimple || outer) && mesh_.relaxEquation(f));
        }
        if (relaxed && !d.lookupOrDefault<bool>("consistent", false))
        {
            FatalIOErrorInFunction(d)
                << "plugRelaxation " << name_ << " needs SIMPLEC: "
                << "'consistent' is off in " << d.name() << "." << nl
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
    autoBound_(true),
    nuRelaxMax_(0),
    bound_(0),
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

    bound_ = autoBound_ ? autoFraction_*seriesViscosity() : nuRelaxMax_;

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
            << a << " with the pseudo-inertia of nu above " << bound_
            << " m2/s" << (autoBound_ ? " (auto)" : "") << " taken back in "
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

    // nuRelaxMax: a viscosity [m2/s], or auto (the default)
    autoBound_ = true;
    const entry* ePtr = coeffs_.findEntry("nuRelaxMax", keyType::LITERAL);
    if (ePtr)
    {
        ITstream& is = ePtr->stream();
        const token t(is);
        if (t.isNumber() && t.number() > 0 && is.eof())
        {
            autoBound_ = false;
            nuRelaxMax_ = t.number();
        }
        else if (!(t.isWord() && t.wordToken() == "auto" && is.eof()))
        {
            FatalIOErrorInFunction(is)
                << "Entry 'nuRelaxMax' in dictionary " << coeffs_.name()
                << " is not allowed: " << t << nl
                << "    Allowed: nuRelaxMax <viscosity in (0, inf) [m2/s]>;"
                << " or nuRelaxMax auto; (" << autoFraction_ << " times the"
                << " cells' viscosity in series, the default)" << nl
                << exit(FatalIOError);
        }
    }

    checkCoupling();
    checkViscosityField();

    Info<< "    " << type() << " " << name_ << ": the relaxation of "
        << fieldNames_ << " adds no pseudo-inertia for viscosity above ";
    if (autoBound_)
    {
        Info<< autoFraction_ << " times the cells' viscosity in series (auto)";
    }
    else
    {
        Info<< nuRelaxMax_ << " m2/s";
    }
    Info<< endl;

    return true;
}


// ************************************************************************* //
