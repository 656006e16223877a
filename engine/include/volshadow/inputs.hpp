#pragma once
// What a host hands in each frame, in its own conventions: its camera and depth buffer, its
// light with the shadow map it rendered, and the medium. docs/integration.md is the contract.

#include <array>
#include <cstdint>
#include <optional>

#include <vulkan/vulkan_core.h>

#include "volshadow/settings.hpp"
#include "volshadow/types.hpp"

namespace volshadow {

/// The host's camera: the matrices its depth buffer was rasterised with.
struct CameraInput {
    /// World to view: right-handed, the camera looking down its -Z with +Y up (glTF, OpenGL).
    Mat4 view{};
    /// View to Vulkan clip space as rasterised with a positive-height viewport: a symmetric
    /// perspective with depth in [0, 1], standard or reversed, finite or infinite far plane.
    /// A GL-style matrix ([1][1] > 0, image upside down in Vulkan) is accepted and flipped.
    Mat4 projection{};
    float zNear = 0.1f;
    /// Rays that meet no surface are integrated to this distance along the view axis: the
    /// medium's extent. Finite even with an infinite-far projection.
    float zFar = 100.0f;
};

enum class DepthKind {
    HardwareDepth,  ///< the depth buffer: D16, D24 (X8 or S8), D32 (or S8) formats
    EyeDistance,    ///< R32F/R16F: distance from the eye along the pixel's ray; <= 0: no surface
    ViewDepth,      ///< R32F/R16F: distance along the view axis (-z_view); <= 0: no surface
};

struct DepthInput {
    DepthKind kind = DepthKind::HardwareDepth;
    /// HardwareDepth: which end is near. A pixel holding the far end (1 standard, 0 reversed:
    /// the clear value) sees no surface.
    DepthConvention convention = DepthConvention::Standard;
    VkFormat format = VK_FORMAT_D32_SFLOAT;
    uint32_t width = 0;  ///< the image volshadow renders: every output has this size
    uint32_t height = 0;
    /// The layout the host hands the image over in, its writes visible to fragment and compute
    /// shader reads; volshadow leaves it so. DEPTH_STENCIL_READ_ONLY_OPTIMAL,
    /// DEPTH_READ_ONLY_OPTIMAL, SHADER_READ_ONLY_OPTIMAL or GENERAL.
    VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
};

struct LightInput {
    LightType type = LightType::Spot;
    Vec3 position{0, 0, 0};    ///< point and spot
    Vec3 direction{0, 0, -1};  ///< unit: the direction light travels (spot, directional)
    Vec3 up{0, 1, 0};          ///< orients a spot's projector texture
    /// Point/spot: radiant intensity I0 (W/sr per channel). Directional: irradiance E.
    Vec3 intensity{1, 1, 1};
    float innerConeAngle = 0.0f;        ///< spot, radians
    float outerConeAngle = 0.7853982f;  ///< spot, radians, at most 85 degrees
    /// A spot light's projector texture (or VK_NULL_HANDLE): RGBA, sampled linearly, spread
    /// over the square that holds the outer cone, u growing along direction x up and v against
    /// up; in SHADER_READ_ONLY_OPTIMAL and readable by fragment and compute shaders while the
    /// frames that use it run.
    VkImageView projectorTexture = VK_NULL_HANDLE;
};

/// What the texels of the host's shadow map hold.
enum class ShadowMapKind {
    /// Depth as rasterised through viewProjection: a hardware depth format (D16, D24, D32) or
    /// R32F/R16F holding light-space depth in [0, 1], in `convention`.
    Depth,
    /// R32F: the distance from the light to the first surface along the texel's central ray
    /// (directional: along LightInput::direction from the plane at clip depth 0); 1e30 or more
    /// where no surface is seen. What volshadow's own shadow pass writes: a map laid out with
    /// volshadow's matrices is copied exactly, and the depth-to-distance step, whose precision
    /// depends on the near plane, is skipped.
    Distance,
};

/// The light's shadow map as the host rendered it.
struct ShadowMapInput {
    /// false: nothing casts shadows into the volume; no map is bound and none is read.
    bool present = true;
    ShadowMapKind kind = ShadowMapKind::Depth;
    /// Depth: HardwareDepth formats as for DepthInput, or R32F/R16F holding depth in [0, 1].
    /// Distance: R32F.
    VkFormat format = VK_FORMAT_D32_SFLOAT;
    uint32_t size = 0;  ///< side of the square map (of each face of a point light's six)
    DepthConvention convention = DepthConvention::Standard;
    /// World to Vulkan clip space of each layer as rendered (positive-height viewport): one for
    /// a spot (perspective) or directional light (orthographic, looking along
    /// LightInput::direction), six for a point light, layer k rendered with viewProjection[k],
    /// covering every direction together (any orientation of the faces).
    std::array<Mat4, 6> viewProjection{};
    /// As DepthInput::layout.
    VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    /// 0: the map may have changed every frame, and each frame resamples it into volshadow's
    /// layout. Otherwise a number the host changes whenever it re-renders the map: a frame
    /// slot whose copy was made from this version, with the same light and the same fields
    /// above, keeps its copy and skips the resample (FrameReport::shadowMapResampled).
    uint64_t contentVersion = 0;
};

struct MediumInput {
    Vec3 sigmaS{0, 0, 0};  ///< scattering coefficient per unit length, per channel
    Vec3 sigmaA{0, 0, 0};  ///< absorption coefficient
    float g = 0.0f;        ///< Henyey-Greenstein anisotropy, |g| < 1
};

/// A world-space box that holds every surface of the host's scene. Optional: with it, min-max
/// spends most of its columns on the rays' stretch inside the box, where the shadows are, and
/// makes the columns past it MinmaxSettings::outerColumnRatio times wider (window_room: 0.44%
/// -> 0.30% error at the same cost); without it every column is as wide.
struct BoundsInput {
    Vec3 min{0, 0, 0};
    Vec3 max{0, 0, 0};  ///< each component >= min's
};

/// What the passes write for the host.
enum class OutputMode {
    /// An in-scattered radiance image and a transmittance image (exp(-sigma_t d) per channel),
    /// for the host to composite itself: final = surface * transmittance + scatter.
    Images,
    /// The composite into the host's colour target, which already holds the surface radiance:
    /// colour = colour * transmittance + scatter, by blending (the target must be blendable:
    /// not a 32-bit float format, the DX9-class limit).
    CompositeIntoColor,
};

struct OutputDesc {
    OutputMode mode = OutputMode::Images;
    /// Images: the format of both images (RGBA16F or RGBA32F). CompositeIntoColor: the colour
    /// target's format.
    VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT;
    /// Images: the layout the images are left in, written by the colour-attachment stage.
    /// CompositeIntoColor: the target is handed over and left in COLOR_ATTACHMENT_OPTIMAL.
    VkImageLayout finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    /// Images: the scatter image's alpha says how each pixel was computed, for a debug view:
    /// 1 traversed by min-max, 2 the traversal reached minmax.maxIterations and a march
    /// finished it, 0 ray-marched (near the epipole, or Method::Raymarch). false: alpha is 1.
    bool statusInScatterAlpha = false;
};

/// Everything one frame depends on. Only what changed since the frame slot last ran is redone.
struct FrameInputs {
    CameraInput camera;
    DepthInput depth;
    LightInput light;
    ShadowMapInput shadowMap;
    std::optional<MediumInput> medium;       ///< none: nothing scatters, transmittance is 1
    std::optional<BoundsInput> sceneBounds;  ///< none: equal columns (BoundsInput)
    Settings settings;
    OutputDesc output;
};

}  // namespace volshadow
