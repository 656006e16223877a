// tinygltf's file-system and image callbacks. tinygltf 2.7 has no "file size" callback, so the
// sizes and the path rules are settled by the pre-scan (gltf_uris.cpp): these callbacks only
// open files that the pre-scan allowed, with the size it measured. The defaults are replaced
// for safety as well: tinygltf's ExpandFilePath runs wordexp(), and its FindFile falls back to
// the current directory.

#include <fstream>
#include <system_error>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

Context& contextOf(void* user) {
    return *static_cast<Context*>(user);
}

void record(Context& ctx, std::string problem) {
    if (ctx.callbackProblem.empty()) {
        ctx.callbackProblem = std::move(problem);
    }
}

bool fileExists(const std::string& path, void* user) {
    return contextOf(user).allowedFiles.count(fileKey(path)) != 0;
}

std::string expandFilePath(const std::string& path, void*) {
    return path;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
    Context& ctx = contextOf(user);
    const auto allowed = ctx.allowedFiles.find(fileKey(path));
    if (allowed == ctx.allowedFiles.end()) {
        if (err) {
            *err = "not a file this scene may read";
        }
        return false;
    }
    const AllowedFile& file = allowed->second;
    std::error_code ec;
    const uint64_t size = std::filesystem::file_size(path, ec);
    if (ec || size != file.bytes) {
        record(ctx, fmt::format("{}: \"{}\" changed while loading ({} bytes, was {})", file.field,
                                path, ec ? 0 : size, file.bytes));
        if (err) {
            *err = ctx.callbackProblem;
        }
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    out->resize(static_cast<std::size_t>(size));
    in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
    if (!in || static_cast<uint64_t>(in.gcount()) != size) {
        record(ctx, fmt::format("{}: cannot read \"{}\"", file.field, path));
        if (err) {
            *err = ctx.callbackProblem;
        }
        return false;
    }
    return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
    if (err) {
        *err = "the scene loader never writes files";
    }
    return false;
}

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) {
        text.pop_back();
    }
    return text;
}

bool loadImage(tinygltf::Image* image, int imageIndex, std::string* err, std::string* warn,
               int requiredWidth, int requiredHeight, const unsigned char* bytes, int size,
               void* user) {
    Context& ctx = contextOf(user);
    const std::string field = fmt::format("images[{}]", imageIndex);
    auto refuse = [&](std::string problem) {
        record(ctx, field + ": " + problem);
        if (err) {
            *err += ctx.callbackProblem + "\n";
        }
        return false;
    };
    if (bytes == nullptr || size <= 0) {
        return refuse("no image data");
    }
    if (static_cast<uint64_t>(size) > ctx.limits.maxImageBytes) {
        return refuse(
            fmt::format("{} encoded bytes, above the limit of {} "
                        "(LoadLimits::maxImageBytes)",
                        size, ctx.limits.maxImageBytes));
    }
    const auto header = probeImageHeader({bytes, static_cast<std::size_t>(size)});
    if (!header) {
        return refuse("not a PNG or JPEG image (or its header is damaged)");
    }
    const uint32_t side = ctx.limits.maxImageSide;
    if (header->width == 0 || header->height == 0 || header->width > side ||
        header->height > side) {
        return refuse(
            fmt::format("{}x{} pixels; each side must be 1 to {} "
                        "(LoadLimits::maxImageSide)",
                        header->width, header->height, side));
    }
    // tinygltf expands every image to 4 channels of 8 or 16 bits.
    const uint64_t decoded = uint64_t{header->width} * header->height * 4 * header->bytesPerChannel;
    if (decoded > ctx.limits.maxImageBytes - ctx.decodedImageBytes) {
        return refuse(
            fmt::format("decoding {}x{} pixels would bring the decoded images above "
                        "{} bytes (LoadLimits::maxImageBytes)",
                        header->width, header->height, ctx.limits.maxImageBytes));
    }
    ctx.decodedImageBytes += decoded;

    std::string decodeError;
    if (!tinygltf::LoadImageData(image, imageIndex, &decodeError, warn, requiredWidth,
                                 requiredHeight, bytes, size, nullptr)) {
        return refuse("cannot decode: " + trimmed(decodeError));
    }
    if (image->width != static_cast<int>(header->width) ||
        image->height != static_cast<int>(header->height) || image->component != 4 ||
        (image->bits != 8 && image->bits != 16)) {
        return refuse(
            fmt::format("decoded as {}x{} with {} channels of {} bits, which does not "
                        "match its {}x{} header",
                        image->width, image->height, image->component, image->bits, header->width,
                        header->height));
    }
    return true;
}

}  // namespace

void installCallbacks(tinygltf::TinyGLTF& loader, Context& ctx) {
    loader.SetFsCallbacks(
        tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &ctx});
    loader.SetImageLoader(&loadImage, &ctx);
}

}  // namespace vs::scene::gltf
