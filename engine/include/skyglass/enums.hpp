#pragma once
// The vocabulary enums of Skyglass: one enum per concept, used by the public API
// and by every layer inside the engine alike (no internal twin, no mapping).
// Plain C++ with no dependency, so the lowest layers may include it.

namespace skyglass {

/// How BLEND materials are drawn (docs/transparency.md); a scene without any runs none.
enum class Transparency {
  Forward,     ///< objects sorted back to front, blended over (per-object sorting errors)
  Wboit,       ///< weighted blended order-independent transparency (approximate, fast)
  LinkedList,  ///< per-pixel linked lists, exact for up to 64 layers per pixel
  Reference,   ///< exact oracle (unbounded lists, full sort): for tests, slow
  Inferred,    ///< inferred lighting (Kircher & Lawrance 2009): up to 3 layers per pixel, the rest dropped and counted
};

/// How the atmosphere evaluates the sky and aerial perspective.
enum class SkyPath {
  Full,  ///< the precomputed 4D tables per pixel (reference quality)
  Fast,  ///< per-frame sky-view LUT + aerial-perspective froxels (docs/fast-sky-path.md);
         ///< the full path while the camera is above the top of the atmosphere
};

/// How the sun's shadow map is filtered (docs/shadows.md).
enum class ShadowFilter {
  Hard,  ///< one depth comparison at the nearest texel
  Pcf,   ///< a fixed kernel of filtered comparisons (soft by a texel or two)
  Pcss,  ///< a kernel sized by the receiver-occluder distance and the sun's angular size
};

/// How the exposure multiplier of a frame is chosen.
enum class ExposureMode {
  Auto,        ///< from the frame's average log luminance
  Ev100,       ///< manual exposure value at ISO 100
  Multiplier,  ///< radiance times `exposure` (plain lighting's default: 1)
};

}  // namespace skyglass
