#version 450
// Violation: an atomic counter in a storage buffer (OpAtomicIAdd).
layout(set = 0, binding = 2, std430) buffer Counter { uint fragments; } bCounter;
layout(location = 0) out vec4 outColor;
void main() {
    uint previous = atomicAdd(bCounter.fragments, 1u);
    outColor = vec4(float(previous));
}
