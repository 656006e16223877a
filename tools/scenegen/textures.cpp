#include "textures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

// The implementation is compiled static into this file only: the stb symbols that
// libtinygltf's own libstb dependency exports cannot clash with it.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace vs::scenegen {
namespace {

using Rgb = std::array<double, 3>;

constexpr Rgb kLead{0.0, 0.0, 0.0};
constexpr Rgb kGold{235, 175, 40};
constexpr Rgb kRuby{205, 25, 45};
constexpr Rgb kCobalt{35, 70, 215};
constexpr Rgb kEmerald{30, 170, 80};
constexpr Rgb kViolet{140, 50, 185};
constexpr Rgb kClear{225, 220, 190};

/// Colour of the rose window at (r, a): r = radius / window radius, a in [0, 2 pi).
Rgb roseColour(double r, double a) {
    constexpr double kLeadHalfWidth = 0.022;  // about 0.7 texel at 64 x 64
    constexpr std::array<double, 4> kRings{0.2, 0.5, 0.78, 0.93};
    if (r >= kRings[3]) {
        return kLead;  // outer frame and everything outside the circle
    }
    for (double ring : kRings) {
        if (std::abs(r - ring) < kLeadHalfWidth) {
            return kLead;
        }
    }
    // Panes per ring; the pane index picks the colour and its borders are lead lines.
    int ring = 0;
    while (ring < 3 && r >= kRings[ring]) {
        ++ring;
    }
    if (ring == 0) {
        return kGold;
    }
    const std::array<int, 4> panes{1, 6, 12, 24};
    const double sector = a / (2.0 * std::numbers::pi) * panes[ring];
    const double frac = sector - std::floor(sector);
    // Lead line width in angle shrinks with radius so that lines look equally thick.
    if (std::min(frac, 1.0 - frac) * 2.0 * std::numbers::pi * r / panes[ring] < kLeadHalfWidth) {
        return kLead;
    }
    const int pane = static_cast<int>(std::floor(sector)) % panes[ring];
    if (ring == 1) {
        return pane % 2 == 0 ? kRuby : kCobalt;
    }
    if (ring == 2) {
        constexpr std::array<Rgb, 4> kCycle{kEmerald, kGold, kCobalt, kViolet};
        return kCycle[pane % 4];
    }
    return pane % 2 == 0 ? kRuby : kClear;
}

uint8_t toByte(double v) {
    return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

/// Small integer hash for deterministic texel noise (no global random state).
uint32_t hash(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

}  // namespace

TextureDesc makeRoseWindow(uint32_t size) {
    TextureDesc t;
    t.name = "rose_window";
    t.width = t.height = size;
    t.rgba.resize(size_t(size) * size * 4);
    constexpr int kSub = 4;  // 4 x 4 supersamples per texel: antialiased lead lines
    const double half = 0.5 * size;
    for (uint32_t y = 0; y < size; ++y) {
        for (uint32_t x = 0; x < size; ++x) {
            Rgb sum{0.0, 0.0, 0.0};
            for (int sy = 0; sy < kSub; ++sy) {
                for (int sx = 0; sx < kSub; ++sx) {
                    const double px = x + (sx + 0.5) / kSub - half;
                    const double py = half - (y + (sy + 0.5) / kSub);  // +v up in the window
                    const double r = std::sqrt(px * px + py * py) / half;
                    double a = std::atan2(py, px);
                    if (a < 0.0) {
                        a += 2.0 * std::numbers::pi;
                    }
                    const Rgb c = roseColour(r, a);
                    for (int i = 0; i < 3; ++i) {
                        sum[i] += c[i];
                    }
                }
            }
            uint8_t* texel = &t.rgba[(size_t(y) * size + x) * 4];
            for (int i = 0; i < 3; ++i) {
                texel[i] = toByte(sum[i] / (kSub * kSub));
            }
            texel[3] = 255;
        }
    }
    return t;
}

TextureDesc makeFloorTiles(uint32_t tilesX, uint32_t tilesY, uint32_t tilePixels) {
    TextureDesc t;
    t.name = "floor_tiles";
    t.width = tilesX * tilePixels;
    t.height = tilesY * tilePixels;
    t.rgba.resize(size_t(t.width) * t.height * 4);
    for (uint32_t y = 0; y < t.height; ++y) {
        for (uint32_t x = 0; x < t.width; ++x) {
            const bool grout = x % tilePixels == 0 || y % tilePixels == 0;
            const uint32_t tile = (y / tilePixels) * tilesX + x / tilePixels;
            const bool dark = ((x / tilePixels) + (y / tilePixels)) % 2 == 1;
            Rgb c = grout ? Rgb{80, 75, 70} : dark ? Rgb{150, 138, 120} : Rgb{200, 190, 170};
            // Each tile a slightly different stone, each texel a little noise.
            const double tileShade = (hash(tile + 1000) % 21) - 10.0;
            const double noise = (hash(y * t.width + x) % 9) - 4.0;
            uint8_t* texel = &t.rgba[(size_t(y) * t.width + x) * 4];
            for (int i = 0; i < 3; ++i) {
                texel[i] = toByte(c[i] + (grout ? 0.0 : tileShade) + noise);
            }
            texel[3] = 255;
        }
    }
    return t;
}

std::vector<uint8_t> encodePng(const TextureDesc& texture) {
    std::vector<uint8_t> png;
    auto append = [](void* context, void* data, int bytes) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        const auto* p = static_cast<const uint8_t*>(data);
        out->insert(out->end(), p, p + bytes);
    };
    const int w = static_cast<int>(texture.width), h = static_cast<int>(texture.height);
    if (stbi_write_png_to_func(append, &png, w, h, 4, texture.rgba.data(), w * 4) == 0) {
        throw std::runtime_error("PNG encoding failed for " + texture.name);
    }
    return png;
}

}  // namespace vs::scenegen
