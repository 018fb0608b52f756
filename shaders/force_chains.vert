#version 450 core
// Force chains: one quad per contact, pulled from the instance buffer as in disks.vert,
// spanning the segment between the two centres (or the centre and the wall) widened by half
// its width plus a pixel for anti-aliasing.
struct Chain {
  vec4 segment;  // x0, y0, x1, y1 [m], relative to the view centre
  float width;   // full width [m]
  uint colour;   // RGBA8, red in the low byte
};
layout(std430, binding = kInstanceBuffer) readonly buffer Chains { Chain chains[]; };

out vec2 along_across_px;      // position along the segment and across it [px]
flat out float length_px;
flat out float half_width_px;
flat out vec4 chain_colour;

void main() {
  Chain chain = chains[gl_VertexID / 6];
  vec2 a = chain.segment.xy, b = chain.segment.zw;
  float ppm = view.pixels_per_metre;
  vec2 axis = b - a;
  float len = length(axis);
  vec2 t = len > 0.0 ? axis / len : vec2(1.0, 0.0);
  vec2 n = vec2(-t.y, t.x);
  half_width_px = 0.5 * chain.width * ppm;
  length_px = len * ppm;
  float reach_px = half_width_px + 1.0;
  vec2 corner = quadCorner(gl_VertexID % 6) * 0.5 + 0.5;
  float along = mix(-reach_px, length_px + reach_px, corner.x);
  float across = mix(-reach_px, reach_px, corner.y);
  along_across_px = vec2(along, across);
  chain_colour = unpackUnorm4x8(chain.colour);
  vec2 world = a + (t * along + n * across) / ppm;
  gl_Position = vec4(world * view.world_to_ndc.xy + view.world_to_ndc.zw, 0.0, 1.0);
}
