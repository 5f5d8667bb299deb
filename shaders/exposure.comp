#version 460
// Exposure pass: decides the exposure multiplier the tonemap applies.
// Manual: 1 / (1.2 * 2^EV100) (the saturation-based ISO 100 camera of Lagarde &
// de Rousiers 2014). Auto: EV100 from the average log2 luminance of the frame,
// EV100 = log2(L_avg * 100 / 12.5) (reflected-light meter constant K = 12.5).
// One workgroup reads every 4th pixel in each axis: enough for a meter reading.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"

layout(local_size_x = 256) in;
layout(set = 0, binding = EXPOSURE_BINDING_HDR) uniform sampler2D hdr_image;
layout(std430, set = 0, binding = EXPOSURE_BINDING_EXPOSURE) writeonly buffer Exposure { vec4 exposure; };  // x: multiplier, y: EV100
layout(push_constant) uniform Push { ExposureConstants constants; };

shared float partial_sum[256];
shared float partial_count[256];

void main() {
  uint id = gl_LocalInvocationID.x;
  if (constants.params.x == 0.0) {  // manual
    if (id == 0) {
      float ev100 = constants.params.y;
      exposure = constants.params.w != 0.0 ? vec4(constants.params.y, 0.0, 0.0, 0.0)
                                           : vec4(1.0 / (1.2 * exp2(ev100)), ev100, 0.0, 0.0);
    }
    return;
  }
  ivec2 size = textureSize(hdr_image, 0);
  ivec2 samples = max(size / 4, ivec2(1));
  float sum = 0.0, count = 0.0;
  for (int i = int(id); i < samples.x * samples.y; i += 256) {
    ivec2 p = ivec2(i % samples.x, i / samples.x) * 4;
    vec3 c = texelFetch(hdr_image, p, 0).rgb * constants.channel_scale.rgb;
    float lum = dot(c, vec3(0.2126, 0.7152, 0.0722));
    if (lum > 0.0 && !isinf(lum) && !isnan(lum)) {
      sum += log2(lum);
      count += 1.0;
    }
  }
  partial_sum[id] = sum;
  partial_count[id] = count;
  barrier();
  for (uint stride = 128; stride > 0; stride >>= 1) {
    if (id < stride) {
      partial_sum[id] += partial_sum[id + stride];
      partial_count[id] += partial_count[id + stride];
    }
    barrier();
  }
  if (id == 0) {
    float avg_log2 = partial_count[0] > 0.0 ? partial_sum[0] / partial_count[0] : 0.0;
    float ev100 = clamp(avg_log2 + log2(100.0 / 12.5) + constants.params.z, -10.0, 24.0);  // z: compensation
    exposure = vec4(1.0 / (1.2 * exp2(ev100)), ev100, 0.0, 0.0);
  }
}
