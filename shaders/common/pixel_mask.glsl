// A depth image that marks the pixels a later full-screen fragment pass runs on (the pixel
// masks of engine/passes/minmax, kPixelMaskFormat): the marking pass writes one of these depths
// at every pixel, and the running pass draws its triangle at depth 0 (fullscreen.vert) with
// the test LESS, so only the pixels marked kPixelRuns pass. On lavapipe a depth test that
// fails a whole SIMD batch skips its shader, whereas a branch no lane takes still runs, masked,
// and a discarded lane still runs the loops to their end.
const float kPixelSkipped = 0.0;
const float kPixelRuns = 1.0;
