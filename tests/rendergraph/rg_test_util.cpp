#include "tests/rendergraph/rg_test_util.hpp"

#include <algorithm>
#include <functional>
#include <random>
#include <sstream>

namespace skyglass::rg::test {
namespace {

std::string state(const ResourceState& s) {
  std::ostringstream o;
  o << "{stages=0x" << std::hex << s.stages << " access=0x" << s.access << std::dec
    << " layout=" << s.layout << "}";
  return o.str();
}

std::string barrier_text(const RenderGraph& g, const Barrier& b) {
  std::string s = g.resources()[b.resource].name + " " + state(b.src) + " -> " + state(b.dst);
  if (b.alias_handoff) s += " handoff from " + g.resources()[b.alias_previous].name;
  return s;
}

}  // namespace

std::string canonical(const RenderGraph& g, const CompiledGraph& c) {
  std::ostringstream o;
  for (const CompiledPass& p : c.order) {
    o << "pass " << g.passes()[p.pass].name << "\n";
    for (const Barrier& b : p.barriers) o << "  " << barrier_text(g, b) << "\n";
  }
  for (const std::string& n : names_of(g, c.culled)) o << "culled " << n << "\n";
  for (const std::string& n : names_of(g, c.skipped_cached)) o << "skipped " << n << "\n";
  for (const Barrier& b : c.final_barriers) o << "final " << barrier_text(g, b) << "\n";
  std::vector<std::string> lines;
  for (const CompiledResource& r : c.resources) {
    std::ostringstream l;
    l << "resource " << g.resources()[r.resource].name << " used=" << r.used << " [" << r.first_use
      << ".." << r.last_use << "] usage=" << r.image_usage << "/" << r.buffer_usage
      << " aliased=" << (r.alias_group >= 0) << " final=" << state(r.final_state);
    lines.push_back(l.str());
  }
  for (const AliasGroup& a : c.alias_groups) {
    std::string l = "alias " + std::to_string(a.size_estimate) + ":";
    for (uint32_t r : a.resources) l += " " + g.resources()[r].name;
    lines.push_back(l);
  }
  std::sort(lines.begin(), lines.end());
  for (const std::string& l : lines) o << l << "\n";
  return o.str();
}

void declare_frame_like_graph(RenderGraph& g, unsigned seed) {
  struct Handles {
    ImageHandle transmittance, scattering, depth, albedo, normal, material, hdr, ldr;
    BufferHandle readback;
  } h;
  const ImageDesc screen = image2d(640, 480, VK_FORMAT_R8G8B8A8_UNORM);
  auto with_format = [&](VkFormat f) {
    ImageDesc d = screen;
    d.format = f;
    return d;
  };
  struct Step {
    std::vector<int> after;
    std::function<void()> declare;
  };
  std::vector<Step> steps = {
      /*0*/ {{},
             [&] {
               h.transmittance = g.persistent_image(PersistentId("atmosphere.transmittance"),
                                                    image2d(256, 64, VK_FORMAT_R32G32B32A32_SFLOAT));
             }},
      /*1*/
      {{},
       [&] {
         ImageDesc d = image2d(256, 128, VK_FORMAT_R16G16B16A16_SFLOAT);
         d.depth = 32;
         h.scattering = g.persistent_image(PersistentId("atmosphere.scattering"), d);
       }},
      /*2*/
      {{},
       [&] { h.readback = g.import_buffer("output.readback", BufferDesc{640 * 480 * 12}, k_host_read, k_host_read); }},
      /*3*/
      {{0},
       [&] {
         add(g, "atmosphere.transmittance", PassType::Compute, [&](PassBuilder& b) {
           h.transmittance = b.write(h.transmittance, Access::StorageImageWrite);
           b.set_cache_key(PersistentId("atmosphere.transmittance"), k_transmittance_key);
         });
       }},
      /*4*/
      {{1, 3},
       [&] {
         add(g, "atmosphere.scattering", PassType::Compute, [&](PassBuilder& b) {
           b.read(h.transmittance, Access::Sampled, Stage::Compute);
           h.scattering = b.write(h.scattering, Access::StorageImageWrite);
           b.set_cache_key(PersistentId("atmosphere.scattering"), k_scattering_key);
         });
       }},
      /*5*/
      {{},
       [&] {
         add(g, "gbuffer", PassType::Graphics, [&](PassBuilder& b) {
           h.depth = b.write(b.create_image("gbuffer.depth", with_format(VK_FORMAT_D32_SFLOAT)),
                             Access::DepthAttachmentWrite);
           h.albedo = b.write(b.create_image("gbuffer.albedo", screen), Access::ColorAttachmentWrite);
           h.normal = b.write(b.create_image("gbuffer.normal", with_format(VK_FORMAT_R16G16B16A16_SFLOAT)),
                              Access::ColorAttachmentWrite);
           h.material = b.write(b.create_image("gbuffer.material", screen), Access::ColorAttachmentWrite);
         });
       }},
      /*6*/
      {{4, 5},
       [&] {
         add(g, "lighting", PassType::Graphics, [&](PassBuilder& b) {
           b.read(h.albedo, Access::Sampled, Stage::Fragment);
           b.read(h.normal, Access::Sampled, Stage::Fragment);
           b.read(h.material, Access::Sampled, Stage::Fragment);
           b.read(h.depth, Access::Sampled, Stage::Fragment);
           b.read(h.transmittance, Access::Sampled, Stage::Fragment);
           b.read(h.scattering, Access::Sampled, Stage::Fragment);
           h.hdr =
               b.write(b.create_image("hdr", with_format(VK_FORMAT_R16G16B16A16_SFLOAT)), Access::ColorAttachmentWrite);
         });
       }},
      /*7*/
      {{6},
       [&] {
         add(g, "tonemap", PassType::Graphics, [&](PassBuilder& b) {
           b.read(h.hdr, Access::Sampled);
           h.ldr = b.write(b.create_image("ldr", screen), Access::ColorAttachmentWrite);
         });
       }},
      /*8*/
      {{6},
       [&] {
         add(g, "debug.overlay", PassType::Graphics, [&](PassBuilder& b) {
           b.read(h.hdr, Access::Sampled);
           (void)b.write(b.create_image("debug.overlay", screen), Access::ColorAttachmentWrite);
         });
       }},
      /*9*/
      {{2, 6, 7},
       [&] {
         add(g, "readback", PassType::Transfer, [&](PassBuilder& b) {
           b.read(h.hdr, Access::TransferSrc);
           b.read(h.ldr, Access::TransferSrc);
           h.readback = b.write(h.readback, Access::TransferDst);
           b.set_side_effect();
         });
       }},
  };
  // A random linear extension of the "after" order (seed 0: declaration order as listed).
  std::mt19937 rng(seed);
  std::vector<bool> done(steps.size(), false);
  for (size_t n = 0; n < steps.size(); ++n) {
    std::vector<size_t> ready;
    for (size_t i = 0; i < steps.size(); ++i)
      if (!done[i] && std::all_of(steps[i].after.begin(), steps[i].after.end(),
                                  [&](int a) { return done[static_cast<size_t>(a)]; }))
        ready.push_back(i);
    const size_t pick = seed == 0 ? ready.front() : ready[rng() % ready.size()];
    steps[pick].declare();
    done[pick] = true;
  }
}

}  // namespace skyglass::rg::test
