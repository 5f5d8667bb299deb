// png_check FILE.png WIDTH HEIGHT: exit 0 when the PNG has that size (0 0: any) and is not
// trivial: at least 64 distinct colours and both dark and bright pixels (a
// blank, cleared or single-colour frame fails). Used by the sample smoke tests.
#include "engine/io/png.hpp"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <iostream>
#include <set>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: png_check FILE.png WIDTH HEIGHT\n";
    return 2;
  }
  try {
    uint32_t w = 0, h = 0;
    const std::vector<uint8_t> rgba = skyglass::io::read_png(argv[1], w, h);
    const unsigned long want_w = std::stoul(argv[2]), want_h = std::stoul(argv[3]);
    if ((want_w != 0 || want_h != 0) && (w != want_w || h != want_h)) {
      std::cerr << "size " << w << "x" << h << ", expected " << argv[2] << "x" << argv[3] << "\n";
      return 1;
    }
    std::set<uint32_t> colours;
    int darkest = 255 * 3, brightest = 0;
    for (size_t i = 0; i + 3 < rgba.size(); i += 4) {
      colours.insert(uint32_t(rgba[i]) | uint32_t(rgba[i + 1]) << 8 | uint32_t(rgba[i + 2]) << 16);
      const int sum = rgba[i] + rgba[i + 1] + rgba[i + 2];
      darkest = std::min(darkest, sum);
      brightest = std::max(brightest, sum);
    }
    std::cout << colours.size() << " colours, channel sums " << darkest << " to " << brightest << "\n";
    if (colours.size() < 64 || brightest - darkest < 150) {
      std::cerr << "the image is (nearly) one colour: " << colours.size() << " colours\n";
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
