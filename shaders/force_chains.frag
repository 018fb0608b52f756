#version 450 core
// A capsule: coverage from the distance to the segment in pixels, one-pixel ramp.
in vec2 along_across_px;
flat in float length_px;
flat in float half_width_px;
flat in vec4 chain_colour;

layout(location = 0) out vec4 colour;

void main() {
  float along = clamp(along_across_px.x, 0.0, length_px);
  float d = length(vec2(along_across_px.x - along, along_across_px.y));
  // Chains thinner than a pixel fade instead of flickering.
  float w = max(half_width_px, 0.5);
  float coverage = clamp(w - d + 0.5, 0.0, 1.0) * min(1.0, 2.0 * half_width_px + 0.25);
  if (coverage <= 0.0) discard;
  colour = vec4(chain_colour.rgb, chain_colour.a * coverage);
}
