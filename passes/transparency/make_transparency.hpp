#pragma once
// Builds the transparency node a TransparencySettings names.
#include "passes/transparency/transparency.hpp"

#include <memory>

namespace skyglass::core {
class Context;
}

namespace skyglass::passes {

std::unique_ptr<TransparencyNode> make_transparency(core::Context& ctx, const TransparencySettings& settings);

}  // namespace skyglass::passes
