// voxlab::Image on OIIO::ImageBuf: pixel access, PNG/EXR writing (atomic) and reading.
#include "core/image_oiio.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <vector>

#include "core/error.h"

namespace voxlab {

namespace fs = std::filesystem;

namespace {

OIIO::ImageSpec makeSpec(int w, int h, bool with_depth) {
  OIIO::ImageSpec spec(w, h, with_depth ? 5 : 4, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "A"};
  if (with_depth) spec.channelnames.push_back("Z");
  spec.alpha_channel = 3;
  spec.z_channel = with_depth ? 4 : -1;
  return spec;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// Integer level of a float channel value for an n-bit PNG (top = 2^n - 1): clamp to [0,1]
/// (NaN -> 0), round half up.
template <class T>
T toLevel(float v) {
  constexpr double top = double(std::numeric_limits<T>::max());
  if (!(v > 0.0f)) return 0;
  if (v >= 1.0f) return std::numeric_limits<T>::max();
  return T(std::floor(double(v) * top + 0.5));
}

/// The image's RGBA channels as n-bit integers (T = uint8_t or uint16_t), interleaved.
template <class T>
std::vector<T> levels(const Image& im) {
  const int w = im.width(), h = im.height();
  std::vector<T> out(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* p = im.pixel(x, y);
      T* o = &out[(size_t(y) * size_t(w) + size_t(x)) * 4];
      for (int c = 0; c < 4; ++c) o[c] = toLevel<T>(p[c]);
    }
  return out;
}

/// Opens `out` on a PNG of the image's RGBA at `bits` per channel and writes it.
bool writePng(OIIO::ImageOutput& out, const std::string& file, const Image& im, int bits) {
  const OIIO::TypeDesc type = bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(im.width(), im.height(), 4, type);
  spec.channelnames = {"R", "G", "B", "A"};
  spec.alpha_channel = 3;
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the levels are exactly our straight RGBA
  if (!out.open(file, spec)) return false;
  if (bits == 16) return out.write_image(type, levels<uint16_t>(im).data());
  return out.write_image(type, levels<uint8_t>(im).data());
}

/// Builds an Image from interleaved pixels of `nch` channels already converted to float,
/// mapping channels by name.
Image imageFromFloats(const std::vector<float>& data, int w, int h, const std::vector<std::string>& names, int nch) {
  auto find = [&](std::initializer_list<const char*> wanted) {
    for (const char* n : wanted)
      for (int c = 0; c < nch && c < int(names.size()); ++c)
        if (names[size_t(c)] == n) return c;
    return -1;
  };
  int r = find({"R", "r", "red"}), g = find({"G", "g", "green"}), b = find({"B", "b", "blue"});
  int a = find({"A", "a", "alpha"}), z = find({"Z", "z", "depth"}), y = find({"Y", "y"});
  if (r < 0 && g < 0 && b < 0) {
    if (y >= 0) {
      r = g = b = y;
    } else if (nch <= 2) {  // grey or grey + alpha without names
      r = g = b = 0;
      if (nch == 2 && a < 0) a = 1;
    } else {  // unnamed: positional
      r = 0;
      g = 1;
      b = 2;
      if (nch >= 4 && a < 0 && z != 3) a = 3;
    }
  }
  Image im(w, h, z >= 0);
  for (int yy = 0; yy < h; ++yy)
    for (int xx = 0; xx < w; ++xx) {
      const float* s = &data[(size_t(yy) * size_t(w) + size_t(xx)) * size_t(nch)];
      float* d = im.pixel(xx, yy);
      d[0] = r >= 0 ? s[r] : 0.0f;
      d[1] = g >= 0 ? s[g] : 0.0f;
      d[2] = b >= 0 ? s[b] : 0.0f;
      d[3] = a >= 0 ? s[a] : 1.0f;
      if (z >= 0) d[4] = s[z];
    }
  return im;
}

/// Reads pixels of `format` (any OIIO type) into floats; 8- and 16-bit unsigned integers
/// map k to exactly k / (2^n - 1) (OIIO's own conversion may differ by an ulp).
template <class Getter>
std::vector<float> pixelsAsFloat(OIIO::TypeDesc format, size_t count, Getter get) {
  std::vector<float> out(count);
  if (format == OIIO::TypeDesc::UINT8) {
    std::vector<uint8_t> raw(count);
    if (!get(OIIO::TypeDesc::UINT8, raw.data())) return {};
    for (size_t i = 0; i < count; ++i) out[i] = float(raw[i]) / 255.0f;
  } else if (format == OIIO::TypeDesc::UINT16) {
    std::vector<uint16_t> raw(count);
    if (!get(OIIO::TypeDesc::UINT16, raw.data())) return {};
    for (size_t i = 0; i < count; ++i) out[i] = float(raw[i]) / 65535.0f;
  } else {
    if (!get(OIIO::TypeDesc::FLOAT, out.data())) return {};
  }
  return out;
}

std::string tempNameFor(const fs::path& target) {
  static std::atomic<uint64_t> counter{0};
  return "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter.fetch_add(1));
}

}  // namespace

Image::Image() : impl_(std::make_unique<Impl>()) {}

Image::Image(int w, int h, bool with_depth) : impl_(std::make_unique<Impl>()) {
  if (w < 0 || h < 0)
    throw InputError("Image: size " + std::to_string(w) + "x" + std::to_string(h) + " must not be negative");
  if (w > 0 && h > 0) impl_->buf.reset(makeSpec(w, h, with_depth), OIIO::InitializePixels::Yes);
  else impl_->buf.reset(makeSpec(0, 0, with_depth), OIIO::InitializePixels::No);
}

Image::Image(const Image& other) : impl_(std::make_unique<Impl>()) { *this = other; }
Image::Image(Image&& other) noexcept = default;
Image& Image::operator=(Image&& other) noexcept = default;
Image::~Image() = default;

Image& Image::operator=(const Image& other) {
  if (this == &other) return *this;
  if (!impl_) impl_ = std::make_unique<Impl>();
  int w = other.width(), h = other.height();
  bool d = other.hasDepth();
  if (w > 0 && h > 0) {
    impl_->buf.reset(makeSpec(w, h, d), OIIO::InitializePixels::No);
    std::memcpy(pixel(0, 0), other.pixel(0, 0), size_t(w) * size_t(h) * size_t(channels()) * sizeof(float));
  } else {
    impl_->buf.reset(makeSpec(0, 0, d), OIIO::InitializePixels::No);
  }
  return *this;
}

int Image::width() const { return impl_ ? impl_->buf.spec().width : 0; }
int Image::height() const { return impl_ ? impl_->buf.spec().height : 0; }
bool Image::hasDepth() const { return impl_ && impl_->buf.spec().nchannels == 5; }

float* Image::pixel(int x, int y) {
  float* base = static_cast<float*>(impl_->buf.localpixels());
  return base + (size_t(y) * size_t(width()) + size_t(x)) * size_t(channels());
}

const float* Image::pixel(int x, int y) const {
  const float* base = static_cast<const float*>(impl_->buf.localpixels());
  return base + (size_t(y) * size_t(width()) + size_t(x)) * size_t(channels());
}

void Image::setRGBA(int x, int y, float r, float g, float b, float a) {
  float* p = pixel(x, y);
  p[0] = r;
  p[1] = g;
  p[2] = b;
  p[3] = a;
}

void Image::getRGBA(int x, int y, float rgba[4]) const {
  const float* p = pixel(x, y);
  for (int c = 0; c < 4; ++c) rgba[c] = p[c];
}

float Image::depth(int x, int y) const { return hasDepth() ? pixel(x, y)[4] : 0.0f; }

void Image::setDepth(int x, int y, float z) {
  if (!hasDepth()) throw InputError("Image::setDepth: image has no depth channel");
  pixel(x, y)[4] = z;
}

void Image::fill(float r, float g, float b, float a, float z) {
  int n = channels();
  size_t count = size_t(width()) * size_t(height());
  if (count == 0) return;
  float* p = pixel(0, 0);
  for (size_t i = 0; i < count; ++i, p += n) {
    p[0] = r;
    p[1] = g;
    p[2] = b;
    p[3] = a;
    if (n == 5) p[4] = z;
  }
}

void Image::write(const std::string& path, int png_bits) const {
  const std::string ext = lowerExtension(path);
  if (ext != ".png" && ext != ".exr")
    throw InputError(path + ": unsupported image extension '" + ext + "' (expected .png or .exr)");
  if (ext == ".png" && png_bits != 8 && png_bits != 16)
    throw InputError(path + ": PNG bits per channel must be 8 or 16, not " + std::to_string(png_bits));
  const int w = width(), h = height();
  if (w == 0 || h == 0)
    throw InputError(path + ": cannot write an empty " + std::to_string(w) + "x" + std::to_string(h) + " image");

  const fs::path target(path);
  const fs::path dir = target.parent_path();
  std::error_code ec;
  if (!dir.empty()) {
    fs::create_directories(dir, ec);
    if (ec) throw InputError(path + ": cannot create directory " + dir.string() + ": " + ec.message());
  }
  const fs::path tmp = (dir.empty() ? fs::path(".") : dir) / tempNameFor(target);

  auto out = OIIO::ImageOutput::create(ext == ".png" ? "png" : "openexr");
  if (!out) throw InputError(path + ": no OpenImageIO writer: " + OIIO::geterror());

  bool ok = false;
  if (ext == ".png") {
    ok = writePng(*out, tmp.string(), *this, png_bits);
  } else {
    OIIO::ImageSpec spec = makeSpec(w, h, hasDepth());
    // zip is lossless and OpenEXR compresses each 16-line block on its own, so the bytes do not
    // depend on its thread count. OIIO stamps the write time into EXR headers (capDate) unless
    // DateTime is set; an empty one writes none, so equal pixels give equal files.
    spec.attribute("compression", "zip");
    spec.attribute("DateTime", "");
    ok = out->open(tmp.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixel(0, 0));
  }
  ok = out->close() && ok;
  if (!ok) {
    std::string err = out->geterror();
    fs::remove(tmp, ec);
    throw InputError(path + ": writing failed: " + err);
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw InputError(path + ": cannot rename temporary file into place: " + ec.message());
  }
}

Image Image::read(const std::string& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep PNG colour as stored
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) throw InputError(path + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, nch = spec.nchannels;
  if (w <= 0 || h <= 0 || nch <= 0) throw InputError(path + ": image has no pixels");
  std::vector<std::string> names = spec.channelnames;
  std::vector<float> data =
      pixelsAsFloat(spec.format, size_t(w) * size_t(h) * size_t(nch),
                    [&](OIIO::TypeDesc t, void* dst) { return in->read_image(0, 0, 0, nch, t, dst); });
  if (data.empty()) throw InputError(path + ": reading pixels failed: " + in->geterror());
  in->close();
  return imageFromFloats(data, w, h, names, nch);
}

Image imageFromBuf(const OIIO::ImageBuf& buf, const std::string& what) {
  const OIIO::ImageSpec& spec = buf.spec();
  const int w = spec.width, h = spec.height, nch = spec.nchannels;
  if (w <= 0 || h <= 0 || nch <= 0) throw InputError(what + ": image has no pixels");
  OIIO::ROI roi(spec.x, spec.x + w, spec.y, spec.y + h, spec.z, spec.z + 1, 0, nch);
  std::vector<float> data = pixelsAsFloat(spec.format, size_t(w) * size_t(h) * size_t(nch),
                                          [&](OIIO::TypeDesc t, void* dst) { return buf.get_pixels(roi, t, dst); });
  if (data.empty()) throw InputError(what + ": reading pixels failed: " + buf.geterror());
  return imageFromFloats(data, w, h, spec.channelnames, nch);
}

}  // namespace voxlab
