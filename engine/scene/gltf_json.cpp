// Strict JSON parsing and typed access to it. The document is first streamed through a SAX
// handler that tracks where it is, so that a syntax error or a number overflow ("1e400", the
// only way to write Inf in JSON) is reported at its JSON path, and so that depth and size are
// capped before any tree is built: tinygltf converts extensions recursively and would overflow
// the stack on a deeply nested file.

#include <cmath>
#include <limits>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

constexpr std::size_t kMaxDepth = 64;

class PathTracker : public nlohmann::json_sax<Json> {
public:
    explicit PathTracker(uint64_t maxValues) : maxValues_(maxValues) {}

    bool null() override { return scalar(); }
    bool boolean(bool) override { return scalar(); }
    bool number_integer(number_integer_t) override { return scalar(); }
    bool number_unsigned(number_unsigned_t) override { return scalar(); }
    bool number_float(number_float_t, const string_t&) override { return scalar(); }
    bool string(string_t&) override { return scalar(); }
    bool binary(binary_t&) override { return scalar(); }
    bool start_object(std::size_t) override { return open(false); }
    bool key(string_t& name) override {
        frames_.back().key = name;
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&,
                     const nlohmann::detail::exception& ex) override {
        problem_ = stripExceptionId(ex.what());
        return false;
    }

    const std::string& problem() const { return problem_; }
    bool limitHit() const { return limitHit_; }

    std::string path() const {
        std::string out;
        for (const Frame& f : frames_) {
            if (f.array) {
                out += fmt::format("[{}]", f.next);
            } else if (!f.key.empty()) {
                out += out.empty() ? f.key : "." + f.key;
            }
        }
        return out.empty() ? std::string("(document root)") : out;
    }

private:
    struct Frame {
        bool array = false;
        std::size_t next = 0;  // index of the element being parsed, for arrays
        std::string key;       // member being parsed, for objects
    };

    static std::string stripExceptionId(std::string_view what) {
        // "[json.exception.parse_error.101] parse error at ..." -> "parse error at ..."
        if (!what.empty() && what.front() == '[') {
            const auto end = what.find("] ");
            if (end != std::string_view::npos) {
                what.remove_prefix(end + 2);
            }
        }
        return std::string(what);
    }

    bool count() {
        if (++values_ > maxValues_) {
            problem_ =
                fmt::format("more than {} JSON values, above the limit (LoadLimits::maxJsonValues)",
                            maxValues_);
            limitHit_ = true;
            return false;
        }
        return true;
    }

    void elementDone() {
        if (!frames_.empty() && frames_.back().array) {
            ++frames_.back().next;
        }
    }

    bool scalar() {
        if (!count()) {
            return false;
        }
        elementDone();
        return true;
    }

    bool open(bool array) {
        if (!count()) {
            return false;
        }
        if (frames_.size() >= kMaxDepth) {
            problem_ = fmt::format("nesting deeper than {} levels", kMaxDepth);
            limitHit_ = true;
            return false;
        }
        frames_.push_back(Frame{array, 0, {}});
        return true;
    }

    bool close() {
        frames_.pop_back();
        elementDone();
        return true;
    }

    uint64_t maxValues_;
    uint64_t values_ = 0;
    std::vector<Frame> frames_;
    std::string problem_;
    bool limitHit_ = false;
};

}  // namespace

Json parseJson(const Context& ctx, std::span<const std::byte> text) {
    const auto* first = reinterpret_cast<const char*>(text.data());
    const auto* last = first + text.size();
    PathTracker tracker(ctx.limits.maxJsonValues);
    if (!Json::sax_parse(first, last, &tracker)) {
        ctx.fail("{} at {}: {}", tracker.limitHit() ? "JSON" : "malformed JSON", tracker.path(),
                 tracker.problem().empty() ? std::string("parse failed") : tracker.problem());
    }
    // The SAX pass accepted exactly this text, so the tree parse cannot fail on syntax.
    Json doc = Json::parse(first, last);
    if (!doc.is_object()) {
        ctx.fail("the document root must be a JSON object");
    }
    return doc;
}

std::string quoteForMessage(std::string_view text) {
    constexpr std::size_t kMaxShown = 120;
    std::string out = "\"";
    for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7F || c == '"' || c == '\\') {
            out += fmt::format("\\x{:02x}", c);
        } else {
            out += static_cast<char>(c);
        }
    }
    out += text.size() > kMaxShown ? "\"..." : "\"";
    return out;
}

const Json* member(const Json& obj, std::string_view key) {
    if (!obj.is_object()) {
        return nullptr;
    }
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

double number(const Context& ctx, const Json& value, std::string_view field) {
    if (!value.is_number()) {
        ctx.fail("{}: must be a number (found {})", field, value.type_name());
    }
    const double v = value.get<double>();
    if (!std::isfinite(v)) {
        ctx.fail("{}: must be finite", field);
    }
    return v;
}

uint64_t index(const Context& ctx, const Json& value, std::string_view field) {
    if (!value.is_number_unsigned()) {
        ctx.fail("{}: must be a non-negative integer (found {})", field,
                 value.is_number() ? value.dump() : std::string(value.type_name()));
    }
    return value.get<uint64_t>();
}

glm::dvec3 vec3(const Context& ctx, const Json& value, std::string_view field) {
    if (!value.is_array() || value.size() != 3) {
        ctx.fail("{}: must be an array of 3 numbers", field);
    }
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) {
        v[i] = number(ctx, value[static_cast<std::size_t>(i)], fmt::format("{}[{}]", field, i));
    }
    return v;
}

const Json& object(const Context& ctx, const Json& value, std::string_view field) {
    if (!value.is_object()) {
        ctx.fail("{}: must be a JSON object (found {})", field, value.type_name());
    }
    return value;
}

}  // namespace vs::scene::gltf
