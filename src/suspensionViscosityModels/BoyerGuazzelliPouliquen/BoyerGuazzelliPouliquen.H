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
    Foam::viscosityModels::BoyerGuazzelliPouliquen

Description
    Rate-independent suspension viscosity of Boyer, Guazzelli & Pouliquen (PRL 107, 2011), mu(J) rheology at fixed
    phi: J = (phiMax/phi - 1)^2, nu = nuFluid mu(J)/J,
        mu(J) = mu1 + (mu2 - mu1)/(1 + J0/J) + J + 2.5 phiMax J^(1/2)

    A phiLaw model: see phiLaw.H for the behaviour at phi >= phiMax and
    suspensionViscosityModel.H for the common keywords.

Usage
    \verbatim
    transportModel  BoyerGuazzelliPouliquen;
    BoyerGuazzelliPouliquenCoeffs
    {
        nuFluid     1e-6;   // [m2/s]
    }
    \endverbatim
    \table
        Property           | Description                              | Required | Default
        phiMax             | jamming fraction, in (0, 1)              | no | 0.585
        mu1                | static friction, >= 0                    | no | 0.32
        mu2                | limiting friction, >= mu1                | no | 0.7
        J0                 | crossover viscous number, > 0            | no | 0.005
    \endtable

SourceFiles
    BoyerGuazzelliPouliquen.C

\*---------------------------------------------------------------------------*/

#ifndef BoyerGuazzelliPouliquen_H
#define BoyerGuazzelliPouliquen_H

#include "phiLaw.H"
#include "ClassicLaws.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

//- The BoyerGuazzelliPouliquen law and its parameters, for phiLaw
struct BoyerGuazzelliPouliquenLaw
:
    public phiLawBase<suspension::BoyerGuazzelliPouliquenParams, &suspension::boyerGuazzelliPouliquen>
{
    static const char* const typeName;

    template<class Getter>
    void read(const Getter& get)
    {
        p = decltype(p)();  // keys left out on a re-read go back to defaults
        p.phiMax = get("phiMax", 0, 1, true, true, p.phiMax);
        p.mu1 = get("mu1", 0, VGREAT, false, false, p.mu1);
        p.mu2 = get("mu2", p.mu1, VGREAT, false, false, p.mu2);
        p.J0 = get("J0", 0, VGREAT, true, false, p.J0);
    }
};

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
