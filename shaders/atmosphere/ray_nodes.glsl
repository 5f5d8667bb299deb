// Integration nodes along a table ray, crowded quadratically towards the ray's
// lowest point (the start of upward rays, the tangent point of rays that dip,
// the end of ground rays), where the dense air is. A share k_ray_nodes_linear
// of the spacing is uniform, the rest quadratic.
#ifndef SKYGLASS_ATMOSPHERE_RAY_NODES_GLSL
#define SKYGLASS_ATMOSPHERE_RAY_NODES_GLSL

const float k_ray_nodes_linear = 0.5;

struct RayNodes {
  float length_to_boundary;
  float d_low;    // distance of the lowest point from the ray's origin
  int n_before;   // nodes before it (the rest after it)
  int segments;
};

RayNodes ray_nodes(float r, float mu, float length_to_boundary, int segments) {
  RayNodes n;
  n.length_to_boundary = length_to_boundary;
  n.d_low = clamp(-r * mu, 0.0, length_to_boundary);
  n.n_before = clamp(int(round(float(segments) * n.d_low / max(length_to_boundary, 1e-30))), 0, segments);
  // At least one segment on each side of the lowest point that has length: rounding
  // to none put node 0 at d_low (or the last node there) and skipped a piece of the ray.
  if (n.d_low > 0.0) n.n_before = max(n.n_before, 1);
  if (n.d_low < length_to_boundary) n.n_before = min(n.n_before, segments - 1);
  n.segments = segments;
  return n;
}

// Distance of node i (0..segments) from the ray's origin.
float ray_node_distance(RayNodes n, int i) {
  if (i <= n.n_before) {
    float t = float(n.n_before - i) / float(max(n.n_before, 1));
    return n.d_low - n.d_low * (k_ray_nodes_linear * t + (1.0 - k_ray_nodes_linear) * t * t);
  }
  float t = float(i - n.n_before) / float(n.segments - n.n_before);
  return n.d_low + (n.length_to_boundary - n.d_low) * (k_ray_nodes_linear * t + (1.0 - k_ray_nodes_linear) * t * t);
}

#endif
