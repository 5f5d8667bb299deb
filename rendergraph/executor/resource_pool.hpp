#pragma once
// Physical resources behind a compiled graph, kept across frames:
// - transients are created for the compiled graph's alias groups (images of one
//   group share one memory range) and reused while the frame's shape is unchanged;
// - persistent resources live by name until their description changes, and
//   remember their last state and whether their contents are valid;
// - imported resources are those the graph itself is bound to (rg::import_*,
//   rendergraph/executor/imports.hpp): the pool keeps none of them past a frame.
#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "engine/core/memory.hpp"
#include "rendergraph/compiled_graph.hpp"
#include "rendergraph/graph.hpp"

#include <map>
#include <optional>
#include <span>
#include <string_view>
#include <memory>
#include <string>
#include <vector>

namespace skyglass::rg {

enum class ConditionOutcome : uint8_t;  // executor.hpp

class ResourcePool {
 public:
  explicit ResourcePool(core::Context& ctx) : ctx_(ctx) {}
  ~ResourcePool();
  ResourcePool(const ResourcePool&) = delete;
  ResourcePool& operator=(const ResourcePool&) = delete;

  /// Makes every used resource of `compiled` physically exist. Persistent
  /// resources whose description changed are recreated (contents invalid).
  void realize(const RenderGraph& graph, const CompiledGraph& compiled);
  /// Persistent states and cache keys for compiling `graph` (a persistent
  /// resource whose description changed is reported as not valid).
  CompileContext compile_context(const RenderGraph& graph) const;
  /// Records what a frame did: final states of persistent resources, cache keys
  /// of cached passes that ran, and validity of written persistent contents.
  /// `conditional` holds what the GPU did with each executed conditional pass
  /// (by pass index; Executor::execute says what each outcome means here).
  void commit_frame(const RenderGraph& graph, const CompiledGraph& compiled,
                    const std::map<uint32_t, ConditionOutcome>& conditional = {});
  /// Forgets persistent contents (forces every cached pass to run again).
  void invalidate_persistent();

  // Seeding: contents made outside any frame (a disk cache of an earlier process),
  // so that the cached passes that would make them are skipped as if they had run.
  /// Creates (or recreates) the persistent image `id` for `desc` with `usage`
  /// (plus sampled and transfer usage, as realize() gives every persistent image),
  /// uploads `texels` (mip 0, tightly packed), leaves it in `layout` and marks its
  /// contents valid. std::invalid_argument when the byte count does not match.
  void seed_image(const PersistentId& id, const ImageDesc& desc, VkImageUsageFlags usage,
                  std::span<const std::byte> texels, VkImageLayout layout);
  /// Creates the persistent image `id` and marks it valid with undefined
  /// contents: for scratch tables that only the seeded passes read, which are
  /// skipped together. An executed pass that reads it before writing it is a
  /// logic error (realize() throws naming both) rather than a silent wrong read.
  void seed_scratch_image(const PersistentId& id, const ImageDesc& desc, VkImageUsageFlags usage);
  /// Records `key` as the last key of the cached pass with cache id `pass`, as if it had run.
  void seed_cache_key(const PersistentId& pass, uint64_t key) { cache_keys_.insert_or_assign(pass, key); }

  /// The persistent image `id` and the state the last frame left it in (null when
  /// there is none): for disk caches, tests and debugging tools.
  const core::Image* persistent_image(const PersistentId& id, ResourceState* state = nullptr) const;
  /// The key the cached pass with cache id `pass` last committed (nullopt: none; it will run).
  std::optional<uint64_t> cache_key(const PersistentId& pass) const;

  const core::Image& image(uint32_t resource) const;
  const core::Buffer& buffer(uint32_t resource) const;

  /// Bytes of device memory held for transients and persistent resources.
  uint64_t transient_bytes() const { return transient_bytes_; }
  uint64_t persistent_bytes() const;

 private:
  struct Persistent {
    ResourceKind kind;
    ImageDesc image_desc;
    BufferDesc buffer_desc;
    VkImageUsageFlags image_usage = 0;
    VkBufferUsageFlags buffer_usage = 0;
    std::unique_ptr<core::Image> image;
    std::unique_ptr<core::Buffer> buffer;
    ResourceState state;
    bool contents_valid = false;
    bool contents_undefined = false;  ///< seed_scratch_image: valid for skipping, never to be read
    uint64_t bytes = 0;
  };
  Persistent& create_persistent_image(const PersistentId& id, const ImageDesc& desc, VkImageUsageFlags usage);
  void check_undefined_reads(const RenderGraph& graph, const CompiledGraph& compiled) const;
  void realize_transients(const RenderGraph& graph, const CompiledGraph& compiled);
  void release_transients();

  core::Context& ctx_;
  std::map<PersistentId, Persistent> persistent_;
  std::map<PersistentId, uint64_t> cache_keys_;

  // Transients of the current frame shape.
  std::string transient_signature_;
  std::vector<core::Allocation> transient_memory_;
  std::vector<std::unique_ptr<core::Image>> transient_image_storage_;
  std::vector<std::unique_ptr<core::Buffer>> transient_buffer_storage_;
  uint64_t transient_bytes_ = 0;
  std::vector<const core::Image*> transient_images_;   // by resource index
  std::vector<const core::Buffer*> transient_buffers_;

  // Resource index -> physical object for the graph being executed.
  std::vector<const core::Image*> images_;
  std::vector<const core::Buffer*> buffers_;
};

}  // namespace skyglass::rg
