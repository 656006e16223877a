# The glTF loader under fuzzing. With clang, volshadow_gltf_fuzz is a libFuzzer binary over the
# loader's own sources, instrumented with AddressSanitizer (tinygltf itself is the system's
# shared library and is not instrumented):
#   volshadow_gltf_fuzz -max_total_time=20 NEW_INPUTS_DIR tests/fuzz/corpus
# In every build, the unit test scene.gltf_fuzz_corpus runs the corpus through the same entry
# point without libFuzzer and checks each file's outcome (corpus_runner.cpp); in the sanitizer
# build (-DVOLSHADOW_SANITIZE) the loader runs under AddressSanitizer and UBSan there too.
set(fuzz_corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")

add_executable(volshadow_gltf_corpus_runner gltf_loader_fuzz.cpp corpus_runner.cpp)
target_link_libraries(volshadow_gltf_corpus_runner PRIVATE volshadow_engine volshadow_warnings)
target_compile_definitions(volshadow_gltf_corpus_runner PRIVATE
  VOLSHADOW_FUZZ_BASE_DIR="${fuzz_corpus}")
add_test(NAME scene.gltf_fuzz_corpus COMMAND volshadow_gltf_corpus_runner "${fuzz_corpus}")
set_tests_properties(scene.gltf_fuzz_corpus PROPERTIES LABELS unit TIMEOUT 120
  ENVIRONMENT "${sanitizer_env}")

if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # Only the loader's sources: the rest of the engine (Vulkan, passes) plays no part.
  file(GLOB fuzz_loader_sources CONFIGURE_DEPENDS
    "${PROJECT_SOURCE_DIR}/engine/scene/gltf_*.cpp"
    "${PROJECT_SOURCE_DIR}/engine/scene/scene_validation.cpp"
    "${PROJECT_SOURCE_DIR}/engine/scene/scene.cpp")
  add_executable(volshadow_gltf_fuzz gltf_loader_fuzz.cpp ${fuzz_loader_sources})
  target_include_directories(volshadow_gltf_fuzz PRIVATE "${PROJECT_SOURCE_DIR}/engine")
  target_compile_options(volshadow_gltf_fuzz PRIVATE -fsanitize=fuzzer,address -g)
  target_link_options(volshadow_gltf_fuzz PRIVATE -fsanitize=fuzzer,address)
  target_compile_definitions(volshadow_gltf_fuzz PRIVATE
    GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS VOLSHADOW_FUZZ_BASE_DIR="${fuzz_corpus}")
  target_link_libraries(volshadow_gltf_fuzz PRIVATE
    TinyGLTF::TinyGLTF fmt::fmt glm::glm volshadow_warnings)
endif()
