// The pre-scan of buffers, bufferViews and images, done on our own parse of the JSON before
// tinygltf reads a byte of them. It enforces the URI rules (relative paths inside the scene's
// folder, or base64 data: URIs exactly as tinygltf decodes them), compares every declared
// size with the real one, and applies the caps, so that tinygltf is only ever asked to read
// files we have already sized, and never indexes a buffer out of range (2.7 does not check the
// buffer view of an image).

#include <array>
#include <cctype>
#include <limits>
#include <system_error>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

// The prefixes tinygltf 2.7's IsDataURI/DecodeDataURI accept; any other data: URI would be
// treated as a file name by it, so we refuse it instead.
constexpr std::array<std::string_view, 7> kDataUriPrefixes = {
    "data:application/octet-stream;base64,",
    "data:image/jpeg;base64,",
    "data:image/png;base64,",
    "data:image/bmp;base64,",
    "data:image/gif;base64,",
    "data:text/plain;base64,",
    "data:application/gltf-buffer;base64,",
};

bool hasScheme(std::string_view uri) {
    if (uri.find("://") != std::string_view::npos) {
        return true;
    }
    // RFC 3986: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":"
    if (uri.empty() || !std::isalpha(static_cast<unsigned char>(uri[0]))) {
        return false;
    }
    for (std::size_t i = 1; i < uri.size(); ++i) {
        const auto c = static_cast<unsigned char>(uri[i]);
        if (c == ':') {
            return true;
        }
        if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') {
            return false;
        }
    }
    return false;
}

/// What is wrong with an external (non-data) URI, checked on both the raw and the decoded
/// text because tinygltf URL-decodes before it opens the file ("%2e%2e" is "..").
Problem externalUriProblem(std::string_view raw, std::string_view decoded) {
    if (decoded.empty()) {
        return std::string("is empty");
    }
    if (decoded.find('\0') != std::string_view::npos) {
        return std::string("contains a NUL character");
    }
    if (hasScheme(raw) || hasScheme(decoded)) {
        return std::string(
            "has a URI scheme; only file names relative to the glTF file and base64 data: URIs "
            "are allowed");
    }
    if (raw.front() == '/' || raw.front() == '\\' || decoded.front() == '/' ||
        decoded.front() == '\\') {
        return std::string("is an absolute path; only paths relative to the glTF file are allowed");
    }
    if (raw.find("..") != std::string_view::npos || decoded.find("..") != std::string_view::npos) {
        return std::string("contains \"..\"; files must stay inside the glTF file's folder");
    }
    return std::nullopt;
}

struct ResolvedUri {
    bool dataUri = false;
    uint64_t bytes = 0;  ///< decoded data-URI bytes, or the file's size
    std::string key;     ///< Context::allowedFiles key, for files
};

/// Applies the URI rules and measures what the URI holds, without reading a file.
ResolvedUri resolveUri(const Context& ctx, const Json& uriValue, std::string_view field) {
    if (!uriValue.is_string()) {
        ctx.fail("{}: must be a string", field);
    }
    const std::string& raw = uriValue.get_ref<const std::string&>();
    if (raw.rfind("data:", 0) == 0) {
        const auto offset = dataUriPayloadOffset(raw);
        if (!offset) {
            ctx.fail(
                "{}: unsupported data: URI (only base64 data: URIs of type "
                "application/octet-stream, application/gltf-buffer, image/png or image/jpeg)",
                field);
        }
        const uint64_t bytes = base64DecodedBytes(std::string_view(raw).substr(*offset));
        if (bytes == 0) {
            ctx.fail("{}: the data: URI holds no data", field);
        }
        return ResolvedUri{true, bytes, {}};
    }

    const std::string decoded = urlDecode(raw);
    if (auto problem = externalUriProblem(raw, decoded)) {
        ctx.fail("{} = {}: {}", field, quoteForMessage(raw), *problem);
    }
    if (ctx.baseDir.empty()) {
        ctx.fail(
            "{} = {}: external files cannot be resolved: the scene was loaded from memory "
            "without a base directory",
            field, quoteForMessage(raw));
    }
    const std::filesystem::path path = ctx.baseDir / decoded;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        ctx.fail("{} = {}: file not found in {}", field, quoteForMessage(raw),
                 ctx.baseDir.string());
    }
    const uint64_t bytes = std::filesystem::file_size(path, ec);
    if (ec) {
        ctx.fail("{} = {}: cannot read its size: {}", field, quoteForMessage(raw), ec.message());
    }
    return ResolvedUri{false, bytes, fileKey(path)};
}

const Json* arrayMember(const Context& ctx, std::string_view key) {
    const Json* array = member(ctx.json, key);
    if (array && !array->is_array()) {
        ctx.fail("{}: must be an array", key);
    }
    return array;
}

std::vector<uint64_t> scanBuffers(Context& ctx, bool glb, std::optional<uint64_t> glbBinBytes) {
    std::vector<uint64_t> lengths;
    const Json* buffers = arrayMember(ctx, "buffers");
    if (!buffers) {
        return lengths;
    }
    uint64_t total = 0;
    for (std::size_t i = 0; i < buffers->size(); ++i) {
        const std::string field = fmt::format("buffers[{}]", i);
        const Json& buffer = object(ctx, (*buffers)[i], field);
        const Json* lengthValue = member(buffer, "byteLength");
        if (!lengthValue) {
            ctx.fail("{}.byteLength: missing", field);
        }
        const uint64_t length = index(ctx, *lengthValue, field + ".byteLength");
        if (length == 0) {
            ctx.fail("{}.byteLength: must be >= 1", field);
        }
        if (length > ctx.limits.maxBufferBytes - total) {
            ctx.fail(
                "{}.byteLength = {}: the buffers would exceed the limit of {} bytes "
                "(LoadLimits::maxBufferBytes)",
                field, length, ctx.limits.maxBufferBytes);
        }
        total += length;
        lengths.push_back(length);

        const Json* uri = member(buffer, "uri");
        if (!uri) {
            if (!glb || i != 0) {
                ctx.fail("{}.uri: missing (only the first buffer of a .glb may omit it)", field);
            }
            if (!glbBinBytes) {
                ctx.fail("{}: has no uri, and the .glb has no BIN chunk", field);
            }
            if (length > *glbBinBytes) {
                ctx.fail(
                    "{}.byteLength = {}: the .glb's BIN chunk holds only {} bytes "
                    "(truncated buffer)",
                    field, length, *glbBinBytes);
            }
            continue;
        }
        const ResolvedUri resolved = resolveUri(ctx, *uri, field + ".uri");
        if (resolved.bytes != length) {
            ctx.fail("{}.byteLength = {}: {} holds {} bytes (truncated or mismatched buffer)",
                     field, length,
                     resolved.dataUri ? std::string("its data: URI")
                                      : quoteForMessage(uri->get_ref<const std::string&>()),
                     resolved.bytes);
        }
        if (!resolved.dataUri) {
            ctx.allowedFiles[resolved.key] = AllowedFile{resolved.bytes, field + ".uri"};
        }
    }
    return lengths;
}

std::vector<uint64_t> scanBufferViews(const Context& ctx, const std::vector<uint64_t>& buffers) {
    std::vector<uint64_t> lengths;
    const Json* views = arrayMember(ctx, "bufferViews");
    if (!views) {
        return lengths;
    }
    for (std::size_t i = 0; i < views->size(); ++i) {
        const std::string field = fmt::format("bufferViews[{}]", i);
        const Json& view = object(ctx, (*views)[i], field);
        const Json* bufferValue = member(view, "buffer");
        if (!bufferValue) {
            ctx.fail("{}.buffer: missing", field);
        }
        const uint64_t buffer = index(ctx, *bufferValue, field + ".buffer");
        if (buffer >= buffers.size()) {
            ctx.fail("{}.buffer = {}: out of range ({} buffers)", field, buffer, buffers.size());
        }
        const Json* offsetValue = member(view, "byteOffset");
        const uint64_t offset = offsetValue ? index(ctx, *offsetValue, field + ".byteOffset") : 0;
        const Json* lengthValue = member(view, "byteLength");
        if (!lengthValue) {
            ctx.fail("{}.byteLength: missing", field);
        }
        const uint64_t length = index(ctx, *lengthValue, field + ".byteLength");
        if (length == 0) {
            ctx.fail("{}.byteLength: must be >= 1", field);
        }
        if (offset > buffers[buffer] || length > buffers[buffer] - offset) {
            ctx.fail(
                "{}: byteOffset {} + byteLength {} runs past the end of buffers[{}] "
                "(byteLength {})",
                field, offset, length, buffer, buffers[buffer]);
        }
        if (const Json* strideValue = member(view, "byteStride")) {
            const uint64_t stride = index(ctx, *strideValue, field + ".byteStride");
            if (stride < 4 || stride > 252 || stride % 4 != 0) {
                ctx.fail("{}.byteStride = {}: must be a multiple of 4 from 4 to 252", field,
                         stride);
            }
        }
        lengths.push_back(length);
    }
    return lengths;
}

void scanImages(Context& ctx, const std::vector<uint64_t>& views) {
    const Json* images = arrayMember(ctx, "images");
    if (!images) {
        return;
    }
    const uint64_t cap = ctx.limits.maxImageBytes;
    for (std::size_t i = 0; i < images->size(); ++i) {
        const std::string field = fmt::format("images[{}]", i);
        const Json& image = object(ctx, (*images)[i], field);
        const Json* uri = member(image, "uri");
        const Json* viewValue = member(image, "bufferView");
        if ((uri != nullptr) == (viewValue != nullptr)) {
            ctx.fail("{}: needs exactly one of uri and bufferView", field);
        }
        uint64_t bytes = 0;
        if (viewValue) {
            const uint64_t view = index(ctx, *viewValue, field + ".bufferView");
            if (view >= views.size()) {
                ctx.fail("{}.bufferView = {}: out of range ({} buffer views)", field, view,
                         views.size());
            }
            bytes = views[view];
        } else {
            const ResolvedUri resolved = resolveUri(ctx, *uri, field + ".uri");
            bytes = resolved.bytes;
            if (!resolved.dataUri) {
                ctx.allowedFiles[resolved.key] = AllowedFile{resolved.bytes, field + ".uri"};
            }
        }
        if (bytes > cap) {
            ctx.fail("{}: {} encoded bytes, above the limit of {} (LoadLimits::maxImageBytes)",
                     field, bytes, cap);
        }
    }
}

}  // namespace

std::string fileKey(const std::filesystem::path& path) {
    return path.lexically_normal().string();
}

std::string urlDecode(std::string_view uri) {
    // Mirrors tinygltf 2.7's dlib::urldecode, including its treatment of '+' and of a bad
    // hex digit (read as 0), so that we check the name it will actually open.
    auto hex = [](char c) -> unsigned {
        if (c >= '0' && c <= '9') {
            return static_cast<unsigned>(c - '0');
        }
        if (c >= 'a' && c <= 'f') {
            return static_cast<unsigned>(c - 'a' + 10);
        }
        if (c >= 'A' && c <= 'F') {
            return static_cast<unsigned>(c - 'A' + 10);
        }
        return 0;
    };
    std::string out;
    out.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            out += ' ';
        } else if (uri[i] == '%' && uri.size() > i + 2) {
            out += static_cast<char>((hex(uri[i + 1]) << 4) | hex(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

std::optional<std::size_t> dataUriPayloadOffset(std::string_view uri) {
    for (std::string_view prefix : kDataUriPrefixes) {
        if (uri.substr(0, prefix.size()) == prefix) {
            return prefix.size();
        }
    }
    return std::nullopt;
}

uint64_t base64DecodedBytes(std::string_view payload) {
    // tinygltf's decoder stops at the first '=' or non-base64 character.
    uint64_t chars = 0;
    for (char c : payload) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '=' || !(std::isalnum(u) || c == '+' || c == '/')) {
            break;
        }
        ++chars;
    }
    const uint64_t tail = chars % 4;
    return chars / 4 * 3 + (tail > 1 ? tail - 1 : 0);
}

void scanResources(Context& ctx, bool glb, std::optional<uint64_t> glbBinBytes) {
    const std::vector<uint64_t> buffers = scanBuffers(ctx, glb, glbBinBytes);
    const std::vector<uint64_t> views = scanBufferViews(ctx, buffers);
    scanImages(ctx, views);
}

}  // namespace vs::scene::gltf
