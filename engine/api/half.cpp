#include "engine/api/half.hpp"

#include <bit>

namespace skyglass::api {

uint16_t float_to_half(float value) {
  const uint32_t f = std::bit_cast<uint32_t>(value);
  const uint32_t sign = (f >> 16) & 0x8000u;
  const uint32_t abs = f & 0x7fffffffu;
  if (abs >= 0x7f800000u) {  // Inf, or NaN (kept quiet, payload's top bit set)
    return uint16_t(sign | 0x7c00u | (abs > 0x7f800000u ? 0x0200u | ((abs >> 13) & 0x3ffu) : 0u));
  }
  if (abs >= 0x477ff000u) return uint16_t(sign | 0x7c00u);  // rounds past 65504: Inf
  if (abs < 0x38800000u) {                                  // below the smallest normal half: subnormal or zero
    if (abs < 0x33000000u) return uint16_t(sign);           // below half the smallest subnormal: 0
    const uint32_t exponent = abs >> 23;
    const uint32_t mantissa = (abs & 0x7fffffu) | 0x800000u;
    // In units of the smallest subnormal (2^-24): mantissa * 2^(exponent - 126).
    const uint32_t shift = 126u - exponent;
    const uint32_t half_mantissa = mantissa >> shift;
    const uint32_t remainder = mantissa & ((1u << shift) - 1u);
    const uint32_t halfway = 1u << (shift - 1u);
    uint32_t h = half_mantissa;
    if (remainder > halfway || (remainder == halfway && (h & 1u))) ++h;
    return uint16_t(sign | h);
  }
  // Normal: rebias the exponent (127 -> 15) and round the mantissa's low 13 bits.
  uint32_t h = ((abs - 0x38000000u) >> 13);
  const uint32_t remainder = abs & 0x1fffu;
  if (remainder > 0x1000u || (remainder == 0x1000u && (h & 1u))) ++h;  // may carry into the exponent: right
  return uint16_t(sign | h);
}

void floats_to_halves(std::span<const float> in, std::span<uint16_t> out) {
  for (size_t i = 0; i < in.size() && i < out.size(); ++i) out[i] = float_to_half(in[i]);
}

}  // namespace skyglass::api
