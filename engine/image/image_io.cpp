#include "image/image_io.hpp"

#include <span>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <fmt/ranges.h>

#include "core/atomic_write.hpp"
#include "core/error.hpp"

namespace vs {
namespace fs = std::filesystem;

namespace {

// OpenEXR stores channels sorted by name and OpenImageIO reads them back with R, G, B, A
// first, so the order an image was written in is kept in this header attribute.
constexpr const char* kChannelOrderAttribute = "volshadow:channelOrder";
constexpr char kChannelOrderSeparator = '\n';

// A corrupt or hostile header must not make readImage allocate without bound: 2^31 samples is
// 8 GiB of floats, far above any image this renderer makes.
constexpr uint64_t kMaxReadSamples = uint64_t{1} << 31;

std::string lowerCase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return text;
}

void checkWritable(const fs::path& path, const FloatImage& image) {
    const std::string where = fmt::format("cannot write image '{}'", path.string());
    if (image.width == 0 || image.height == 0 || image.channels.empty()) {
        fail("{}: the image is empty ({}x{}, {} channels)", where, image.width, image.height,
             image.channels.size());
    }
    if (image.width > static_cast<uint32_t>(std::numeric_limits<int>::max()) ||
        image.height > static_cast<uint32_t>(std::numeric_limits<int>::max())) {
        fail("{}: {}x{} is too large for an image file", where, image.width, image.height);
    }
    checkImageShape(image, where);
    const std::set<std::string> unique(image.channels.begin(), image.channels.end());
    if (unique.size() != image.channels.size() || unique.count("") != 0) {
        fail("{}: channel names must be distinct and not empty, got [{}]", where,
             fmt::join(image.channels, ", "));
    }
    if (const size_t bad = countNonFinite(image); bad != 0) {
        fail("{}: the image holds {} NaN or infinite samples (of {})", where, bad,
             image.data.size());
    }
}

/// OpenImageIO reports ImageOutput::create failures globally, open/write failures per object.
void writeWithOiio(const fs::path& target, const fs::path& temporary, const OIIO::ImageSpec& spec,
                   const void* pixels) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(temporary.string());
    if (!out) {
        fail("cannot write image '{}': {}", target.string(), OIIO::geterror());
    }
    if (!out->open(temporary.string(), spec) || !out->write_image(spec.format, pixels) ||
        !out->close()) {
        fail("cannot write image '{}': {}", target.string(), out->geterror());
    }
}

void writeExr(const fs::path& path, const FloatImage& image) {
    OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height),
                         static_cast<int>(image.channelCount()), OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channels;
    spec.attribute("compression", "zip");
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute(
        kChannelOrderAttribute,
        fmt::format("{}", fmt::join(image.channels, std::string(1, kChannelOrderSeparator))));
    writeFileAtomically(path, [&](const fs::path& temporary) {
        writeWithOiio(path, temporary, spec, image.data.data());
    });
}

void writeCodes(const fs::path& path, uint32_t width, uint32_t height,
                const std::vector<std::string>& names, std::span<const uint8_t> codes) {
    OIIO::ImageSpec spec(static_cast<int>(width), static_cast<int>(height),
                         static_cast<int>(names.size()), OIIO::TypeDesc::UINT8);
    spec.channelnames = names;
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("oiio:dither", 0);
    writeFileAtomically(path, [&](const fs::path& temporary) {
        writeWithOiio(path, temporary, spec, codes.data());
    });
}

void writePng(const fs::path& path, const FloatImage& image, const PngOptions& options) {
    const float exposure = options.toneMap.exposure;
    if (!std::isfinite(exposure) || exposure < 0.0f) {
        fail("cannot write image '{}': exposure must be finite and >= 0, got {}", path.string(),
             exposure);
    }
    std::vector<uint32_t> sources;
    std::vector<std::string> names;
    if (image.channelCount() == 1) {
        sources = {0};
        names = {"Y"};
    } else {
        for (const char* name : {"R", "G", "B"}) {
            const std::optional<uint32_t> c = image.findChannel(name);
            if (!c) {
                fail(
                    "cannot write image '{}': PNG output needs one channel or channels named R, "
                    "G and B; the image has [{}]",
                    path.string(), fmt::join(image.channels, ", "));
            }
            sources.push_back(*c);
            names.emplace_back(name);
        }
    }

    // Quantise here rather than hand floats to OpenImageIO, which may dither when it converts
    // float to 8 bits: a flat image must give a flat PNG so that PNGs can be diffed.
    const size_t pixels = static_cast<size_t>(image.width) * image.height;
    const size_t stride = image.channelCount();
    std::vector<uint8_t> codes(pixels * sources.size());
    for (size_t p = 0; p < pixels; ++p) {
        for (size_t s = 0; s < sources.size(); ++s) {
            codes[p * sources.size() + s] =
                toneMapToSrgb8(image.data[p * stride + sources[s]], options.toneMap);
        }
    }

    writeCodes(path, image.width, image.height, names, codes);
}

/// Puts the channels back into the order named by kChannelOrderAttribute, when that attribute
/// is present and still matches the file's channels.
void restoreChannelOrder(FloatImage& image, const std::string& order) {
    if (order.empty()) {
        return;
    }
    std::vector<std::string> wanted;
    for (size_t begin = 0; begin <= order.size();) {
        size_t end = order.find(kChannelOrderSeparator, begin);
        if (end == std::string::npos) {
            end = order.size();
        }
        wanted.push_back(order.substr(begin, end - begin));
        begin = end + 1;
    }
    if (wanted.size() != image.channels.size() || wanted == image.channels) {
        return;
    }
    std::vector<uint32_t> sourceOf;
    for (const std::string& name : wanted) {
        const std::optional<uint32_t> c = image.findChannel(name);
        if (!c || std::find(sourceOf.begin(), sourceOf.end(), *c) != sourceOf.end()) {
            return;  // edited by another tool since: trust the file's channels instead
        }
        sourceOf.push_back(*c);
    }
    const size_t stride = image.channels.size();
    std::vector<float> reordered(image.data.size());
    for (size_t p = 0; p < image.data.size() / stride; ++p) {
        for (size_t c = 0; c < stride; ++c) {
            reordered[p * stride + c] = image.data[p * stride + sourceOf[c]];
        }
    }
    image.data = std::move(reordered);
    image.channels = std::move(wanted);
}

}  // namespace

ImageFormat imageFormatFor(const fs::path& path) {
    const std::string extension = lowerCase(path.extension().string());
    if (extension == ".exr") {
        return ImageFormat::Exr;
    }
    if (extension == ".png") {
        return ImageFormat::Png;
    }
    fail("{}: unknown image extension '{}' (use .exr or .png)", path.string(),
         path.extension().string());
}

void writeImage(const fs::path& path, const FloatImage& image, const PngOptions& pngOptions) {
    const ImageFormat format = imageFormatFor(path);
    checkWritable(path, image);
    switch (format) {
        case ImageFormat::Exr:
            writeExr(path, image);
            return;
        case ImageFormat::Png:
            writePng(path, image, pngOptions);
            return;
    }
}

FloatImage readImage(const fs::path& path) {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path.string());
    if (!in) {
        fail("cannot read image '{}': {}", path.string(), OIIO::geterror());
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.deep || spec.depth > 1) {
        fail("cannot read image '{}': deep and volume images are not supported", path.string());
    }
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
        fail("cannot read image '{}': it is empty ({}x{}, {} channels)", path.string(), spec.width,
             spec.height, spec.nchannels);
    }
    const uint64_t samples = static_cast<uint64_t>(spec.width) *
                             static_cast<uint64_t>(spec.height) *
                             static_cast<uint64_t>(spec.nchannels);
    if (samples > kMaxReadSamples) {
        fail("cannot read image '{}': {}x{} with {} channels is larger than the {} samples allowed",
             path.string(), spec.width, spec.height, spec.nchannels, kMaxReadSamples);
    }

    std::vector<std::string> names = spec.channelnames;
    names.resize(static_cast<size_t>(spec.nchannels));
    FloatImage image = FloatImage::make(static_cast<uint32_t>(spec.width),
                                        static_cast<uint32_t>(spec.height), std::move(names));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.data.data())) {
        fail("cannot read image '{}': {}", path.string(), in->geterror());
    }
    restoreChannelOrder(image, spec.get_string_attribute(kChannelOrderAttribute));
    in->close();
    return image;
}

void writeSrgb8Png(const fs::path& path, uint32_t width, uint32_t height,
                   std::span<const uint8_t> rgb) {
    if (imageFormatFor(path) != ImageFormat::Png) {
        fail("cannot write image '{}': 8-bit sRGB codes can only go to a .png", path.string());
    }
    if (width == 0 || height == 0 || rgb.size() != size_t(width) * height * 3) {
        fail("cannot write image '{}': {} codes for a {}x{} RGB image", path.string(), rgb.size(),
             width, height);
    }
    writeCodes(path, width, height, {"R", "G", "B"}, rgb);
}

}  // namespace vs
