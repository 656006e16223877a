#pragma once
// A CPU-side floating-point image: what the renderer reads back, what tests compare and what
// image_io.hpp writes. Plain data on purpose, so that code can fill `data` directly.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vs {

struct FloatImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<std::string> channels;  ///< channel names, e.g. {"R", "G", "B"}
    std::vector<float> data;            ///< interleaved by pixel, row 0 is the top row

    uint32_t channelCount() const { return static_cast<uint32_t>(channels.size()); }

    /// Position of sample (x, y, c) in `data`; throws vs::Error when it is out of range (or
    /// `data` is too short), because a silent out-of-bounds read in a test hides the bug.
    size_t index(uint32_t x, uint32_t y, uint32_t c) const {
        const size_t i = (static_cast<size_t>(y) * width + x) * channels.size() + c;
        if (x >= width || y >= height || c >= channels.size() || i >= data.size()) {
            failOutOfRange(x, y, c);
        }
        return i;
    }
    float& at(uint32_t x, uint32_t y, uint32_t c) { return data[index(x, y, c)]; }
    float at(uint32_t x, uint32_t y, uint32_t c) const { return data[index(x, y, c)]; }

    /// Index of the channel called `name`, if there is one.
    std::optional<uint32_t> findChannel(std::string_view name) const;

    /// A width x height image with the given channels, every sample set to `fill`.
    static FloatImage make(uint32_t width, uint32_t height, std::vector<std::string> channelNames,
                           float fill = 0.0f);

private:
    [[noreturn]] void failOutOfRange(uint32_t x, uint32_t y, uint32_t c) const;
};

/// Number of samples (not pixels) that are NaN or infinite.
size_t countNonFinite(const FloatImage& image);

/// Throws vs::Error, naming `what`, unless data.size() == width * height * channelCount().
void checkImageShape(const FloatImage& image, std::string_view what);

}  // namespace vs
