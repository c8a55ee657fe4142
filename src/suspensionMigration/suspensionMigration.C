/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | suspensionMigration: shear-induced migration of
   \\    /   O peration     | dense non-Brownian suspensions
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as OpenFOAM.

\*---------------------------------------------------------------------------*/

#include "suspensionMigration.H"
#include "NessSun.H"
#include "suspensionViscosityModel.H"
#include "NessSunSchema.hpp"
#include "fvm.H"
#include "fvc.H"
#include "linear.H"
#include "convectionScheme.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "calculatedFvPatchFields.H"
#include "cyclicFvPatch.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(suspensionMigration, 0);
    addToRunTimeSelectionTable
    (
        functionObject,
        suspensionMigration,
        dictionary
    );
}
}


Foam::HashTable<Foam::word> Foam::functionObjects::suspensionMigration::owners_;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::viscosityModels::NessSun&
Foam::functionObjects::suspensionMigration::model() const
{
    const auto* inst =
        mesh_.findObject<viscosityModels::NessSunInstance>
        (
            viscosityModels::NessSunInstance::registryName
        );
    if (!inst)
    {
        word has("no transportModel");
        const auto* tp = mesh_.findObject<IOdictionary>("transportProperties");
        if (tp)
        {
            has = "transportModel "
                + tp->getOrDefault<word>("transportModel", "(none)");
        }
        // an IOerror: functionObjectList turns a plain FatalError thrown
        // while it constructs the object into a warning and runs on
        FatalIOErrorInFunction(dict_)
            << type() << " " << name() << ": the case's viscosity model must"
            << " be NessSun (transportModel NessSun; in"
            << " constant/transportProperties): the migration takes d, rho,"
            << " nuFluid and the particle pressure from NessSunCoeffs." << nl
            << "    This case has " << has << "." << nl
            << exit(FatalIOError);
    }
    return inst->model();
}


Foam::scalar Foam::functionObjects::suspensionMigration::readBounded
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const scalar hi,
    const bool loOpen,
    const bool hiOpen
) const
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (!e)
    {
        return deflt;
    }
    const scalar v = readScalar(e->stream());
    OStringStream note;
    note << "(default " << deflt << ")";
    checkInRange(*e, dict, v, lo, hi, loOpen, hiOpen, note.str());
    return v;
}


void Foam::functionObjects::suspensionMigration::checkBelowPhiMax
(
    const volScalarField& alpha
) const
{
    const scalar top = gMax(alpha.primitiveField());
    if (!(top < phiMax_))
    {
        const entry* e = dict_.findEntry("phiMax", keyType::LITERAL);
        FatalIOErrorInFunction(e ? e->stream() : dict_)
            << "phiMax " << phiMax_ << " in " << dict_.name()
            << " is not above the solid fraction " << alpha.name()
            << " = " << top << " of the case: phiMax bounds phi from"
            << " above, so it must exceed the initial field everywhere"
            << exit(FatalIOError);
    }
}


Foam::word Foam::functionObjects::suspensionMigration::ownerKey() const
{
    return mesh_.name() + "/" + phiFieldName_;
}


void Foam::functionObjects::suspensionMigration::resolveRatios
(
    const dictionary& dict
)
{
    // The ratios are the material's: NessSunCoeffs' (where demShear fit's
    // coefficients file puts them) when it sets any, else this dictionary's
    // constants, else the defaults (Morris & Boulay); both: the same
    // constants, or the run stops
    const viscosityModels::NessSun& law = model();
    const suspension::NessSunCoefficients& c = law.law().coefficients();
    const suspension::NormalStressRatios defaults;
    word modelKey;
    string modelFile;
    for (const suspension::CoefficientSpec& k : suspension::nessSunSchema())
    {
        if (k.part != suspension::CoefficientPart::NormalStress) continue;
        const string src(law.coefficientSource(k.key));
        if (!src.empty() && src != "default" && modelKey.empty())
        {
            modelKey = k.key;
            modelFile = src;
        }
    }
    const bool own = dict.found("lambda2") || dict.found("lambda3");
    if (!own)
    {
        ratios_ = c.normalStress;
        ratiosSource_ = modelKey.empty()
            ? string("the defaults, Morris & Boulay 1999")
            : "NessSunCoeffs, " + modelFile;
        return;
    }
    const scalar top = suspension::kLargestNormalStressRatio;
    suspension::NormalStressRatios mine;
    mine.lambda2 = readBounded(dict, "lambda2", defaults.lambda2, 0, top, true, false);
    mine.lambda3 = readBounded(dict, "lambda3", defaults.lambda3, 0, top, true, false);
    if (!modelKey.empty())
    {
        const suspension::NormalStressRatios& m = c.normalStress;
        if (!m.constant() || m.lambda2 != mine.lambda2 || m.lambda3 != mine.lambda3)
        {
            const entry* e = dict.findEntry
            (
                dict.found("lambda2") ? "lambda2" : "lambda3", keyType::LITERAL
            );
            FatalIOErrorInFunction(e->stream())
                << "The normal stress ratios are given twice: lambda2 "
                << mine.lambda2 << ", lambda3 " << mine.lambda3 << " in "
                << dict.name() << " (line " << e->startLineNumber()
                << "), and the material's in NessSunCoeffs (" << modelKey
                << " from " << modelFile.c_str() << "): lambda2 " << m.lambda2
                << ", lambda3 " << m.lambda3
                << (m.constant() ? "" : " at phiC, varying with phi") << nl
                << "    They are the material's: give them once, in"
                << " NessSunCoeffs (demShear fit's coefficients file has"
                << " them) or here (constants), not in both" << nl
                << exit(FatalIOError);
        }
    }
    ratios_ = mine;
    ratiosSource_ = dict.name();
}


void Foam::functionObjects::suspensionMigration::checkCase() const
{
    // One migration per solid fraction field and mesh: a second would move
    // phi twice per step
    const word key(ownerKey());
    const auto iter = owners_.cfind(key);
    if (iter.found() && iter.val() != name())
    {
        FatalIOErrorInFunction(dict_)
            << type() << " " << name() << " moves phiField " << phiFieldName_
            << ", which function object " << iter.val() << " moves already."
            << nl << "    Allowed: one " << type() << " per solid fraction"
            << " field (two would migrate it twice per step)" << nl
            << exit(FatalIOError);
    }
    owners_.set(key, name());

    // What the first call needs, at start-up rather than after timeStart:
    // the scheme and the solver of the phi equation
    const word divScheme("div(phi," + phiFieldName_ + ")");
    mesh_.divScheme(divScheme);
    mesh_.solverDict(phiFieldName_);

    // The viscosity model, once the case has built it (the solvers build
    // it before the function objects; a utility may not)
    if (!mesh_.foundObject<IOdictionary>("transportProperties"))
    {
        return;
    }
    const viscosityModels::NessSun& law = model();
    checkSameField(law);
    const scalar phiC = law.law().coefficients().phiC;
    if (!(phiDilute_ < phiC))
    {
        const entry* e = dict_.findEntry("phiDilute", keyType::LITERAL);
        FatalIOErrorInFunction(e ? e->stream() : dict_)
            << "phiDilute " << phiDilute_ << " in " << dict_.name()
            << " is not below the law's phiC = " << phiC << nl
            << "    Allowed: 0 <= phiDilute < phiC (default "
            << suspension::kDefaultPhiDilute << "; below it the"
            << " migration's particle pressure goes to zero with phi)" << nl
            << exit(FatalIOError);
    }
    checkPlugRelaxation();
}


void Foam::functionObjects::suspensionMigration::checkPlugRelaxation() const
{
    // simpleFoam's pseudo-time with U relaxed: where the viscosity is capped
    // (a plug) the relaxation gives the plug a pseudo-inertia of about
    // nuMax/Delta^2 and its velocity crawls, so the migration's steady state
    // depends on the mesh and the factor (issue 35's channel: U 33-87% off
    // after 8000 iterations at 0.9). The plugRelaxation fvOption takes that
    // back; without it, say so.
    if (!steadySolver() || !mesh_.relaxEquation("U"))
    {
        return;
    }
    const scalar factor = mesh_.equationRelaxationFactor("U");
    if (factor >= 1 - 1e-3)
    {
        return;
    }
    for (const word& dir : {time_.system(), time_.constant()})
    {
        IOobject io
        (
            "fvOptions", dir, mesh_, IOobject::MUST_READ, IOobject::NO_WRITE,
            false
        );
        if (!io.typeHeaderOk<IOdictionary>(true))
        {
            continue;
        }
        const IOdictionary options(io);
        for (const entry& e : options)
        {
            if
            (
                e.isDict()
             && e.dict().getOrDefault<word>("type", word::null)
             == "plugRelaxation"
             && e.dict().getOrDefault<Switch>("active", true)
            )
            {
                return;
            }
        }
    }
    WarningInFunction
        << type() << " " << name() << ": the steady solver's U equation is"
        << " relaxed by " << factor << " (relaxationFactors in "
        << mesh_.solutionDict().name() << ") and no plugRelaxation fvOption"
        << " is active (system/fvOptions, constant/fvOptions): where the"
        << " viscosity is capped at nuMax (a plug) the relaxation adds a"
        << " pseudo-inertia of about nuMax/Delta^2, the plug's velocity then"
        << " takes far more iterations to settle than the migration, and the"
        << " state reached depends on the mesh and on the factor." << nl
        << "    Add the plugRelaxation fvOption (libplugRelaxation.so,"
        << " src/plugRelaxation/README.md; it needs SIMPLEC, consistent yes)"
        << " or relax U by 0.99999" << endl;
}


void Foam::functionObjects::suspensionMigration::checkSameField
(
    const viscosityModels::NessSun& law
) const
{
    if (law.uniformSolidFraction())
    {
        FatalIOErrorInFunction(dict_)
            << type() << " " << name() << " moves the field " << phiFieldName_
            << ", but the NessSun model takes a uniform solid fraction"
            << " (keyword phi in NessSunCoeffs)." << nl
            << "    Allowed: the solid fraction as a field: remove phi from"
            << " NessSunCoeffs and give 0/" << phiFieldName_
            << " (or name it with phiField in both)" << nl
            << exit(FatalIOError);
    }
    const word& lawField = law.solidFractionField().name();
    if (lawField != phiFieldName_)
    {
        FatalIOErrorInFunction(dict_)
            << type() << " " << name() << " moves phiField " << phiFieldName_
            << " but the NessSun model reads " << lawField << nl
            << "    Allowed: the same phiField in both" << nl
            << exit(FatalIOError);
    }
}


void Foam::functionObjects::suspensionMigration::publishState
(
    const volScalarField& alpha
) const
{
    // The state after this call is the state at this time. Function objects
    // execute after the solver has written the time (and the last call comes
    // after the last write): at a write time phi is written again, after the
    // call. The viscosity written with it is the one computed before the
    // call, which the next iteration or step solves with; a restarted run's
    // model takes that one (suspensionViscosityModel::restoreWrittenNu), so
    // that it continues exactly as the uninterrupted run.
    if (time_.writeTime())
    {
        alpha.write();
        if (writeFields_)
        {
            particleStress_().write();
            particleFlux_().write();
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::suspensionMigration::suspensionMigration
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    phiFieldName_("alpha.particles"),
    ratios_(),
    ratiosSource_(),
    hindrance_(suspension::Hindrance::RichardsonZaki),
    hindranceExponent_(5.1),
    phiMax_(0.64),
    writeFields_(false),
    nCorrectors_(20),
    tolerance_(1e-9),
    linearRelTol_(-1),
    maxDeltaPhi_(0.02),
    deltaT_(0),
    phiDilute_(suspension::kDefaultPhiDilute),
    solidVolume0_(-1),
    netInflow_(0),
    throughput_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::functionObjects::suspensionMigration::~suspensionMigration()
{
    const word key(ownerKey());
    const auto iter = owners_.cfind(key);
    if (iter.found() && iter.val() == name())
    {
        owners_.erase(key);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::suspensionMigration::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);

    // Every keyword must be one this object or every function object reads
    static const wordList own
    ({
        "phiField", "lambda2", "lambda3", "hindrance", "hindranceExponent",
        "phiMax", "writeFields", "nCorrectors", "tolerance", "maxDeltaPhi",
        "deltaT", "phiDilute", "linearRelTol"
    });
    static const wordList common
    ({
        "type", "libs", "enabled", "log", "region", "timeStart", "timeEnd",
        "executeControl", "executeInterval", "writeControl", "writeInterval"
    });
    for (const entry& e : dict)
    {
        if (!own.found(e.keyword()) && !common.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown keyword '" << e.keyword() << "' in " << dict.name()
                << " (line " << e.startLineNumber() << "). Allowed for "
                << type() << ": " << flatOutput(own) << " and the common "
                << flatOutput(common) << nl << exit(FatalIOError);
        }
    }

    phiFieldName_ = dict.getOrDefault<word>("phiField", "alpha.particles");
    hindranceExponent_ =
        readBounded(dict, "hindranceExponent", 5.1, 0, VGREAT, false, false);
    phiMax_ = readBounded(dict, "phiMax", 0.64, 0, 1, true, true);
    writeFields_ = dict.getOrDefault<Switch>("writeFields", false);
    nCorrectors_ = label
    (
        readBounded(dict, "nCorrectors", 20, 1, VGREAT, false, false)
    );
    tolerance_ = readBounded(dict, "tolerance", 1e-9, 0, 1, true, false);
    // (default: 1e-4 with a steady solver, simpleFoam's pseudo-time, in
    // which only the steady state counts; 0, exact solves, in physical time:
    // in pimpleFoam's stalling plug of tutorials/channelMigration (80
    // cells, mean 0.55, 2 s steps) 1e-4 took the run elsewhere, phi 6.4e-3
    // from the steady state after 4000 steps against 1.2e-3)
    linearRelTol_ = dict.found("linearRelTol")
      ? readBounded(dict, "linearRelTol", 1e-4, 0, 0.1, false, false)
      : -1;
    maxDeltaPhi_ = readBounded(dict, "maxDeltaPhi", 0.02, 0, 1, true, false);
    deltaT_ = readBounded(dict, "deltaT", 0, 0, VGREAT, false, false);
    phiDilute_ = readBounded
    (
        dict, "phiDilute", suspension::kDefaultPhiDilute, 0, 1, false, true
    );

    const word h(dict.getOrDefault<word>("hindrance", "RichardsonZaki"));
    if (h == "RichardsonZaki")
    {
        hindrance_ = suspension::Hindrance::RichardsonZaki;
    }
    else if (h == "MorrisBoulay")
    {
        hindrance_ = suspension::Hindrance::MorrisBoulay;
    }
    else
    {
        FatalIOErrorInFunction(dict.findEntry("hindrance")->stream())
            << "Unknown hindrance " << h << " in " << dict.name() << nl
            << "    Allowed: RichardsonZaki ((1 - phi)^n, default),"
            << " MorrisBoulay ((1 - phi/phiMax)(1 - phi)^(n - 1))"
            << exit(FatalIOError);
    }

    // the initial phi must lie below phiMax: checked here when the field
    // exists already, else at the first step
    dict_ = dict;
    const auto* alphaPtr = mesh_.findObject<volScalarField>(phiFieldName_);
    if (alphaPtr)
    {
        checkBelowPhiMax(*alphaPtr);
    }

    if (writeFields_ && !particleStress_.valid())
    {
        particleStress_.reset
        (
            new volSymmTensorField
            (
                IOobject
                (
                    "particleStress", time_.timeName(), mesh_,
                    IOobject::NO_READ, IOobject::AUTO_WRITE
                ),
                mesh_,
                dimensionedSymmTensor(dimPressure, Zero)
            )
        );
        particleFlux_.reset
        (
            new volVectorField
            (
                IOobject
                (
                    "particleFlux", time_.timeName(), mesh_,
                    IOobject::NO_READ, IOobject::AUTO_WRITE
                ),
                mesh_,
                dimensionedVector(dimVelocity, Zero)
            )
        );
    }

    checkCase();
    resolveRatios(dict);

    const suspension::NormalStressRatios& q = ratios_;
    Info<< type() << " " << name() << ": phiField " << phiFieldName_
        << ", lambda2 " << q.lambda2 << ", lambda3 " << q.lambda3;
    if (!q.constant())
    {
        Info<< " at phiC, slopes below " << q.lambda2SlopeBelow << " "
            << q.lambda3SlopeBelow << ", above " << q.lambda2SlopeAbove
            << " " << q.lambda3SlopeAbove << ", held outside phi ["
            << q.lambdaPhiMin << ", " << q.lambdaPhiMax << "]";
    }
    Info<< " (from " << ratiosSource_.c_str() << "), hindrance " << h << " (n " << hindranceExponent_ << ")"
        << ", phiMax " << phiMax_ << ", phiDilute " << phiDilute_
        << ", linearRelTol " << newtonRelTol()
        << (linearRelTol_ >= 0 ? "" : " (the default for this ddt scheme)")
        << endl;
    return true;
}


// * * * * * * * * * * * * * * The steps of a call  * * * * * * * * * * * * //

Foam::IOobject Foam::functionObjects::suspensionMigration::scratch
(
    const word& n
) const
{
    return IOobject
    (
        n, time_.timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE,
        false
    );
}


Foam::scalar Foam::functionObjects::suspensionMigration::newtonRelTol() const
{
    if (linearRelTol_ >= 0)
    {
        return linearRelTol_;
    }
    // not given: 1e-4 in simpleFoam's pseudo-time, exact solves in
    // physical time
    return steadySolver() ? 1e-4 : 0;
}


bool Foam::functionObjects::suspensionMigration::steadySolver() const
{
    // simpleFoam's pseudo-time: the case's default ddt scheme is steadyState
    ITstream& ddt = mesh_.ddtScheme("default");
    return ddt.size() > 0 && ddt[0].isWord()
        && ddt[0].wordToken() == "steadyState";
}


Foam::tmp<Foam::surfaceScalarField>
Foam::functionObjects::suspensionMigration::flowFlux() const
{
    // The flow's volume flux, with the two sides of each cyclic pair made
    // exact opposites (their antisymmetric part). A flow solver leaves them
    // opposite only to its tolerance (1.6e-11 of the azimuthal flux through
    // the 1-degree sector of tutorials/TaylorCouetteMigration), and where a
    // strong flow crosses the pair that mismatch, times phi, is a source of
    // solid: 1e-10 of the solid volume per step there. Internal and
    // processor faces carry one flux for both cells and conserve as they are.
    tmp<surfaceScalarField> tF
    (
        new surfaceScalarField
        (
            scratch("migrationVolumeFlux"),
            lookupObject<surfaceScalarField>("phi")
        )
    );
    surfaceScalarField& F = tF.ref();
    forAll(mesh_.boundary(), patchi)
    {
        if (isA<cyclicFvPatch>(mesh_.boundary()[patchi]))
        {
            const cyclicFvPatch& cp =
                refCast<const cyclicFvPatch>(mesh_.boundary()[patchi]);
            if (cp.owner())
            {
                scalarField& own = F.boundaryFieldRef()[patchi];
                scalarField& nbr = F.boundaryFieldRef()[cp.neighbPatchID()];
                const scalarField half(0.5*(own - nbr));
                own = half;
                nbr = -half;
            }
        }
    }
    return tF;
}


Foam::tmp<Foam::volTensorField>
Foam::functionObjects::suspensionMigration::shearFrames
(
    const volVectorField& U
) const
{
    // rows e_f, e_g, e_v of each cell's shear frame; zero where there is none
    tmp<volTensorField> tE
    (
        new volTensorField
        (
            scratch("migrationShearFrame"), mesh_,
            dimensionedTensor(dimless, Zero),
            calculatedFvPatchScalarField::typeName
        )
    );
    volTensorField& E = tE.ref();
    const tmp<volTensorField> tgradU(fvc::grad(U));
    const volTensorField& gradU = tgradU();
    forAll(E, celli)
    {
        const tensor& T = gradU[celli];  // T_ij = d_i U_j = L_ji
        const suspension::Mat L
        {{
            {{T.xx(), T.yx(), T.zx()}},
            {{T.xy(), T.yy(), T.zy()}},
            {{T.xz(), T.yz(), T.zz()}}
        }};
        const suspension::ShearFrame f(suspension::shearFrame(L));
        if (f.defined)
        {
            E[celli] = tensor
            (
                f.flow[0], f.flow[1], f.flow[2],
                f.gradient[0], f.gradient[1], f.gradient[2],
                f.vorticity[0], f.vorticity[1], f.vorticity[2]
            );
        }
    }
    return tE;
}


void Foam::functionObjects::suspensionMigration::stressShape
(
    const Frame& fr,
    const volScalarField& alpha,
    Iterate& it
) const
{
    // A = 3 Q/(1 + lambda2 + lambda3) of the local shear frame, the ratios
    // at the cell's phi (NormalStressRatios.hpp); where they are constant,
    // once per call (and the Jacobian takes dP/dphi as it is)
    const bool constant = ratios_.constant();
    if (it.shaped && constant)
    {
        return;
    }
    if (!constant)
    {
        it.slope = it.dPdPhi;
    }
    forAll(it.A, celli)
    {
        const tensor& e = fr.E[celli];
        suspension::ShearFrame f;
        f.defined = magSqr(e) > 0;
        for (direction i = 0; i < 3; ++i)
        {
            f.flow[i] = e(0, i);
            f.gradient[i] = e(1, i);
            f.vorticity[i] = e(2, i);
        }
        const suspension::RatiosAt r = suspension::normalStressRatios
        (
            ratios_, fr.phiC, alpha[celli]
        );
        const suspension::Mat a = suspension::normalisedAnisotropy
        (
            f, r.lambda2, r.lambda3
        );
        it.A[celli] = symmTensor
        (
            a[0][0], a[0][1], a[0][2], a[1][1], a[1][2], a[2][2]
        );
        if (f.defined && !constant)
        {
            it.slope[celli] += it.P[celli]*suspension::gradientShareLogSlope
            (
                r.lambda2, r.lambda3, r.dLambda2, r.dLambda3
            );
        }
    }
    forAll(it.A.boundaryField(), patchi)
    {
        fvPatchSymmTensorField& Ap = it.A.boundaryFieldRef()[patchi];
        Ap = Ap.patchInternalField();
    }
    it.A.correctBoundaryConditions();
    it.ASf = mesh_.Sf() & linearInterpolate(it.A);
    it.ASn = it.ASf & fr.nHat;
    it.divAS = linearInterpolate(fvc::surfaceIntegrate(it.ASf)) & mesh_.Sf();
    it.shaped = true;
}


Foam::functionObjects::suspensionMigration::Frame::Frame
(
    const suspensionMigration& owner,
    const viscosityModels::NessSun& law,
    const volVectorField& U
)
:
    law(law),
    F(owner.flowFlux()),
    E(owner.shearFrames(U)),
    nHat(owner.mesh_.Sf()/owner.mesh_.magSf()),
    strainRate(law.strainRate()),
    mobility
    (
        "mobility", dimVolume*dimTime/dimMass,
        2*sqr(0.5*law.law().material().d)/(9*law.law().material().etaF)
    ),
    phiC(law.law().coefficients().phiC)
{}


Foam::functionObjects::suspensionMigration::Iterate::Iterate
(
    const suspensionMigration& owner
)
:
    P
    (
        owner.scratch("migrationPressure"), owner.mesh_,
        dimensionedScalar(dimPressure, Zero),
        calculatedFvPatchScalarField::typeName
    ),
    dPdPhi
    (
        owner.scratch("migrationPressureSlope"), owner.mesh_,
        dimensionedScalar(dimPressure, Zero),
        calculatedFvPatchScalarField::typeName
    ),
    f
    (
        owner.scratch("migrationHindrance"), owner.mesh_,
        dimensionedScalar(dimless, Zero),
        calculatedFvPatchScalarField::typeName
    ),
    J
    (
        owner.scratch("migrationFlux"), owner.mesh_,
        dimensionedScalar(dimVolume/dimTime, Zero)
    ),
    K
    (
        owner.scratch("Kmigration"), owner.mesh_,
        dimensionedScalar(dimArea/dimTime, Zero)
    ),
    A
    (
        owner.scratch("migrationAnisotropy"), owner.mesh_,
        dimensionedSymmTensor(dimless, Zero),
        calculatedFvPatchScalarField::typeName
    ),
    ASf
    (
        owner.scratch("migrationASf"), owner.mesh_,
        dimensionedVector(dimArea, Zero)
    ),
    ASn
    (
        owner.scratch("migrationASn"), owner.mesh_,
        dimensionedScalar(dimArea, Zero)
    ),
    divAS
    (
        owner.scratch("migrationDivAS"), owner.mesh_,
        dimensionedScalar(dimLength, Zero)
    ),
    shaped(false),
    slope
    (
        owner.scratch("migrationJacobianSlope"), owner.mesh_,
        dimensionedScalar(dimPressure, Zero),
        calculatedFvPatchScalarField::typeName
    )
{}


Foam::scalar Foam::functionObjects::suspensionMigration::migrationPressure
(
    const viscosityModels::NessSun& law,
    const scalar phi,
    const scalar gd
) const
{
    return suspension::dilutePressureFactor(phi, phiDilute_).value
        *law.particlePressure(phi, gd);
}


void Foam::functionObjects::suspensionMigration::migrationFluxes
(
    const Frame& fr,
    const volScalarField& alpha,
    Iterate& it
) const
{
    // P and dP/dphi: the law's, taken to zero with phi below phiDilute
    // (MigrationLaw.hpp), the slope by the product rule
    fr.law.particlePressure(it.P, it.dPdPhi, fr.strainRate());
    auto toDilute = [&](const scalar phi, scalar& p, scalar& dp)
    {
        const suspension::DiluteFactor d =
            suspension::dilutePressureFactor(phi, phiDilute_);
        dp = d.value*dp + d.slope*p;
        p *= d.value;
    };
    auto hindrance = [&](const scalar phi)
    {
        return suspension::hindrance
        (
            hindrance_, phi, hindranceExponent_, phiMax_
        );
    };
    forAll(it.P, celli)
    {
        toDilute(alpha[celli], it.P[celli], it.dPdPhi[celli]);
        it.f[celli] = hindrance(alpha[celli]);
    }
    forAll(it.P.boundaryField(), patchi)
    {
        const fvPatchScalarField& ap = alpha.boundaryField()[patchi];
        fvPatchScalarField& Pp = it.P.boundaryFieldRef()[patchi];
        fvPatchScalarField& dPp = it.dPdPhi.boundaryFieldRef()[patchi];
        fvPatchScalarField& fp = it.f.boundaryFieldRef()[patchi];
        forAll(ap, facei)
        {
            toDilute(ap[facei], Pp[facei], dPp[facei]);
            fp[facei] = hindrance(ap[facei]);
        }
    }
    it.P.correctBoundaryConditions();
    it.dPdPhi.correctBoundaryConditions();
    it.f.correctBoundaryConditions();

    // A at this phi, and (where the ratios vary) the Jacobian's slope of P A_gg
    stressShape(fr, alpha, it);

    // j_f = -M_f [(n.A_f.n) snGrad(P) |S_f| + (tangential part of A_f S_f).
    // grad(P)_f + P_f div(A)_f . S_f], and K_f = M_f n.A_f.n of its normal
    // part -K_f snGrad(P) |S_f| (in m2/s per Pa of P', which the Jacobian
    // multiplies in as numbers)
    const surfaceScalarField Mf(fr.mobility*linearInterpolate(it.f));
    it.J = -Mf*
    (
        it.ASn*fvc::snGrad(it.P)
      + ((it.ASf - it.ASn*fr.nHat) & linearInterpolate(fvc::grad(it.P)))
      + linearInterpolate(it.P)*it.divAS
    );
    it.K = Mf*(it.ASn/mesh_.magSf())
        *dimensionedScalar("perPa", dimPressure, 1);
    // no particle flux through walls, inlets or outlets (coupled patches
    // carry theirs)
    forAll(it.J.boundaryField(), patchi)
    {
        if (!it.J.boundaryField()[patchi].coupled())
        {
            it.J.boundaryFieldRef()[patchi] = 0;
            it.K.boundaryFieldRef()[patchi] = 0;
        }
    }
}


Foam::tmp<Foam::fvScalarMatrix>
Foam::functionObjects::suspensionMigration::pressureJacobian
(
    const Iterate& it,
    volScalarField& dAlpha
) const
{
    // -div(j) linearised: laplacian(K, P' dAlpha) with P' = dP/dphi in each
    // cell, the exact Jacobian of the normal flux K_f (P_N - P_P)|S_f|/d,
    // assembled as fvm::laplacian with its columns scaled by P'; where the
    // ratios vary with phi, P' + P d ln(A_gg)/dphi (the slope of P A_gg,
    // whose gradient drives the flux along the shear's gradient direction)
    tmp<fvScalarMatrix> tjac
    (
        fvm::laplacian(it.K, dAlpha, "laplacian(Kmigration,dAlpha)")
    );
    fvScalarMatrix& jac = tjac.ref();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const volScalarField& slope = ratios_.constant() ? it.dPdPhi : it.slope;
    const scalarField& dP = slope.primitiveField();
    scalarField& lower = jac.lower();  // first: a copy of upper
    scalarField& upper = jac.upper();
    forAll(upper, facei)
    {
        upper[facei] *= dP[nei[facei]];
        lower[facei] *= dP[own[facei]];
    }
    jac.diag() *= dP;
    forAll(mesh_.boundary(), patchi)
    {
        const labelUList& fc = mesh_.boundary()[patchi].faceCells();
        scalarField& ic = jac.internalCoeffs()[patchi];
        scalarField& bc = jac.boundaryCoeffs()[patchi];
        const fvPatchScalarField& dPp = slope.boundaryField()[patchi];
        const scalarField dPn
        (
            dPp.coupled() ? dPp.patchNeighbourField() : tmp<scalarField>(dPp)
        );
        forAll(ic, i)
        {
            ic[i] *= dP[fc[i]];
            bc[i] *= dPn[i];
        }
    }
    return tjac;
}


Foam::scalar Foam::functionObjects::suspensionMigration::limitedValue
(
    const Frame& fr,
    const Iterate& it,
    const label celli,
    const scalar old,
    scalar v,
    bool& pLimited
) const
{
    // An intermediate iterate, cell by cell: by maxDeltaPhi; not from above
    // phiC to below it (PQS ~ x^(2/3) is concave with an unbounded slope at
    // phiC, and the branch below is far flatter) unless within the
    // tolerance of phiC (where the root lies just below phiC the approach, a
    // tenth of the way per iteration, would otherwise keep the change above
    // the tolerance); not below zero (the Newton model's P + P' dPhi of a
    // pressure ~ phi^2 goes negative before phi does)
    pLimited = false;
    v = min(max(v, old - maxDeltaPhi_), old + maxDeltaPhi_);
    if (old > fr.phiC + tolerance_ && v < fr.phiC)
    {
        v = fr.phiC + 0.1*(old - fr.phiC);
    }
    if (v < 0)
    {
        v = 0.5*old;
    }
    // the step in P: where the law's P at the new phi has gone more than
    // twice as far as the Newton model's P + P' dPhi (a kink or the steep
    // PQS just above phiC crossed on a small slope), the step ends where
    // the law reaches the model's P instead (bisection; P is monotone in
    // phi along the step)
    const scalar gd = fr.strainRate()[celli];
    const scalar p0 = it.P[celli];
    const scalar target = p0 + it.dPdPhi[celli]*(v - old);
    const scalar pv = migrationPressure(fr.law, v, gd);
    if ((pv - p0)*(target - p0) > 0 && mag(pv - p0) > 2*mag(target - p0))
    {
        scalar lo = old, hi = v;
        for (label k = 0; k < 60; ++k)
        {
            const scalar mid = 0.5*(lo + hi);
            const scalar pm = migrationPressure(fr.law, mid, gd);
            ((pm - target)*(target - p0) < 0 ? lo : hi) = mid;
            if (mag(hi - lo) < 1e-3*tolerance_) break;
        }
        v = hi;
        pLimited = true;
    }
    return v;
}


Foam::tmp<Foam::fvScalarMatrix>
Foam::functionObjects::suspensionMigration::newtonSystem
(
    const Frame& fr,
    const Iterate& it,
    const dimensionedScalar& rDeltaT,
    const volScalarField& alphaK,
    const volScalarField& alpha0,
    volScalarField& dAlpha,
    const fv::convectionScheme<scalar>& upwind
) const
{
    // the residual of implicit Euler at alphaK, and its Jacobian (the
    // convection's upwind, the normal flux's exact at fixed rate)
    const word divScheme("div(phi," + phiFieldName_ + ")");
    tmp<fvScalarMatrix> teqn
    (
        new fvScalarMatrix
        (
            fvm::Sp(rDeltaT, dAlpha)
          + upwind.fvmDiv(fr.F, dAlpha)
          - pressureJacobian(it, dAlpha)
         ==
          - rDeltaT*(alphaK - alpha0)
          - fvc::div(fr.F, alphaK, divScheme)
          - fvc::div(it.J)
        )
    );
    fvScalarMatrix& eqn = teqn.ref();
    // The change of a boundary value is the linear part of alpha's
    // condition on it (fixedValue: none, zeroGradient: the cell's,
    // inletOutlet and mixed: the cell's times 1 - valueFraction): dAlpha
    // carries alpha's conditions, whose constant parts (an inlet's phi)
    // the residual holds already, so they are taken out of the
    // Jacobian; else each iteration would add an inflow of solid once
    // more. Coupled patches keep their neighbours.
    forAll(mesh_.boundary(), patchi)
    {
        if (!mesh_.boundary()[patchi].coupled())
        {
            eqn.boundaryCoeffs()[patchi] = Zero;
        }
    }
    return teqn;
}


Foam::label Foam::functionObjects::suspensionMigration::takeIterate
(
    const Frame& fr,
    const Iterate& it,
    const volScalarField& alphaK,
    const volScalarField& dAlpha,
    const bool last,
    volScalarField& alpha
) const
{
    // alphaK + dAlpha: an intermediate iterate limited cell by cell, the
    // last as solved (clear cells within the tolerance below zero set to
    // zero); returns how many were
    scalarField& aI = alpha.primitiveFieldRef();
    label pLimited = 0;
    label roundedOff = 0;
    forAll(aI, celli)
    {
        const scalar old = alphaK[celli];
        scalar v = old + dAlpha[celli];
        if (!last)
        {
            bool limited = false;
            v = limitedValue(fr, it, celli, old, v, limited);
            pLimited += limited;
        }
        else if (v < 0 && v >= -tolerance_)
        {
            v = 0;
            ++roundedOff;
        }
        aI[celli] = v;
    }
    if (debug)
    {
        Info<< "    cells whose step the law's P limited: "
            << returnReduce(pLimited, sumOp<label>()) << endl;
    }
    return roundedOff;
}


Foam::scalar Foam::functionObjects::suspensionMigration::eulerStep
(
    const Frame& fr,
    Iterate& it,
    const scalar dt,
    volScalarField& alpha,
    volScalarField& dAlpha,
    const fv::convectionScheme<scalar>& upwind,
    label& iter,
    label& roundedOff
) const
{
    // Implicit Euler, solved by Newton iterations on the fixed-rate problem
    // for the change dAlpha of each iteration:
    //   dAlpha/dt + div(F dAlpha) - laplacian(K, P' dAlpha)
    //       = -(alphaK - alpha0)/dt - div(F alphaK) - div(j(alphaK))
    // (the convection's Jacobian upwind). Every solve conserves the solid
    // volume whatever alphaK is, so the iterates in between may be limited
    // cell by cell (limitedValue); the last iterate is an unlimited solve.
    // A clear cell (P = P' = 0: no flux leaves it) can end a little below
    // zero: by the linear solver's round-off, or by what Newton has not
    // converged (below tolerance; with tolerance 1e-9, -1e-12 where a front
    // fills a clear channel). Within the tolerance it is zero.
    const dimensionedScalar rDeltaT("rDeltaT", dimless/dimTime, 1.0/dt);
    const volScalarField alpha0("alpha0", alpha);
    // fvSolution's solver and tolerance, each solve ending at linearRelTol
    // of its initial residual (inexact Newton): the next iteration's
    // residual is the nonlinear one, so what a solve leaves of the step, and
    // of the solid balance, the next one takes up. The last iterate's solve
    // decides the balance: it ends at 1e-16/tolerance of its initial
    // residual and, where its residual still leaves more than round-off of
    // the balance (a stiff migration's residual is far above V/dt times the
    // step), at fvSolution's tolerance. A solve is the last's where Newton's own
    // rate (this change over the last) predicts that the next change is
    // below tolerance; where an inexact solve converged, one more follows.
    // (Every solve at 1e-4: the pipe tutorial's solid drifted 6e-10 in
    // 3000 calls, 1e-13 with exact ones.) Where convection dominates
    // (Courant numbers of hundreds in a pseudo-time step) a step's error is
    // far above linearRelTol times the step: 1e-4 keeps the iterations of
    // exact solves (the 3D box of bench/migration:
    // 4.2 per call against 4.0, 11 linear iterations each against 42), 1e-3
    // does not (5.8). linearRelTol 0: every solve to fvSolution's tolerance.
    const scalar relTol = newtonRelTol();
    dictionary inexactControls(mesh_.solverDict(phiFieldName_));
    dictionary exactControls(inexactControls);
    dictionary strictControls(inexactControls);
    inexactControls.set("relTol", relTol);
    strictControls.set("relTol", 0);
    exactControls.set
    (
        "relTol",
        tolerance_ > 0 ? min(relTol, 1e-16/tolerance_) : scalar(0)
    );
    bool exact = relTol <= 0;
    scalar lastChange = -1;
    iter = 0;
    scalar change = GREAT;
    while (iter < nCorrectors_)
    {
        ++iter;
        migrationFluxes(fr, alpha, it);
        const volScalarField alphaK("alphaK", alpha);
        dAlpha.primitiveFieldRef() = 0;
        dAlpha.correctBoundaryConditions();

        fvScalarMatrix eqn
        (
            newtonSystem(fr, it, rDeltaT, alphaK, alpha0, dAlpha, upwind)
        );
        // (the nCorrectors-th solve is exact too: an unconverged step's last
        // iterate is kept where the substeps run out)
        const bool finalIteration = iter >= nCorrectors_;
        exact = exact || finalIteration;
        eqn.solve(exact ? exactControls : inexactControls);
        change = gMax(mag(dAlpha.primitiveField())());
        if (exact && relTol > 0 && (change <= tolerance_ || finalIteration))
        {
            // the last solve: where what it leaves of the solid balance
            // (its residual's sum times dt, a volume) is above 1e-17 of
            // the mesh's volume, solved on to fvSolution's tolerance
            const scalar imbalance =
                mag(gSum(eqn.residual()()))/rDeltaT.value();
            if (imbalance > 1e-17*gSum(mesh_.V().field()))
            {
                eqn.solve(strictControls);
                change = gMax(mag(dAlpha.primitiveField())());
            }
        }
        if (debug)
        {
            // where the largest change is (DebugSwitches
            // { suspensionMigration 1; } in controlDict; serial cells)
            label worst = 0;
            forAll(dAlpha, celli)
            {
                if (mag(dAlpha[celli]) > mag(dAlpha[worst])) worst = celli;
            }
            Info<< "    Newton " << iter << ": change " << change
                << " at cell " << worst << " (" << phiFieldName_ << " "
                << alphaK[worst] << ", P " << it.P[worst] << ", dP/dphi "
                << it.dPdPhi[worst] << ")" << endl;
        }
        bool converged = change <= tolerance_;
        if (!exact)
        {
            // converged on an inexact solve: one exact iteration more (at
            // the latest the nCorrectors-th, which is exact)
            exact = converged
             || (lastChange > 0 && sqr(change)/lastChange <= tolerance_);
            converged = false;
        }
        lastChange = change;
        const bool last = converged || finalIteration;
        roundedOff = takeIterate(fr, it, alphaK, dAlpha, last, alpha);
        alpha.correctBoundaryConditions();
        if (last)
        {
            break;
        }
    }
    return change;
}


void Foam::functionObjects::suspensionMigration::throughBoundaries
(
    const surfaceScalarField& F,
    const volScalarField& alpha,
    const scalar dt,
    scalar& in,
    scalar& out
) const
{
    // the solid a step of dt carries through the open boundaries [m3]: the
    // convective flux of the boundary value at the step's end (implicit
    // Euler), as the residual holds it
    forAll(mesh_.boundary(), patchi)
    {
        if (mesh_.boundary()[patchi].coupled()) continue;
        const scalarField& Fp = F.boundaryField()[patchi];
        const scalarField& ap = alpha.boundaryField()[patchi];
        forAll(Fp, facei)
        {
            const scalar q = dt*Fp[facei]*ap[facei];
            (q > 0 ? out : in) += mag(q);
        }
    }
}


void Foam::functionObjects::suspensionMigration::report
(
    const volScalarField& alpha,
    const CallResult& r
)
{
    const scalar lo = gMin(alpha.primitiveField());
    const scalar hi = gMax(alpha.primitiveField());
    const scalar solid = gSum(alpha.primitiveField()*mesh_.V().field());
    const scalar in = returnReduce(r.solidIn, sumOp<scalar>());
    const scalar out = returnReduce(r.solidOut, sumOp<scalar>());
    netInflow_ += in - out;
    throughput_ += in + out;
    // the balance d/dt(solid) - (in - out): of this call relative to what
    // crossed the boundaries, and since the first call relative to the
    // solid volume then (or to all that has crossed since, if larger)
    const scalar balance = solid - r.solidStart - (in - out);
    const scalar drift = solid - solidVolume0_ - netInflow_;
    Log << type() << " " << name() << ": " << r.iterations << " iterations"
        << (r.pieces > 1 ? " in the last of " + std::to_string(r.pieces) + " steps" : std::string()).c_str()
        << " (last change " << r.change << "), " << phiFieldName_ << " min "
        << lo << " max " << hi << ", solid volume " << solid << " m3";
    if (throughput_ > 0)
    {
        Log << ", in " << in << " out " << out << " m3 (balance "
            << balance/max(in + out, VSMALL) << ")";
    }
    Log << " (drift "
        << drift/max(max(solidVolume0_, throughput_), VSMALL) << ")";
    const label roundedOff = returnReduce(r.roundedOff, sumOp<label>());
    if (roundedOff > 0)
    {
        Log << "; " << roundedOff << " clear cells at -" << tolerance_
            << " (the tolerance) or less below zero set to 0";
    }
    Log << endl;
    if (r.change > tolerance_)
    {
        WarningInFunction
            << type() << " " << name() << ": not converged in "
            << r.iterations << " iterations (change " << r.change
            << " > tolerance " << tolerance_ << "): a smaller time step helps"
            << endl;
    }
    if (lo < 0 || hi >= phiMax_)
    {
        WarningInFunction
            << phiFieldName_ << " left [0, phiMax = " << phiMax_ << "): min "
            << lo << ", max " << hi << " (not clipped: a smaller time step"
            << " or a finer mesh keeps it inside)" << endl;
    }
}


bool Foam::functionObjects::suspensionMigration::execute()
{
    const viscosityModels::NessSun& law = model();
    checkSameField(law);
    volScalarField& alpha = lookupObjectRef<volScalarField>(phiFieldName_);
    const volVectorField& U = lookupObject<volVectorField>("U");

    if (solidVolume0_ < 0)
    {
        checkBelowPhiMax(alpha);
        solidVolume0_ = gSum(alpha.primitiveField()*mesh_.V().field());
        netInflow_ = 0;
        throughput_ = 0;
    }

    // what the call holds fixed: the flow's flux, shear frame and strain
    // rate, and the law
    const Frame fr(*this, law, U);
    Iterate it(*this);
    volScalarField dAlpha("dAlpha", alpha);
    IStringStream upwindStream("Gauss upwind");
    const tmp<fv::convectionScheme<scalar>> upwind
    (
        fv::convectionScheme<scalar>::New(mesh_, fr.F, upwindStream)
    );

    // Where Newton does not converge in nCorrectors (a cell crossing phiC,
    // a jump of the flow), the step is redone as 2, 4, ... 16 steps; every
    // piece conserves the solid volume
    const scalar dtCall = deltaT_ > 0 ? deltaT_ : time_.deltaTValue();
    const volScalarField alphaStart("alphaStart", alpha);
    CallResult r;
    r.solidStart = gSum(alpha.primitiveField()*mesh_.V().field());
    for (;;)
    {
        r.solidIn = r.solidOut = 0;
        for (label k = 0; k < r.pieces; ++k)
        {
            r.change = eulerStep
            (
                fr, it, dtCall/r.pieces, alpha, dAlpha, upwind(),
                r.iterations, r.roundedOff
            );
            if (r.change > tolerance_)
            {
                break;
            }
            throughBoundaries(fr.F, alpha, dtCall/r.pieces, r.solidIn, r.solidOut);
        }
        if (r.change <= tolerance_ || r.pieces >= 16)
        {
            break;
        }
        r.pieces *= 2;
        alpha = alphaStart;
        alpha.correctBoundaryConditions();
    }

    report(alpha, r);

    // the output fields, where they are written (they cost about a tenth
    // of a call: a reconstruction of the flux)
    if (writeFields_ && time_.writeTime())
    {
        particleStress_.ref() = -it.P*it.A;
        particleFlux_.ref() = fvc::reconstruct(it.J);
    }

    publishState(alpha);
    return true;
}


bool Foam::functionObjects::suspensionMigration::write()
{
    // phi and the output fields are registered AUTO_WRITE: they are written
    // at the case's write times, with the case
    return true;
}


// ************************************************************************* //
