#pragma once
// The glTF loader as the fuzzer drives it (gltf_loader_fuzz.cpp), for the corpus runner too.

#include <cstddef>
#include <cstdint>
#include <string>

namespace vs::fuzz {

/// Loads `data` with the fuzzer's limits, external URIs resolved inside the corpus folder.
/// Returns true when it loaded, false when it was refused with a vs::Error whose message starts
/// with the input's name (the message goes to `refusal` if given). Aborts on anything else: a
/// scene under another name, a refusal that names no file, any other exception escapes.
bool loadOrRefuse(const uint8_t* data, size_t size, std::string* refusal = nullptr);

}  // namespace vs::fuzz
