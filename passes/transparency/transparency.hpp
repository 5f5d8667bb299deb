#pragma once
// The transparency interface: a technique is a small group of graph passes that
// reads the lit opaque HDR image, the opaque depth, the scene's BLEND draws and
// the lighting (plain or atmosphere) resources, and writes the composited HDR
// image. Every technique shades fragments with the same shader functions
// (shaders/transparency/transparent_surface.glsl), so they differ only in how
// they order and composite. A frame whose scene has no BLEND draw adds no
// technique at all.
#include "engine/include/skyglass/enums.hpp"
#include "passes/draw_list.hpp"
#include "passes/lighting_environment.hpp"
#include "passes/transparency/technique_knobs.hpp"
#include "rendergraph/graph.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <map>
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

/// Which technique draws BLEND materials, and its knobs. Each technique declares
/// its own knobs (their names, defaults and ranges) in its file, registered with
/// it in technique_registry.cpp; technique_registry.hpp lists and checks them.
struct TransparencySettings {
  Transparency technique = Transparency::LinkedList;
  /// Knob values by name ("list-depth" -> 16); a knob left out takes its default,
  /// and knobs the technique does not declare are ignored (but must name a
  /// registered knob and hold a value it allows).
  KnobValues knobs;

  bool operator==(const TransparencySettings&) const = default;
};

/// What the technique did in the last frame: the figures every technique has,
/// and the technique's own ones by name.
struct TransparencyStats {
  std::string technique;
  /// Visible transparent fragments, for techniques that count them (lists: insert
  /// pass; inferred: material pass); 0 for the others.
  uint64_t fragments = 0;
  /// Fragments missing from the final image: lists, those that did not fit the pool;
  /// inferred, those whose surface lost its stipple slot to a nearer one (4th layer, shared slot).
  uint64_t lost = 0;
  uint64_t memory_bytes = 0;  ///< all memory the technique owns (pools, heads, counters, targets)
  uint32_t renders = 1;       ///< renders of this frame (> 1: the technique asked to render it again)
  /// The technique's own figures by name, as its file documents them (linked list:
  /// "merged", "pool-nodes", "pool-bytes", "pool-occupancy"; inferred: "borrowed").
  std::map<std::string, double, std::less<>> figures;
  /// The technique's own figures in one line for logs (TransparencyNode::summary()).
  std::string summary;

  /// figures[name]; std::out_of_range naming the figure and the technique when it has none.
  double figure(std::string_view name) const;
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
