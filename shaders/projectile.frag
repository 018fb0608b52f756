#version 450 core
// A crash-test marker: light steel with two opposite dark quadrants and a dark rim, colours no
// colour map uses, so the projectile stands out and its rotation can be read. Quadrant edges
// and the rim are anti-aliased over one pixel.
in vec2 local_px;
flat in float radius_px;

layout(location = 0) out vec4 colour;

const vec3 kLight = vec3(0.86, 0.88, 0.91);
const vec3 kDark = vec3(0.13, 0.14, 0.17);

void main() {
  float d = length(local_px);
  float coverage = clamp(radius_px - d + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  // Signed distances to the body's two axes, in pixels: dark where x*y > 0 (quadrants 1, 3).
  float qx = clamp(local_px.x + 0.5, 0.0, 1.0);
  float qy = clamp(local_px.y + 0.5, 0.0, 1.0);
  float dark = qx * qy + (1.0 - qx) * (1.0 - qy);
  float rim_width = max(1.0, 0.08 * radius_px);
  float rim = smoothstep(radius_px - rim_width - 0.5, radius_px - rim_width + 0.5, d);
  vec3 rgb = mix(mix(kLight, kDark, dark), kDark, rim);
  colour = vec4(rgb, coverage);
}
