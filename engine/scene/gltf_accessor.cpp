#include "engine/scene/gltf_accessor.hpp"

#include <algorithm>
#include <cstring>

namespace skyglass::scene::gltf {
namespace {

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:  // not allowed by glTF 2.0 but harmless
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

template <class T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // memcpy: glTF data need not be aligned for us
  return v;
}

// One component, as the glTF spec converts it ("Animations" / "Meshes":
// normalized signed values clamp to -1).
double decode(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = load<int8_t>(p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = load<uint8_t>(p);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = load<int16_t>(p);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = load<uint16_t>(p);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: return load<int32_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<uint32_t>(p);
    default: return static_cast<double>(load<float>(p));
  }
}

// The bytes [view.byteOffset, +byteLength) of a buffer view, checked against
// its buffer.
struct ViewBytes {
  const unsigned char* data;
  std::size_t size;
  std::size_t stride;  // 0 = tightly packed
};

ViewBytes view_bytes(const Context& ctx, int view_index, const std::string& user) {
  const auto& m = ctx.model;
  ctx.check_index(view_index, m.bufferViews.size(), "bufferView", user);
  const auto& view = m.bufferViews[static_cast<std::size_t>(view_index)];
  const std::string who = user + " (bufferView " + std::to_string(view_index) + ")";
  ctx.check_index(view.buffer, m.buffers.size(), "buffer", who);
  const auto& buffer = m.buffers[static_cast<std::size_t>(view.buffer)];
  const std::size_t have = buffer.data.size();
  if (view.byteOffset > have || view.byteLength > have - view.byteOffset)
    ctx.fail(who + " covers bytes " + std::to_string(view.byteOffset) + ".." +
             std::to_string(view.byteOffset + view.byteLength) + " but buffer " +
             std::to_string(view.buffer) + " has only " + std::to_string(have) +
             " bytes: the file is truncated or corrupt; re-export it");
  return {buffer.data.data() + view.byteOffset, view.byteLength, view.byteStride};
}

// Checks that `count` elements of `elem` bytes, `stride` apart, starting at
// `offset`, fit in `size` bytes, without overflow.
bool fits(std::size_t offset, std::size_t count, std::size_t stride, std::size_t elem,
          std::size_t size) {
  if (count == 0) return offset <= size;
  if (offset > size || elem > size - offset) return false;
  // count - 1 more strides must fit in what is left after the first element.
  const std::size_t room = size - offset - elem;
  return stride == 0 ? true : (count - 1) <= room / stride;
}

void apply_sparse(const Context& ctx, const tinygltf::Accessor& acc, int components,
                  int elem_size, const std::string& user, AccessorData& out) {
  const auto& sp = acc.sparse;
  const std::string who = user + " sparse";
  if (sp.count < 1 || static_cast<std::size_t>(sp.count) > acc.count)
    ctx.fail(who + " count " + std::to_string(sp.count) + " is outside [1, " +
             std::to_string(acc.count) + "]");
  const std::size_t n = static_cast<std::size_t>(sp.count);

  const int index_size = component_size(sp.indices.componentType);
  if (sp.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      sp.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      sp.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    ctx.fail(who + " indices have component type " + std::to_string(sp.indices.componentType) +
             "; glTF allows only unsigned byte, short or int");
  if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
    ctx.fail(who + " has a negative byteOffset");

  const ViewBytes iv = view_bytes(ctx, sp.indices.bufferView, who + " indices");
  const ViewBytes vv = view_bytes(ctx, sp.values.bufferView, who + " values");
  const auto ioff = static_cast<std::size_t>(sp.indices.byteOffset);
  const auto voff = static_cast<std::size_t>(sp.values.byteOffset);
  const auto isz = static_cast<std::size_t>(index_size);
  const auto vsz = static_cast<std::size_t>(elem_size);
  if (!fits(ioff, n, isz, isz, iv.size)) ctx.fail(who + " indices run past the end of their bufferView");
  if (!fits(voff, n, vsz, vsz, vv.size)) ctx.fail(who + " values run past the end of their bufferView");

  const int csize = component_size(acc.componentType);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t target = static_cast<std::size_t>(
        decode(iv.data + ioff + i * isz, sp.indices.componentType, false));
    if (target >= out.count)
      ctx.fail(who + " index " + std::to_string(target) + " is out of range (accessor has " +
               std::to_string(out.count) + " elements)");
    for (int c = 0; c < components; ++c)
      out.values[target * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
          decode(vv.data + voff + i * vsz + static_cast<std::size_t>(c * csize), acc.componentType,
                 acc.normalized);
  }
}

}  // namespace

AccessorData read_accessor(const Context& ctx, int index, int components, const std::string& user) {
  const auto& m = ctx.model;
  ctx.check_index(index, m.accessors.size(), "accessor", user);
  const auto& acc = m.accessors[static_cast<std::size_t>(index)];
  const std::string who = user + " (accessor " + std::to_string(index) + ")";

  const int csize = component_size(acc.componentType);
  if (csize == 0) ctx.fail(who + " has unknown component type " + std::to_string(acc.componentType));
  const int have_components = type_components(acc.type);
  if (have_components != components)
    ctx.fail(who + " has " + std::to_string(have_components) + " components per element, expected " +
             std::to_string(components));
  const int elem_size = csize * components;

  AccessorData out;
  out.components = components;
  out.count = acc.count;

  if (acc.bufferView >= 0) {
    const ViewBytes view = view_bytes(ctx, acc.bufferView, who);
    const std::size_t stride = view.stride == 0 ? static_cast<std::size_t>(elem_size) : view.stride;
    if (stride < static_cast<std::size_t>(elem_size))
      ctx.fail(who + " has byteStride " + std::to_string(stride) + ", smaller than its " +
               std::to_string(elem_size) + "-byte elements");
    if (!fits(acc.byteOffset, acc.count, stride, static_cast<std::size_t>(elem_size), view.size))
      ctx.fail(who + ": " + std::to_string(acc.count) + " elements from byte " +
               std::to_string(acc.byteOffset) + " with stride " + std::to_string(stride) +
               " run past the end of bufferView " + std::to_string(acc.bufferView) + " (" +
               std::to_string(view.size) + " bytes): the file is corrupt; re-export it");
    out.values.resize(acc.count * static_cast<std::size_t>(components));
    for (std::size_t i = 0; i < acc.count; ++i) {
      const unsigned char* elem = view.data + acc.byteOffset + i * stride;
      for (int c = 0; c < components; ++c)
        out.values[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
            decode(elem + c * csize, acc.componentType, acc.normalized);
    }
  } else {
    // No bufferView: all zeros (then usually overwritten by sparse values).
    // Guard the allocation: without a buffer nothing bounds `count`.
    if (!acc.sparse.isSparse)
      ctx.fail(who + " has neither a bufferView nor sparse values; nothing to read");
    if (acc.count > (std::size_t{1} << 28))
      ctx.fail(who + " declares " + std::to_string(acc.count) + " elements without a bufferView");
    out.values.assign(acc.count * static_cast<std::size_t>(components), 0.0);
  }

  if (acc.sparse.isSparse) apply_sparse(ctx, acc, components, elem_size, who, out);
  return out;
}

std::vector<uint32_t> read_indices(const Context& ctx, int index, const std::string& user) {
  ctx.check_index(index, ctx.model.accessors.size(), "accessor", user);
  const int type = ctx.model.accessors[static_cast<std::size_t>(index)].componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    ctx.fail(user + " (accessor " + std::to_string(index) + ") has component type " +
             std::to_string(type) + "; indices must be unsigned byte, short or int");
  const AccessorData data = read_accessor(ctx, index, 1, user);
  std::vector<uint32_t> out(data.count);
  for (std::size_t i = 0; i < data.count; ++i) out[i] = static_cast<uint32_t>(data.values[i]);
  return out;
}

}  // namespace skyglass::scene::gltf
