#version 450 core
// The projectile: a quad pulled from the instance buffer as in disks.vert, with its angle.
struct Projectile {
  vec2 centre;   // [m], relative to the view centre
  float radius;  // [m]
  float angle;   // [rad], counter-clockwise
};
layout(std430, binding = kInstanceBuffer) readonly buffer Projectiles { Projectile bodies[]; };

out vec2 local_px;          // relative to the centre, in the body's own rotated frame [px]
flat out float radius_px;

void main() {
  Projectile body = bodies[gl_VertexID / 6];
  vec2 corner = quadCorner(gl_VertexID % 6);
  radius_px = body.radius * view.pixels_per_metre;
  float half_size_px = radius_px + 1.0;
  vec2 offset_px = corner * half_size_px;
  // Into the body frame: rotate by -angle, so the marker turns with the body.
  float c = cos(body.angle), s = sin(body.angle);
  local_px = vec2(c * offset_px.x + s * offset_px.y, -s * offset_px.x + c * offset_px.y);
  vec2 world = body.centre + offset_px / view.pixels_per_metre;
  gl_Position = vec4(world * view.world_to_ndc.xy + view.world_to_ndc.zw, 0.0, 1.0);
}
