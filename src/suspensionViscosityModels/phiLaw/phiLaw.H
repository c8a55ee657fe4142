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
    Foam::viscosityModels::phiLaw

Description
    A rate-independent suspension viscosity nu = nuFluid eta_r(phi) from a
    classic relative-viscosity law (src/rheology/ClassicLaws.hpp). The law is
    a template parameter (no virtual call per cell); each model folder
    (KriegerDougherty, MaronPierce, Eilers, MorrisBoulay,
    BoyerGuazzelliPouliquen) supplies it and registers the model.

    At or above the law's maximum packing fraction phiMax the relative
    viscosity diverges. What the model does there is chosen by
    \c aboveMaxPacking: \c error (default) stops with the cell and value;
    \c cap sets nu = nuMax in those cells.

Usage
    \table
        Property        | Description                           | Required | Default
        phiMax          | maximum packing fraction, in (0, 1)   | no       | law's own
        aboveMaxPacking | error or cap                          | no       | error
    \endtable
    plus the law's own keywords and the common keywords of
    suspensionViscosityModel (nuFluid, phiField, nuMax, ...).

SourceFiles
    phiLaw.H

\*---------------------------------------------------------------------------*/

#ifndef phiLaw_H
#define phiLaw_H

#include "suspensionViscosityModel.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

//- What every classic law shares: its parameter struct and the function of
//- ClassicLaws.hpp that evaluates it. A model's law struct derives from this
//- and adds its typeName and read().
template<class Params, double (*RelativeViscosity)(const Params&, double)>
struct phiLawBase
{
    Params p;

    scalar phiMax() const
    {
        return p.phiMax;
    }

    scalar relativeViscosity(const scalar phi) const
    {
        return RelativeViscosity(p, phi);
    }
};


/*---------------------------------------------------------------------------*\
                           Class phiLaw Declaration
\*---------------------------------------------------------------------------*/

template<class Law>
class phiLaw
:
    public suspensionViscosityModel
{
    // Private Data

        //- The law and its parameters
        Law law_;

        //- Cap at nuMax instead of stopping above the maximum packing
        bool capAboveMax_;


    // Private Member Functions

        virtual void readModelCoeffs()
        {
            // Each law reads its own keywords through this reader, which
            // range-checks and reports file, line and keyword
            auto get = [this]
            (
                const char* key, scalar lo, scalar hi, bool loOpen,
                bool hiOpen, scalar deflt
            )
            {
                return readCoeff(key, dimless, lo, hi, loOpen, hiOpen, deflt);
            };
            law_.read(get);

            noteKeyword("aboveMaxPacking");
            const word mode
            (
                coeffs_.getOrDefault<word>("aboveMaxPacking", "error")
            );
            if (mode != "error" && mode != "cap")
            {
                FatalIOErrorInFunction(coeffs_)
                    << "aboveMaxPacking " << mode << " in " << coeffs_.name()
                    << nl << "    Allowed: error (default), cap" << nl
                    << exit(FatalIOError);
            }
            capAboveMax_ = (mode == "cap");

            Info<< type() << ": phiMax " << law_.phiMax()
                << ", nuFluid " << nuFluid_ << " m2/s, above phiMax: "
                << mode << endl;
        }

        virtual void calcNu()
        {
            const volScalarField& alpha = solidFraction();
            if (capAboveMax_)
            {
                checkSolidFraction(alpha, 1, "solid fractions are below 1");
            }
            else
            {
                checkSolidFraction
                (
                    alpha,
                    law_.phiMax(),
                    "the maximum packing phiMax of " + type()
                  + "; set aboveMaxPacking cap to cap at nuMax instead"
                );
            }

            const scalar nuF = nuFluid_;
            const scalar cap = nuMax_;
            updateNu
            (
                [&](const scalar a, const scalar)
                {
                    const scalar etaR = law_.relativeViscosity(a);
                    return std::isfinite(etaR) ? nuF*etaR : cap;
                },
                false
            );
        }


public:

    //- Runtime type information
    TypeName(Law::typeName);


    // Constructors

        //- Construct from components
        phiLaw
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        )
        :
            suspensionViscosityModel(name, viscosityProperties, U, phi),
            law_(),
            capAboveMax_(false)
        {
            read(viscosityProperties);
            calcNu();
            restoreWrittenNu();
        }


    //- Destructor
    virtual ~phiLaw() = default;


    // Member Functions

        //- The law in use
        const Law& law() const
        {
            return law_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam


//- Define the type name and register a phiLaw model under Law::typeName.
//  Use at global scope.
#define makePhiLawViscosityModel(Model, Law)                                  \
    namespace Foam                                                            \
    {                                                                         \
    namespace viscosityModels                                                 \
    {                                                                         \
        typedef phiLaw<Law> Model;                                            \
    }                                                                         \
    }                                                                         \
    defineTemplateTypeNameAndDebugWithName                                    \
    (                                                                         \
        Foam::viscosityModels::Model,                                         \
        Foam::viscosityModels::Law::typeName,                                 \
        0                                                                     \
    );                                                                        \
    namespace Foam                                                            \
    {                                                                         \
    namespace viscosityModels                                                 \
    {                                                                         \
        addToRunTimeSelectionTable(viscosityModel, Model, dictionary);        \
    }                                                                         \
    }

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
