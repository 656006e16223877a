// Near the epipole the min-max tables do not hold (1 / sin beta, short spans): these pixels
// are ray-marched (algorithm.md 9) into the scatter image the min-max pass wrote; every
// other pixel is discarded, so its min-max value stays.
#include "raymarch/raymarch.glsl"
#include "minmax/minmax.glsl"

layout(location = 0) out vec4 scatter;

void main() {
    if (!marchedPixel(cameraRay(gl_FragCoord.xy))) {
        discard;
    }
    scatter = vec4(marchEpipolePixel(gl_FragCoord.xy), 0.0);
}
