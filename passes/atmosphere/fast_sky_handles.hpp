#pragma once
// The per-frame tables of the fast sky path (docs/fast-sky-path.md), made by
// SkyViewNode and AerialPerspectiveNode and read by the atmospheric lighting
// and the transparency passes. All persistent RGBA32F images, sampled linearly
// with clamp-to-edge (the AtmosphereLuts sampler).
#include "rendergraph/graph.hpp"

namespace skyglass::passes::atmosphere {

struct FastSkyHandles {
  rg::ImageHandle sky_view;              ///< 2D: background radiance per (sun azimuth, zenith)
  rg::ImageHandle aerial_inscatter;      ///< 3D froxels: in-scattering camera -> point
  rg::ImageHandle aerial_transmittance;  ///< 3D froxels: transmittance camera -> point, per channel
  bool valid() const { return sky_view.valid() && aerial_inscatter.valid() && aerial_transmittance.valid(); }
};

}  // namespace skyglass::passes::atmosphere
