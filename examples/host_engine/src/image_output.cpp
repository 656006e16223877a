#include "image_output.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "check.hpp"

namespace host {

namespace {

void write(const std::string& path, uint32_t width, uint32_t height, OIIO::TypeDesc type,
           const void* rgb) {
    OIIO::ImageSpec spec(int(width), int(height), 3, type);
    spec.channelnames = {"R", "G", "B"};
    const bool png = path.size() > 4 && path.compare(path.size() - 4, 4, ".png") == 0;
    spec.attribute("oiio:ColorSpace", png ? "sRGB" : "Linear");
    auto out = OIIO::ImageOutput::create(path);
    if (!out || !out->open(path, spec) || !out->write_image(type, rgb) || !out->close()) {
        fail("cannot write " + path + ": " + (out ? out->geterror() : OIIO::geterror()));
    }
}

std::vector<float> rgbOf(const std::vector<float>& rgba) {
    std::vector<float> rgb;
    rgb.reserve(rgba.size() / 4 * 3);
    for (size_t i = 0; i < rgba.size(); i += 4) {
        rgb.insert(rgb.end(), {rgba[i], rgba[i + 1], rgba[i + 2]});
    }
    return rgb;
}

uint8_t srgb(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float encoded = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return uint8_t(std::lround(encoded * 255.0f));
}

}  // namespace

size_t nonFinitePixels(const FramePixels& pixels) {
    size_t count = 0;
    for (const std::vector<float>* image :
         {&pixels.surface, &pixels.scatter, &pixels.transmittance}) {
        count += size_t(
            std::count_if(image->begin(), image->end(), [](float v) { return !std::isfinite(v); }));
    }
    return count;
}

void writeImages(const FramePixels& pixels, const std::string& dir, const std::string& prefix) {
    std::filesystem::create_directories(dir);
    const std::string base = (std::filesystem::path(dir) / prefix).string();
    write(base + "-scatter.exr", pixels.width, pixels.height, OIIO::TypeDesc::FLOAT,
          rgbOf(pixels.scatter).data());
    write(base + "-transmittance.exr", pixels.width, pixels.height, OIIO::TypeDesc::FLOAT,
          rgbOf(pixels.transmittance).data());
    std::vector<uint8_t> composite;
    for (size_t i = 0; i < pixels.scatter.size(); i += 4) {
        for (size_t c = 0; c < 3; ++c) {
            const float radiance =
                pixels.surface[i + c] * pixels.transmittance[i + c] + pixels.scatter[i + c];
            composite.push_back(srgb(radiance));
        }
    }
    write(base + "-composite.png", pixels.width, pixels.height, OIIO::TypeDesc::UINT8,
          composite.data());
}

}  // namespace host
