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

// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class NuLaw>
void Foam::viscosityModels::suspensionViscosityModel::updateNu
(
    const NuLaw& nuLaw,
    const bool rateDependent
)
{
    const volScalarField& alpha = solidFraction();
    // a law of phi alone needs no gradient: strainRate_ stays as it was
    const volScalarField& sr =
        rateDependent ? updateStrainRate() : strainRate_;

    const bool relax = !firstUpdate_ && nuRelax_ < 1;
    const scalar cap = nuMax_;
    const scalar w = nuRelax_;

    auto blend = [relax, cap, w](scalar nuNew, scalar nuOld)
    {
        nuNew = min(nuNew, cap);
        if (relax && nuOld > 0)
        {
            // log-space relaxation: stays positive across decades
            nuNew = Foam::exp((1 - w)*Foam::log(nuOld) + w*Foam::log(nuNew));
        }
        return nuNew;
    };

    scalarField& nuI = nu_.primitiveFieldRef();
    const scalarField& aI = alpha.primitiveField();
    const scalarField& srI = sr.primitiveField();
    forAll(nuI, celli)
    {
        nuI[celli] = blend
        (
            nuLaw(aI[celli], effectiveShearRate(srI[celli])),
            nuI[celli]
        );
    }

    volScalarField::Boundary& nuBf = nu_.boundaryFieldRef();
    forAll(nuBf, patchi)
    {
        fvPatchScalarField& nup = nuBf[patchi];
        const fvPatchScalarField& ap = alpha.boundaryField()[patchi];
        const fvPatchScalarField& srp = sr.boundaryField()[patchi];
        forAll(nup, facei)
        {
            nup[facei] = blend
            (
                nuLaw(ap[facei], effectiveShearRate(srp[facei])),
                nup[facei]
            );
        }
    }

    firstUpdate_ = false;
}


// ************************************************************************* //
