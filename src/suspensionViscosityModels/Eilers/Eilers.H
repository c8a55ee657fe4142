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
    Foam::viscosityModels::Eilers

Description
    Rate-independent suspension viscosity of Eilers (Kolloid-Z. 97, 1941):
        nu = nuFluid (1 + B phi/(1 - phi/phiMax))^2

    A phiLaw model: see phiLaw.H for the behaviour at phi >= phiMax and
    suspensionViscosityModel.H for the common keywords.

Usage
    \verbatim
    transportModel  Eilers;
    EilersCoeffs
    {
        nuFluid     1e-6;   // [m2/s]
    }
    \endverbatim
    \table
        Property           | Description                              | Required | Default
        phiMax             | maximum packing fraction, in (0, 1)      | no | 0.64
        B                  | Eilers constant, >= 0                    | no | 1.25
    \endtable

SourceFiles
    Eilers.C

\*---------------------------------------------------------------------------*/

#ifndef Eilers_H
#define Eilers_H

#include "phiLaw.H"
#include "ClassicLaws.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

//- The Eilers law and its parameters, for phiLaw
struct EilersLaw
:
    public phiLawBase<suspension::EilersParams, &suspension::eilers>
{
    static const char* const typeName;

    template<class Getter>
    void read(const Getter& get)
    {
        p = decltype(p)();  // keys left out on a re-read go back to defaults
        p.phiMax = get("phiMax", 0, 1, true, true, p.phiMax);
        p.B = get("B", 0, VGREAT, false, false, p.B);
    }
};

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
