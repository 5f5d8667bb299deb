#pragma once
// fp32 -> IEEE 754 binary16 bits, round to nearest even (Inf and NaN kept), for
// the API's RGBA16F output. Done on the host: the renderer's output is fp32.
#include <cstdint>
#include <span>

namespace skyglass::api {

uint16_t float_to_half(float value);
void floats_to_halves(std::span<const float> in, std::span<uint16_t> out);

}  // namespace skyglass::api
