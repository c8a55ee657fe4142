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
    Foam::fv::plugRelaxation

Description
    Implicit under-relaxation of the momentum equation that does not freeze
    plugs: the pseudo-inertia the relaxation adds is taken with the
    viscosity bounded by nuRelaxMax.

    OpenFOAM's fvMatrix::relax(a) divides the diagonal D by a and adds
    (D/a - D) U_old to the source: a pseudo-time step in each cell of
        dt = a/(1 - a) V/D,   D ~ nu |S|/delta summed over the faces,
    i.e. a local diffusion time delta^2/nu. Where the viscosity is capped
    (a yield-stress suspension's plug, nu = nuMax) that step is nuMax/nu_s
    times shorter than in the sheared layer beside it, and a plug that
    moves as a rigid body under the stress at its edges then takes of order
    (1 - a)/a nuMax/nu_s times more iterations than its surroundings: with
    a = 0.9 the plug of tutorials/channel hardly moves in 5000 iterations.

    After the solver's UEqn.relax() (fvOptions.constrain is called next by
    simpleFoam, pimpleFoam and the other incompressible solvers) this
    option takes back the share of that pseudo-inertia that comes from
    viscosity above nuRelaxMax, face by face:
      - internal and coupled faces: (1 - a)/a (nu_f - min(nu_f, nuRelaxMax))
        |S_f| deltaCoeff_f;
      - other boundary faces, where relax() adds cmptMax|iC|/a and takes
        back cmptMin(iC) (on a wedge iC is large only in the components
        normal to the axis, so the axial velocity gets a pseudo-inertia of
        about nu |S|/delta even at a = 1): that amount times
        (1 - nuRelaxMax/nu_f);
    from the diagonal, and the same times U_old from the source, never
    below the unrelaxed diagonal. A cell then relaxes as if its viscosity
    were at most nuRelaxMax. The steady state is unchanged: the relaxation
    terms vanish when U = U_old.

    nuRelaxMax auto (the default) is 0.2 times the cells' viscosity in
    series, V/sum(V_i/nu_i), each iteration: the viscosity of the sheared
    material, which a plug hardly changes. In 2D and 3D flows the sheared
    cells keep the relaxation SIMPLEC's pressure-velocity coupling needs
    (on the laminar pitzDaily step at phi 0.60 a bound of 0.036 times it
    oscillates at the outlet, 0.18 and 1 converge) while the plug loses
    what froze it. A parallel 1D flow (channel, pipe) has no such coupling
    and converges fastest with the fluid's viscosity (the tutorials give
    nuRelaxMax 1e-6).

    Needs SIMPLEC (consistent yes): with SIMPLE's own coupling the
    pseudo-inertia taken back is what keeps the pressure-velocity iteration
    stable (the plug channel diverged); checked at start-up.

    The face viscosity is the linear interpolate of the field nu, as in the
    laplacian of Gauss linear schemes; deltaCoeff is the mesh's
    nonOrthDeltaCoeffs (corrected and uncorrected snGrad).

Usage
    In constant/fvOptions (or system/fvOptions):
    \verbatim
    plugRelaxation
    {
        type            plugRelaxation;
        libs            ("libplugRelaxation.so");
        // nuRelaxMax   auto;   // or a viscosity [m2/s]
    }
    \endverbatim

    \table
        Property    | Description                               | Required | Default
        nuRelaxMax  | viscosity above which the relaxation's    | no       | auto
                    | pseudo-inertia is bounded [m2/s], or auto |          |
        fields      | the momentum field                        | no       | (U)
        nu          | the kinematic viscosity field             | no       | nu
        active      | switch                                    | no       | true
    \endtable

SourceFiles
    plugRelaxation.C

\*---------------------------------------------------------------------------*/

#ifndef plugRelaxation_H
#define plugRelaxation_H

#include "fvOption.H"
#include "scalarField.H"
#include "fvMatricesFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                       Class plugRelaxation Declaration
\*---------------------------------------------------------------------------*/

class plugRelaxation
:
    public option
{
    // Private Data

        //- Name of the kinematic viscosity field
        word nuName_;

        //- nuRelaxMax auto: the bound follows the flow (seriesViscosity)
        bool autoBound_;

        //- Viscosity above which the pseudo-inertia is bounded [m2/s]
        //- (nuRelaxMax given as a number)
        scalar nuRelaxMax_;

        //- The bound of the current call [m2/s]
        scalar bound_;

        //- auto: the bound as a fraction of seriesViscosity(). Measured on
        //- the laminar backward-facing step of pitzDaily at phi 0.60
        //- (src/plugRelaxation/README.md): 0.036 of it oscillates at the
        //- outlet, 0.18 and 1 converge; parallel 1D flows allow any value
        //- and converge fastest with the fluid's viscosity.
        static constexpr scalar autoFraction_ = 0.2;

        //- Calls that changed the matrix (for the log's first report)
        label nApplied_;


    // Private Member Functions

        //- A FatalIOError naming the keyword unless the field nu exists
        void checkViscosityField() const;

        //- Per cell: sum over internal and coupled faces of
        //- (nu_f - min(nu_f, nuRelaxMax)) |S_f| deltaCoeff_f
        tmp<scalarField> excessDiagonal() const;

        //- Add to taken the share above nuRelaxMax of what relax() added
        //- to the diagonal for the non-coupled boundary faces
        void addExcessBoundary
        (
            const fvMatrix<vector>& eqn,
            const scalar a,
            scalarField& taken
        ) const;

        //- The cells' viscosity in series, V/sum(V_i/nu_i) [m2/s]
        scalar seriesViscosity() const;

        //- Refuse SIMPLE/PIMPLE without consistent (SIMPLEC) where the
        //- fields are relaxed
        void checkCoupling() const;


public:

    //- Runtime type information
    TypeName("plugRelaxation");


    // Constructors

        //- Construct from components
        plugRelaxation
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );

        //- No copy construct
        plugRelaxation(const plugRelaxation&) = delete;

        //- No copy assignment
        void operator=(const plugRelaxation&) = delete;


    //- Destructor
    virtual ~plugRelaxation() = default;


    // Member Functions

        //- Take back the pseudo-inertia above nuRelaxMax
        virtual void constrain(fvMatrix<vector>& eqn, const label fieldi);

        //- Read the dictionary
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
