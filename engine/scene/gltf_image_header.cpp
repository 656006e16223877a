// Image dimensions from the PNG or JPEG header, read before decoding so that a small file
// claiming a huge image is refused before stb allocates for it. glTF allows only these two
// formats; anything else stb might decode (BMP, GIF, PSD, ...) is refused too.

#include <array>
#include <cstring>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

uint32_t bigEndian32(const unsigned char* p) {
    return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

uint32_t bigEndian16(const unsigned char* p) {
    return (uint32_t{p[0]} << 8) | p[1];
}

std::optional<ImageHeader> probePng(std::span<const unsigned char> bytes) {
    static constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P',  'N',  'G',
                                                                '\r', '\n', 0x1A, '\n'};
    // signature, IHDR length and type, width, height, bit depth
    if (bytes.size() < 25 || std::memcmp(bytes.data(), kSignature.data(), 8) != 0 ||
        std::memcmp(bytes.data() + 12, "IHDR", 4) != 0) {
        return std::nullopt;
    }
    ImageHeader header;
    header.width = bigEndian32(bytes.data() + 16);
    header.height = bigEndian32(bytes.data() + 20);
    header.bytesPerChannel = bytes[24] == 16 ? 2 : 1;
    return header;
}

bool isStartOfFrame(unsigned char marker) {
    // SOF0..SOF15 except DHT (C4), JPG (C8) and DAC (CC).
    return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

std::optional<ImageHeader> probeJpeg(std::span<const unsigned char> bytes) {
    if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) {
        return std::nullopt;
    }
    std::size_t pos = 2;
    while (pos + 1 < bytes.size()) {
        if (bytes[pos] != 0xFF) {
            return std::nullopt;
        }
        std::size_t markerPos = pos + 1;
        while (markerPos < bytes.size() && bytes[markerPos] == 0xFF) {
            ++markerPos;  // fill bytes
        }
        if (markerPos >= bytes.size()) {
            return std::nullopt;
        }
        const unsigned char marker = bytes[markerPos];
        pos = markerPos + 1;
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {
            continue;  // markers without a length
        }
        if (marker == 0xD9 || marker == 0xDA || pos + 2 > bytes.size()) {
            return std::nullopt;  // end of image or start of scan before any frame header
        }
        const uint32_t length = bigEndian16(bytes.data() + pos);
        if (length < 2) {
            return std::nullopt;
        }
        if (isStartOfFrame(marker)) {
            // length, precision, height, width
            if (length < 7 || pos + 7 > bytes.size()) {
                return std::nullopt;
            }
            ImageHeader header;
            header.height = bigEndian16(bytes.data() + pos + 3);
            header.width = bigEndian16(bytes.data() + pos + 5);
            return header;
        }
        pos += length;
    }
    return std::nullopt;
}

}  // namespace

std::optional<ImageHeader> probeImageHeader(std::span<const unsigned char> bytes) {
    if (auto png = probePng(bytes)) {
        return png;
    }
    return probeJpeg(bytes);
}

}  // namespace vs::scene::gltf
