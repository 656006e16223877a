#version 450
// Violation: an input attachment (subpassInput, OpTypeImage Dim SubpassData).
layout(input_attachment_index = 0, set = 0, binding = 5) uniform subpassInput uPrevious;
layout(location = 0) out vec4 outColor;
void main() {
    outColor = subpassLoad(uPrevious);
}
