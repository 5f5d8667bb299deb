#version 460
// Driver probe (tests/core/helper_lane_lod_test.cpp): one quad, two triangles
// (corners 0-1-2 and 0-2-3, so the diagonal 0-2 is a shared edge), clip-space
// corners and UVs from push constants. No vertex buffers.
layout(push_constant) uniform Push {
  vec4 clip[4];  // clip-space corners
  vec4 uv[2];    // corner UVs: uv[0] = (uv0, uv1), uv[1] = (uv2, uv3)
  vec4 scale;    // the push-constant source of the UV scale (xy), for the fragment stage
} pc;

layout(location = 0) out vec2 out_uv;

const int k_corner[6] = int[6](0, 1, 2, 0, 2, 3);

void main() {
  int c = k_corner[gl_VertexIndex];
  vec4 pair = pc.uv[c / 2];
  out_uv = (c & 1) == 0 ? pair.xy : pair.zw;
  gl_Position = pc.clip[c];
}
