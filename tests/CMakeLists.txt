include(GoogleTest)

# Shaders that only tests use: deliberate DX9-profile violations for the checker's
# negative tests, and small passes that exercise the graph.
file(GLOB_RECURSE test_shader_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl")
volshadow_add_shader_library(volshadow_test_shaders
  ROOT "${CMAKE_CURRENT_SOURCE_DIR}/shaders" REGISTRY testShaders SOURCES ${test_shader_sources})

set(test_support_dir "${CMAKE_CURRENT_SOURCE_DIR}")
# With -DVOLSHADOW_SANITIZE, every test runs with the sanitizers' run-time options: stack
# traces for undefined behaviour, and the suppressions of leaks inside the Vulkan loader,
# lavapipe and the validation layer, which are not built with the sanitizers (sanitizer/).
set(sanitizer_env "")
if(VOLSHADOW_SANITIZE)
  set(sanitizer_env
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1")
endif()
# Helpers shared by the unit and GPU tests (scenes built in code, which form a pass ran in).
file(GLOB support_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp")
add_library(volshadow_test_support STATIC ${support_sources})
target_include_directories(volshadow_test_support PUBLIC "${test_support_dir}")
target_link_libraries(volshadow_test_support PUBLIC volshadow_engine GTest::gtest PRIVATE volshadow_warnings)
target_compile_definitions(volshadow_test_support PRIVATE
  VOLSHADOW_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# CPU-only tests: no Vulkan device is created.
file(GLOB unit_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(volshadow_unit_tests ${unit_sources})
target_link_libraries(volshadow_unit_tests PRIVATE
  volshadow_engine volshadow_test_support volshadow_test_shaders GTest::gtest_main
  volshadow_warnings)
target_include_directories(volshadow_unit_tests PRIVATE "${test_support_dir}")
target_compile_definitions(volshadow_unit_tests PRIVATE
  VOLSHADOW_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# GPU tests: lavapipe, validation layer with synchronization validation, every message fatal.
set(lavapipe_icd "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
set(gpu_env
  "VK_DRIVER_FILES=${lavapipe_icd}"
  "VK_ICD_FILENAMES=${lavapipe_icd}"
  "VOLSHADOW_VALIDATE=1"
  "LVP_POISON_MEMORY=1"
  ${sanitizer_env})
# gtest_discover_tests (CMake 3.25) hands PROPERTIES on as one flat list, so a list value
# ("gpu;image", the environment) falls apart into stray properties: `ctest -L image` found no
# test, and the environment stopped after its first entry. Each discovery instead names its
# tests in a TEST_LIST variable, and a script that ctest runs after the discovered tests
# (appended to TEST_INCLUDE_FILES at the end of this file) sets their properties.
set(discovered_test_properties "${CMAKE_CURRENT_BINARY_DIR}/volshadow_discovered_test_properties.cmake")
file(WRITE "${discovered_test_properties}" "")
function(volshadow_discovered_test_properties list labels timeout environment)
  file(APPEND "${discovered_test_properties}" "if(${list})\n  set_tests_properties(\${${list}} "
    "PROPERTIES LABELS \"${labels}\" ENVIRONMENT \"${environment}\" TIMEOUT ${timeout})\nendif()\n")
endfunction()
function(volshadow_gpu_test_properties list labels timeout)
  volshadow_discovered_test_properties(${list} "${labels}" ${timeout} "${gpu_env}")
endfunction()
# One gtest binary's tests: in the normal build each test case is a ctest of its own
# (gtest_discover_tests); in the sanitizer build the binary runs whole, as SHARDS ctests named
# sanitized.NAME[.I] (gtest's own sharding), because an instrumented process takes about a
# second to start and to bring up a validated Vulkan device, and a few hundred of them would
# not fit CI's time. FILTER is a gtest filter; the timeout is per test case, and per shard
# in the sanitizer build.
function(volshadow_gtests target name list labels timeout environment)
  cmake_parse_arguments(PARSE_ARGV 6 arg "" "FILTER;SHARDS;SHARD_TIMEOUT" "")
  if(NOT arg_FILTER)
    set(arg_FILTER "*")
  endif()
  if(NOT VOLSHADOW_SANITIZE)
    gtest_discover_tests(${target} TEST_FILTER "${arg_FILTER}" TEST_LIST ${list}
      DISCOVERY_TIMEOUT 60)
    volshadow_discovered_test_properties(${list} "${labels}" ${timeout} "${environment}")
    return()
  endif()
  volshadow_keep_vulkan_modules(${target})
  if(NOT arg_SHARDS)
    set(arg_SHARDS 1)
  endif()
  math(EXPR last "${arg_SHARDS} - 1")
  foreach(shard RANGE ${last})
    set(test_name "sanitized.${name}")
    if(arg_SHARDS GREATER 1)
      set(test_name "${test_name}.${shard}")
    endif()
    add_test(NAME ${test_name} COMMAND ${target} "--gtest_filter=${arg_FILTER}")
    set_tests_properties(${test_name} PROPERTIES LABELS "${labels}" TIMEOUT ${arg_SHARD_TIMEOUT}
      ENVIRONMENT "${environment};GTEST_TOTAL_SHARDS=${arg_SHARDS};GTEST_SHARD_INDEX=${shard}")
  endforeach()
endfunction()
volshadow_gtests(volshadow_unit_tests unit volshadow_unit_cases unit 1500 "${sanitizer_env}"
  SHARD_TIMEOUT 1500)
file(GLOB gpu_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp")
list(FILTER gpu_sources EXCLUDE REGEX "gpu_main\\.cpp$")
add_executable(volshadow_gpu_tests ${gpu_sources} "${CMAKE_CURRENT_SOURCE_DIR}/gpu/gpu_main.cpp")
target_link_libraries(volshadow_gpu_tests PRIVATE
  volshadow_engine volshadow_test_support volshadow_host_stand_in volshadow_test_shaders GTest::gtest
  volshadow_warnings)
target_include_directories(volshadow_gpu_tests PRIVATE "${test_support_dir}")
target_compile_definitions(volshadow_gpu_tests PRIVATE
  VOLSHADOW_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VOLSHADOW_HOUSE_SCENE="${VOLSHADOW_HOUSE_SCENE}")
add_dependencies(volshadow_gpu_tests volshadow_house_scene)
volshadow_gtests(volshadow_gpu_tests gpu volshadow_gpu_cases gpu 300 "${gpu_env}"
  SHARDS 2 SHARD_TIMEOUT 1800)

# Image tests: shipped scenes against stored reference images (tests/image/image_test.cpp).
file(GLOB image_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp")
add_executable(volshadow_image_tests ${image_sources} "${CMAKE_CURRENT_SOURCE_DIR}/gpu/gpu_main.cpp")
target_link_libraries(volshadow_image_tests PRIVATE
  volshadow_engine volshadow_test_support GTest::gtest volshadow_warnings)
target_include_directories(volshadow_image_tests PRIVATE "${test_support_dir}")
target_compile_definitions(volshadow_image_tests PRIVATE
  VOLSHADOW_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VOLSHADOW_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
volshadow_gtests(volshadow_image_tests image volshadow_image_cases "gpu;image" 600 "${gpu_env}"
  SHARDS 2 SHARD_TIMEOUT 3600)

# The harness itself must fail a run that produced a validation message: this binary makes
# them on purpose, and each of its ctests passes only when the run failed by exit code with the
# named failure in its output (canary/expect_failure.cmake).
add_executable(volshadow_validation_canary
  "${CMAKE_CURRENT_SOURCE_DIR}/canary/deliberate_error_test.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/gpu/provoke.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/gpu/gpu_main.cpp")
target_link_libraries(volshadow_validation_canary PRIVATE
  volshadow_engine volshadow_test_support GTest::gtest volshadow_warnings)
function(volshadow_canary_test name filter pattern)
  add_test(NAME ${name}
    COMMAND "${CMAKE_COMMAND}"
            "-DCOMMAND=$<TARGET_FILE:volshadow_validation_canary>;--gtest_filter=${filter}"
            "-DPATTERN=${pattern}" -P "${CMAKE_CURRENT_SOURCE_DIR}/canary/expect_failure.cmake")
  set_tests_properties(${name} PROPERTIES LABELS gpu ENVIRONMENT "${gpu_env}" TIMEOUT 120)
endfunction()
volshadow_keep_vulkan_modules(volshadow_validation_canary)
# The fixture reports the hazard as a failure of that very test.
volshadow_canary_test(gpu.validation_message_fails_the_run DeliberateError.SyncHazardFailsTheTest
  "validation message: \\[SYNC-HAZARD-WRITE-AFTER-WRITE\\].*\\[  FAILED  \\] DeliberateError\\.SyncHazardFailsTheTest")
# The test passes; the sampler it never destroyed is reported when the device is destroyed.
volshadow_canary_test(gpu.validation_message_at_teardown_fails_the_run
  DeliberateError.LeakFailsTheRunAtTeardown
  "\\[  PASSED  \\] 1 test.*validation message at teardown: \\[VUID-vkDestroyDevice-device-00378\\].*VkSampler")

add_subdirectory(fuzz)

# The binary as a user meets it: exit codes, messages, no output after a failure.
add_test(NAME cli.volshadow
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh" $<TARGET_FILE:volshadow>
          "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/cli-work")
set_tests_properties(cli.volshadow PROPERTIES LABELS gpu ENVIRONMENT "${gpu_env}" TIMEOUT 900)
volshadow_keep_vulkan_modules(volshadow)

# The sanitizers themselves must fail a run that makes their error, with the suppressions in
# force (sanitizer/deliberate_errors.cpp).
if(VOLSHADOW_SANITIZE)
  add_executable(volshadow_sanitizer_canary "${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/deliberate_errors.cpp")
  target_link_libraries(volshadow_sanitizer_canary PRIVATE volshadow_warnings)
  foreach(error IN ITEMS "leak;ERROR: LeakSanitizer: detected memory leaks"
                         "overflow;ERROR: AddressSanitizer: heap-buffer-overflow"
                         "undefined;runtime error: signed integer overflow")
    list(GET error 0 mode)
    list(GET error 1 pattern)
    add_test(NAME sanitizer.${mode}_fails_the_run
      COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=$<TARGET_FILE:volshadow_sanitizer_canary>;${mode}"
              "-DPATTERN=${pattern}" -P "${CMAKE_CURRENT_SOURCE_DIR}/canary/expect_failure.cmake")
    set_tests_properties(sanitizer.${mode}_fails_the_run PROPERTIES LABELS unit
      ENVIRONMENT "${sanitizer_env}")
  endforeach()
endif()

# What tools/test_sanitized.sh builds for its default selection (-L 'unit|gpu' -LE
# 'image|stability'), so that the sanitizer build compiles no more than it runs.
add_custom_target(volshadow_unit_gpu_test_programs)
add_dependencies(volshadow_unit_gpu_test_programs volshadow_unit_tests volshadow_gpu_tests
  volshadow_validation_canary volshadow volshadow-scenegen volshadow_gltf_corpus_runner)
if(VOLSHADOW_SANITIZE)
  add_dependencies(volshadow_unit_gpu_test_programs volshadow_sanitizer_canary)
endif()

# The sanitizer build leaves out the tests that check no memory of ours: formatting, layering
# and test names, the plotting scripts, the sweep (its binary's code paths are those of
# `volshadow render`, which cli.volshadow runs), the example built as a separate project, and
# the viewer under Xvfb.
if(NOT VOLSHADOW_SANITIZE)
  # Debian's interpreter first: it is the one that sees python3-matplotlib (tools/setup.sh); a
  # python3 earlier on PATH (pyenv, a venv) may lack it.
  find_program(VOLSHADOW_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(VOLSHADOW_PYTHON python3 REQUIRED)
  # The Pareto front and speed-up computation of tools/plots on a synthetic sweep.
  add_test(NAME unit.pareto
    COMMAND "${VOLSHADOW_PYTHON}" "${PROJECT_SOURCE_DIR}/tools/plots/test_pareto.py")
  set_tests_properties(unit.pareto PROPERTIES LABELS unit)
  # volshadow-bench sweep: bad input, its plan, a small real sweep of a bare glTF and its figure.
  add_test(NAME cli.bench_sweep
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_sweep_test.sh" $<TARGET_FILE:volshadow-bench>
            "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/bench-sweep-work" "${VOLSHADOW_PYTHON}")
  set_tests_properties(cli.bench_sweep PROPERTIES LABELS gpu ENVIRONMENT "${gpu_env}" TIMEOUT 300)

  # The example host engine (examples/host_engine) built against volshadow installed to a
  # temporary prefix, run with validation, its images compared with `volshadow render`'s.
  add_test(NAME example.host_engine
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/example/host_engine_test.sh" "${PROJECT_BINARY_DIR}"
            "${PROJECT_SOURCE_DIR}" $<TARGET_FILE:volshadow>
            "${CMAKE_CURRENT_BINARY_DIR}/host-engine-work" "${CMAKE_CXX_COMPILER}")
  set_tests_properties(example.host_engine PROPERTIES
    LABELS example ENVIRONMENT "${gpu_env}" TIMEOUT 600)

  # The viewer under a virtual X server (xvfb-run, Debian's xvfb): a scripted path on two
  # shipped scenes, compared with `volshadow render` (tests/viewer/viewer_test.sh).
  find_program(XVFB_RUN xvfb-run REQUIRED)
  add_test(NAME viewer.xvfb_script
    COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
            bash "${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_test.sh" $<TARGET_FILE:volshadow>
            "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/viewer-work")
  set_tests_properties(viewer.xvfb_script PROPERTIES LABELS "gpu;viewer" ENVIRONMENT "${gpu_env}"
    TIMEOUT 300)
  # The viewer driven by key presses (xdotool through XTEST): tests/viewer/viewer_keys_test.sh.
  add_test(NAME viewer.xvfb_keys
    COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
            bash "${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_keys_test.sh" $<TARGET_FILE:volshadow>
            "${CMAKE_CURRENT_BINARY_DIR}/viewer-keys-work")
  set_tests_properties(viewer.xvfb_keys PROPERTIES LABELS "gpu;viewer" ENVIRONMENT "${gpu_env}"
    TIMEOUT 300)

  # Formatting is checked, not hoped for.
  add_test(NAME lint.clang_format
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/lint/check_format.sh" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(lint.clang_format PROPERTIES LABELS unit)
  # The engine's layers include only downwards (the order is in the script).
  add_test(NAME lint.shader_interface
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/lint/check_shader_interface.sh" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(lint.shader_interface PROPERTIES LABELS unit)

  add_test(NAME lint.layers
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/lint/check_layers.sh" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(lint.layers PROPERTIES LABELS unit)
  # The names ctest prints for parameterised tests show parameters by name, not bytes.
  add_test(NAME lint.readable_test_names
    COMMAND "${CMAKE_COMMAND}"
            "-DBINARIES=$<TARGET_FILE:volshadow_unit_tests>;$<TARGET_FILE:volshadow_gpu_tests>;$<TARGET_FILE:volshadow_image_tests>;$<TARGET_FILE:volshadow_stability_tests>;$<TARGET_FILE:volshadow_validation_canary>"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/lint/readable_test_names.cmake")
  set_tests_properties(lint.readable_test_names PROPERTIES LABELS unit ENVIRONMENT "${sanitizer_env}")
endif()

# Stability suite (issue 5): the hard cases of algorithm.md section 11 on lavapipe with the
# same validated fixture. Label `stability`: the table of cases; `stability-heavy`: the
# continuity sweeps, whose image size VOLSHADOW_SWEEP_SIZE (WxH) raises from the small default.
file(GLOB stability_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/stability/*.cpp")
add_executable(volshadow_stability_tests ${stability_sources}
  "${CMAKE_CURRENT_SOURCE_DIR}/gpu/gpu_main.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/gpu/provoke.cpp")
target_link_libraries(volshadow_stability_tests PRIVATE
  volshadow_engine volshadow_test_support GTest::gtest volshadow_warnings)
target_include_directories(volshadow_stability_tests PRIVATE "${test_support_dir}")
target_compile_definitions(volshadow_stability_tests PRIVATE
  VOLSHADOW_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VOLSHADOW_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
volshadow_gtests(volshadow_stability_tests stability volshadow_stability_cases "gpu;stability" 300
  "${gpu_env}" FILTER "-Sweep*" SHARDS 2 SHARD_TIMEOUT 3600)
volshadow_gtests(volshadow_stability_tests stability_sweeps volshadow_stability_sweeps
  "gpu;stability-heavy" 900 "${gpu_env}" FILTER "Sweep*" SHARD_TIMEOUT 3600)

# After every gtest_discover_tests: the properties of the discovered tests.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${discovered_test_properties}")
