#pragma once
// Plain-data vocabulary of the render graph: resource descriptions, handles,
// accesses and the synchronization2 state a resource is in. Vulkan enums are
// used for formats, stages and layouts; no Vulkan function is ever called here.
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <limits>

namespace skyglass::rg {

/// How long a resource lives and who owns its memory.
enum class Lifetime : uint8_t {
  Transient,   ///< one frame; the executor may alias its memory with others
  Persistent,  ///< survives across frames (LUTs, history); owned by the executor's pool
  Imported,    ///< owned outside the graph (swapchain, readback buffer); state given on import
};

enum class ResourceKind : uint8_t { Image, Buffer };

/// Shader stages a shader access happens in (sampled, storage, uniform).
enum class Stage : uint8_t {
  None = 0,
  Vertex = 1,
  Fragment = 2,
  Compute = 4,
  AllGraphics = Vertex | Fragment,
};
constexpr Stage operator|(Stage a, Stage b) {
  return static_cast<Stage>(static_cast<uint8_t>(a) | static_cast<uint8_t>(b));
}
constexpr bool has_stage(Stage set, Stage s) {
  return (static_cast<uint8_t>(set) & static_cast<uint8_t>(s)) != 0;
}

/// Every way a pass may touch a resource. The compiler derives stages, access
/// masks, layouts and image/buffer usage flags from these.
enum class Access : uint8_t {
  // images
  Sampled,                 ///< texture fetch (SHADER_READ_ONLY_OPTIMAL); read
  StorageImageRead,        ///< imageLoad (GENERAL); read
  StorageImageWrite,       ///< imageStore (GENERAL); write
  StorageImageReadWrite,   ///< imageLoad + imageStore / atomics (GENERAL); write
  ColorAttachmentWrite,    ///< render target, overwritten or cleared; write
  ColorAttachmentBlend,    ///< render target read by blending; write
  DepthAttachmentWrite,    ///< depth test + write; write
  DepthAttachmentRead,     ///< depth test only (DEPTH_READ_ONLY_OPTIMAL); read
  // images and buffers
  TransferSrc,             ///< copy source; read
  TransferDst,             ///< copy / clear / fill destination; write
  // buffers
  UniformBuffer,           ///< read
  StorageBufferRead,       ///< read
  StorageBufferWrite,      ///< write (also read-modify-write and atomics)
  VertexBuffer,            ///< read
  IndexBuffer,             ///< read
  IndirectBuffer,          ///< read
  HostRead,                ///< mapped read after the frame (readback); read
  /// The 32-bit predicate of VK_EXT_conditional_rendering; read. Declared only
  /// through PassBuilder::conditional_on(), which also makes the pass conditional.
  ConditionalRenderingRead,
};

/// True for accesses that must be declared with write() (they produce a new version).
constexpr bool is_write(Access a) {
  switch (a) {
    case Access::StorageImageWrite:
    case Access::StorageImageReadWrite:
    case Access::ColorAttachmentWrite:
    case Access::ColorAttachmentBlend:
    case Access::DepthAttachmentWrite:
    case Access::TransferDst:
    case Access::StorageBufferWrite:
      return true;
    default:
      return false;
  }
}

const char* to_string(Access a);
const char* to_string(Lifetime l);
const char* to_string(ResourceKind k);

/// What went wrong in a graph declaration (DeclarationError) or compilation (CompileError).
/// Declared here, next to the vocabulary, so that graph.hpp can record declaration
/// errors without including the compiler's output header.
enum class CompileErrorKind : uint8_t {
  Cycle,
  ReadBeforeWrite,     ///< a transient read before any pass wrote it
  StaleHandle,         ///< an older version used after a newer one was written
  IncompatibleUsage,   ///< e.g. a buffer access on an image, sampled depth as color target, two writers of one version
  InvalidHandle,
  UnknownPass,         ///< run_after names no pass
  DuplicateName,
};
const char* to_string(CompileErrorKind k);

struct ImageDesc {
  uint32_t width = 1;
  uint32_t height = 1;
  uint32_t depth = 1;  ///< > 1 makes a 3D image
  uint32_t mip_levels = 1;
  uint32_t array_layers = 1;
  VkFormat format = VK_FORMAT_UNDEFINED;
  friend bool operator==(const ImageDesc&, const ImageDesc&) = default;
};

struct BufferDesc {
  uint64_t size = 0;
  friend bool operator==(const BufferDesc&, const BufferDesc&) = default;
};

/// Synchronization2 state of a resource between two accesses.
struct ResourceState {
  VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 access = VK_ACCESS_2_NONE;
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;  ///< ignored for buffers
  friend bool operator==(const ResourceState&, const ResourceState&) = default;
};

/// Typed, versioned handle. Every write() returns the next version; using an
/// older version afterwards is a "stale handle" compile error.
template <class Tag>
struct Handle {
  static constexpr uint32_t k_invalid = std::numeric_limits<uint32_t>::max();
  uint32_t index = k_invalid;  ///< resource index in the graph
  uint32_t version = 0;
  bool valid() const { return index != k_invalid; }
  friend bool operator==(const Handle&, const Handle&) = default;
};
struct ImageTag {};
struct BufferTag {};
using ImageHandle = Handle<ImageTag>;
using BufferHandle = Handle<BufferTag>;

}  // namespace skyglass::rg
