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
    Foam::viscosityModels::MaronPierce

Description
    Rate-independent suspension viscosity of Maron & Pierce (J. Colloid Sci. 11, 1956), Quemada (Rheol. Acta 16,
    1977):
        nu = nuFluid (1 - phi/phiMax)^-2

    A phiLaw model: see phiLaw.H for the behaviour at phi >= phiMax and
    suspensionViscosityModel.H for the common keywords.

Usage
    \verbatim
    transportModel  MaronPierce;
    MaronPierceCoeffs
    {
        nuFluid     1e-6;   // [m2/s]
    }
    \endverbatim
    \table
        Property           | Description                              | Required | Default
        phiMax             | maximum packing fraction, in (0, 1)      | no | 0.64
    \endtable

SourceFiles
    MaronPierce.C

\*---------------------------------------------------------------------------*/

#ifndef MaronPierce_H
#define MaronPierce_H

#include "phiLaw.H"
#include "ClassicLaws.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

//- The MaronPierce law and its parameters, for phiLaw
struct MaronPierceLaw
:
    public phiLawBase<suspension::MaronPierceParams, &suspension::maronPierce>
{
    static const char* const typeName;

    template<class Getter>
    void read(const Getter& get)
    {
        p = decltype(p)();  // keys left out on a re-read go back to defaults
        p.phiMax = get("phiMax", 0, 1, true, true, p.phiMax);
    }
};

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
