#include "core/volume.h"

#include "core/error.h"

namespace voxlab {

const char* voxelTypeName(VoxelType t) {
  switch (t) {
    case VoxelType::u8: return "uint8";
    case VoxelType::i16: return "int16";
    case VoxelType::u16: return "uint16";
    case VoxelType::f32: return "float";
  }
  return "?";
}

size_t voxelTypeBytes(VoxelType t) {
  switch (t) {
    case VoxelType::u8: return 1;
    case VoxelType::i16: return 2;
    case VoxelType::u16: return 2;
    case VoxelType::f32: return 4;
  }
  return 0;
}

VoxelType parseVoxelType(const std::string& s) {
  if (s == "uint8" || s == "u8" || s == "uchar") return VoxelType::u8;
  if (s == "int16" || s == "i16" || s == "short") return VoxelType::i16;
  if (s == "uint16" || s == "u16" || s == "ushort") return VoxelType::u16;
  if (s == "float" || s == "float32" || s == "f32") return VoxelType::f32;
  throw InputError("unknown voxel type '" + s + "' (expected uint8, int16, uint16 or float)");
}

Volume<float> toFloat(const AnyVolume& v) {
  return std::visit([](const auto& vol) { return toFloat(vol); }, v);
}

}  // namespace voxlab
