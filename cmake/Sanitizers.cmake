# The sanitizer build (-DVOLSHADOW_SANITIZE=address,undefined; tools/test_sanitized.sh).
#
# The sanitizers apply to every target (engine, tools, tests), compiled and linked alike. An
# error stops the program (no recovery), so undefined behaviour fails a test as a crash would;
# frame pointers keep the reports' stacks whole. tests/sanitizer/ holds the run-time options.
if(NOT VOLSHADOW_SANITIZE)
  function(volshadow_keep_vulkan_modules target)
  endfunction()
  return()
endif()

# -O1 -g1 after the build type's flags: half the compile time of -O2 -g (gcc 12 with ASan and
# UBSan: 9.4 s against 19.3 s of CPU for scene/gltf_json.cpp), which keeps the sanitizer run
# inside CI's time, and line tables are all the reports' stacks need; -O1 is what the
# AddressSanitizer documentation recommends for reasonable speed.
add_compile_options(-fsanitize=${VOLSHADOW_SANITIZE} -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -O1 -g1)
add_link_options(-fsanitize=${VOLSHADOW_SANITIZE})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # gcc 12 with -fsanitize=address warns of a maybe-uninitialized value inside libstdc++'s
  # <regex> (std::__detail::_Compiler), a false positive of the instrumented code; the normal
  # build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
endif()

# A program that runs Vulkan gets tests/sanitizer/keep_modules.cpp, which keeps lavapipe and
# the layers loaded until exit, so that LeakSanitizer's stacks name them and lsan.supp can
# match its entries by library.
function(volshadow_keep_vulkan_modules target)
  target_sources(${target} PRIVATE "${PROJECT_SOURCE_DIR}/tests/sanitizer/keep_modules.cpp")
  target_link_libraries(${target} PRIVATE ${CMAKE_DL_LIBS})
endfunction()
