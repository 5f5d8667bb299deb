#pragma once
// Image error metrics of the quality benchmark, on the renderer's frame
// layouts (RGBA rows, alpha ignored): RMSE and max absolute error of linear HDR
// floats, PSNR and SSIM of 8-bit tonemapped images, and a difference image.
// SSIM follows Wang, Bovik, Sheikh & Simoncelli, "Image quality assessment:
// from error visibility to structural similarity", IEEE TIP 13(4), 2004: an
// 11x11 Gaussian window (sigma 1.5), K1 = 0.01, K2 = 0.03, L = 255, the mean of
// the SSIM map over the window positions inside the image, here averaged over R, G, B.
#include <cstdint>
#include <vector>

namespace skyglass::bench {

/// Root mean square of a - b over the RGB channels of RGBA floats. Values where
/// either image is not finite (inf, NaN) are left out: count them with
/// count_nonfinite_rgb so that they are reported rather than poisoning the mean.
double rmse_rgb(const std::vector<float>& a, const std::vector<float>& b);
/// Largest |a - b| over the finite RGB values of RGBA floats.
double max_abs_rgb(const std::vector<float>& a, const std::vector<float>& b);
/// Root mean square of the finite RGB values of RGBA floats.
double rms_rgb(const std::vector<float>& a);
/// Pixels with an RGB value that is not finite in `a` or in `b`.
uint64_t count_nonfinite_rgb(const std::vector<float>& a, const std::vector<float>& b);
/// 10 log10(255^2 / MSE) over the RGB channels of RGBA8 images; +inf when identical.
double psnr_rgb8(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);
/// Mean SSIM of two width x height RGBA8 images (1 when identical). Images
/// smaller than the 11-pixel window throw std::invalid_argument.
double ssim_rgb8(uint32_t width, uint32_t height, const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);
/// |a - b| x gain per RGB channel (clamped to 255), opaque: where two images differ.
std::vector<uint8_t> difference_rgb8(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, double gain);

}  // namespace skyglass::bench
