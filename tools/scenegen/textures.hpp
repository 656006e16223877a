#pragma once
// Procedural textures for the scenes, and their PNG encoding.

#include <cstdint>
#include <vector>

#include "scene_desc.hpp"

namespace vs::scenegen {

/// A round stained-glass rose window filling the square (black outside the circle, black
/// lead lines between the panes): a projector texture whose colours and hard edges are easy
/// to recognise in the beam.
TextureDesc makeRoseWindow(uint32_t size);

/// A whole floor of stone tiles, tilesX x tilesY of them, tilePixels texels each, with darker
/// grout. The floor maps it once (uv in [0, 1]) rather than repeating a small tile: volshadow's
/// renderer samples every texture with clamp-to-edge whatever the glTF sampler says.
TextureDesc makeFloorTiles(uint32_t tilesX, uint32_t tilesY, uint32_t tilePixels);

/// PNG bytes of the texture (stb_image_write, deterministic for a given stb version).
std::vector<uint8_t> encodePng(const TextureDesc& texture);

}  // namespace vs::scenegen
