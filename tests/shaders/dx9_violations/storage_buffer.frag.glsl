#version 450
// Violation: a storage buffer (StorageBuffer storage class), read only here but still storage.
layout(set = 0, binding = 1, std430) readonly buffer Samples { vec4 samples[]; } bSamples;
layout(location = 0) flat in int vIndex;
layout(location = 0) out vec4 outColor;
void main() {
    outColor = bSamples.samples[vIndex];
}
