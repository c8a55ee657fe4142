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
    Foam::viscosityModels::KriegerDougherty

Description
    Rate-independent suspension viscosity of Krieger & Dougherty (Trans. Soc. Rheol. 3, 1959):
        nu = nuFluid (1 - phi/phiMax)^(-intrinsicViscosity phiMax)

    A phiLaw model: see phiLaw.H for the behaviour at phi >= phiMax and
    suspensionViscosityModel.H for the common keywords.

Usage
    \verbatim
    transportModel  KriegerDougherty;
    KriegerDoughertyCoeffs
    {
        nuFluid     1e-6;   // [m2/s]
    }
    \endverbatim
    \table
        Property           | Description                              | Required | Default
        phiMax             | maximum packing fraction, in (0, 1)      | no | 0.64
        intrinsicViscosity | intrinsic viscosity [eta], > 0           | no | 2.5
    \endtable

SourceFiles
    KriegerDougherty.C

\*---------------------------------------------------------------------------*/

#ifndef KriegerDougherty_H
#define KriegerDougherty_H

#include "phiLaw.H"
#include "ClassicLaws.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

//- The KriegerDougherty law and its parameters, for phiLaw
struct KriegerDoughertyLaw
:
    public phiLawBase<suspension::KriegerDoughertyParams, &suspension::krieger>
{
    static const char* const typeName;

    template<class Getter>
    void read(const Getter& get)
    {
        p = decltype(p)();  // keys left out on a re-read go back to defaults
        p.phiMax = get("phiMax", 0, 1, true, true, p.phiMax);
        p.intrinsicViscosity = get("intrinsicViscosity", 0, VGREAT, true, false, p.intrinsicViscosity);
    }
};

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
