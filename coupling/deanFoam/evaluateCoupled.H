/*---------------------------------------------------------------------------*\
    DeanDEM: evaluates the coupled patches (cyclic, processor, processorCyclic)
    of a field read from a file, leaving the others as read.

    A processor patch keeps the neighbour's cell values and is not evaluated
    on reading, and decomposePar (v1912, processorVolPatchFieldDecomposer)
    gives a face that was cyclic the value of the cell on its own side: until
    the first evaluation, interpolates and gradients across those faces use
    the wrong neighbour value. The other patches are left alone: a
    fixedFluxPressure patch, for one, must not be evaluated before its
    gradient is set (fatal).
\*---------------------------------------------------------------------------*/
#ifndef DeanDEM_evaluateCoupled_H
#define DeanDEM_evaluateCoupled_H

#include "fvCFD.H"

namespace Foam
{
namespace deanDem
{

template<class Type>
void evaluateCoupled(GeometricField<Type, fvPatchField, volMesh>& f)
{
    auto& bf = f.boundaryFieldRef();
    // Blocking: every send is buffered, so all sends first, then the receives.
    const auto comms = Pstream::commsTypes::blocking;
    forAll(bf, patchi)
    {
        if (bf[patchi].coupled())
        {
            bf[patchi].initEvaluate(comms);
        }
    }
    forAll(bf, patchi)
    {
        if (bf[patchi].coupled())
        {
            bf[patchi].evaluate(comms);
        }
    }
}

} // End namespace deanDem
} // End namespace Foam

#endif
