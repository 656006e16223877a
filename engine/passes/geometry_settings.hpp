#pragma once
// How the geometry passes (shadow map, camera) draw the scene: docs/results.md, "Geometry
// passes on a real model", measured each choice on lavapipe.

namespace vs::passes {

enum class DrawBatching {
    PerMaterial,  ///< one draw per material (scene::batchByMaterial): the default
    PerNode,      ///< one draw per DrawRange of the scene, as loaded: to compare with
};

struct GeometrySettings {
    DrawBatching batching = DrawBatching::PerMaterial;
    /// The camera pass first fills its depth buffer in a depth-only pass ("camera depth"),
    /// then shades each pixel's nearest surface alone (depth test LESS_OR_EQUAL, no depth
    /// write). On by default: 15% off the camera pass and 17% off the frame on the house,
    /// no slower beyond noise on the shipped scenes (docs/results.md).
    bool depthPrepass = true;
};

const char* toString(DrawBatching batching);

}  // namespace vs::passes
