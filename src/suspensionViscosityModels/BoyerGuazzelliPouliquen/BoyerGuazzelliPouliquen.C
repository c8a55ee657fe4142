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

#include "BoyerGuazzelliPouliquen.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const char* const Foam::viscosityModels::BoyerGuazzelliPouliquenLaw::typeName = "BoyerGuazzelliPouliquen";

makePhiLawViscosityModel(BoyerGuazzelliPouliquen, BoyerGuazzelliPouliquenLaw);

// ************************************************************************* //
