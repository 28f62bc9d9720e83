#pragma once
// An RGB image written as PNG (zlib-compressed, 8 bits per channel), with
// what a map picture needs: filled rectangles and short labels in a built-in
// 5 x 7 pixel font (digits, '.', '-', ' ', and the letters of "sea dry max depth m s").
#include <cstdint>
#include <string>
#include <vector>

namespace nami {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class PngImage {
 public:
  PngImage(int width, int height, Rgb background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  void set(int x, int y, Rgb c);
  Rgb get(int x, int y) const;
  void fill(int x0, int y0, int x1, int y1, Rgb c);  ///< [x0, x1) x [y0, y1), clipped
  /// Text from (x, y) (its top left corner), each glyph `scale` pixels per font pixel;
  /// characters without a glyph are left blank.
  void text(int x, int y, const std::string& s, int scale, Rgb c);
  static int textWidth(const std::string& s, int scale) { return static_cast<int>(s.size()) * 6 * scale; }

  /// Throws std::runtime_error naming the path when it cannot be written.
  void write(const std::string& path) const;

 private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_;  ///< rows top first, RGB
};

}  // namespace nami
