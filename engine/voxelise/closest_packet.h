// Exact closest-distance queries for packets of points (the dense far field of voxeliseMesh):
// our own BVH over the triangles (binned SAH build, small leaves, per-triangle data precomputed
// in double) traversed once by a packet of up to 64 points, e.g. a 4^3 brick of voxels. A node
// is entered when its box is nearer than the current upper bound of at least one active point;
// a leaf's triangles are tested against the active points only, in three steps over SoA lanes:
// a float lower bound (the distance to the triangle's disc: tight far away, where a sphere or a
// box is not), a float distance estimate, and for the pairs neither rules out the exact
// branchless double-precision point–triangle distance. GCC vector extensions; an AVX2 build of
// the same kernel is chosen at run time when the CPU has it.
//
// Exactness and determinism: the result for a point is the minimum over all triangles of one
// fixed function distance(t, p) (the same operation sequence in every lane, every packet and
// both builds: the kernel is compiled without floating-point contraction), so it does not
// depend on packet composition, seeds, bounds, traversal order or thread count. Pruning is
// conservative (float boxes rounded outwards, a relative margin on the bounds).
// No OpenVDB, no Embree.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "core/vec.h"
#include "voxelise/closest_packet_kernel.h"

namespace voxlab::voxelise {

class ClosestPacketBVH {
 public:
  static constexpr int kMaxLanes = 64;
  static constexpr uint32_t kNone = 0xffffffffu;

  /// Work done by queries (deterministic for a given sequence of calls).
  struct Counters {
    uint64_t nodes = 0;  ///< BVH nodes whose box was tested against the packet (root included)
    uint64_t tests = 0;  ///< (point, triangle) pairs tested in leaves and seeds (float lower bound)
    uint64_t pairs = 0;  ///< of those, the pairs not ruled out by the bound: float distance estimate
    uint64_t exact = 0;  ///< of those, the pairs not ruled out by the estimate: exact double distance
  };

  /// @brief Builds the BVH. @param leaf_size at most this many triangles per leaf (1..16)
  /// @throws InputError on an empty mesh
  explicit ClosestPacketBVH(const Mesh& mesh, int leaf_size = 4);

  /// @brief Exact unsigned distances of n <= 64 points to the mesh.
  /// @param x,y,z the points (world)
  /// @param bound per point an upper bound on its distance, or null (none). A bound only prunes:
  ///   a bound below the true distance is detected and the point searched again without it.
  /// @param seeds triangles (mesh indices) evaluated first for every point, e.g. the previous
  ///   packet's nearest; they only speed the search up. @throws InputError for n > 64 or a bad seed
  /// @param dist receives the distances; @param tri receives the nearest triangle of each
  ///   point (the lowest index among exact ties is not guaranteed; the distance is)
  /// @param kernel Auto: the AVX2 build when the CPU has AVX2, else the generic one (SSE2); both
  ///   give identical results (distances, triangles and counters; tests compare them). A 16-lane
  ///   AVX-512 build of the same kernel was tried and was ~12 % slower on bunny4 (not kept).
  enum class Kernel { Auto, Generic, Avx2 };
  void query(int n, const double* x, const double* y, const double* z, const double* bound, const uint32_t* seeds,
             int nseeds, double* dist, uint32_t* tri, Counters& c, Kernel kernel = Kernel::Auto) const;

  /// @brief The point–triangle distance the queries minimise (double; degenerate triangles:
  /// distance to their edges).
  double distance(uint32_t t, const Vec3& p) const;

  /// @brief One point (a packet of one).
  double closestDistance(const Vec3& p, uint32_t* tri = nullptr) const;

  size_t numNodes() const { return nodes_.size(); }
  size_t numTriangles() const { return ntri_; }
  /// "avx2" or "generic": the kernel build Kernel::Auto uses on this CPU.
  static const char* kernelName();
  static bool kernelAvailable(Kernel k);
  /// Nodes with a cylinder bound (flat-ish subtrees of at most 8 leaves).
  size_t numCylinders() const { return cylinders_; }
  /// Depth of the tree (root = 1).
  int depth() const { return depth_; }

  using Node = packet_kernel::Node;
  using Tri = packet_kernel::Tri;
  using TriF = packet_kernel::TriF;
  using Disc = packet_kernel::Disc;

 private:
  std::vector<Node> nodes_;
  std::vector<packet_kernel::Cylinder> cyls_;  ///< per node (kHasCylinder)
  std::vector<Tri> tris_;
  std::vector<TriF> trisf_;
  std::vector<packet_kernel::Disc> discs_;
  std::vector<uint32_t> slot_;  ///< mesh triangle -> position in tris_
  double centre_[3] = {0, 0, 0};
  double radius_ = 0;  ///< half diagonal of the mesh box (scale of the rounding margins)
  size_t ntri_ = 0;
  int depth_ = 0;
  size_t cylinders_ = 0;
};

}  // namespace voxlab::voxelise
