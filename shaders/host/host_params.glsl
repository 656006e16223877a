// Constants of the passes that turn a host's inputs into volshadow's and write its outputs
// (engine/passes/host_io). Their blocks' fields are defined once for GLSL and C++ in
// host/host_params.glsl.h: HostDepth (host_depth.frag), HostShadow and HostFace
// (host_shadow.frag), HostOutput (host_output_inputs.glsl).
#include "common/fields.glsl"
#include "host/host_params.glsl.h"

const int kHostDepthHardware = 0;
const int kHostDepthEyeDistance = 1;
const int kHostDepthViewDepth = 2;
