#version 450 core
// Dark-field circular polariscope: I/I0 = sin^2(pi N), with the fringe order N from the
// superposed Flamant point-load solutions of the disk's contacts (photoelastic.hpp gives the
// derivation and fringeOrder() the same sum on the CPU). Each pixel averages four samples
// (rotated grid), and where fringes get denser than about one per pixel (next to a contact)
// the picture fades to their mean, 1/2, instead of aliasing.
in vec2 local;
flat in float radius_px;
flat in float radius_m;
flat in ivec2 disk_loads;

struct ContactLoad {
  vec2 dir;      // unit vector from the centre to the contact point
  float force;   // |F_n| [N]
  float unused;
};
layout(std430, binding = kContactBuffer) readonly buffer Loads { ContactLoad loads[]; };
layout(binding = kColormapUnit) uniform sampler2D colormap;
layout(location = kUniformFringeValue) uniform float fringe_value;  // f_sigma [N/m]

layout(location = 0) out vec4 colour;

const float kPi = 3.14159265358979;

// Fringe order N at a point of the disk given in radii from its centre.
float fringeOrder(vec2 p) {
  float sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int k = disk_loads.x; k < disk_loads.x + disk_loads.y; ++k) {
    vec2 d = p - loads[k].dir;
    float r = max(length(d), 1.0e-3);
    vec2 u = d / r;
    float cos_theta = max(0.0, -dot(u, loads[k].dir));
    float s = -2.0 * loads[k].force / kPi * cos_theta / (r * radius_m);
    sxx += s * u.x * u.x;
    syy += s * u.y * u.y;
    sxy += s * u.x * u.y;
  }
  return sqrt((sxx - syy) * (sxx - syy) + 4.0 * sxy * sxy) / fringe_value;
}

float intensity(float n) {
  float s = sin(kPi * n);
  return s * s;
}

void main() {
  float d_px = length(local) * radius_px;
  float coverage = clamp(radius_px - d_px + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  // The spread of N over the samples (about half a pixel apart) measures the fringe density
  // without screen-space derivatives, which go wrong along the quad's diagonal seam.
  const vec2 kSamples[4] = vec2[](vec2(0.125, 0.375), vec2(-0.375, 0.125),
                                  vec2(-0.125, -0.375), vec2(0.375, -0.125));
  // Disks a few pixels across show no fringe pattern anyway: one sample, the centre value.
  int samples = radius_px < 3.0 ? 1 : 4;
  float light = 0.0, n_min = 1.0e30, n_max = 0.0;
  for (int i = 0; i < samples; ++i) {
    float n = fringeOrder(samples == 1 ? local : local + kSamples[i] / radius_px);
    light += intensity(n);
    n_min = min(n_min, n);
    n_max = max(n_max, n);
  }
  light = mix(light / float(samples), 0.5, smoothstep(0.3, 0.6, n_max - n_min));
  int entry = clamp(int(light * 256.0), 0, 255);
  vec3 rgb = texelFetch(colormap, ivec2(entry, 0), 0).rgb;
  float rim = radius_px > 4.0 ? smoothstep(radius_px - 1.6, radius_px - 0.6, d_px) : 0.0;
  colour = vec4(rgb * (1.0 - 0.3 * rim), coverage);
}
