// Declaration: what setup() calls. Why checks happen here: the declaring call is
// the one place that knows the source line, so every mistake visible from a single
// call (stale or invalid handle, access on the wrong kind of resource, read() of a
// writing access, duplicate names) is recorded here, with its line, and reported
// by compile() together with everything else. Nothing here ever throws.
#include "rendergraph/access_info.hpp"
#include "rendergraph/compile_internal.hpp"
#include "rendergraph/graph.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace skyglass::rg {
namespace {

using detail::quoted;

std::string describe(const ResourceNode& r) {
  return std::string(to_string(r.kind)) + " " + quoted(r.name);
}

}  // namespace

uint32_t RenderGraph::find_resource(std::string_view name) const {
  for (uint32_t i = 0; i < resources_.size(); ++i)
    if (resources_[i].name == name) return i;
  return ImageHandle::k_invalid;
}

uint32_t RenderGraph::find_pass(std::string_view name) const {
  for (uint32_t i = 0; i < passes_.size(); ++i)
    if (passes_[i].name == name) return i;
  return ImageHandle::k_invalid;
}

void RenderGraph::add_error(CompileErrorKind kind, std::string pass, std::string resource,
                            std::string access, std::string text, SourceLocation where) {
  std::string message = detail::located(text, where);
  declaration_errors_.push_back(DeclarationError{std::move(pass), std::move(resource),
                                                 std::move(message), where, kind,
                                                 std::move(access)});
}

uint32_t RenderGraph::begin_pass(std::string name, PassType type, SourceLocation where) {
  const uint32_t existing = find_pass(name);
  if (existing != ImageHandle::k_invalid) {
    add_error(CompileErrorKind::DuplicateName, name, "", "",
              "pass " + quoted(name) + " is declared twice (first at " +
                  detail::location(passes_[existing].where) +
                  ") — pass names must be unique; rename one of them",
              where);
  }
  PassNode node;
  node.name = std::move(name);
  node.type = type;
  node.where = where;
  passes_.push_back(std::move(node));
  return static_cast<uint32_t>(passes_.size() - 1);
}

uint32_t RenderGraph::add_resource(ResourceNode node) {
  const std::string pass =
      node.created_by == ResourceNode::k_no_pass ? "" : passes_[node.created_by].name;
  const std::string prefix = pass.empty() ? "" : "pass " + quoted(pass) + ": ";
  const uint32_t existing = find_resource(node.name);
  if (existing != ImageHandle::k_invalid) {
    add_error(CompileErrorKind::DuplicateName, pass, node.name, "",
              prefix + "resource " + quoted(node.name) + " is declared twice (first at " +
                  detail::location(resources_[existing].where) +
                  ") — resource names must be unique; rename one of them",
              node.where);
  }
  const bool empty = node.kind == ResourceKind::Image
                         ? node.image.format == VK_FORMAT_UNDEFINED || node.image.width == 0 ||
                               node.image.height == 0 || node.image.depth == 0
                         : node.buffer.size == 0;
  if (empty) {
    add_error(CompileErrorKind::IncompatibleUsage, pass, node.name, "",
              prefix + describe(node) +
                  (node.kind == ResourceKind::Image
                       ? " has no format or a zero extent — set ImageDesc::format and a size >= 1"
                       : " has size 0 — set BufferDesc::size"),
              node.where);
  }
  resources_.push_back(std::move(node));
  return static_cast<uint32_t>(resources_.size() - 1);
}

uint32_t RenderGraph::record_access(uint32_t pass, ResourceKind kind, uint32_t index,
                                    uint32_t version, Access access, Stage stages, bool write,
                                    SourceLocation where) {
  const PassNode& p = passes_[pass];
  const std::string prefix = "pass " + quoted(p.name) + ": ";
  const std::string verb = write ? "writes " : "reads ";
  const std::string acc = to_string(access);
  const char* kind_name = to_string(kind);
  if (index >= resources_.size() || resources_[index].kind != kind) {
    add_error(CompileErrorKind::InvalidHandle, p.name, "", acc,
              prefix + verb + "an invalid " + kind_name + " handle (" + acc +
                  ") — use a handle returned by create_" + kind_name + "(), import_" + kind_name +
                  "(), persistent_" + kind_name + "() or write()",
              where);
    return version;
  }
  ResourceNode& r = resources_[index];
  const std::string what = describe(r) + " (" + acc + ")";
  auto usage_error = [&](const std::string& why) {
    add_error(CompileErrorKind::IncompatibleUsage, p.name, r.name, acc, prefix + why, where);
    return write ? r.version : version;
  };
  if (kind == ResourceKind::Image ? !is_image_access(access) : !is_buffer_access(access)) {
    return usage_error("uses " + what + ", which is a " +
                       (kind == ResourceKind::Image ? "buffer" : "image") +
                       " access — declare an access that fits " +
                       (kind == ResourceKind::Image ? "an image" : "a buffer"));
  }
  if (write != is_write(access)) {
    return usage_error(write ? "declares write() of " + what +
                                   ", which only reads — declare it with read()"
                             : "declares read() of " + what +
                                   ", which writes — declare it with write() and use the "
                                   "handle it returns");
  }
  if (kind == ResourceKind::Image) {
    const bool depth_access =
        access == Access::DepthAttachmentWrite || access == Access::DepthAttachmentRead;
    const bool color_access =
        access == Access::ColorAttachmentWrite || access == Access::ColorAttachmentBlend;
    if (depth_access && !is_depth_format(r.image.format))
      return usage_error("uses " + what + " as a depth attachment, but its format is not a depth format");
    if (color_access && is_depth_format(r.image.format))
      return usage_error("uses " + what + " as a color attachment, but its format is a depth format — use depth attachment write");
  }
  if (is_shader_access(access) && stages == Stage::None && p.type == PassType::Transfer) {
    return usage_error("uses " + what + " from a shader in a transfer pass — pass the shader "
                       "Stage explicitly, or declare the pass Compute or Graphics");
  }
  if (version > r.version) {
    add_error(CompileErrorKind::InvalidHandle, p.name, r.name, acc,
              prefix + verb + what + " at version " + std::to_string(version) +
                  ", which was never written (latest is " + std::to_string(r.version) +
                  ") — use a handle returned by the graph",
              where);
    return write ? r.version : version;
  }
  if (version < r.version) {
    const uint32_t latest_writer = r.producers[r.version - 1];
    const std::string writer =
        latest_writer == pass ? "this pass" : quoted(passes_[latest_writer].name);
    add_error(CompileErrorKind::StaleHandle, p.name, r.name, acc,
              prefix + verb + what + " at version " + std::to_string(version) + ", but " +
                  writer + " already wrote version " + std::to_string(r.version) +
                  " — use the handle returned by write()",
              where);
    return write ? r.version : version;
  }
  if (write) {
    ++r.version;
    r.producers.push_back(pass);
  }
  passes_[pass].accesses.push_back(
      AccessRecord{kind, index, write ? r.version : version, access, stages, write, where});
  return write ? r.version : version;
}

ImageHandle PassBuilder::create_image(std::string name, const ImageDesc& desc,
                                      SourceLocation where) {
  ResourceNode node;
  node.name = std::move(name);
  node.kind = ResourceKind::Image;
  node.image = desc;
  node.where = where;
  node.created_by = pass_;
  return ImageHandle{graph_.add_resource(std::move(node)), 0};
}

BufferHandle PassBuilder::create_buffer(std::string name, const BufferDesc& desc,
                                        SourceLocation where) {
  ResourceNode node;
  node.name = std::move(name);
  node.kind = ResourceKind::Buffer;
  node.buffer = desc;
  node.where = where;
  node.created_by = pass_;
  return BufferHandle{graph_.add_resource(std::move(node)), 0};
}

ImageHandle PassBuilder::read(ImageHandle h, Access access, Stage stages,
                              SourceLocation where) {
  graph_.record_access(pass_, ResourceKind::Image, h.index, h.version, access, stages, false, where);
  return h;
}

BufferHandle PassBuilder::read(BufferHandle h, Access access, Stage stages,
                               SourceLocation where) {
  if (access == Access::ConditionalRenderingRead) {
    const PassNode& p = graph_.passes_[pass_];
    graph_.add_error(CompileErrorKind::IncompatibleUsage, p.name, "", to_string(access),
                     "pass " + quoted(p.name) +
                         ": declares read() of a buffer as a conditional rendering predicate — declare it "
                         "with conditional_on(), which also makes the pass conditional",
                     where);
    return h;
  }
  graph_.record_access(pass_, ResourceKind::Buffer, h.index, h.version, access, stages, false, where);
  return h;
}

ImageHandle PassBuilder::write(ImageHandle h, Access access, Stage stages,
                               SourceLocation where) {
  const uint32_t v =
      graph_.record_access(pass_, ResourceKind::Image, h.index, h.version, access, stages, true, where);
  return ImageHandle{h.index, v};
}

BufferHandle PassBuilder::write(BufferHandle h, Access access, Stage stages,
                                SourceLocation where) {
  const uint32_t v =
      graph_.record_access(pass_, ResourceKind::Buffer, h.index, h.version, access, stages, true, where);
  return BufferHandle{h.index, v};
}

void PassBuilder::set_side_effect() { graph_.passes_[pass_].side_effect = true; }

void PassBuilder::set_cache_key(const PersistentId& id, uint64_t key, SourceLocation where) {
  PassNode& p = graph_.passes_[pass_];
  for (const PassNode& other : graph_.passes_)
    if (&other != &p && other.cache_id == id)
      graph_.add_error(CompileErrorKind::DuplicateName, p.name, "", "",
                       "pass " + quoted(p.name) + ": cache id " + quoted(id.name()) +
                           " is already the cache id of pass " + quoted(other.name) +
                           " — each cached pass needs its own",
                       where);
  p.cache_id = id;
  p.cache_key = key;
}

void PassBuilder::run_after(std::string pass_name, SourceLocation where) {
  graph_.passes_[pass_].run_after.push_back(std::move(pass_name));
  graph_.passes_[pass_].run_after_where.push_back(where);
}

void PassBuilder::conditional_on(BufferHandle predicate, uint64_t offset, SourceLocation where) {
  PassNode& p = graph_.passes_[pass_];
  const std::string acc = to_string(Access::ConditionalRenderingRead);
  const auto fail = [&](const std::string& resource, const std::string& why) {
    graph_.add_error(CompileErrorKind::IncompatibleUsage, p.name, resource, acc, "pass " + quoted(p.name) + ": " + why,
                     where);
  };
  if (p.type == PassType::Transfer) {
    fail("", "is a transfer pass, which conditional rendering cannot skip (it discards draws and dispatches "
             "only) — declare the pass Compute or Graphics, or drop conditional_on()");
    return;
  }
  if (p.conditional()) {
    fail("", "declares conditional_on() twice (first predicate " + quoted(graph_.resources_[p.condition].name) +
                 ") — a pass has one predicate; combine them into one buffer");
    return;
  }
  const bool known = predicate.index < graph_.resources_.size() &&
                     graph_.resources_[predicate.index].kind == ResourceKind::Buffer;
  if (known) {
    const ResourceNode& r = graph_.resources_[predicate.index];
    if (offset % 4 != 0 || offset + 4 > r.buffer.size) {
      fail(r.name, "conditional_on(" + quoted(r.name) + ", offset " + std::to_string(offset) +
                       ") needs a multiple of 4 with 4 bytes inside the buffer (" + std::to_string(r.buffer.size) +
                       " bytes)");
      return;
    }
  }
  const size_t before = p.accesses.size();
  graph_.record_access(pass_, ResourceKind::Buffer, predicate.index, predicate.version,
                       Access::ConditionalRenderingRead, Stage::None, false, where);
  if (graph_.passes_[pass_].accesses.size() == before) return;  // invalid or stale: already reported
  PassNode& node = graph_.passes_[pass_];
  node.condition = predicate.index;
  node.condition_version = predicate.version;
  node.condition_offset = offset;
}

namespace {

// Graph-level resources differ only in kind, lifetime, description and states.
ResourceNode graph_resource(std::string name, Lifetime lifetime, SourceLocation where) {
  ResourceNode node;
  node.name = std::move(name);
  node.lifetime = lifetime;
  node.where = where;
  return node;
}

void set_import_states(ResourceNode& node, ResourceState initial, std::optional<ResourceState> final) {
  node.initial_state = initial;
  node.has_final_state = final.has_value();
  node.final_state = final.value_or(ResourceState{});
}

ResourceNode image_node(std::string name, Lifetime lifetime, const ImageDesc& desc, SourceLocation where) {
  ResourceNode node = graph_resource(std::move(name), lifetime, where);
  node.kind = ResourceKind::Image;
  node.image = desc;
  return node;
}

ResourceNode buffer_node(std::string name, Lifetime lifetime, const BufferDesc& desc, SourceLocation where) {
  ResourceNode node = graph_resource(std::move(name), lifetime, where);
  node.kind = ResourceKind::Buffer;
  node.buffer = desc;
  return node;
}

}  // namespace

ImageHandle RenderGraph::persistent_image(const PersistentId& id, const ImageDesc& desc, SourceLocation where) {
  ResourceNode node = image_node(id.name(), Lifetime::Persistent, desc, where);
  node.persistent_id = id;
  return ImageHandle{add_resource(std::move(node)), 0};
}

BufferHandle RenderGraph::persistent_buffer(const PersistentId& id, const BufferDesc& desc, SourceLocation where) {
  ResourceNode node = buffer_node(id.name(), Lifetime::Persistent, desc, where);
  node.persistent_id = id;
  return BufferHandle{add_resource(std::move(node)), 0};
}

ImageHandle RenderGraph::import_image(std::string name, const ImageDesc& desc, ResourceState initial,
                                      std::optional<ResourceState> final,
                                      SourceLocation where) {
  ResourceNode node = image_node(std::move(name), Lifetime::Imported, desc, where);
  set_import_states(node, initial, final);
  return ImageHandle{add_resource(std::move(node)), 0};
}

BufferHandle RenderGraph::import_buffer(std::string name, const BufferDesc& desc,
                                        ResourceState initial, std::optional<ResourceState> final,
                                        SourceLocation where) {
  ResourceNode node = buffer_node(std::move(name), Lifetime::Imported, desc, where);
  set_import_states(node, initial, final);
  return BufferHandle{add_resource(std::move(node)), 0};
}

void RenderGraph::bind_import(uint32_t resource, const void* physical) {
  if (resource >= resources_.size() || resources_[resource].lifetime != Lifetime::Imported)
    throw std::logic_error("RenderGraph::bind_import: resource " + std::to_string(resource) + " is not an import");
  resources_[resource].physical = physical;
}

}  // namespace skyglass::rg
