#pragma once
// The declarative render graph. A pass is two-phase (Filament style):
//   setup(PassBuilder&, Data&)        declares every resource it reads and writes,
//   execute(const Data&, PassContext&) records commands, reaching only what setup declared.
// setup runs immediately inside add_pass(); execute runs later in the executor.
// This header is plain C++: PassContext is only declared here and defined by the
// executor (rendergraph/executor.hpp), which is the layer that talks to Vulkan.
#include "rendergraph/persistent_id.hpp"
#include "rendergraph/types.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include "rendergraph/source_location.hpp"
#include <string>
#include <string_view>
#include <vector>

namespace skyglass::rg {

class PassContext;  // defined by the executor
class RenderGraph;

/// What kind of queue work a pass records (informational, and picks default stages).
enum class PassType : uint8_t { Graphics, Compute, Transfer };

/// One declared access of a pass, kept for the compiler and for error messages.
struct AccessRecord {
  ResourceKind kind = ResourceKind::Image;
  uint32_t resource = 0;
  uint32_t version = 0;       ///< version read, or version produced by a write
  Access access = Access::Sampled;
  Stage stages = Stage::None; ///< shader stages for shader accesses
  bool write = false;
  SourceLocation where;
};

/// Declaration-time state of one pass (owned by the graph).
struct PassNode {
  std::string name;
  PassType type = PassType::Graphics;
  std::vector<AccessRecord> accesses;
  std::vector<std::string> run_after;  ///< explicit ordering edges (by pass name)
  std::vector<SourceLocation> run_after_where;  ///< where each run_after() was declared (same index)
  bool side_effect = false;            ///< never culled (e.g. writes to host memory)
  /// Cached passes (set_cache_key): the identity under which the executor keeps
  /// the pass's last key from frame to frame; the pass runs only when the key changes.
  std::optional<PersistentId> cache_id;
  uint64_t cache_key = 0;
  bool cached() const { return cache_id.has_value(); }
  /// conditional_on(): the buffer whose 32-bit value at condition_offset decides
  /// on the GPU whether the pass's draws and dispatches run (k_no_condition: always).
  uint32_t condition = k_no_condition;
  uint32_t condition_version = 0;  ///< version of the predicate the pass reads
  uint64_t condition_offset = 0;
  static constexpr uint32_t k_no_condition = std::numeric_limits<uint32_t>::max();
  bool conditional() const { return condition != k_no_condition; }
  SourceLocation where;
  std::function<void(PassContext&)> execute;  ///< type-erased execute with its Data bound
};

/// Declaration-time state of one resource (owned by the graph).
struct ResourceNode {
  std::string name;
  ResourceKind kind = ResourceKind::Image;
  Lifetime lifetime = Lifetime::Transient;
  std::optional<PersistentId> persistent_id;  ///< persistent resources: their identity across frames
  ImageDesc image;
  BufferDesc buffer;
  uint32_t version = 0;          ///< latest version (number of writes so far)
  ResourceState initial_state;   ///< imported: state on entry; persistent: set by the compile context
  ResourceState final_state;     ///< imported only: state the graph must leave it in (layout UNDEFINED = keep last)
  bool has_final_state = false;
  SourceLocation where;
  /// producers[v - 1] is the pass that wrote version v (one entry per write).
  std::vector<uint32_t> producers;
  /// Transients: the pass whose setup called create_*(); k_no_pass for graph-level resources.
  uint32_t created_by = k_no_pass;
  static constexpr uint32_t k_no_pass = std::numeric_limits<uint32_t>::max();
  /// Imported: the physical object (a core::Image or core::Buffer by `kind`), bound
  /// by rg::import_image / rg::import_buffer of rendergraph/executor/imports.hpp and
  /// opaque at this layer; null in a graph declared without a device.
  const void* physical = nullptr;
};

/// A declaration problem found during setup (reported by compile() with the others).
struct DeclarationError {
  std::string pass;
  std::string resource;
  std::string message;  ///< full sentence, ends with "(file:line)"
  SourceLocation where;
  CompileErrorKind kind = CompileErrorKind::IncompatibleUsage;
  std::string access;   ///< to_string(Access) of the offending access, or empty
};

/// Handed to setup(): the only way a pass declares what it touches.
class PassBuilder {
 public:
  /// A transient image that lives only in this frame; its first access must be a write.
  ImageHandle create_image(std::string name, const ImageDesc& desc,
                           SourceLocation where = SourceLocation::current());
  BufferHandle create_buffer(std::string name, const BufferDesc& desc,
                             SourceLocation where = SourceLocation::current());

  /// Declares a read; returns the same handle (reads do not make versions).
  ImageHandle read(ImageHandle h, Access access, Stage stages = Stage::None,
                   SourceLocation where = SourceLocation::current());
  BufferHandle read(BufferHandle h, Access access, Stage stages = Stage::None,
                    SourceLocation where = SourceLocation::current());

  /// Declares a write; the returned handle is the new version, the old one goes stale.
  [[nodiscard]] ImageHandle write(ImageHandle h, Access access, Stage stages = Stage::None,
                                  SourceLocation where = SourceLocation::current());
  [[nodiscard]] BufferHandle write(BufferHandle h, Access access, Stage stages = Stage::None,
                                   SourceLocation where = SourceLocation::current());

  /// The pass must run even if nothing in the graph consumes its outputs.
  void set_side_effect();
  /// The pass is cached: it runs only when `key` differs from the key its last
  /// execution committed under `id` (or its persistent outputs are not valid yet);
  /// otherwise it is absent. Two cached passes of one graph may not share an id.
  void set_cache_key(const PersistentId& id, uint64_t key, SourceLocation where = SourceLocation::current());
  /// Explicit ordering edge for work the resources do not express.
  void run_after(std::string pass_name,
                 SourceLocation where = SourceLocation::current());
  /// Makes the pass conditional (VK_EXT_conditional_rendering): the executor
  /// records it between vkCmdBegin/EndConditionalRenderingEXT on `predicate`, so
  /// its draws, dispatches and attachment clears are discarded on the GPU when the
  /// 32-bit value at `offset` is 0. Barriers, copies, fills and render-pass load/store
  /// operations still run: put only work that may be skipped in such a pass. The
  /// predicate is read like any input (ConditionalRenderingRead), so the compiler
  /// orders the pass after the predicate's writer, keeps that writer and derives
  /// the barrier into the conditional-rendering stage. One predicate per pass;
  /// `offset` a multiple of 4 inside the buffer; not in a transfer pass. A cached
  /// conditional pass keeps its new key only if the executor can tell it ran
  /// (rg::Executor::execute says how). The device must have the extension: check
  /// before declaring one (a graph without conditions is always correct).
  void conditional_on(BufferHandle predicate, uint64_t offset = 0,
                      SourceLocation where = SourceLocation::current());

 private:
  friend class RenderGraph;
  PassBuilder(RenderGraph& graph, uint32_t pass) : graph_(graph), pass_(pass) {}
  RenderGraph& graph_;
  uint32_t pass_;
};

/// The declared graph of one frame.
class RenderGraph {
 public:
  RenderGraph() = default;
  RenderGraph(const RenderGraph&) = delete;
  RenderGraph& operator=(const RenderGraph&) = delete;

  /// Adds a pass: runs `setup(builder, data)` now and keeps `execute(data, ctx)` for later.
  /// Returns the pass data so that later passes can use the handles it declared.
  template <class Data, class Setup, class Execute>
  const Data& add_pass(std::string name, PassType type, Setup&& setup, Execute&& execute,
                       SourceLocation where = SourceLocation::current()) {
    auto data = std::make_shared<Data>();
    const uint32_t index = begin_pass(std::move(name), type, where);
    PassBuilder builder(*this, index);
    setup(builder, *data);
    passes_[index].execute = [data, fn = std::forward<Execute>(execute)](PassContext& ctx) {
      fn(static_cast<const Data&>(*data), ctx);
    };
    return *data;
  }

  /// A resource that lives across frames (LUTs), found again by `id` (its name in
  /// this frame is id.name()). Its contents and state are tracked by the executor
  /// and passed back through the compile context.
  ImageHandle persistent_image(const PersistentId& id, const ImageDesc& desc,
                               SourceLocation where = SourceLocation::current());
  BufferHandle persistent_buffer(const PersistentId& id, const BufferDesc& desc,
                                 SourceLocation where = SourceLocation::current());

  /// A resource owned outside the graph, in `initial` state on entry. If `final`
  /// is given, the compiler emits a last barrier that leaves it in that state.
  ImageHandle import_image(std::string name, const ImageDesc& desc, ResourceState initial,
                           std::optional<ResourceState> final = std::nullopt,
                           SourceLocation where = SourceLocation::current());
  BufferHandle import_buffer(std::string name, const BufferDesc& desc, ResourceState initial,
                             std::optional<ResourceState> final = std::nullopt,
                             SourceLocation where = SourceLocation::current());

  /// Binds the imported resource `resource` to its physical object for this graph
  /// (used by the executor layer's rg::import_*; the object must outlive execution).
  void bind_import(uint32_t resource, const void* physical);

  const std::vector<PassNode>& passes() const { return passes_; }
  const std::vector<ResourceNode>& resources() const { return resources_; }
  const std::vector<DeclarationError>& declaration_errors() const { return declaration_errors_; }
  /// Index of the resource called `name`, or Handle::k_invalid.
  uint32_t find_resource(std::string_view name) const;
  /// Index of the pass called `name`, or Handle::k_invalid.
  uint32_t find_pass(std::string_view name) const;

 private:
  friend class PassBuilder;
  uint32_t begin_pass(std::string name, PassType type, SourceLocation where);
  uint32_t add_resource(ResourceNode node);
  /// Validates and records one access of `pass`; returns the version the returned
  /// handle carries (the new one for a successful write).
  uint32_t record_access(uint32_t pass, ResourceKind kind, uint32_t index, uint32_t version,
                         Access access, Stage stages, bool write, SourceLocation where);
  void add_error(CompileErrorKind kind, std::string pass, std::string resource,
                 std::string access, std::string text, SourceLocation where);

  std::vector<PassNode> passes_;
  std::vector<ResourceNode> resources_;
  std::vector<DeclarationError> declaration_errors_;
};

}  // namespace skyglass::rg
