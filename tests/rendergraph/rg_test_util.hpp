#pragma once
// Helpers shared by the render-graph compiler tests: declaring passes without a
// Data struct, looking compiled results up by name, and a frame-like graph.
#include "rendergraph/compiled_graph.hpp"
#include "rendergraph/graph.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace skyglass::rg::test {

struct NoData {};

/// Declares a pass whose setup is `setup(builder)`; handles leave through captures.
template <class Setup>
void add(RenderGraph& g, std::string name, PassType type, Setup&& setup) {
  g.add_pass<NoData>(
      std::move(name), type, [&](PassBuilder& b, NoData&) { setup(b); },
      [](const NoData&, PassContext&) {});
}

inline ImageDesc image2d(uint32_t w, uint32_t h, VkFormat f) {
  ImageDesc d;
  d.width = w;
  d.height = h;
  d.format = f;
  return d;
}

/// Compiles and fails the test (with every message) if compilation fails.
inline CompiledGraph compile_ok(const RenderGraph& g, const CompileContext& ctx = {}) {
  CompileResult r = compile(g, ctx);
  EXPECT_TRUE(r.ok()) << r.error_text();
  return r.ok() ? std::move(*r.graph) : CompiledGraph{};
}

inline std::vector<std::string> order_names(const RenderGraph& g, const CompiledGraph& c) {
  std::vector<std::string> names;
  for (const CompiledPass& p : c.order) names.push_back(g.passes()[p.pass].name);
  return names;
}

inline std::vector<std::string> names_of(const RenderGraph& g, const std::vector<uint32_t>& passes) {
  std::vector<std::string> names;
  for (uint32_t p : passes) names.push_back(g.passes()[p].name);
  return names;
}

inline const CompiledPass* find_pass(const RenderGraph& g, const CompiledGraph& c,
                                     std::string_view name) {
  for (const CompiledPass& p : c.order)
    if (g.passes()[p.pass].name == name) return &p;
  return nullptr;
}

/// The barrier recorded before pass `pass` for resource `resource`, if any.
inline std::optional<Barrier> barrier(const RenderGraph& g, const CompiledGraph& c,
                                      std::string_view pass, std::string_view resource) {
  const CompiledPass* p = find_pass(g, c, pass);
  if (p == nullptr) {
    ADD_FAILURE() << "pass '" << pass << "' is not executed";
    return std::nullopt;
  }
  const uint32_t r = g.find_resource(resource);
  for (const Barrier& b : p->barriers)
    if (b.resource == r) return b;
  return std::nullopt;
}

inline const CompiledResource& res(const RenderGraph& g, const CompiledGraph& c,
                                   std::string_view name) {
  const uint32_t r = g.find_resource(name);
  EXPECT_NE(r, ImageHandle::k_invalid) << name;
  return c.resources.at(r);
}

/// Everything the compiler decided, by name, so graphs declared in another order compare equal.
std::string canonical(const RenderGraph& g, const CompiledGraph& c);

inline constexpr ResourceState k_host_read{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
                                           VK_IMAGE_LAYOUT_UNDEFINED};

/// A frame-like graph whose compiled form frame_test.cpp derives by hand (not the
/// engine's frame). `seed` permutes the declaration order where the data allows;
/// 0 is the natural order.
void declare_frame_like_graph(RenderGraph& g, unsigned seed);
inline constexpr uint64_t k_transmittance_key = 0x7a11;
inline constexpr uint64_t k_scattering_key = 0x5ca7;

}  // namespace skyglass::rg::test
