// Checked accessor reads. tinygltf 2.7 parses accessors and buffer views but checks neither
// against the data, so every read goes through here: index, type and component type for the
// use, then byteOffset + (count - 1) * stride + element size against the buffer view, and the
// view against the bytes actually loaded, all without overflow. Elements are copied with
// memcpy, so unaligned data reads correctly rather than faulting.

#include <cmath>
#include <cstring>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

struct Layout {
    const unsigned char* data = nullptr;  // first element
    std::size_t stride = 0;
    std::size_t count = 0;
    int componentType = 0;
    int components = 0;
    bool normalized = false;
    std::string field;  // "accessors[3] (POSITION of meshes[0].primitives[1])"
};

const char* useName(AccessorUse use) {
    switch (use) {
        case AccessorUse::Position:
            return "POSITION";
        case AccessorUse::Normal:
            return "NORMAL";
        case AccessorUse::Texcoord:
            return "TEXCOORD_0";
        case AccessorUse::Indices:
            return "indices";
    }
    return "?";
}

const tinygltf::Accessor& accessorAt(const Context& ctx, int index, std::string_view usage) {
    if (index < 0 || static_cast<std::size_t>(index) >= ctx.model.accessors.size()) {
        ctx.fail("{} = {}: accessor index out of range ({} accessors)", usage, index,
                 ctx.model.accessors.size());
    }
    return ctx.model.accessors[static_cast<std::size_t>(index)];
}

std::size_t componentBytes(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

void checkKind(const Context& ctx, const tinygltf::Accessor& a, AccessorUse use,
               const std::string& field) {
    const int ct = a.componentType;
    bool typeOk = false;
    bool componentOk = false;
    const char* needs = "";
    switch (use) {
        case AccessorUse::Position:
        case AccessorUse::Normal:
            typeOk = a.type == TINYGLTF_TYPE_VEC3;
            componentOk = ct == TINYGLTF_COMPONENT_TYPE_FLOAT;
            needs = "VEC3 of FLOAT (5126)";
            break;
        case AccessorUse::Texcoord:
            typeOk = a.type == TINYGLTF_TYPE_VEC2;
            componentOk = ct == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                          (a.normalized && (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                            ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
            needs = "VEC2 of FLOAT, or of normalized UNSIGNED_BYTE/UNSIGNED_SHORT";
            break;
        case AccessorUse::Indices:
            typeOk = a.type == TINYGLTF_TYPE_SCALAR;
            componentOk = !a.normalized && (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                            ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                                            ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
            needs = "SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT";
            break;
    }
    if (!typeOk || !componentOk) {
        ctx.fail("{}: type {} / componentType {}{} cannot be used as {}; needs {}", field, a.type,
                 ct, a.normalized ? " (normalized)" : "", useName(use), needs);
    }
}

Layout checkedLayout(const Context& ctx, int index, AccessorUse use, std::string_view usage) {
    const tinygltf::Accessor& a = accessorAt(ctx, index, usage);
    Layout layout;
    layout.field = fmt::format("accessors[{}] ({} of {})", index, useName(use), usage);
    if (a.sparse.isSparse) {
        ctx.fail("{}: sparse accessors are not supported", layout.field);
    }
    if (a.bufferView < 0) {
        ctx.fail("{}: bufferView missing; accessors without data are not supported", layout.field);
    }
    const auto& views = ctx.model.bufferViews;
    if (static_cast<std::size_t>(a.bufferView) >= views.size()) {
        ctx.fail("{}: bufferView {} out of range ({} buffer views)", layout.field, a.bufferView,
                 views.size());
    }
    const tinygltf::BufferView& view = views[static_cast<std::size_t>(a.bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= ctx.model.buffers.size()) {
        ctx.fail("bufferViews[{}].buffer = {}: out of range ({} buffers)", a.bufferView,
                 view.buffer, ctx.model.buffers.size());
    }
    const std::size_t loaded = ctx.model.buffers[static_cast<std::size_t>(view.buffer)].data.size();
    if (view.byteOffset > loaded || view.byteLength > loaded - view.byteOffset) {
        ctx.fail(
            "bufferViews[{}]: byteOffset {} + byteLength {} runs past the {} bytes of "
            "buffers[{}]",
            a.bufferView, view.byteOffset, view.byteLength, loaded, view.buffer);
    }
    checkKind(ctx, a, use, layout.field);

    layout.componentType = a.componentType;
    layout.components = use == AccessorUse::Indices ? 1 : use == AccessorUse::Texcoord ? 2 : 3;
    layout.normalized = a.normalized;
    const std::size_t elementBytes =
        componentBytes(a.componentType) * static_cast<std::size_t>(layout.components);
    layout.stride = view.byteStride != 0 ? view.byteStride : elementBytes;
    if (layout.stride < elementBytes) {
        ctx.fail("bufferViews[{}].byteStride = {}: smaller than one element of {} ({} bytes)",
                 a.bufferView, layout.stride, layout.field, elementBytes);
    }
    if (a.count == 0) {
        ctx.fail("accessors[{}].count: must be >= 1", index);
    }
    // Fits iff byteOffset + (count - 1) * stride + elementBytes <= byteLength; evaluated so that
    // no term can overflow, whatever count claims.
    const std::size_t available = view.byteLength;
    const bool fits = a.byteOffset <= available && elementBytes <= available - a.byteOffset &&
                      (a.count - 1) <= (available - a.byteOffset - elementBytes) / layout.stride;
    if (!fits) {
        ctx.fail(
            "accessors[{}].count = {}: byteOffset {} + count x stride {} (element {} bytes) "
            "runs past bufferViews[{}].byteLength {} (used as {} of {})",
            index, a.count, a.byteOffset, layout.stride, elementBytes, a.bufferView, available,
            useName(use), usage);
    }
    layout.count = a.count;
    layout.data = ctx.model.buffers[static_cast<std::size_t>(view.buffer)].data.data() +
                  view.byteOffset + a.byteOffset;
    return layout;
}

template <typename T>
T load(const unsigned char* p) {
    T value;
    std::memcpy(&value, p, sizeof value);
    return value;
}

double component(const Layout& layout, std::size_t element, int c) {
    const unsigned char* p = layout.data + element * layout.stride;
    switch (layout.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return load<float>(p + 4 * static_cast<std::size_t>(c));
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return load<uint8_t>(p + static_cast<std::size_t>(c)) / 255.0;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return load<uint16_t>(p + 2 * static_cast<std::size_t>(c)) / 65535.0;
        default:
            return 0.0;  // checkKind admits no other type for vertex attributes
    }
}

}  // namespace

uint64_t accessorCount(const Context& ctx, int accessor, AccessorUse use, std::string_view usage) {
    return checkedLayout(ctx, accessor, use, usage).count;
}

std::vector<glm::dvec3> readVec3(const Context& ctx, int accessor, AccessorUse use,
                                 std::string_view usage) {
    const Layout layout = checkedLayout(ctx, accessor, use, usage);
    std::vector<glm::dvec3> out(layout.count);
    for (std::size_t i = 0; i < layout.count; ++i) {
        const glm::dvec3 v(component(layout, i, 0), component(layout, i, 1),
                           component(layout, i, 2));
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
            ctx.fail("{}: element {} is not finite (NaN or Inf)", layout.field, i);
        }
        if (use == AccessorUse::Normal && glm::length(v) == 0.0) {
            ctx.fail("{}: element {} has zero length", layout.field, i);
        }
        out[i] = v;
    }
    return out;
}

std::vector<glm::dvec2> readTexcoords(const Context& ctx, int accessor, std::string_view usage) {
    const Layout layout = checkedLayout(ctx, accessor, AccessorUse::Texcoord, usage);
    std::vector<glm::dvec2> out(layout.count);
    for (std::size_t i = 0; i < layout.count; ++i) {
        const glm::dvec2 v(component(layout, i, 0), component(layout, i, 1));
        if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
            ctx.fail("{}: element {} is not finite (NaN or Inf)", layout.field, i);
        }
        out[i] = v;
    }
    return out;
}

std::vector<uint32_t> readIndices(const Context& ctx, int accessor, std::string_view usage) {
    const Layout layout = checkedLayout(ctx, accessor, AccessorUse::Indices, usage);
    std::vector<uint32_t> out(layout.count);
    for (std::size_t i = 0; i < layout.count; ++i) {
        const unsigned char* p = layout.data + i * layout.stride;
        switch (layout.componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                out[i] = load<uint8_t>(p);
                break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
                out[i] = load<uint16_t>(p);
                break;
            default:
                out[i] = load<uint32_t>(p);
                break;
        }
    }
    return out;
}

}  // namespace vs::scene::gltf
