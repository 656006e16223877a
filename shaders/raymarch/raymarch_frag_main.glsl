#include "raymarch/raymarch.glsl"

layout(location = 0) out vec4 scatter;

void main() { scatter = vec4(marchRay(gl_FragCoord.xy), 1.0); }
