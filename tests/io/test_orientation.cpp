// Tests of the canonical frame (io/orientation.h): NRRD files whose space directions flip and
// permute the axes (LPS, RAS and LAS spaces), NIfTI-1 and NIfTI-2 files with sform and qform,
// each read into the same canonical volume as the plain file; oblique files refused naming
// their matrix; the world bounding box of the canonical volume equals the file's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/io_test_util.h"
#include "isosurface/marching_cubes.h"
#include "io/nifti_reader.h"
#include "io/nrrd_reader.h"
#include "io/orientation.h"

using namespace voxlab;
using namespace voxlab::io;
using voxlab::iotest::putValue;
using voxlab::iotest::TempDir;
using voxlab::iotest::writeBytes;

namespace {

const Vec3 kSpacing{0.5, 1.25, 3.0};
const Vec3 kOrigin{-10, 20, 5};

/// The reference: a 5 x 4 x 3 int16 volume in LPS with identity directions.
Volume<int16_t> plain() {
  Volume<int16_t> v(5, 4, 3, kSpacing, kOrigin);
  for (int64_t k = 0; k < 3; ++k)
    for (int64_t j = 0; j < 4; ++j)
      for (int64_t i = 0; i < 5; ++i) v.at(i, j, k) = int16_t(i + 10 * j + 100 * k);
  return v;
}

/// The plain volume stored with a signed axis permutation: file axis c runs along world axis
/// axis[c], against it when flip[c]. Returns the file's voxels (file order), its direction
/// vectors (LPS) and origin (LPS world position of file voxel 0).
struct Stored {
  Index3 dims;
  std::vector<int16_t> voxels;
  Vec3 dirs[3];
  Vec3 origin;
};

Stored store(const Volume<int16_t>& v, std::array<int, 3> axis, std::array<bool, 3> flip) {
  Stored s;
  const Index3 d = v.dims();
  for (int c = 0; c < 3; ++c) s.dims[size_t(c)] = d[size_t(axis[size_t(c)])];
  s.origin = kOrigin;
  for (int c = 0; c < 3; ++c) {
    const int a = axis[size_t(c)];
    Vec3 dir{0, 0, 0};
    dir[a] = flip[size_t(c)] ? -kSpacing[a] : kSpacing[a];
    s.dirs[c] = dir;
    if (flip[size_t(c)]) s.origin[a] += kSpacing[a] * double(d[size_t(a)] - 1);
  }
  for (int64_t k = 0; k < s.dims[2]; ++k)
    for (int64_t j = 0; j < s.dims[1]; ++j)
      for (int64_t i = 0; i < s.dims[0]; ++i) {
        const int64_t f[3] = {i, j, k};
        int64_t w[3] = {0, 0, 0};
        for (int c = 0; c < 3; ++c) {
          const int a = axis[size_t(c)];
          w[a] = flip[size_t(c)] ? d[size_t(a)] - 1 - f[c] : f[c];
        }
        s.voxels.push_back(v.at(w[0], w[1], w[2]));
      }
  return s;
}

std::string vec(const Vec3& v) {
  std::ostringstream os;
  os << '(' << v.x << ',' << v.y << ',' << v.z << ')';
  return os.str();
}

/// An attached little-endian raw NRRD; `space` "left-posterior-superior" keeps LPS vectors,
/// RAS / LAS negate the axes LPS differs in, so the file still describes the same object.
std::string nrrdFile(const Stored& s, const std::string& space) {
  auto toSpace = [&](Vec3 v) {
    if (space == "right-anterior-superior") v.x = -v.x, v.y = -v.y;
    if (space == "left-anterior-superior") v.y = -v.y;
    return v;
  };
  std::ostringstream h;
  h << "NRRD0004\ntype: short\ndimension: 3\nspace: " << space << "\nsizes: " << s.dims[0] << ' ' << s.dims[1] << ' '
    << s.dims[2] << "\nspace directions: " << vec(toSpace(s.dirs[0])) << ' ' << vec(toSpace(s.dirs[1])) << ' '
    << vec(toSpace(s.dirs[2])) << "\nspace origin: " << vec(toSpace(s.origin)) << "\nendian: little\nencoding: raw\n\n";
  std::string bytes = h.str();
  for (int16_t v : s.voxels) putValue<int16_t>(bytes, v, false);
  return bytes;
}

void expectCanonical(const AnyVolume& any, const Volume<int16_t>& want) {
  ASSERT_EQ(typeOf(any), VoxelType::i16);
  const auto& v = std::get<Volume<int16_t>>(any);
  EXPECT_EQ(v.dims(), want.dims());
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(v.spacing()[a], want.spacing()[a]) << "axis " << a;
    EXPECT_DOUBLE_EQ(v.origin()[a], want.origin()[a]) << "axis " << a;
  }
  EXPECT_EQ(v.values(), want.values());
}

struct Case {
  std::array<int, 3> axis;
  std::array<bool, 3> flip;
};
const Case kCases[] = {
    {{0, 1, 2}, {true, false, false}}, {{0, 1, 2}, {false, true, true}},  {{2, 0, 1}, {false, false, false}},
    {{1, 2, 0}, {true, false, true}},  {{1, 0, 2}, {true, true, true}},   {{0, 1, 2}, {true, true, false}},
    {{0, 1, 2}, {true, true, true}},   {{0, 1, 2}, {false, true, false}},
};

}  // namespace

TEST(Orientation, FlippedAndPermutedNrrdReadsAsThePlainVolumeInEverySpace) {
  TempDir tmp;
  const auto ref = plain();
  for (const char* space : {"left-posterior-superior", "right-anterior-superior", "left-anterior-superior"}) {
    for (const auto& c : kCases) {
      const std::string f = tmp.file("o.nrrd");
      writeBytes(f, nrrdFile(store(ref, c.axis, c.flip), space));
      SCOPED_TRACE(std::string(space) + " axes " + std::to_string(c.axis[0]) + std::to_string(c.axis[1]) +
                   std::to_string(c.axis[2]));
      expectCanonical(readNrrd(f), ref);
      const VolumeHeader h = probeNrrd(f);
      EXPECT_TRUE(h.orientation.reorders());
      EXPECT_EQ(h.orientation.canonical_dims, ref.dims());
    }
  }
}

TEST(Orientation, CanonicalWorldBoxIsTheFilesVoxelCentreBox) {
  const auto ref = plain();
  const Stored s = store(ref, {1, 2, 0}, {true, false, true});
  Affine a;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) a.m[size_t(r)][size_t(c)] = s.dirs[c][r];
  for (int r = 0; r < 3; ++r) a.m[size_t(r)][3] = s.origin[r];
  const Orientation o = canonicalOrientation(a, s.dims, "x");
  Vec3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  for (int corner = 0; corner < 8; ++corner) {
    Vec3 p;
    for (int r = 0; r < 3; ++r) {
      p[r] = a.m[size_t(r)][3];
      for (int c = 0; c < 3; ++c)
        p[r] += a.m[size_t(r)][size_t(c)] * double((corner >> c & 1) ? s.dims[size_t(c)] - 1 : 0);
      lo[r] = std::min(lo[r], p[r]);
      hi[r] = std::max(hi[r], p[r]);
    }
  }
  Volume<int16_t> canon(o.canonical_dims[0], o.canonical_dims[1], o.canonical_dims[2], o.spacing(), o.origin());
  EXPECT_EQ(canon.worldMin(), lo);
  EXPECT_EQ(canon.worldMax(), hi);
  EXPECT_EQ(canon.worldMin(), ref.worldMin());
  EXPECT_EQ(canon.worldMax(), ref.worldMax());
}

TEST(Orientation, ObliqueDirectionsAreRefusedNamingTheMatrix) {
  TempDir tmp;
  const double c = std::cos(10 * M_PI / 180), s = std::sin(10 * M_PI / 180);
  const std::string f = tmp.file("oblique.nrrd");
  std::ostringstream h;
  h << "NRRD0004\ntype: uchar\ndimension: 3\nspace: left-posterior-superior\nsizes: 2 2 2\n"
    << "space directions: (" << c << ',' << s << ",0) (" << -s << ',' << c << ",0) (0,0,1)\n"
    << "space origin: (0,0,0)\nencoding: raw\n\n"
    << std::string(8, '\0');
  writeBytes(f, h.str());
  for (auto call : {+[](const std::string& p) { readNrrd(p); }, +[](const std::string& p) { probeNrrd(p); }}) {
    try {
      call(f);
      ADD_FAILURE() << "oblique file accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(f + ": oblique orientation (index-to-world [[0.98480"), std::string::npos) << m;
      EXPECT_NE(m.find("axis 0 is 10° off the nearest world axis"), std::string::npos) << m;
      EXPECT_NE(m.find("resample the file onto an axis-aligned grid first"), std::string::npos) << m;
    }
  }
}

TEST(Orientation, RoundingNoiseOffTheAxesIsAxisAligned) {
  Affine a;
  a.m[0] = {-2, 1e-9, 0, 7};
  a.m[1] = {0, 0, 3, 0};
  a.m[2] = {-3e-9, 1, 0, 0};
  const Orientation o = canonicalOrientation(a, {4, 5, 6}, "x");
  EXPECT_EQ(o.file_axis, (std::array<int, 3>{0, 2, 1}));
  EXPECT_EQ(o.flipped, (std::array<bool, 3>{true, false, false}));
  EXPECT_EQ(o.canonical_dims, (Index3{4, 6, 5}));
  EXPECT_EQ(o.spacing(), Vec3(2, 3, 1));
  EXPECT_EQ(o.origin(), Vec3(1, 0, 0));  // 7 - 2 * 3: the file's last voxel on the flipped axis
  EXPECT_EQ(affineText(o.canonical), "[[2,0,0,1],[0,3,0,0],[0,0,1,0],[0,0,0,1]]");
}

TEST(Orientation, SingularMatrixIsAnError) {
  Affine a;
  a.m[0] = {1, 1, 0, 0};
  a.m[1] = {0, 0, 0, 0};
  EXPECT_INPUT_ERROR(canonicalOrientation(a, {2, 2, 2}, "s.nrrd"),
                     "s.nrrd: index-to-world [[1,1,0,0],[0,0,0,0],[0,0,1,0],[0,0,0,1]]: axes 0 and 1 both run along "
                     "world axis 0 (singular matrix)");
}

// --- NIfTI: sform and qform in RAS, NIfTI-1 and NIfTI-2 ---------------------------------------

namespace {

struct NiftiOrient {
  int version = 1;
  int qform_code = 0, sform_code = 0;
  float quatern[3] = {0, 0, 0};
  float qfac = 1;
  Vec3 qoffset{0, 0, 0};
  double srow[3][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
};

/// A single-file .nii (int16, little-endian) of the stored voxels with pixdim = |dirs|.
std::string niftiFile(const Stored& s, const NiftiOrient& o) {
  std::string h;
  auto pad = [&](size_t to) { h.resize(to, '\0'); };
  const bool v1 = o.version == 1;
  auto real = [&](double v) { v1 ? putValue<float>(h, float(v), false) : putValue<double>(h, v, false); };
  putValue<int32_t>(h, v1 ? 348 : 540, false);
  if (!v1) h.append("n+2\0\r\n\032\n", 8);
  pad(v1 ? 40 : 12);
  if (!v1) putValue<int16_t>(h, 4, false), putValue<int16_t>(h, 16, false);  // datatype, bitpix
  const int64_t dim[8] = {3, s.dims[0], s.dims[1], s.dims[2], 1, 1, 1, 1};
  for (int64_t d : dim) v1 ? putValue<int16_t>(h, int16_t(d), false) : putValue<int64_t>(h, d, false);
  if (v1) pad(70), putValue<int16_t>(h, 4, false), putValue<int16_t>(h, 16, false), pad(76);
  else pad(104);
  real(o.qfac);
  for (int c = 0; c < 3; ++c) real(length(s.dirs[c]));
  for (int c = 3; c < 7; ++c) real(1);
  const double vox = v1 ? 352 : 544;
  v1 ? putValue<float>(h, float(vox), false) : putValue<int64_t>(h, int64_t(vox), false);
  real(1), real(0);  // scl_slope, scl_inter
  pad(v1 ? 252 : 344);
  v1 ? putValue<int16_t>(h, int16_t(o.qform_code), false) : putValue<int32_t>(h, o.qform_code, false);
  v1 ? putValue<int16_t>(h, int16_t(o.sform_code), false) : putValue<int32_t>(h, o.sform_code, false);
  for (float q : o.quatern) real(q);
  for (int a = 0; a < 3; ++a) real(o.qoffset[a]);
  for (const auto& row : o.srow)
    for (double v : row) real(v);
  if (v1) pad(344), h.append("n+1\0", 4);
  pad(size_t(vox));
  for (int16_t v : s.voxels) putValue<int16_t>(h, v, false);
  return h;
}

/// The sform rows (RAS) of a stored file: LPS directions and origin with x and y negated.
NiftiOrient sformOf(const Stored& s, int version) {
  NiftiOrient o;
  o.version = version;
  o.sform_code = 2;
  for (int r = 0; r < 3; ++r) {
    const double sign = r < 2 ? -1 : 1;
    for (int c = 0; c < 3; ++c) o.srow[r][c] = sign * s.dirs[c][r];
    o.srow[r][3] = sign * s.origin[r];
  }
  return o;
}

}  // namespace

TEST(Orientation, NiftiSformFlipsAndPermutationsNifti1AndNifti2) {
  TempDir tmp;
  const auto ref = plain();
  for (int version : {1, 2})
    for (const auto& c : kCases) {
      const Stored s = store(ref, c.axis, c.flip);
      const std::string f = tmp.file("s.nii");
      writeBytes(f, niftiFile(s, sformOf(s, version)));
      SCOPED_TRACE("NIfTI-" + std::to_string(version));
      expectCanonical(readNifti(f), ref);
      EXPECT_EQ(probeNifti(f).orientation.canonical_dims, ref.dims());
    }
}

TEST(Orientation, NiftiQformQuaternionAndTheSformPreferredOverIt) {
  TempDir tmp;
  const auto ref = plain();
  // Rotation by 180° about z (quatern d = 1) in RAS is the identity in LPS: the file is the
  // plain volume, and the RAS offset is the LPS origin with x and y negated.
  const Stored s = store(ref, {0, 1, 2}, {false, false, false});
  for (int version : {1, 2}) {
    NiftiOrient q;
    q.version = version;
    q.qform_code = 1;
    q.quatern[2] = 1;
    q.qoffset = {-kOrigin.x, -kOrigin.y, kOrigin.z};
    const std::string f = tmp.file("q.nii");
    writeBytes(f, niftiFile(s, q));
    SCOPED_TRACE("NIfTI-" + std::to_string(version));
    expectCanonical(readNifti(f), ref);
    EXPECT_FALSE(probeNifti(f).orientation.reorders());

    // The same qform with qfac -1 negates the k axis; an sform (code > 0) describing the
    // stored file wins over it.
    const Stored flipped = store(ref, {0, 2, 1}, {true, false, true});
    NiftiOrient both = sformOf(flipped, version);
    both.qform_code = 1;
    both.quatern[2] = 1;
    both.qfac = -1;
    writeBytes(f, niftiFile(flipped, both));
    expectCanonical(readNifti(f), ref);
  }
}

TEST(Orientation, NiftiWithoutTransformKeepsTheVoxelSizesUnflipped) {
  TempDir tmp;
  const auto ref = plain();
  const Stored s = store(ref, {0, 1, 2}, {false, false, false});
  writeBytes(tmp.file("p.nii"), niftiFile(s, NiftiOrient{}));
  const AnyVolume any = readNifti(tmp.file("p.nii"));
  const auto& v = std::get<Volume<int16_t>>(any);
  EXPECT_EQ(v.values(), ref.values());
  EXPECT_EQ(v.spacing(), kSpacing);
  EXPECT_EQ(v.origin(), Vec3(0, 0, 0));
}

// --- world units downstream: an isosurface of a flipped file lies where the plain one does ---

TEST(Orientation, IsosurfaceOfAFlippedPermutedFileHasThePlainFilesWorldVertices) {
  TempDir tmp;
  const auto ref = plain();
  writeBytes(tmp.file("plain.nrrd"), nrrdFile(store(ref, {0, 1, 2}, {false, false, false}), "left-posterior-superior"));
  writeBytes(tmp.file("turned.nrrd"), nrrdFile(store(ref, {1, 2, 0}, {true, false, true}), "right-anterior-superior"));
  auto vertices = [&](const std::string& f) {
    const Mesh m = isosurface::marchingCubes(readNrrd(tmp.file(f)), 155.0);
    std::vector<std::array<float, 3>> v;
    for (size_t i = 0; i < m.numVertices(); ++i)
      v.push_back({m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]});
    std::sort(v.begin(), v.end());
    return v;
  };
  const auto a = vertices("plain.nrrd"), b = vertices("turned.nrrd");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);  // identical world positions (mm), not a mirrored or rotated copy
}

TEST(Orientation, Nifti2HeaderClaimsAreCheckedAgainstTheFileBeforeAllocating) {
  TempDir tmp;
  Stored s;
  s.dims = {30000, 30000, 30000};  // 5.4e13 bytes of int16 in a 544-byte file
  s.dirs[0] = {1, 0, 0}, s.dirs[1] = {0, 1, 0}, s.dirs[2] = {0, 0, 1};
  NiftiOrient o;
  o.version = 2;
  const std::string f = tmp.file("big2.nii");
  writeBytes(f, niftiFile(s, o));
  setMaxVolumeBytes(int64_t(1) << 50);  // the size check, not the memory ceiling, must refuse it
  try {
    readNifti(f);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("NIfTI header claims 30000×30000×30000 int16 (54000000000000 bytes) from "
                                         "vox_offset 544, but the file has 544 bytes"),
              std::string::npos)
        << e.what();
  }
  setMaxVolumeBytes(0);
}
