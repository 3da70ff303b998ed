// OpenImageIO view of voxlab::Image: include this (not image.h) where the ImageBuf is needed,
// e.g. to run OIIO::ImageBufAlgo on a rendered image.
#pragma once

#include <OpenImageIO/imagebuf.h>

#include "core/image.h"

namespace voxlab {

/// @brief The pimpl of Image: one ImageBuf with local float pixels, 4 channels (R,G,B,A)
/// or 5 (R,G,B,A,Z), contiguous and interleaved.
struct Image::Impl {
  OIIO::ImageBuf buf;
};

/// @brief The ImageBuf behind an image (float, 4 or 5 channels, local pixels).
/// Do not change its spec (size, channel count or type) through the mutable overload.
inline const OIIO::ImageBuf& imageBuf(const Image& im) { return im.impl().buf; }
inline OIIO::ImageBuf& imageBuf(Image& im) { return im.impl().buf; }

/// @brief Copies an arbitrary ImageBuf into an Image: channels named R, G, B, A and Z are
/// mapped (a single channel, or one named Y, is grey); missing alpha becomes 1.
/// @param buf source (any pixel type; converted to float)
/// @param what name used in error messages (e.g. the file)
/// @throws InputError when the buffer has no pixels
Image imageFromBuf(const OIIO::ImageBuf& buf, const std::string& what = "ImageBuf");

}  // namespace voxlab
