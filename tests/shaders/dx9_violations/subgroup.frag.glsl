#version 450
#extension GL_KHR_shader_subgroup_arithmetic : require
// Violation: a subgroup reduction (OpGroupNonUniformFAdd).
layout(location = 0) in float vDensity;
layout(location = 0) out vec4 outColor;
void main() {
    outColor = vec4(subgroupAdd(vDensity));
}
