#version 450 core
// Disks as quads pulled from the instance buffer: vertex k draws corner k % 6 of disk k / 6
// (see gl_bindings.hpp for why not instancing). The quad reaches one pixel past the rim so
// the fragment shader can anti-alias the edge.
struct Disk {
  vec2 centre;   // [m], relative to the view centre
  float radius;  // [m]
  uint colour;   // RGBA8, red in the low byte
};
layout(std430, binding = kInstanceBuffer) readonly buffer Disks { Disk disks[]; };

out vec2 local_px;             // fragment position relative to the disk centre [px]
flat out float radius_px;      // [px]
flat out vec4 disk_colour;

void main() {
  Disk disk = disks[gl_VertexID / 6];
  vec2 corner = quadCorner(gl_VertexID % 6);
  radius_px = disk.radius * view.pixels_per_metre;
  float half_size_px = radius_px + 1.0;
  local_px = corner * half_size_px;
  disk_colour = unpackUnorm4x8(disk.colour);
  vec2 world = disk.centre + corner * (half_size_px / view.pixels_per_metre);
  gl_Position = vec4(world * view.world_to_ndc.xy + view.world_to_ndc.zw, 0.0, 1.0);
}
