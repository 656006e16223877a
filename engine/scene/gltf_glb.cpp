// The .glb container: a 12-byte header, a JSON chunk and an optional BIN chunk. Checked here,
// strictly, because tinygltf 2.7's own checks let a BIN chunk header claim up to 8 bytes past
// the end of the data.

#include <cstring>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr std::size_t kHeaderBytes = 12;
constexpr std::size_t kChunkHeaderBytes = 8;

uint32_t readU32(std::span<const std::byte> bytes, std::size_t offset) {
    // .glb is little-endian, as is every machine volshadow builds for.
    uint32_t value = 0;
    std::memcpy(&value, bytes.data() + offset, sizeof value);
    return value;
}

}  // namespace

bool isGlb(std::span<const std::byte> bytes) {
    return bytes.size() >= 4 && readU32(bytes, 0) == kGlbMagic;
}

GlbChunks splitGlb(const Context& ctx, std::span<const std::byte> bytes) {
    if (bytes.size() < kHeaderBytes + kChunkHeaderBytes) {
        ctx.fail("glb header: truncated ({} bytes; a .glb needs at least {})", bytes.size(),
                 kHeaderBytes + kChunkHeaderBytes);
    }
    const uint32_t version = readU32(bytes, 4);
    if (version != 2) {
        ctx.fail("glb header: version {} is not supported (only 2)", version);
    }
    const uint32_t length = readU32(bytes, 8);
    if (length != bytes.size()) {
        ctx.fail("glb header: length {} does not match the {} bytes of data (truncated?)", length,
                 bytes.size());
    }

    const uint64_t jsonLength = readU32(bytes, 12);
    const uint32_t jsonType = readU32(bytes, 16);
    if (jsonType != kChunkJson) {
        ctx.fail("glb chunk 0: type 0x{:08x} is not JSON", jsonType);
    }
    const uint64_t jsonStart = kHeaderBytes + kChunkHeaderBytes;
    if (jsonLength == 0 || jsonStart + jsonLength > length) {
        ctx.fail("glb chunk 0 (JSON): length {} does not fit in the {} bytes after its header",
                 jsonLength, length - jsonStart);
    }
    if (jsonLength % 4 != 0) {
        ctx.fail("glb chunk 0 (JSON): length {} is not a multiple of 4", jsonLength);
    }
    GlbChunks chunks;
    chunks.json = bytes.subspan(jsonStart, jsonLength);

    const uint64_t binHeader = jsonStart + jsonLength;
    if (binHeader == length) {
        return chunks;
    }
    if (binHeader + kChunkHeaderBytes > length) {
        ctx.fail("glb chunk 1: truncated header ({} bytes left, needs {})", length - binHeader,
                 kChunkHeaderBytes);
    }
    const uint64_t binLength = readU32(bytes, binHeader);
    const uint32_t binType = readU32(bytes, binHeader + 4);
    if (binType != kChunkBin) {
        ctx.fail("glb chunk 1: type 0x{:08x} is not BIN", binType);
    }
    const uint64_t binStart = binHeader + kChunkHeaderBytes;
    if (binLength == 0 || binLength % 4 != 0 || binStart + binLength > length) {
        ctx.fail(
            "glb chunk 1 (BIN): length {} must be a non-zero multiple of 4 that fits in the {} "
            "bytes after its header",
            binLength, length - binStart);
    }
    chunks.bin = bytes.subspan(binStart, binLength);
    return chunks;
}

}  // namespace vs::scene::gltf
