#pragma once
// The transparency interface: a technique is a small group of graph passes that
// reads the lit opaque HDR image, the opaque depth, the scene's BLEND draws and
// the lighting (plain or atmosphere) resources, and writes the composited HDR
// image. Every technique shades fragments with the same shader functions
// (shaders/transparency/transparent_surface.glsl), so they differ only in how
// they order and composite. A frame whose scene has no BLEND draw adds no
// technique at all.
#include "passes/draw_list.hpp"
#include "engine/include/skyglass/enums.hpp"
#include "passes/lighting_environment.hpp"
#include "rendergraph/graph.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace skyglass::passes {


/// The technique enum is skyglass::Transparency (engine/include/skyglass/enums.hpp);
/// names come from the registration table (technique_registry.hpp).
/// "forward", "wboit", "linked-list", "reference", "inferred".
std::string_view technique_name(Transparency t);
/// The technique named `name`; nullopt for an unknown name.
std::optional<Transparency> parse_technique(std::string_view name);

struct TransparencySettings {
  Transparency technique = Transparency::LinkedList;
  /// Linked list: entries sorted per walk of a pixel's list (a register array of K).
  uint32_t list_depth = 16;
  /// Linked list: walks per pixel. Lists of up to list_depth * list_rounds fragments
  /// are sorted exactly; the fragments behind those merge into one counted tail layer.
  uint32_t list_rounds = 4;
  /// Linked list / reference: pool size the first frame allocates, in nodes per pixel
  /// (the pool then follows the frames' needs, see FragmentPoolSizer).
  float initial_nodes_per_pixel = 4.0f;
  /// Most memory the node pool may take; beyond it fragments are lost and counted.
  uint64_t pool_budget_bytes = uint64_t(1) << 30;
  /// Re-render a frame whose fragments overflowed the pool into a grown pool.
  bool rerender_on_overflow = true;
  /// Inferred: output pixels per lighting texel and axis (1, 2 or 4): its
  /// G-buffer and lighting run at 1, 1/2 or 1/4 of the output resolution per axis.
  uint32_t inferred_lighting_scale = 1;

  bool operator==(const TransparencySettings&) const = default;
};

/// What the technique did in the last frame (lists and inferred: the fragment figures).
struct TransparencyStats {
  std::string technique;
  uint64_t fragments = 0;        ///< visible transparent fragments (lists: insert pass; inferred: material pass)
  /// Fragments missing from the final image: lists, those that did not fit the pool;
  /// inferred, those whose surface lost its stipple slot to a nearer one (4th layer, shared slot).
  uint64_t lost = 0;
  uint64_t borrowed = 0;         ///< inferred: fragments lit from the wider DSF search window
  uint64_t merged = 0;           ///< fragments beyond the K nearest, merged into the tail layer
  uint64_t capacity_nodes = 0;   ///< node pool capacity
  uint64_t pool_bytes = 0;       ///< node pool memory
  uint64_t memory_bytes = 0;     ///< all memory the technique owns (pool, heads, counters)
  double occupancy = 0.0;        ///< stored nodes / capacity
  uint32_t renders = 1;          ///< renders of this frame (> 1: the pool grew and the frame re-rendered)
  /// The technique's own figures in one line for logs (TransparencyNode::summary()).
  std::string summary;
};

/// What a technique reads. Handles are of the frame's graph.
struct TransparencyInputs {
  rg::BufferHandle camera;     ///< CameraUniforms
  rg::BufferHandle vertices;   ///< scene::Vertex array
  rg::BufferHandle indices;
  rg::BufferHandle materials;  ///< MaterialData array
  LightingEnvironment lighting;
  rg::ImageHandle radiance;  ///< lit opaque HDR, RGBA32F: composited in place
  rg::ImageHandle depth;     ///< opaque depth (D32): transparent fragments behind it are not drawn
  const DrawList* draws = nullptr;  ///< BLEND draws; must outlive the frame's execution
  glm::vec3 camera_position{0.0f};  ///< world metres (forward's sort key)
  uint32_t width = 0, height = 0;
};

class TransparencyNode {
 public:
  virtual ~TransparencyNode() = default;
  /// Adds the technique's passes; returns the composited radiance.
  virtual rg::ImageHandle add(rg::RenderGraph& graph, const TransparencyInputs& in) = 0;
  /// After the frame ran: updates the statistics and resizes what the frame
  /// outgrew. True when the frame must be rendered again (fragments were lost
  /// and a grown pool can hold them).
  virtual bool after_frame() { return false; }
  /// Called when the frame starts (renders reset to 1).
  virtual void begin_frame() { stats_.renders = 1; }
  const TransparencyStats& stats() const { return stats_; }
  /// This frame's figures that matter for this technique, in one line for logs
  /// and readouts (the CLI prints it as it is); empty when there are none.
  virtual std::string summary() const { return {}; }

 protected:
  TransparencyStats stats_;
};

}  // namespace skyglass::passes
