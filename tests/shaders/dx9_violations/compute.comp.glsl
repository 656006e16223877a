#version 450
// Violation when checked as a fragment-path shader: a compute entry point. checkFragmentPath
// skips it because compute shaders are the compute path.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) buffer Data { float values[]; } bData;
void main() {
    bData.values[gl_GlobalInvocationID.x] *= 2.0;
}
