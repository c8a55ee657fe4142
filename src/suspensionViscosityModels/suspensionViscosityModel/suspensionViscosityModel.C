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

#include "suspensionViscosityModel.H"
#include "surfaceFields.H"
#include "OStringStream.H"
#include "OSspecific.H"
#include "coefficientFiles/FoamText.hpp"
#include <sstream>
#include "gaussGrad.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(suspensionViscosityModel, 0);
}
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::checkInRange
(
    const entry& e,
    const dictionary& dict,
    const scalar v,
    const scalar lo,
    const scalar hi,
    const bool loOpen,
    const bool hiOpen,
    const std::string& after
)
{
    const bool below = loOpen ? !(v > lo) : !(v >= lo);
    const bool above = hiOpen ? !(v < hi) : !(v <= hi);
    if (!below && !above)
    {
        return;
    }
    ITstream& is = e.stream();
    FatalIOErrorInFunction(is)
        << "Entry '" << e.keyword() << "' = " << v << " in dictionary "
        << dict.name() << " is out of range." << nl
        << "    Allowed: " << e.keyword() << " in " << (loOpen ? "(" : "[")
        << lo << ", ";
    if (hi < VGREAT)
    {
        FatalIOError << hi;
    }
    else
    {
        FatalIOError << "inf";
    }
    FatalIOError << (hiOpen ? ")" : "]") << " " << after.c_str() << nl
        << exit(FatalIOError);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::List<Foam::fileName>
Foam::viscosityModels::suspensionViscosityModel::includedFiles
(
    const fileName& top
) const
{
    // The entries of an #include'd file carry no file name of their own, so
    // the case's dictionary file is read as text: the #include and
    // #includeIfPresent lines of the coefficients' block, in order, their
    // paths expanded ($FOAM_CASE) and taken relative to the file
    List<fileName> files;
    if (top.empty())
    {
        return files;
    }
    const std::string text(suspension::readText(top));
    const std::string block(coeffs_.dictName());
    std::size_t k = 0;
    while ((k = text.find(block, k)) != std::string::npos)
    {
        const std::size_t open = text.find_first_not_of(" \t\r\n", k + block.size());
        k += block.size();
        if (open == std::string::npos || text[open] != '{') continue;
        int depth = 0;
        std::size_t end = open;
        for (; end < text.size(); ++end)
        {
            depth += text[end] == '{' ? 1 : text[end] == '}' ? -1 : 0;
            if (depth == 0) break;
        }
        std::istringstream lines(text.substr(open + 1, end - open - 1));
        for (std::string line; std::getline(lines, line);)
        {
            const std::size_t h = line.find_first_not_of(" \t");
            if (h == std::string::npos || line.compare(h, 8, "#include") != 0) continue;
            const std::size_t q0 = line.find('"', h), q1 = line.find('"', q0 + 1);
            if (q0 == std::string::npos || q1 == std::string::npos) continue;
            fileName f(line.substr(q0 + 1, q1 - q0 - 1));
            f.expand();
            if (!f.isAbsolute()) f = top.path()/f;
            files.append(f);
        }
        break;
    }
    return files;
}


void Foam::viscosityModels::suspensionViscosityModel::checkIncludedFiles() const
{
    // OpenFOAM keeps the last of a key given twice without a word; in a
    // coefficients file #include'd into the block (demShear fit's output)
    // that is refused, with both lines; and each coefficient's source is
    // the last included file that sets it, else the case's file
    const fileName top(dictionaryFile());
    forAllIters(sources_, iter)
    {
        if (iter.val().empty())
        {
            iter.val() = relativeToCase(top);
        }
    }
    for (const fileName& f : includedFiles(top))
    {
        if (!isFile(f)) continue;
        const std::string text(suspension::readText(f));
        const suspension::RepeatedEntry r = suspension::repeatedEntry(text);
        if (!r.key.empty())
        {
            FatalIOErrorInFunction(coeffs_)
                << "Entry '" << r.key.c_str() << "' is given twice in " << f
                << " (lines " << r.firstLine << " and " << r.secondLine
                << "), included into " << coeffs_.name() << nl
                << "    OpenFOAM would keep the second silently. Allowed: each"
                << " coefficient once" << nl
                << exit(FatalIOError);
        }
        for (const auto& kv : suspension::foamEntries(text))
        {
            const word key(kv.first);
            if (sources_.found(key) && sources_[key] != "default")
            {
                sources_.set(key, relativeToCase(f));
            }
        }
    }
}


Foam::fileName
Foam::viscosityModels::suspensionViscosityModel::dictionaryFile() const
{
    // coeffs_ is named <file>.<dictionary>[.<dictionary>...]: the longest
    // prefix that is a file
    std::string name(coeffs_.name());
    while (!name.empty() && !isFile(fileName(name)))
    {
        const std::size_t dot = name.rfind('.');
        const std::size_t slash = name.rfind('/');
        if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        {
            return fileName();
        }
        name.resize(dot);
    }
    return fileName(name);
}


Foam::string Foam::viscosityModels::suspensionViscosityModel::relativeToCase
(
    const fileName& f
)
{
    const std::string caseDir(getEnv("FOAM_CASE"));
    const std::string s(f);
    if (!caseDir.empty() && s.compare(0, caseDir.size() + 1, caseDir + "/") == 0)
    {
        return s.substr(caseDir.size() + 1);
    }
    return s;
}


void Foam::viscosityModels::suspensionViscosityModel::reportSources
(
    const wordList& keys
) const
{
    Info<< "    " << type() << " coefficients (value, from):";
    label n = 0;
    for (const word& k : keys)
    {
        const auto iter = sources_.cfind(k);
        if (!iter.found()) continue;
        Info<< (n++ % 4 == 0 ? "\n        " : ",  ") << k << " "
            << (values_.found(k) ? values_[k] : scalar(0))
            << " (" << iter.val().c_str() << ")";
    }
    Info<< endl;
}

Foam::scalar Foam::viscosityModels::suspensionViscosityModel::readCoeff
(
    const word& key,
    const dimensionSet& dims,
    const scalar lo,
    const scalar hi,
    const bool loOpen,
    const bool hiOpen,
    const scalar* deflt
) const
{
    keywords_.insert(key);
    const entry* ePtr = coeffs_.findEntry(key, keyType::LITERAL);

    if (!ePtr)
    {
        if (deflt)
        {
            sources_.set(key, "default");
            values_.set(key, *deflt);
            return *deflt;
        }
        FatalIOErrorInFunction(coeffs_)
            << "Missing required entry '" << key << "' in dictionary "
            << coeffs_.name() << nl
            << "    Give it in SI units " << dims
            << ", e.g.  " << key << " <value>;" << nl
            << exit(FatalIOError);
    }

    // Accepts "key value;" and "key [dims] value;" (dimensions are checked):
    // after an optional [dims] block, one number. (dimensionedScalar would
    // take a word such as nan or inf for a name and then report "attempt to
    // read beyond EOF")
    {
        const ITstream& is = ePtr->stream();
        label first = 0;
        if (is.size() && is[0].isPunctuation() && is[0].pToken() == token::BEGIN_SQR)
        {
            while (first < is.size() && !(is[first].isPunctuation() && is[first].pToken() == token::END_SQR))
            {
                ++first;
            }
            ++first;
        }
        if (is.size() - first != 1 || !is[first].isNumber())
        {
            OStringStream got;
            for (label i = first; i < is.size(); ++i)
            {
                got << (i > first ? " " : "") << is[i];
            }
            FatalIOErrorInFunction(coeffs_)
                << "Entry '" << key << "' in dictionary " << coeffs_.name()
                << " (line " << ePtr->startLineNumber() << ") is not a number: '"
                << got.str().c_str() << "'" << nl
                << "    Allowed: " << key << " <number>; or " << key << " "
                << dims << " <number>; (SI units)" << nl
                << exit(FatalIOError);
        }
    }
    const dimensionedScalar ds(key, dims, coeffs_);
    const scalar v = ds.value();
    sources_.set(key, string());  // from coeffs_: its file, checkIncludedFiles
    values_.set(key, v);

    OStringStream unit;
    unit << dims;
    checkInRange(*ePtr, coeffs_, v, lo, hi, loOpen, hiOpen, unit.str());

    return v;
}


const Foam::volScalarField&
Foam::viscosityModels::suspensionViscosityModel::solidFraction() const
{
    if (uniformPhi_.valid())
    {
        return uniformPhi_();
    }

    const fvMesh& mesh = U_.mesh();

    if (!mesh.foundObject<volScalarField>(phiFieldName_))
    {
        if (mesh.foundObject<regIOobject>(phiFieldName_))
        {
            FatalIOErrorInFunction(coeffs_)
                << "phiField " << phiFieldName_ << " (in " << coeffs_.name()
                << ") names a "
                << mesh.lookupObject<regIOobject>(phiFieldName_).type()
                << " the case has registered: the solid fraction must be"
                << " a volScalarField" << nl
                << exit(FatalIOError);
        }

        IOobject io
        (
            phiFieldName_,
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        );

        if (!io.typeHeaderOk<volScalarField>(true, true, false))
        {
            if (io.typeHeaderOk<volScalarField>(false))
            {
                FatalIOErrorInFunction(coeffs_)
                    << "phiField " << phiFieldName_ << " (in "
                    << coeffs_.name() << "): " << io.objectPath()
                    << " holds a " << io.headerClassName()
                    << ": the solid fraction must be a volScalarField" << nl
                    << exit(FatalIOError);
            }
            // (the time folder's field searched as OpenFOAM does: this
            // time's file, or the case's 0/ through the instance search)
            const fileName here(io.path()/io.name());
            if (isFile(here) || isFile(here + ".gz"))
            {
                FatalIOErrorInFunction(coeffs_)
                    << "The solid fraction file " << here << " (phiField "
                    << phiFieldName_ << " in " << coeffs_.name() << ") exists"
                    << " but has no FoamFile header"
                    << (fileSize(here) == 0 ? " (it is empty: a write that"
                        " failed, e.g. on a full disk)" : "") << nl
                    << "    Restore it (or start from another time) so that"
                    << " it holds a volScalarField" << nl
                    << exit(FatalIOError);
            }
            FatalIOErrorInFunction(coeffs_)
                << "The solid fraction field '" << phiFieldName_
                << "' (keyword phiField in " << coeffs_.name()
                << ") is not registered by the solver or a function object"
                << " and there is no file " << io.objectPath() << nl
                << "    Provide " << io.objectPath()
                << " (e.g. with setFields), set phiField to an existing"
                << " volScalarField, or give a uniform solid fraction"
                << " instead: phi <value>;" << nl
                << exit(FatalIOError);
        }

        Info<< type() << ": reading solid fraction field " << phiFieldName_
            << " from " << mesh.time().timeName() << endl;

        volScalarField* alphaPtr = new volScalarField(io, mesh);
        if (alphaPtr->dimensions() != dimless)
        {
            FatalIOErrorInFunction(coeffs_)
                << "phiField " << phiFieldName_ << " (" << io.objectPath()
                << ") has dimensions " << alphaPtr->dimensions()
                << ": a solid fraction is dimensionless [0 0 0 0 0 0 0]"
                << exit(FatalIOError);
        }
        alphaPtr->store();
    }

    return mesh.lookupObject<volScalarField>(phiFieldName_);
}


void Foam::viscosityModels::suspensionViscosityModel::checkSolidFraction
(
    const volScalarField& alpha,
    const scalar phiUpper,
    const word& what
) const
{
    auto fail = [&](const word& where, label i, scalar v)
    {
        FatalErrorInFunction
            << "Solid fraction " << alpha.name() << " = " << v
            << " at " << where << " " << i << " is outside [0, "
            << phiUpper << ")" << nl
            << "    " << type() << " needs 0 <= " << alpha.name() << " < "
            << phiUpper << " (" << what << ")." << nl
            << exit(FatalError);
    };

    forAll(alpha, celli)
    {
        const scalar v = alpha[celli];
        if (!(v >= 0 && v < phiUpper))
        {
            fail("cell", celli, v);
        }
    }
    forAll(alpha.boundaryField(), patchi)
    {
        const fvPatchScalarField& ap = alpha.boundaryField()[patchi];
        forAll(ap, facei)
        {
            const scalar v = ap[facei];
            if (!(v >= 0 && v < phiUpper))
            {
                fail("face of patch " + ap.patch().name(), facei, v);
            }
        }
    }
}


Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::suspensionViscosityModel::newOutputField
(
    const word& name,
    const dimensionSet& dims
) const
{
    return tmp<volScalarField>
    (
        new volScalarField
        (
            IOobject
            (
                name,
                U_.time().timeName(),
                U_.db(),
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            U_.mesh(),
            dimensionedScalar(dims, Zero)
        )
    );
}


bool Foam::viscosityModels::suspensionViscosityModel::gaussLinearGrad() const
{
    const ITstream& is = U_.mesh().gradScheme("grad(" + U_.name() + ')');
    return
        is.size() == 2
     && is[0].isWord() && is[0].wordToken() == "Gauss"
     && is[1].isWord() && is[1].wordToken() == "linear";
}


const Foam::volScalarField&
Foam::viscosityModels::suspensionViscosityModel::updateStrainRate()
{
    if (!gaussLinearGrad())
    {
        // Any other scheme (leastSquares, limited, corrected...): the
        // solver's own gradient, as viscosityModel::strainRate(). Forced
        // assignment (==): a plain one would let constraint patches
        // (symmetry, wedge) re-evaluate their values instead of copying.
        strainRate_ == strainRate();
        return strainRate_;
    }

    const fvMesh& mesh = U_.mesh();
    if (!gradU_.valid())
    {
        // Patch types as fv::gaussGrad::gradf makes them: extrapolated on
        // ordinary patches, the constraint types (processor, cyclic, wedge,
        // empty, symmetry) where the mesh has them
        gradU_.reset
        (
            new volTensorField
            (
                IOobject
                (
                    nu_.name() + ":gradU",
                    U_.time().timeName(),
                    U_.db(),
                    IOobject::NO_READ,
                    IOobject::NO_WRITE
                ),
                mesh,
                dimensionedTensor(U_.dimensions()/dimLength, Zero),
                extrapolatedCalculatedFvPatchField<tensor>::typeName
            )
        );
    }
    volTensorField& gradU = gradU_.ref();

    // The Gauss linear gradient, with OpenFOAM's arithmetic in OpenFOAM's
    // order (surfaceInterpolationScheme::dotInterpolate with the mesh
    // weights, then fv::gaussGrad::gradf), so that the result is the same to
    // the last bit; the face values are used as they are made instead of
    // being stored in a surface field.
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& Sf = mesh.Sf();
    const surfaceScalarField& weights = mesh.weights();
    const scalarField& w = weights;
    const vectorField& Ui = U_.primitiveField();

    tensorField& g = gradU.primitiveFieldRef();
    g = Zero;

    forAll(own, facei)
    {
        const label o = own[facei], n = nei[facei];
        const vector Uf = w[facei]*(Ui[o] - Ui[n]) + Ui[n];
        const tensor SfUf = Sf[facei]*Uf;
        g[o] += SfUf;
        g[n] -= SfUf;
    }

    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& p = mesh.boundary()[patchi];
        const labelUList& fc = p.faceCells();
        const vectorField& pSf = mesh.Sf().boundaryField()[patchi];
        const fvPatchVectorField& Up = U_.boundaryField()[patchi];

        if (Up.coupled())
        {
            // patch-sized, not cell-sized
            const tmp<vectorField> tUn(Up.patchNeighbourField());
            const vectorField& Un = tUn();
            const scalarField& pw = weights.boundaryField()[patchi];
            forAll(p, facei)
            {
                const vector Uf =
                    pw[facei]*Ui[fc[facei]] + (1.0 - pw[facei])*Un[facei];
                g[fc[facei]] += pSf[facei]*Uf;
            }
        }
        else
        {
            forAll(p, facei)
            {
                g[fc[facei]] += pSf[facei]*Up[facei];
            }
        }
    }

    g /= mesh.V().field();

    gradU.correctBoundaryConditions();
    fv::gaussGrad<vector>::correctBoundaryConditions(U_, gradU);

    // sqrt(2)|symm(grad U)|, cell by cell and face by face
    const scalar sqrt2 = sqrt(2.0);
    scalarField& sr = strainRate_.primitiveFieldRef();
    forAll(sr, celli)
    {
        sr[celli] = sqrt2*mag(symm(g[celli]));
    }
    volScalarField::Boundary& srBf = strainRate_.boundaryFieldRef();
    forAll(srBf, patchi)
    {
        const tensorField& gp = gradU.boundaryField()[patchi];
        fvPatchScalarField& srp = srBf[patchi];
        forAll(srp, facei)
        {
            srp[facei] = sqrt2*mag(symm(gp[facei]));
        }
    }

    return strainRate_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::suspensionViscosityModel::suspensionViscosityModel
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    coeffs_(),
    phiFieldName_("alpha.particles"),
    uniformPhi_(),
    nuFluid_(0),
    shearRateMin_(0),
    nuMax_(VGREAT),
    nuRelax_(1),
    writeFields_(false),
    firstUpdate_(true),
    nu_
    (
        IOobject
        (
            name,
            U_.time().timeName(),
            U_.db(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U_.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    ),
    keywords_(),
    strainRate_
    (
        IOobject
        (
            name + ":strainRate",
            U_.time().timeName(),
            U_.db(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        U_.mesh(),
        dimensionedScalar(dimless/dimTime, Zero)
    ),
    gradU_()
{}


void Foam::viscosityModels::suspensionViscosityModel::restoreWrittenNu()
{
    IOobject io
    (
        nu_.name(),
        U_.time().timeName(),
        U_.db(),
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (U_.time().timeIndex() != U_.time().startTimeIndex()
     || !io.typeHeaderOk<volScalarField>(true))
    {
        return;
    }
    const volScalarField written(io, U_.mesh());
    nu_.primitiveFieldRef() = written.primitiveField();
    forAll(nu_.boundaryField(), patchi)
    {
        nu_.boundaryFieldRef()[patchi] == written.boundaryField()[patchi];
    }
    firstUpdate_ = false;
    Info<< "    " << nu_.name() << " from " << io.objectPath()
        << " (a restart: the viscosity the run wrote)" << endl;
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

bool Foam::viscosityModels::suspensionViscosityModel::read
(
    const dictionary& viscosityProperties
)
{
    viscosityModel::read(viscosityProperties);

    const word coeffsName(type() + "Coeffs");
    if (!viscosityProperties.found(coeffsName))
    {
        FatalIOErrorInFunction(viscosityProperties)
            << "Missing sub-dictionary " << coeffsName << " in "
            << viscosityProperties.name() << " for transportModel "
            << type() << exit(FatalIOError);
    }
    coeffs_ = viscosityProperties.subDict(coeffsName);

    keywords_.clear();
    noteKeyword("phiField");
    noteKeyword("writeFields");
    if (coeffs_.found("phi", keyType::LITERAL))
    {
        if (coeffs_.found("phiField", keyType::LITERAL))
        {
            FatalIOErrorInFunction(coeffs_)
                << "Both phi (a uniform solid fraction) and phiField (a"
                << " field) are given in " << coeffs_.name() << nl
                << "    Give exactly one of the two." << nl
                << exit(FatalIOError);
        }
        const scalar phiUniform =
            readCoeff("phi", dimless, 0, 1, false, true);
        if (!uniformPhi_.valid())
        {
            uniformPhi_.reset
            (
                new volScalarField
                (
                    IOobject
                    (
                        nu_.name() + ":phi",
                        U_.time().timeName(),
                        U_.db(),
                        IOobject::NO_READ,
                        IOobject::NO_WRITE
                    ),
                    U_.mesh(),
                    dimensionedScalar(dimless, Zero)
                )
            );
        }
        uniformPhi_.ref() == dimensionedScalar("phi", dimless, phiUniform);
    }
    else
    {
        uniformPhi_.clear();
    }
    phiFieldName_ = coeffs_.getOrDefault<word>("phiField", "alpha.particles");
    if (phiFieldName_ == "phi")
    {
        FatalIOErrorInFunction(coeffs_)
            << "phiField cannot be 'phi': that is the solvers' face flux."
            << " Name the solid fraction e.g. alpha.particles"
            << exit(FatalIOError);
    }

    nuFluid_ = readCoeff("nuFluid", dimViscosity, 0, VGREAT, true, false);
    shearRateMin_ =
        readCoeff("shearRateMin", dimless/dimTime, 0, VGREAT, false, false, 0.0);
    // a cap below the solvent's own viscosity would cap every cell
    nuMax_ =
        readCoeff("nuMax", dimViscosity, nuFluid_, VGREAT, true, false, 1e6*nuFluid_);
    nuRelax_ = readCoeff("nuRelax", dimless, 0, 1, true, false, 1.0);
    writeFields_ = coeffs_.getOrDefault<Switch>("writeFields", false);

    readModelCoeffs();

    // A misspelt optional keyword (phiCC, nuMaxx) would silently leave its
    // default: every entry must be one the model read. Entries of an
    // #include'd file are the dictionary's own and count alike.
    for (const entry& e : coeffs_)
    {
        if (!keywords_.found(e.keyword()))
        {
            string allowed;
            for (const word& k : keywords_.sortedToc())
            {
                allowed += (allowed.empty() ? "" : " ") + k;
            }
            FatalIOErrorInFunction(coeffs_)
                << "Unknown keyword '" << e.keyword() << "' in dictionary "
                << coeffs_.name() << " (line " << e.startLineNumber()
                << "). Allowed for " << type() << ": " << allowed.c_str() << nl
                << exit(FatalIOError);
        }
    }

    return true;
}


// ************************************************************************* //
