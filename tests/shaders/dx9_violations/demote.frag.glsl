#version 450
#extension GL_EXT_demote_to_helper_invocation : require
// Violation: demote-to-helper (OpDemoteToHelperInvocation); SM3 has texkill (discard) only.
layout(location = 0) in vec4 vColor;
layout(location = 0) out vec4 outColor;
void main() {
    if (vColor.a < 0.5) {
        demote;
    }
    outColor = vColor;
}
