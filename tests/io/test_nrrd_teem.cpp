// The own NRRD reader against teem's (libteem, the format's reference implementation) on a
// generated corpus of headers: attached and detached (single file, pattern and LIST multi-file),
// raw and gzip, byte and line skips, both endians, six sample types, and the space fields (LPS,
// RAS, LAS, scanner-xyz, none; flipped and permuted directions; signed spacings). For each file:
// the dims, the type, the spacing, the orientation (world position of every voxel) and every
// voxel value must agree. Encodings the own reader does not support (ascii, bzip2) must be
// refused with a message while teem reads them. Skipped when voxlab was built without teem.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "io/io_test_util.h"
#include "io/nrrd_reader.h"

#ifdef VOXLAB_HAVE_TEEM
#include <teem/nrrd.h>
#endif

using namespace voxlab;
using namespace voxlab::io;
using voxlab::iotest::gzipBytes;
using voxlab::iotest::putValue;
using voxlab::iotest::TempDir;
using voxlab::iotest::writeBytes;

#ifdef VOXLAB_HAVE_TEEM
namespace {

struct TypeSpec {
  const char* nrrd_name;
  int bytes;
  double (*value)(int64_t n);  // the n-th sample, exactly representable in the type
};
const TypeSpec kTypes[] = {
    {"uchar", 1, [](int64_t n) { return double((n * 37) % 251); }},
    {"short", 2, [](int64_t n) { return double((n * 977) % 30011 - 15000); }},
    {"ushort", 2, [](int64_t n) { return double((n * 4099) % 65521); }},
    {"float", 4, [](int64_t n) { return double(float(n) * 0.25f - 3.5f); }},
    {"double", 8, [](int64_t n) { return double(n) / 8 - 100; }},
    {"int", 4, [](int64_t n) { return double((n * 7919) % 1000003 - 500000); }},
};

void putSample(std::string& out, const TypeSpec& t, double v, bool big) {
  const std::string name = t.nrrd_name;
  if (name == "uchar") out.push_back(char(uint8_t(v)));
  else if (name == "short") putValue<int16_t>(out, int16_t(v), big);
  else if (name == "ushort") putValue<uint16_t>(out, uint16_t(v), big);
  else if (name == "float") putValue<float>(out, float(v), big);
  else if (name == "double") putValue<double>(out, v, big);
  else putValue<int32_t>(out, int32_t(v), big);
}

/// One corpus entry.
struct Entry {
  const TypeSpec* type;
  bool big = false, gz = false;
  enum { attached, detached_one, detached_pattern, detached_list } layout = attached;
  int64_t byte_skip = 0, line_skip = 0;
  std::string space;                         // "" = no space field (spacings instead of directions)
  std::array<int, 3> axis{0, 1, 2};          // world axis of each file axis
  std::array<double, 3> step{1.5, 0.75, 2};  // signed step along it
};

/// Writes the entry (nx, ny, nz = 4, 3, 5) into `dir` and returns the header's path.
std::string writeEntry(const TempDir& tmp, const Entry& e, int n) {
  const int64_t dims[3] = {4, 3, 5};
  std::ostringstream h;
  h << "NRRD0004\n# corpus entry " << n << "\ntype: " << e.type->nrrd_name << "\ndimension: 3\nsizes: " << dims[0]
    << ' ' << dims[1] << ' ' << dims[2] << '\n';
  if (e.space.empty()) {
    h << "spacings: " << e.step[0] << ' ' << e.step[1] << ' ' << e.step[2] << '\n';
  } else {
    h << "space: " << e.space << "\nspace directions:";
    for (int c = 0; c < 3; ++c) {
      double v[3] = {0, 0, 0};
      v[e.axis[size_t(c)]] = e.step[size_t(c)];
      h << " (" << v[0] << ',' << v[1] << ',' << v[2] << ')';
    }
    h << "\nspace origin: (10,-20,30.5)\n";
  }
  if (e.type->bytes > 1) h << "endian: " << (e.big ? "big" : "little") << '\n';
  h << "encoding: " << (e.gz ? "gzip" : "raw") << '\n';
  if (e.byte_skip) h << "byte skip: " << e.byte_skip << '\n';
  if (e.line_skip) h << "line skip: " << e.line_skip << '\n';
  auto chunk = [&](int64_t first, int64_t count) {
    std::string s;
    for (int64_t v = first; v < first + count; ++v) putSample(s, *e.type, e.type->value(v), e.big);
    return s;
  };
  auto wrap = [&](const std::string& data) {
    std::string lines;
    for (int64_t l = 0; l < e.line_skip; ++l) lines += "skipped line " + std::to_string(l) + "\n";
    const std::string skipped(size_t(std::max<int64_t>(e.byte_skip, 0)), '\x5a');
    return lines + (e.gz ? gzipBytes(skipped + data) : skipped + data);
  };
  const int64_t slice = dims[0] * dims[1];
  const std::string base = "e" + std::to_string(n);
  if (e.layout == Entry::attached) {
    h << '\n';
    const std::string f = tmp.file(base + ".nrrd");
    writeBytes(f, h.str() + wrap(chunk(0, slice * dims[2])));
    return f;
  }
  if (e.layout == Entry::detached_one) {
    h << "data file: " << base << ".raw\n";
    writeBytes(tmp.file(base + ".raw"), wrap(chunk(0, slice * dims[2])));
  } else if (e.layout == Entry::detached_pattern) {
    h << "data file: " << base << ".%03d 1 " << dims[2] << " 1 2\n";
    for (int64_t k = 0; k < dims[2]; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, ".%03d", int(k + 1));
      writeBytes(tmp.file(base + name), wrap(chunk(k * slice, slice)));
    }
  } else {
    h << "data file: LIST 2\n";
    for (int64_t k = 0; k < dims[2]; ++k) {
      const std::string name = base + "_slice" + std::to_string(k) + ".bin";
      h << name << '\n';
      writeBytes(tmp.file(name), wrap(chunk(k * slice, slice)));
    }
  }
  const std::string f = tmp.file(base + ".nhdr");
  writeBytes(f, h.str());
  return f;
}

std::vector<Entry> corpus() {
  std::vector<Entry> out;
  int n = 0;
  const char* spaces[] = {"", "left-posterior-superior", "right-anterior-superior", "left-anterior-superior",
                          "scanner-xyz"};
  const std::array<int, 3> perms[] = {{0, 1, 2}, {2, 0, 1}, {1, 0, 2}};
  for (const auto& t : kTypes)
    for (int layout = 0; layout < 4; ++layout)
      for (int variant = 0; variant < 5; ++variant, ++n) {
        Entry e;
        e.type = &t;
        e.layout = decltype(e.layout)(layout);
        e.big = (n % 2) == 1;
        e.gz = (n % 3) == 1;
        e.space = spaces[n % 5];
        e.axis = perms[n % 3];
        e.step = {n % 4 == 1 ? -1.5 : 1.5, n % 7 < 3 ? -0.75 : 0.75, (n / 5) % 2 ? -2.0 : 2.0};
        if (variant == 2) e.byte_skip = 7;
        if (variant == 3) e.line_skip = 2;
        if (variant == 4 && !e.gz) e.byte_skip = -1;
        out.push_back(e);
      }
  return out;
}

/// LPS world position of file voxel (i, j, k) according to teem.
Vec3 teemWorld(const Nrrd* n, int64_t i, int64_t j, int64_t k) {
  const int64_t idx[3] = {i, j, k};
  Vec3 p{0, 0, 0};
  const bool has_space = n->spaceDim == 3;
  for (int r = 0; r < 3; ++r) {
    p[r] = has_space ? n->spaceOrigin[r] : 0.0;
    for (int c = 0; c < 3; ++c)
      p[r] += double(idx[c]) * (has_space ? n->axis[c].spaceDirection[r] : (r == c ? n->axis[c].spacing : 0.0));
  }
  if (n->space == nrrdSpaceRightAnteriorSuperior) p.x = -p.x, p.y = -p.y;
  if (n->space == nrrdSpaceLeftAnteriorSuperior) p.y = -p.y;
  return p;
}

std::string teemError() {
  char* err = biffGetDone(NRRD);
  std::string s = err ? err : "";
  free(err);
  return s;
}

}  // namespace

TEST(NrrdAgainstTeem, EveryVoxelOfTheCorpusAgrees) {
  TempDir tmp;
  const auto entries = corpus();
  int n = 0, compared = 0;
  for (const auto& e : entries) {
    const std::string f = writeEntry(tmp, e, n);
    SCOPED_TRACE("corpus entry " + std::to_string(n) + ": " + f);
    ++n;
    Nrrd* t = nrrdNew();
    ASSERT_EQ(nrrdLoad(t, f.c_str(), nullptr), 0) << teemError();
    const AnyVolume mine = readNrrd(f);
    ASSERT_EQ(t->dim, 3u);
    const Index3 md = dimsOf(mine);
    EXPECT_EQ(md[0] * md[1] * md[2], int64_t(t->axis[0].size * t->axis[1].size * t->axis[2].size));
    const Vec3 spacing = std::visit([](const auto& v) { return v.spacing(); }, mine);
    const Vec3 origin = std::visit([](const auto& v) { return v.origin(); }, mine);
    for (int64_t k = 0; k < int64_t(t->axis[2].size); ++k)
      for (int64_t j = 0; j < int64_t(t->axis[1].size); ++j)
        for (int64_t i = 0; i < int64_t(t->axis[0].size); ++i) {
          const Vec3 w = teemWorld(t, i, j, k);
          const Vec3 ijk = cdiv(w - origin, spacing);
          const int64_t a = std::llround(ijk.x), b = std::llround(ijk.y), c = std::llround(ijk.z);
          ASSERT_LT(std::fabs(ijk.x - double(a)) + std::fabs(ijk.y - double(b)) + std::fabs(ijk.z - double(c)), 1e-9)
              << "teem voxel (" << i << ", " << j << ", " << k << ") is not on the canonical grid";
          ASSERT_TRUE(a >= 0 && b >= 0 && c >= 0 && a < md[0] && b < md[1] && c < md[2]);
          const size_t lin = size_t(i + int64_t(t->axis[0].size) * (j + int64_t(t->axis[1].size) * k));
          const double want = nrrdDLookup[t->type](t->data, lin);
          const double got = std::visit([&](const auto& v) { return double(v.at(a, b, c)); }, mine);
          ASSERT_EQ(got, double(float(want))) << "voxel (" << i << ", " << j << ", " << k << ")";
          ++compared;
        }
    nrrdNuke(t);
  }
  EXPECT_EQ(n, 120);
  EXPECT_EQ(compared, 120 * 60);
}

TEST(NrrdAgainstTeem, EncodingsTheOwnReaderLacksAreRefusedNotMisread) {
  TempDir tmp;
  for (const char* enc : {"ascii", "bzip2"}) {
    const std::string f = tmp.file(std::string("x_") + enc + ".nrrd");
    std::string body = std::string("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 1 1\nencoding: ") + enc + "\n\n";
    if (std::string(enc) == "ascii") body += "1 2\n";
    writeBytes(f, body);
    if (std::string(enc) == "ascii") {
      Nrrd* t = nrrdNew();
      EXPECT_EQ(nrrdLoad(t, f.c_str(), nullptr), 0) << teemError();
      nrrdNuke(t);
    }
    EXPECT_INPUT_ERROR(readNrrd(f), f + ": unsupported NRRD encoding '" + enc + "' (supported: raw, gzip)");
  }
}

#else
TEST(NrrdAgainstTeem, EveryVoxelOfTheCorpusAgrees) {
  GTEST_SKIP() << "teem not found at configure time (install libteem-dev: scripts/install-deps.sh)";
}
#endif
