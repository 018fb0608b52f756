#version 450 core
// Disks for the photoelastic mode, pulled from the instance buffer as in disks.vert, with
// where the disk's contact loads start in the contact buffer and how many there are.
struct Disk {
  vec2 centre;   // [m], relative to the view centre
  float radius;  // [m]
  int first;     // first load in the contact buffer
  int count;     // number of loads
};
layout(std430, binding = kInstanceBuffer) readonly buffer Disks { Disk disks[]; };

out vec2 local;             // fragment position relative to the centre, in radii
flat out float radius_px;   // [px]
flat out float radius_m;    // [m]
flat out ivec2 disk_loads;

void main() {
  Disk disk = disks[gl_VertexID / 6];
  vec2 corner = quadCorner(gl_VertexID % 6);
  radius_px = disk.radius * view.pixels_per_metre;
  radius_m = disk.radius;
  float half_size_px = radius_px + 1.0;
  local = corner * (half_size_px / radius_px);
  disk_loads = ivec2(disk.first, disk.count);
  vec2 world = disk.centre + corner * (half_size_px / view.pixels_per_metre);
  gl_Position = vec4(world * view.world_to_ndc.xy + view.world_to_ndc.zw, 0.0, 1.0);
}
