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
    Foam::viscosityModels::MorrisBoulay

Description
    Rate-independent suspension viscosity of Morris & Boulay (J. Rheol. 43, 1999), shear viscosity:
        nu = nuFluid (1 + 2.5 phi/(1 - phi/phiMax)
                      + Ks (phi/phiMax)^2/(1 - phi/phiMax)^2)

    A phiLaw model: see phiLaw.H for the behaviour at phi >= phiMax and
    suspensionViscosityModel.H for the common keywords.

Usage
    \verbatim
    transportModel  MorrisBoulay;
    MorrisBoulayCoeffs
    {
        nuFluid     1e-6;   // [m2/s]
    }
    \endverbatim
    \table
        Property           | Description                              | Required | Default
        phiMax             | maximum packing fraction, in (0, 1)      | no | 0.68
        Ks                 | contact contribution, >= 0               | no | 0.1
    \endtable

SourceFiles
    MorrisBoulay.C

\*---------------------------------------------------------------------------*/

#ifndef MorrisBoulay_H
#define MorrisBoulay_H

#include "phiLaw.H"
#include "ClassicLaws.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

//- The MorrisBoulay law and its parameters, for phiLaw
struct MorrisBoulayLaw
:
    public phiLawBase<suspension::MorrisBoulayParams, &suspension::morrisBoulay>
{
    static const char* const typeName;

    template<class Getter>
    void read(const Getter& get)
    {
        p = decltype(p)();  // keys left out on a re-read go back to defaults
        p.phiMax = get("phiMax", 0, 1, true, true, p.phiMax);
        p.Ks = get("Ks", 0, VGREAT, false, false, p.Ks);
    }
};

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
