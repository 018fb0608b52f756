#version 450 core
// Coverage of a pixel by the disk, from the distance to the rim in pixels (a one-pixel ramp),
// and a slightly darker rim once disks are large enough for it, so touching disks of one
// colour still read as separate grains. The centre keeps the exact colour-map colour.
in vec2 local_px;
flat in float radius_px;
flat in vec4 disk_colour;

layout(location = 0) out vec4 colour;

void main() {
  float d = length(local_px);
  float coverage = clamp(radius_px - d + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float rim = radius_px > 4.0 ? smoothstep(radius_px - 1.6, radius_px - 0.6, d) : 0.0;
  colour = vec4(disk_colour.rgb * (1.0 - 0.3 * rim), disk_colour.a * coverage);
}
