# cmake -DINPUT=<file> -DOUTPUT=<cpp> -P embed_file.cmake
# Writes the bytes of INPUT as the array behind vs::cli::defaultSceneBytes().
file(READ "${INPUT}" hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
string(REGEX REPLACE "(0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,)" "\\1\n" bytes "${bytes}")
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT} by embed_file.cmake: do not edit.
#include \"default_scene.hpp\"
namespace vs::cli {
namespace {
const unsigned char kBytes[] = {
${bytes}};
}  // namespace
std::span<const std::byte> defaultSceneBytes() {
    return std::as_bytes(std::span<const unsigned char>(kBytes, sizeof(kBytes)));
}
}  // namespace vs::cli
")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
