// RGBA float images with an optional depth channel, stored in an OpenImageIO ImageBuf.
// OIIO stays out of this header (pimpl); code that needs the ImageBuf includes image_oiio.h.
#pragma once

#include <memory>
#include <string>

namespace voxlab {

/// @brief A width × height image of float RGBA pixels, optionally with a depth channel "Z".
///
/// Pixels are stored interleaved, row-major, y = 0 at the top, 4 floats per pixel (R, G, B,
/// A) or 5 when the image has depth (R, G, B, A, Z). Colour is straight (unassociated)
/// alpha; no colour-space conversion is ever applied. The storage is an OIIO::ImageBuf with
/// local float pixels (see image_oiio.h for direct access).
///
/// Files: `.png` is written as 8- or 16-bit RGBA (each channel clamped to [0,1] and rounded
/// to the nearest of 0..255 or 0..65535, so the bytes are deterministic; depth is dropped);
/// `.exr` is written as 32-bit float R, G, B, A (+ Z), lossless, so a round trip is exact
/// (negative values such as signed normal components and depth survive).
class Image {
 public:
  struct Impl;  ///< Defined in image_oiio.h.

  /// @brief An empty 0 × 0 image.
  Image();
  /// @brief A transparent black image (all channels 0; depth 0 when present).
  /// @param w width in pixels (>= 0)
  /// @param h height in pixels (>= 0)
  /// @param with_depth add the fifth channel "Z"
  /// @throws InputError for negative sizes
  Image(int w, int h, bool with_depth = false);
  Image(const Image& other);
  Image(Image&& other) noexcept;
  Image& operator=(const Image& other);
  Image& operator=(Image&& other) noexcept;
  ~Image();

  int width() const;
  int height() const;
  bool hasDepth() const;
  /// @brief Floats per pixel: 4, or 5 with depth.
  int channels() const { return hasDepth() ? 5 : 4; }
  bool empty() const { return width() == 0 || height() == 0; }

  /// @brief Pointer to the RGBA(+Z) floats of pixel (x, y) inside the ImageBuf's local pixels.
  /// No bounds check. Pixel (x, y+1) is `channels() * width()` floats further on.
  float* pixel(int x, int y);
  const float* pixel(int x, int y) const;

  /// @brief Sets the colour of one pixel (depth unchanged).
  void setRGBA(int x, int y, float r, float g, float b, float a = 1.0f);
  /// @brief Reads the colour of one pixel into rgba[0..3].
  void getRGBA(int x, int y, float rgba[4]) const;
  /// @brief Depth of pixel (x, y); 0 when the image has no depth channel.
  float depth(int x, int y) const;
  /// @brief Sets the depth of pixel (x, y). @throws InputError when the image has no depth.
  void setDepth(int x, int y, float z);
  /// @brief Sets every pixel to (r, g, b, a) and, when present, depth to z.
  void fill(float r, float g, float b, float a = 1.0f, float z = 0.0f);

  /// @brief Writes by extension: .png (8- or 16-bit RGBA) or .exr (float RGBA + Z).
  /// Creates missing parent directories and writes to a temporary file in the same
  /// directory that is renamed over `path`, so readers never see a partial file. The bytes
  /// depend on the pixels only (no time stamps, no thread-dependent compression).
  /// @param path destination file
  /// @param png_bits bits per PNG channel, 8 or 16 (ignored for .exr)
  /// @throws InputError naming the file for an unsupported extension, bit depth or an I/O failure
  void write(const std::string& path, int png_bits = 8) const;
  /// @brief Reads a PNG/EXR (or any format OIIO reads). Channels named R, G, B, A, Z (or Y
  /// for grey) are mapped; a missing alpha becomes 1; a Z channel gives an image with depth.
  /// 8-bit files map byte k to exactly k / 255.0f.
  /// @throws InputError naming the file
  static Image read(const std::string& path);

  /// @brief Implementation access for image_oiio.h; not for general use.
  const Impl& impl() const { return *impl_; }
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace voxlab
