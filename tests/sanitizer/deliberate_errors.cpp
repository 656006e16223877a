// The sanitizer build's own canary: each mode makes one error on purpose, and its ctest
// (sanitizer.*_fails_the_run, tests/CMakeLists.txt) passes only when the run failed with that
// sanitizer's report, under the same run-time options as every other test (the suppressions
// of tests/sanitizer/lsan.supp included, which must not hide a leak of volshadow's own).
// Usage: volshadow_sanitizer_canary leak|overflow|undefined

#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace {

// Out of the optimiser's sight, so that the errors below are really made at run time.
volatile int gIndex = 8;
volatile int gLarge = std::numeric_limits<int>::max();
int* volatile gKept = nullptr;

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "leak") {
        gKept = new int[16];
        gKept = nullptr;  // the only pointer to the block is gone: LeakSanitizer at exit
        return 0;
    }
    if (mode == "overflow") {
        // One int past the end, through memset: AddressSanitizer's heap-buffer-overflow (a
        // plain store there is UBSan's object-size report first, and the optimiser may drop
        // it as dead).
        int* block = new int[8];
        std::memset(block, 0, sizeof(int) * size_t(gIndex + 1));
        std::printf("%d\n", block[0]);
        delete[] block;
        return 0;
    }
    if (mode == "undefined") {
        const int sum = gLarge + 1;  // signed overflow: UndefinedBehaviorSanitizer
        std::printf("%d\n", sum);
        return 0;
    }
    std::fprintf(stderr, "usage: %s leak|overflow|undefined\n", argv[0]);
    return 2;
}
