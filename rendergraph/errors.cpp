// Names of the vocabulary enums and the formatting every error message shares.
// Why one place: a message a user can act on names the pass, the resource, the
// access and the file:line of the declaration, always in the same shape.
#include "rendergraph/compile_internal.hpp"

#include <string_view>

namespace skyglass::rg {

const char* to_string(Access a) {
  switch (a) {
    case Access::Sampled: return "sampled";
    case Access::StorageImageRead: return "storage image read";
    case Access::StorageImageWrite: return "storage image write";
    case Access::StorageImageReadWrite: return "storage image read-write";
    case Access::ColorAttachmentWrite: return "color attachment write";
    case Access::ColorAttachmentBlend: return "color attachment blend";
    case Access::DepthAttachmentWrite: return "depth attachment write";
    case Access::DepthAttachmentRead: return "depth attachment read";
    case Access::TransferSrc: return "transfer src";
    case Access::TransferDst: return "transfer dst";
    case Access::UniformBuffer: return "uniform buffer";
    case Access::StorageBufferRead: return "storage buffer read";
    case Access::StorageBufferWrite: return "storage buffer write";
    case Access::VertexBuffer: return "vertex buffer";
    case Access::IndexBuffer: return "index buffer";
    case Access::IndirectBuffer: return "indirect buffer";
    case Access::HostRead: return "host read";
    case Access::ConditionalRenderingRead: return "conditional rendering read";
  }
  return "(unknown access)";
}

const char* to_string(Lifetime l) {
  switch (l) {
    case Lifetime::Transient: return "transient";
    case Lifetime::Persistent: return "persistent";
    case Lifetime::Imported: return "imported";
  }
  return "(unknown lifetime)";
}

const char* to_string(ResourceKind k) { return k == ResourceKind::Image ? "image" : "buffer"; }

const char* to_string(CompileErrorKind k) {
  switch (k) {
    case CompileErrorKind::Cycle: return "cycle";
    case CompileErrorKind::ReadBeforeWrite: return "read before write";
    case CompileErrorKind::StaleHandle: return "stale handle";
    case CompileErrorKind::IncompatibleUsage: return "incompatible usage";
    case CompileErrorKind::InvalidHandle: return "invalid handle";
    case CompileErrorKind::UnknownPass: return "unknown pass";
    case CompileErrorKind::DuplicateName: return "duplicate name";
  }
  return "(unknown error)";
}

std::string CompileResult::error_text() const {
  std::string text;
  for (const CompileError& e : errors) {
    text += e.message;
    text += '\n';
  }
  return text;
}

namespace detail {

std::string quoted(std::string_view name) {
  std::string s = "'";
  s += name;
  s += '\'';
  return s;
}

std::string location(SourceLocation where) {
  // Strip the repository root (everything before "rendergraph/errors.cpp" in this
  // file's own path) so messages read "passes/plain_lighting_node.cpp:42".
  std::string_view file = where.file_name();
  constexpr std::string_view self = "rendergraph/errors.cpp";
  const std::string_view this_file = SourceLocation::current().file_name();
  if (this_file.size() >= self.size() && this_file.ends_with(self)) {
    const std::string_view root = this_file.substr(0, this_file.size() - self.size());
    if (!root.empty() && file.starts_with(root)) file.remove_prefix(root.size());
  }
  std::string s(file);
  s += ':';
  s += std::to_string(where.line());
  return s;
}

std::string located(std::string_view text, SourceLocation where) {
  std::string s(text);
  s += " (";
  s += location(where);
  s += ')';
  return s;
}

void Work::error(CompileErrorKind kind, std::string_view pass, std::string_view resource,
                 std::string_view access, std::string_view text, SourceLocation where) {
  errors.push_back(CompileError{kind, std::string(pass), std::string(resource), std::string(access),
                                where, located(text, where)});
}

}  // namespace detail
}  // namespace skyglass::rg
