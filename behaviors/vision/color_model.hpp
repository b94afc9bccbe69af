// thesis §4.5.2 "Visual Segmentation": the colour categories. Each category is a Gaussian in YUV
// fitted to labelled pixel examples; the Gaussians then classify every cell of a lookup table
// over YUV space (64³ cells). The camera delivers RGB, so that table is resampled once onto 64³
// RGB cells: classifying a pixel is one table read. Categories named
// as `background` (the table, the floor, the robot's own paint) are recognised so that they are
// not taken for objects, and never make regions.
// Shading: the light comes from above, so an object's top is brighter than its sides. Each
// object colour's examples fall into two brightness modes (lit tops, shaded sides), split by
// two-means on Y; the table also marks each cell lit or shaded by the midpoint between them. A
// colour whose modes lie closer than `kMinShading` (black: its sides are about as dark as its
// top) has no shaded cells.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/base/errors.hpp"

namespace osm::vision {

// A training file that could not be read: the message names the file and line.
class ColorModelError : public osm::RuntimeError {
 public:
  using osm::RuntimeError::RuntimeError;
};

struct ColorExample {
  std::string label;
  std::uint8_t r = 0, g = 0, b = 0;
};

// The examples of a training file, and which labels are background.
struct ColorTraining {
  std::vector<ColorExample> examples;
  std::set<std::string> background;
};

// Training file: `background NAME…` lines, then `LABEL R G B` lines; `#` starts a comment.
ColorTraining read_training(const std::string& path);
void write_training(const std::string& path, const ColorTraining& training,
                    const std::string& comment);

// YUV (BT.601, full range, U and V offset by 128) of an RGB pixel, in integers.
inline void to_yuv(int r, int g, int b, int& y, int& u, int& v) {
  y = (77 * r + 150 * g + 29 * b) >> 8;
  u = ((-43 * r - 85 * g + 128 * b) >> 8) + 128;
  v = ((128 * r - 107 * g - 21 * b) >> 8) + 128;
}

class ColorModel {
 public:
  static constexpr std::uint8_t kNone = 0;       // no category fits
  static constexpr std::uint8_t kShaded = 0x80;  // the surface bit: a colour's shaded side
  static constexpr int kMinShading = 15;         // Y units between the lit and shaded modes

  // Fits one Gaussian per label (at least 10 examples each) and fills the table.
  static ColorModel train(const ColorTraining& training);
  static ColorModel load(const std::string& path) { return train(read_training(path)); }

  // The category of a pixel: kNone, or an index into names() (1-based).
  std::uint8_t classify(int r, int g, int b) const {
    return static_cast<std::uint8_t>(surface(r, g, b) & ~kShaded);
  }
  // The category with the surface bit: kShaded set where the pixel is the colour's shaded side.
  std::uint8_t surface(int r, int g, int b) const {
    return by_rgb_[(static_cast<std::size_t>(r >> 2) << 12) |
                   (static_cast<std::size_t>(g >> 2) << 6) | static_cast<std::size_t>(b >> 2)];
  }
  // Whether a category's pixels tell a lit top from shaded sides.
  bool shows_shading(std::uint8_t category) const { return lit_from_[category] > 0; }
  // The category of a YUV colour (the table the Gaussians filled).
  std::uint8_t classify_yuv(int y, int u, int v) const { return table_[cell(y, u, v)]; }
  const std::string& name(std::uint8_t category) const { return names_.at(category); }
  std::uint8_t category(const std::string& name) const;  // kNone if unknown
  bool is_object(std::uint8_t category) const { return object_[category]; }

 private:
  static std::size_t cell(int y, int u, int v) {
    auto q = [](int c) { return static_cast<std::size_t>(std::clamp(c, 0, 255) >> 2); };
    return (q(y) << 12) | (q(u) << 6) | q(v);
  }
  std::vector<std::string> names_{"none"};
  std::vector<bool> background_{false};
  std::array<bool, 256> object_{};    // per category: neither none nor background
  std::array<int, 256> lit_from_{};   // per object category: Y from which it is lit; 0: always
  std::vector<std::uint8_t> table_;   // over YUV
  std::vector<std::uint8_t> by_rgb_;  // the same, resampled at RGB cell centres
};

}  // namespace osm::vision
