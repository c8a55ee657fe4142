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
    Foam::viscosityModels::suspensionViscosityModel

Description
    Abstract base of the suspension viscosity models: what they share.

    - The solid fraction: uniform (keyword \c phi, e.g. phi 0.6;) or a field.
      Exactly one of \c phi and \c phiField may be given.
    - The solid volume fraction field (keyword \c phiField, default
      \c alpha.particles; the face flux of the solvers is called \c phi, so the
      solid fraction cannot be). It is looked up in the mesh's registry; if no
      solver or function object registered it, it is read from the time
      directory and registered, so that e.g. a \c scalarTransport function
      object can transport it.
    - Range checks of the solid fraction at every update: values must lie in
      [0, 1) (and below the model's maximum packing where it has one).
    - Regularisation of the strain rate and a cap on the viscosity:
          gammaDotEff = sqrt(gammaDot^2 + shearRateMin^2),
          nu = min(nuLaw(phi, gammaDotEff), nuMax),
      and an optional under-relaxation of successive viscosity updates, done
      in log space so that it stays positive across orders of magnitude:
          nu = nuOld^(1 - nuRelax) nuNew^nuRelax.
    - The strain rate is OpenFOAM's own: gammaDot = sqrt(2) |symm(grad U)|.
      It is computed into fields the model owns (the gradient face by face,
      exactly as OpenFOAM's Gauss linear gradient, boundary correction
      included), so that correct() allocates no cell-sized temporary: with
      glibc's default allocator each such temporary can cost fresh page
      faults. With any other gradScheme for grad(U) the solver's own
      fvc::grad is called instead (same result, with its temporaries).

Usage
    Common keywords of every \c <Model>Coeffs dictionary:
    \table
        Property     | Description                                | Required | Default
        nuFluid      | kinematic viscosity of the fluid [m2/s]    | yes      |
        phiField     | name of the solid fraction field           | no       | alpha.particles
        phi          | a uniform solid fraction instead, [0, 1)   | no       |
        shearRateMin | strain-rate regularisation [1/s]           | no       | 0
        nuMax        | cap on the viscosity [m2/s]                | no       | 1e6 nuFluid
        nuRelax      | under-relaxation of nu updates, (0, 1]     | no       | 1
        writeFields  | write the model's extra fields             | no       | false
    \endtable

SourceFiles
    suspensionViscosityModel.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionViscosityModel_H
#define suspensionViscosityModel_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Stop with a FatalIOError at entry e of dict, naming it, its value and the
//  allowed interval (followed by `after`: the unit, the default), unless v
//  lies in [lo, hi] (ends open as said; hi >= VGREAT prints inf). The one
//  range message of the library and of the migration function object.
void checkInRange
(
    const entry& e,
    const dictionary& dict,
    const scalar v,
    const scalar lo,
    const scalar hi,
    const bool loOpen,
    const bool hiOpen,
    const std::string& after
);

namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                  Class suspensionViscosityModel Declaration
\*---------------------------------------------------------------------------*/

class suspensionViscosityModel
:
    public viscosityModel
{
protected:

    // Protected Data

        //- The <Model>Coeffs dictionary
        dictionary coeffs_;

        //- Name of the solid volume fraction field
        word phiFieldName_;

        //- The solid fraction when the case gives a uniform one (keyword
        //- phi instead of phiField): a field the model owns
        autoPtr<volScalarField> uniformPhi_;

        //- Kinematic viscosity of the suspending fluid [m2/s]
        scalar nuFluid_;

        //- Strain-rate regularisation [1/s]
        scalar shearRateMin_;

        //- Cap on the viscosity [m2/s]
        scalar nuMax_;

        //- Under-relaxation factor of the viscosity update
        scalar nuRelax_;

        //- Write the model's extra fields
        bool writeFields_;

        //- True until the first update (no relaxation then)
        bool firstUpdate_;

        //- The viscosity field
        volScalarField nu_;

        //- The keywords of coeffs_ the model reads (readCoeff, noteKeyword)
        mutable wordHashSet keywords_;

        //- The strain rate sqrt(2)|symm(grad U)| of the last update [1/s]
        volScalarField strainRate_;

        //- grad(U) of the last update, on the Gauss linear path [1/s]
        autoPtr<volTensorField> gradU_;


    // Protected Member Functions

        //- Read a scalar entry of coeffs_ that must lie in [lo, hi] (or the
        //- open interval where loOpen/hiOpen); a missing required entry, a
        //- value out of range or a wrong dimension is a FatalIOError that
        //- names the file, line and keyword and says what is allowed.
        scalar readCoeff
        (
            const word& key,
            const dimensionSet& dims,
            const scalar lo,
            const scalar hi,
            const bool loOpen,
            const bool hiOpen,
            const scalar* deflt = nullptr
        ) const;

        //- Same, with a default value
        scalar readCoeff
        (
            const word& key,
            const dimensionSet& dims,
            const scalar lo,
            const scalar hi,
            const bool loOpen,
            const bool hiOpen,
            const scalar deflt
        ) const
        {
            return readCoeff(key, dims, lo, hi, loOpen, hiOpen, &deflt);
        }

        //- Where each coefficient readCoeff read came from: "default", or
        //- empty (from coeffs_) until checkIncludedFiles names the file (the
        //- case's, or the #include'd one that sets it); and its value
        mutable HashTable<string> sources_;
        mutable HashTable<scalar> values_;

        //- A file name relative to the case directory where inside it
        static string relativeToCase(const fileName& f);

        //- The file coeffs_ was read from (empty if none)
        fileName dictionaryFile() const;

        //- The files #include'd in coeffs_'s block of its dictionary file top
        List<fileName> includedFiles(const fileName& top) const;

        //- Refuse a key given twice in an #include'd file of coeffs_, and
        //- name each read coefficient's file (the dictionary's, or the
        //- included one that sets it)
        void checkIncludedFiles() const;

        //- Log each of keys that readCoeff read: its value and source
        void reportSources(const wordList& keys) const;

        //- Count a keyword of coeffs_ as this model's (readCoeff does it
        //- for the keywords it reads); read() refuses any other
        void noteKeyword(const word& key) const
        {
            keywords_.insert(key);
        }

        //- The solid fraction field: looked up, or read and registered
        const volScalarField& solidFraction() const;

        //- Stop with a FatalError naming the field, cell and value unless
        //- every value lies in [0, phiUpper) (phiUpper is 1 or the model's
        //- maximum packing; what names the limit in the message)
        void checkSolidFraction
        (
            const volScalarField& alpha,
            const scalar phiUpper,
            const word& what
        ) const;

        //- True if the case's scheme for grad(U) is exactly Gauss linear
        bool gaussLinearGrad() const;

        //- Compute strainRate_ from U: on the Gauss linear path into owned
        //- fields (no cell-sized allocation), else with fvc::grad.
        //- Identical to viscosityModel::strainRate() either way.
        const volScalarField& updateStrainRate();

        //- Regularised strain rate from the raw one
        inline scalar effectiveShearRate(const scalar sr) const
        {
            return Foam::sqrt(sr*sr + shearRateMin_*shearRateMin_);
        }

        //- Set nu cell by cell and face by face from nuLaw(phi, gammaDotEff),
        //- where nuLaw is any callable (no virtual call per cell); applies
        //- the cap and the relaxation.
        //- rateDependent false: a law of phi alone, which gets the rate
        //- strainRate_ holds (zero) and no gradient is computed.
        template<class NuLaw>
        void updateNu(const NuLaw& nuLaw, const bool rateDependent = true);

        //- After the constructor's calcNu(): where the start time holds the
        //- viscosity this model wrote (a restart), take it, so that the first
        //- iteration or step solves with the viscosity the interrupted run
        //- had (computed before the solid fraction was last moved, e.g. by
        //- suspensionMigration), and relax the next update against it
        void restoreWrittenNu();

        //- Read the model's own coefficients (called by read())
        virtual void readModelCoeffs() = 0;

        //- Compute nu (called by correct())
        virtual void calcNu() = 0;

        //- Create a registered field for writeFields
        tmp<volScalarField> newOutputField
        (
            const word& name,
            const dimensionSet& dims
        ) const;


public:

    //- Runtime type information
    TypeName("suspensionViscosityModel");


    // Constructors

        //- Construct from components
        suspensionViscosityModel
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~suspensionViscosityModel() = default;


    // Member Functions

        //- True if the case gives a uniform solid fraction (keyword phi)
        //- instead of a field
        bool uniformSolidFraction() const
        {
            return uniformPhi_.valid();
        }

        //- Where a coefficient came from: "default" (not given), or the
        //- file that sets it (the case's, or an #include'd one, relative to
        //- the case); empty for a keyword the model does not read
        string coefficientSource(const word& key) const
        {
            const auto iter = sources_.cfind(key);
            return iter.found() ? iter.val() : string();
        }

        //- The strain rate of the last correct() [1/s]
        const volScalarField& lastStrainRate() const
        {
            return strainRate_;
        }

        //- Return the laminar viscosity
        virtual tmp<volScalarField> nu() const
        {
            return nu_;
        }

        //- Return the laminar viscosity for patch
        virtual tmp<scalarField> nu(const label patchi) const
        {
            return nu_.boundaryField()[patchi];
        }

        //- Correct the laminar viscosity
        virtual void correct()
        {
            calcNu();
        }

        //- Read transportProperties dictionary (also at run time)
        virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "suspensionViscosityModelTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
