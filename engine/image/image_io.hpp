#pragma once
// Image files: linear float EXR for anything that is measured or compared, tone-mapped 8-bit
// PNG for looking at. OpenImageIO does the encoding but stays out of this header so that the
// rest of the engine does not compile against it.

#include <cstdint>
#include <filesystem>
#include <span>

#include "image/float_image.hpp"
#include "image/tonemap.hpp"

namespace vs {

enum class ImageFormat { Exr, Png };

/// The format named by the extension (".exr" or ".png", any case); otherwise throws vs::Error
/// "<path>: unknown image extension '.xyz' (use .exr or .png)".
ImageFormat imageFormatFor(const std::filesystem::path& path);

struct PngOptions {
    ToneMap toneMap;
};

/// Writes `image` atomically (core/atomic_write.hpp), in the format its extension names.
///  - EXR: every channel, linear float32 (never half), channel names and order kept, ZIP
///    (lossless) compression.
///  - PNG: 8-bit sRGB via toneMapToSrgb8 (tonemap.hpp), no dithering. One channel gives a grey
///    PNG; otherwise the channels named R, G and B give an RGB PNG and any others (alpha
///    included) are left out; anything else is refused.
/// Throws vs::Error naming the path, and leaves no file, when the image holds NaN or infinite
/// samples (with their count), is empty, is inconsistent, or cannot be written.
void writeImage(const std::filesystem::path& path, const FloatImage& image,
                const PngOptions& pngOptions = {});

/// Writes 8-bit sRGB codes (already tone-mapped, e.g. by the GPU tonemap pass), RGB
/// interleaved, row 0 at the top, to a .png atomically. Throws vs::Error naming the path.
void writeSrgb8Png(const std::filesystem::path& path, uint32_t width, uint32_t height,
                   std::span<const uint8_t> rgb);

/// Reads the first subimage of any file OpenImageIO understands as float samples, with the
/// file's channel names. Values are as stored, not converted: a PNG gives its encoded sRGB
/// codes / 255, not linear radiance. EXRs written by writeImage come back with their channel
/// order; for other EXRs the order is OpenImageIO's (R, G, B, A first). Throws vs::Error
/// naming the file on failure.
FloatImage readImage(const std::filesystem::path& path);

}  // namespace vs
