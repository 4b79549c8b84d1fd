// The decimation's rules (Decimation.h) on a step's new triangles, in s.Fresh: the link
// condition per material surface and pair sheet, the node types of the neighbourhood,
// the triangles' shape, and the bounds. Each reads the mesh as it is before the step.
// Plain C++.
#ifndef m3c_DecimationRules_h
#define m3c_DecimationRules_h

#include "Decimation.h"
#include "DecimationMesh.h"
#include "DecimationSteps.h"

namespace m3c
{
namespace decimation
{
// The link condition for every material surface and pair sheet around u and v, each
// sheet with a virtual vertex joined to its boundary (the junction curves), and no
// duplicate triangles. Holds when collapsing edge uv keeps each of them homeomorphic.
bool KeepsTopology(const DecimationMesh& mesh, Id u, const Option& option, Scratch& s);

// Material sets never change, but adjacency does: refuse a step that would turn an
// edge node of the neighbourhood into a corner or back, so junction curves keep their
// ends and corners stay corners.
bool KeepsNodeTypes(const DecimationMesh& mesh, Id u, Id v, Scratch& s);

// Each new triangle faces about as the one it replaces and is no sliver.
bool KeepsShape(const DecimationMesh& mesh, const Scratch& s);

// Every corner of the new triangles strictly inside the settings' bounds.
bool StaysInBounds(const DecimationSettings& settings, const Scratch& s);
}
}

#endif
