#include "image/float_image.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace vs {

std::optional<uint32_t> FloatImage::findChannel(std::string_view name) const {
    const auto found = std::find(channels.begin(), channels.end(), name);
    if (found == channels.end()) {
        return std::nullopt;
    }
    return static_cast<uint32_t>(found - channels.begin());
}

FloatImage FloatImage::make(uint32_t width, uint32_t height, std::vector<std::string> channelNames,
                            float fill) {
    const size_t pixels = static_cast<size_t>(width) * height;
    if (!channelNames.empty() &&
        pixels > std::numeric_limits<size_t>::max() / sizeof(float) / channelNames.size()) {
        fail("FloatImage::make: {}x{} with {} channels does not fit in memory", width, height,
             channelNames.size());
    }
    FloatImage image;
    image.width = width;
    image.height = height;
    image.data.assign(pixels * channelNames.size(), fill);
    image.channels = std::move(channelNames);
    return image;
}

void FloatImage::failOutOfRange(uint32_t x, uint32_t y, uint32_t c) const {
    fail(
        "FloatImage sample ({}, {}) channel {} is outside the {}x{} image with {} channels "
        "({} samples stored)",
        x, y, c, width, height, channels.size(), data.size());
}

size_t countNonFinite(const FloatImage& image) {
    return static_cast<size_t>(std::count_if(image.data.begin(), image.data.end(),
                                             [](float v) { return !std::isfinite(v); }));
}

void checkImageShape(const FloatImage& image, std::string_view what) {
    const size_t expected = static_cast<size_t>(image.width) * image.height * image.channels.size();
    if (image.data.size() != expected) {
        fail("{}: a {}x{} image with {} channels needs {} samples but holds {}", what, image.width,
             image.height, image.channels.size(), expected, image.data.size());
    }
}

}  // namespace vs
