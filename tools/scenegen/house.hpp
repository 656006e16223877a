#pragma once
// A procedural house (volshadow-scenegen --house OUTDIR): the workload of a real model, as an
// IFC export converted to glTF gives it: 275 nodes, each its own mesh, sharing 21
// materials, 43.5k triangles, a spot light. Not shipped (scenes/ keeps files under 300 KB);
// docs/results.md, "Geometry passes on a real model", measures it.

#include "scene_desc.hpp"

namespace vs::scenegen {

SceneDesc makeHouse();

}  // namespace vs::scenegen
