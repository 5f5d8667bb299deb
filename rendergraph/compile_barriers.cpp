// Barrier derivation (synchronization2). Why: hand-written barriers are the most
// common source of GPU hazards; the graph knows every access in execution order,
// so it derives the minimal correct barrier before each pass.
//
// Per resource the compiler tracks: its layout, the last write (stages, access),
// the reads since that write, and which (stages, access) the write has already
// been made visible to. Before a pass, for each resource it touches (accesses
// merged into one need), a barrier is emitted when
//   - the layout changes (old → new layout), or
//   - the pass writes and anything touched the resource before (WAW, WAR), or
//   - the pass reads after a write that has not been made visible to its stages
//     and access yet (RAW; also a second reader in a new stage, e.g. a LUT read by
//     compute and later by fragment: one barrier per new destination scope).
// Reads after reads in one layout with an already visible write need nothing.
// The src scope is the reads since the last write (access NONE: an execution
// dependency suffices for WAR, and the write was made available when those reads
// were synchronized), or else the last write (its write bits only).
// A layout transition is itself a write; after one, the pass's stages stand in for
// the last write (access NONE: transitions are made available automatically).
#include "rendergraph/access_info.hpp"
#include "rendergraph/compile_internal.hpp"

#include <algorithm>

namespace skyglass::rg::detail {
namespace {

struct Track {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 write_stages = 0;
  VkAccessFlags2 write_access = 0;
  VkPipelineStageFlags2 read_stages = 0;
  VkAccessFlags2 read_access = 0;
  std::vector<ResourceState> visible;  ///< destination scopes the last write is visible to
  bool written = false;                ///< written this frame (final barrier decision)

  static Track from(const ResourceState& s) {
    Track t;
    t.layout = s.layout;
    if ((s.access & k_write_access_mask) != 0) {
      t.write_stages = s.stages;
      t.write_access = s.access;
    } else {
      t.read_stages = s.stages;
      t.read_access = s.access;
    }
    return t;
  }
  ResourceState src() const {
    if (read_stages != 0) return {read_stages, VK_ACCESS_2_NONE, layout};
    return {write_stages, write_access & k_write_access_mask, layout};
  }
  ResourceState last() const {
    if (read_stages != 0) return {read_stages, read_access, layout};
    return {write_stages, write_access, layout};
  }
  bool is_visible(const ResourceState& need) const {
    if (write_stages == 0) return true;  // nothing written since the known state
    return std::any_of(visible.begin(), visible.end(), [&](const ResourceState& v) {
      return (need.stages & ~v.stages) == 0 && (need.access & ~v.access) == 0;
    });
  }
  void apply(const Requirement& req, bool layout_changed) {
    const ResourceState& s = req.state;
    if (req.write) {
      *this = Track{s.layout, s.stages, s.access, 0, 0, {}, true};
    } else if (layout_changed) {
      *this = Track{s.layout, s.stages, 0, s.stages, s.access, {s}, written};
    } else {
      read_stages |= s.stages;
      read_access |= s.access;
    }
  }
};

ResourceState initial_state(const Work& w, const ResourceNode& r) {
  switch (r.lifetime) {
    case Lifetime::Transient: return {};
    case Lifetime::Imported: return r.initial_state;
    case Lifetime::Persistent: {
      const auto it = w.context.persistent.find(*r.persistent_id);
      if (it == w.context.persistent.end() || !it->second.contents_valid) return {};
      return it->second.state;
    }
  }
  return {};
}

}  // namespace

void derive_barriers(Work& w) {
  const auto& resources = w.graph.resources();
  std::vector<Track> tracks;
  for (const ResourceNode& r : resources) {
    ResourceState s = initial_state(w, r);
    if (r.kind == ResourceKind::Buffer) s.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // buffers have none
    tracks.push_back(Track::from(s));
  }

  // The member before each aliased transient in its group: the memory it takes over.
  std::vector<uint32_t> previous(resources.size(), ImageHandle::k_invalid);
  for (const AliasGroup& g : w.out.alias_groups)
    for (size_t i = 1; i < g.resources.size(); ++i) previous[g.resources[i]] = g.resources[i - 1];
  std::vector<bool> touched(resources.size(), false);

  for (uint32_t p : w.order) {
    CompiledPass cp{p, {}};
    for (const Requirement& req : w.requirements[p]) {
      Track& t = tracks[req.resource];
      const bool is_image = req.kind == ResourceKind::Image;
      const bool layout_changed = is_image && t.layout != req.state.layout;
      Barrier b{req.kind, req.resource, t.src(), req.state, false, 0};
      bool needed = layout_changed ||
                    (req.write ? (t.write_stages | t.read_stages) != 0 : !t.is_visible(req.state));
      if (!touched[req.resource] && previous[req.resource] != ImageHandle::k_invalid) {
        // Aliased memory changes hands: wait for the previous member's last accesses.
        b.src = tracks[previous[req.resource]].src();
        b.src.layout = VK_IMAGE_LAYOUT_UNDEFINED;
        b.alias_handoff = true;
        b.alias_previous = previous[req.resource];
        needed = true;
      }
      touched[req.resource] = true;
      if (!is_image) b.src.layout = b.dst.layout = VK_IMAGE_LAYOUT_UNDEFINED;
      if (needed) {
        cp.barriers.push_back(b);
        if (!req.write && !layout_changed) t.visible.push_back(req.state);
      }
      t.apply(req, layout_changed);
    }
    w.out.order.push_back(std::move(cp));
  }

  // Imported resources leave in the state their importer asked for; layout
  // UNDEFINED in that state means "keep the last layout".
  std::vector<uint32_t> by_name(resources.size());
  for (uint32_t r = 0; r < resources.size(); ++r) by_name[r] = r;
  std::sort(by_name.begin(), by_name.end(),
            [&](uint32_t a, uint32_t b) { return resources[a].name < resources[b].name; });
  for (uint32_t r : by_name) {
    const ResourceNode& node = resources[r];
    Track& t = tracks[r];
    if (node.lifetime == Lifetime::Imported && node.has_final_state) {
      ResourceState want = node.final_state;
      if (node.kind == ResourceKind::Image && want.layout == VK_IMAGE_LAYOUT_UNDEFINED)
        want.layout = t.layout;
      if (node.kind == ResourceKind::Buffer) want.layout = VK_IMAGE_LAYOUT_UNDEFINED;
      if (t.written || t.last() != want) {
        w.out.final_barriers.push_back(Barrier{node.kind, r, t.src(), want, false, 0});
        t = Track::from(want);
      }
    }
    w.out.resources[r].final_state = t.last();
  }
}

}  // namespace skyglass::rg::detail
