#pragma once
// volshadow: volumetric shadows (light shafts) in participating media with the 1D min-max
// mipmap method (Chen, Baran, Durand, Jarosz, I3D 2011), for Vulkan hosts. Start at
// volumetrics.hpp; docs/integration.md is the contract.

#include "volshadow/device.hpp"
#include "volshadow/error.hpp"
#include "volshadow/frame_plan.hpp"
#include "volshadow/inputs.hpp"
#include "volshadow/settings.hpp"
#include "volshadow/types.hpp"
#include "volshadow/version.hpp"
#include "volshadow/volumetrics.hpp"
