// The AVX2 build of the packet kernel (compiled with -mavx2 -ffp-contract=off, see
// CMakeLists.txt); called only when the CPU reports AVX2 (ClosestPacketBVH::query).
#include "voxelise/closest_packet_kernel.h"

#define VOXLAB_PK_NS avx2
#define VOXLAB_PK_ENTRY queryAvx2
#include "voxelise/closest_packet_kernel.inc"
