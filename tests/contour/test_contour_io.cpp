// The contour inputs of chapter 6: the plain contour format (round trip, every documented error
// with its file:line:col), the §6.9 input check (self-crossing and crossing contours rejected,
// keyholes and touching accepted) and DICOM RT Structure Sets.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/contours.h"
#include "contour/contour_io.h"
#include "contour/rtstruct.h"
#include "core/error.h"
#include "cli.h"
#include "csv.h"
#include "io/io_test_util.h"

using namespace voxlab;
using namespace voxlab::contour;
using voxlab::iotest::TempDir;

namespace {

Contour poly(std::vector<Vec2d> p, std::string name = "", bool closed = true) {
  Contour c;
  c.points = std::move(p);
  c.name = std::move(name);
  c.closed = closed;
  return c;
}

Contour circle(double cx, double cy, double r, int n, std::string name = "", bool ccw = true, int start = 0) {
  Contour c;
  c.name = std::move(name);
  for (int i = 0; i < n; ++i) {
    const int k = (i + start) % n;
    const double a = 2 * M_PI * k / n * (ccw ? 1 : -1);
    c.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return c;
}

ContourStack oneSlice(std::vector<Contour> cs, double z = 2.5) {
  ContourStack s;
  s.slices.push_back({z, std::move(cs)});
  return s;
}

std::string validationError(const ContourStack& s) {
  try {
    validateContours(s);
  } catch (const InputError& e) { return e.what(); }
  return "";
}

const char* kHeader = "voxlab-contours 1\n";

}  // namespace

// --- format ---------------------------------------------------------------------------------

TEST(ContourFile, RoundTripIsExact) {
  ContourStack s;
  s.name = "round trip";
  s.slices.push_back(
      {-1.25, {circle(0.1, -0.3, 20 / 3.0, 17, "outer"), circle(0.1, -0.3, 1e-7, 5, "tiny hole", false)}});
  s.slices.push_back({0.1 + 0.2, {poly({{1e300, -1e-300}, {-0.0, 3}, {5, 5}}, "open chain", false)}});
  s.slices.push_back(
      {7, {poly({{0, 0}, {1, 0}, {0, 1}}, "open ended label"), poly({{0, 0}, {1, 0}, {0, 1}}, "closed")}});
  s.slices.push_back({8, {}});  // an empty slice survives
  TempDir tmp;
  const std::string path = tmp.file("s.contours");
  writeContourFile(s, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp" + std::to_string(::getpid())));
  ContourStack r = readContourFile(path);
  EXPECT_EQ(r.name, s.name);
  ASSERT_EQ(r.slices.size(), s.slices.size());
  for (size_t i = 0; i < s.slices.size(); ++i) {
    EXPECT_EQ(r.slices[i].z, s.slices[i].z);
    ASSERT_EQ(r.slices[i].contours.size(), s.slices[i].contours.size());
    for (size_t j = 0; j < s.slices[i].contours.size(); ++j) {
      const Contour& a = s.slices[i].contours[j];
      const Contour& b = r.slices[i].contours[j];
      EXPECT_EQ(b.name, a.name);
      EXPECT_EQ(b.closed, a.closed);
      ASSERT_EQ(b.points.size(), a.points.size());
      for (size_t k = 0; k < a.points.size(); ++k) {
        EXPECT_EQ(b.points[k].x, a.points[k].x);
        EXPECT_EQ(b.points[k].y, a.points[k].y);
        EXPECT_EQ(std::signbit(b.points[k].x), std::signbit(a.points[k].x));
      }
    }
  }
  // And the text is a fixed point.
  EXPECT_EQ(formatContours(r), formatContours(s));
}

TEST(ContourFile, AcceptsAnyOrderOrientationStartPointAndComments) {
  const std::string text =
      "# a comment first\n"
      "\n"
      "  voxlab-contours   1   # trailing comment\n"
      "name  two slices  \n"
      "slice 5\n"
      "contour clockwise\n"
      "0 0\n0 1\n1 1\n1 0\n"
      "end\n"
      "slice -2.5e0\n"
      "\tcontour\n"
      "  +1 0  # a point\n0 1\n-1 0\n"
      "end\n"
      "slice 5.0\n"
      "contour second at five\n"
      "3 3\n4 3\n4 4\n"
      "end\n";
  ContourStack s = parseContours(text, "t.contours");
  EXPECT_EQ(s.name, "two slices");
  ASSERT_EQ(s.slices.size(), 2u);  // sorted, and the two slices at z = 5 merged
  EXPECT_EQ(s.slices[0].z, -2.5);
  EXPECT_EQ(s.slices[1].z, 5.0);
  ASSERT_EQ(s.slices[0].contours.size(), 1u);
  EXPECT_EQ(s.slices[0].contours[0].name, "t.contours:13");  // no label: file:line
  EXPECT_EQ(s.slices[0].contours[0].points[0].x, 1.0);
  ASSERT_EQ(s.slices[1].contours.size(), 2u);
  EXPECT_EQ(s.slices[1].contours[0].name, "clockwise");
  EXPECT_EQ(s.slices[1].contours[1].name, "second at five");
  EXPECT_TRUE(s.slices[1].contours[0].closed);
  EXPECT_NO_THROW(validateContours(s));
}

TEST(ContourFile, RepeatedClosingPointIsDropped) {
  ContourStack s = parseContours(std::string(kHeader) +
                                     "slice 0\ncontour\n0 0\n1 0\n1 1\n0 0\nend\n"
                                     "contour open\n0 0\n1 0\n0 0\nend\n",
                                 "t");
  ASSERT_EQ(s.slices[0].contours.size(), 2u);
  EXPECT_EQ(s.slices[0].contours[0].points.size(), 3u);
  EXPECT_EQ(s.slices[0].contours[1].points.size(), 3u);  // kept on an open contour
  EXPECT_FALSE(s.slices[0].contours[1].closed);
}

TEST(ContourFile, EveryErrorIsLocated) {
  const std::string h = kHeader;
  EXPECT_INPUT_ERROR(
      parseContours("", "e"),
      "e:1:1: expected 'voxlab-contours 1' (the first line of a contour file), found the end of the file");
  EXPECT_INPUT_ERROR(parseContours("# c\nslice 1\n", "e"),
                     "e:2:1: expected 'voxlab-contours 1' (the first line of a contour file), found 'slice'");
  EXPECT_INPUT_ERROR(parseContours("voxlab-contours\n", "e"),
                     "e:1:16: expected the format version 1 after 'voxlab-contours'");
  EXPECT_INPUT_ERROR(parseContours("voxlab-contours 2\n", "e"), "e:1:17: expected format version 1, found '2'");
  EXPECT_INPUT_ERROR(parseContours("voxlab-contours 1 x\n", "e"),
                     "e:1:19: expected end of line after the format version, found 'x'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice\n", "e"), "e:2:6: expected the slice's z after 'slice'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 1O\n", "e"), "e:2:7: expected a number (the slice's z), found '1O'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice nan\n", "e"), "e:2:7: expected a number (the slice's z), found 'nan'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice +-1\n", "e"), "e:2:7: expected a number (the slice's z), found '+-1'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice -inf\n", "e"), "e:2:7: expected a number (the slice's z), found '-inf'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 1e\n", "e"), "e:2:7: expected a number (the slice's z), found '1e'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 1 2\n", "e"),
                     "e:2:9: expected end of line after the slice's z, found '2'");
  EXPECT_INPUT_ERROR(parseContours(h + "contour\n", "e"), "e:2:1: expected 'slice <z>' before the first 'contour'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\n1 2\n", "e"),
                     "e:3:1: expected 'contour' before a point (points go inside a 'contour' ... 'end' block)");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\nend\n", "e"),
                     "e:3:1: expected 'contour' before 'end' (no contour is open)");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\npolygon\n", "e"),
                     "e:3:1: expected 'slice', 'contour' or 'name', found 'polygon'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\ncontour\n0 0\n1 x\n", "e"),
                     "e:5:3: expected a number (the point's y), found 'x'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\ncontour\n0 0\n1\n", "e"), "e:5:2: expected the point's y after its x");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\ncontour\n0 0\n1 1 1\n", "e"),
                     "e:5:5: expected end of line after the point's y, found '1'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\ncontour\n0 0\ny 1\n", "e"),
                     "e:5:1: expected a number (the point's x) or 'end', found 'y'");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\n  contour\n0 0\n1 0\n0 1\n", "e"),
                     "e:3:3: expected 'end' closing this contour before the end of the file");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\ncontour\n0 0\n1 0\n0 1\nslice 1\n", "e"),
                     "e:7:1: expected 'end' before 'slice' (the contour started at line 3 is not ended)");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\ncontour\n0 0\n1 0\n0 0\nend\n", "e"),
                     "e:7:1: expected at least 3 points in a closed contour, found 2 (the contour started at line 3; a "
                     "repeated closing point does not count)");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\ncontour open\n0 0\n end\n", "e"),
                     "e:5:2: expected at least 2 points in an open contour, found 1 (the contour started at line 3)");
  EXPECT_INPUT_ERROR(parseContours(h + "slice 0\ncontour\n0 0\n1 0\n0 1\nend now\n", "e"),
                     "e:7:5: expected end of line after 'end', found 'now'");
  EXPECT_INPUT_ERROR(readContourFile("/nonexistent/x.contours"),
                     "/nonexistent/x.contours: cannot open contour file: No such file or directory");
}

// --- validation (§6.9) --------------------------------------------------------------------

TEST(ContourValidate, FigureEightIsRejectedNamingSliceAndContour) {
  ContourStack s = oneSlice({circle(0, 0, 5, 8, "ok"), poly({{20, 0}, {30, 10}, {30, 0}, {20, 10}}, "eight")}, 7.5);
  s.slices.insert(s.slices.begin(), ContourSlice{0, {circle(0, 0, 5, 8)}});
  EXPECT_EQ(validationError(s),
            "slice 1 (z = 7.5): contour 1 'eight' crosses itself: its edges 0 and 2 cross at (25, 5) (the "
            "reconstruction needs closed, non-self-intersecting contours, §6.9)");
}

TEST(ContourValidate, CrossingsThroughASharedPointAreRejected) {
  // A figure eight whose crossing is a point it passes through twice.
  EXPECT_EQ(
      validationError(oneSlice({poly({{0, 0}, {1, 1}, {2, 2}, {2, 0}, {1, 1}, {0, 2}}, "eight")})),
      "slice 0 (z = 2.5): contour 0 'eight' crosses itself: its points 1 and 4 coincide at (1, 1) and cross there (the "
      "reconstruction needs closed, non-self-intersecting contours, §6.9)");
  // A square and a contour through two of its corners (inside along the diagonal): they cross
  // only at shared vertices.
  const Contour square = poly({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, "square");
  EXPECT_EQ(
      validationError(oneSlice({square, poly({{3, -1}, {2, 0}, {1, 1}, {0, 2}, {-1, 3}, {-1, -1}}, "diagonal")})),
      "slice 0 (z = 2.5): contour 0 'square' and contour 1 'diagonal' cross at (0, 2) (at a shared point; contours of "
      "one slice may nest or touch but not cross) (the reconstruction needs closed, non-self-intersecting contours, "
      "§6.9)");
  // Touching a corner from outside is fine.
  EXPECT_EQ(validationError(oneSlice({square, poly({{3, -1}, {2, 0}, {3, 1}}, "wedge")})), "");
}

TEST(ContourValidate, CrossingContoursAreRejected) {
  ContourStack s = oneSlice({circle(0, 0, 5, 32, "a"), circle(6, 0, 5, 32, "b")}, -1);
  const std::string e = validationError(s);
  EXPECT_EQ(e.rfind("slice 0 (z = -1): contour 0 'a' and contour 1 'b' cross at (3, ", 0), 0u) << e;
  // A crossing through a vertex of one contour lying inside an edge of the other.
  ContourStack t = oneSlice({poly({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, "square"),
                             poly({{5, 5}, {10, 5}, {15, 5}, {15, 8}, {10, 8}, {5, 8}}, "through vertices")});
  EXPECT_EQ(validationError(t),
            "slice 0 (z = 2.5): contour 0 'square' and contour 1 'through vertices' cross at (10, 5) (contours of one "
            "slice may nest "
            "or touch but not cross) (the reconstruction needs closed, non-self-intersecting contours, §6.9)");
}

TEST(ContourValidate, OpenDegenerateAndZeroAreaAreRejected) {
  EXPECT_EQ(validationError(oneSlice({poly({{0, 0}, {1, 0}, {1, 1}}, "chain", false)})),
            "slice 0 (z = 2.5): contour 0 'chain' is open (the reconstruction needs closed, non-self-intersecting "
            "contours, §6.9)");
  EXPECT_EQ(
      validationError(oneSlice({poly({{0, 0}, {1, 0}, {1, 0}, {0, 0}})})),
      "slice 0 (z = 2.5): contour 0 has 2 distinct points (at least 3 are needed) (the reconstruction needs closed, "
      "non-self-intersecting contours, §6.9)");
  EXPECT_EQ(
      validationError(oneSlice({poly({{0, 0}, {1, 1}, {2, 2}}, "line")})),
      "slice 0 (z = 2.5): contour 0 'line' has zero area (its points are collinear) (the reconstruction needs closed, "
      "non-self-intersecting contours, §6.9)");
}

TEST(ContourValidate, KeyholeAndTouchingAreAccepted) {
  // Keyhole: outer square 0..10 (ccw), a channel along y = 5 from x = 10 to the inner square
  // 3..7 (cw), and back along the same line.
  ContourStack k = oneSlice(
      {poly({{0, 0}, {10, 0}, {10, 5}, {7, 5}, {7, 3}, {3, 3}, {3, 7}, {7, 7}, {7, 5}, {10, 5}, {10, 10}, {0, 10}},
            "keyhole")});
  EXPECT_EQ(validationError(k), "");
  // A slanted keyhole (channel not axis aligned, inexact coordinates).
  Contour sk = circle(0, 0, 10, 64, "slanted keyhole");
  {
    const double a = 0.3;
    std::vector<Vec2d> p;
    for (int i = 0; i <= 64; ++i) {
      double t = a + 2 * M_PI * i / 64;
      if (i == 64) t = a + 2 * M_PI;
      p.push_back({10 * std::cos(t), 10 * std::sin(t)});
    }
    Vec2d in{4 * std::cos(a), 4 * std::sin(a)};
    p.push_back(in);
    for (int i = 1; i < 48; ++i) {
      double t = a - 2 * M_PI * i / 48;
      p.push_back({4 * std::cos(t), 4 * std::sin(t)});
    }
    p.push_back(in);
    sk.points = p;  // the last point (outer start) is implicit: the closing edge retraces the channel
  }
  EXPECT_EQ(validationError(oneSlice({sk})), "");
  // Touching: two squares sharing an edge; a square touching another's edge at one vertex;
  // nested contours; a contour touching itself at a vertex (bow tie through a shared point).
  EXPECT_EQ(validationError(oneSlice({poly({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), poly({{1, 0}, {2, 0}, {2, 1}, {1, 1}})})),
            "");
  EXPECT_EQ(validationError(oneSlice({poly({{0, 0}, {10, 0}, {10, 10}, {0, 10}}), poly({{10, 5}, {15, 4}, {15, 6}})})),
            "");
  EXPECT_EQ(validationError(oneSlice({circle(0, 0, 10, 40), circle(0, 0, 5, 40, "", false), circle(1, 0, 2, 20)})), "");
  EXPECT_EQ(validationError(oneSlice({poly({{0, 0}, {1, 1}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}, "touching itself")})), "");
  // Reversed and restarted contours validate the same.
  EXPECT_EQ(validationError(oneSlice({circle(0, 0, 10, 40, "", false, 13), circle(0, 0, 5, 40, "", true, 7)})), "");
}

TEST(ContourValidate, FiveThousandPointsInAHundredSlicesIsFast) {
  ContourStack s;
  for (int k = 0; k < 100; ++k) {
    const double z = -20 + 0.4 * k;
    const double r = std::sqrt(std::max(1.0, 400 - z * z));
    s.slices.push_back({z, {circle(0, 0, r, 40, "outer"), circle(0, 0, r / 2, 10, "hole", false)}});
  }
  ASSERT_EQ(s.numPoints(), 5000u);
  validateContours(s);  // warm
  const auto t0 = std::chrono::steady_clock::now();
  const int reps = 20;
  for (int i = 0; i < reps; ++i) validateContours(s);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / reps;
  RecordProperty("validate_5k_ms", std::to_string(ms));
  std::printf("validate 5k points / 100 slices: %.3f ms\n", ms);
  EXPECT_LT(ms, 10.0);
  // One slice of 5000 points still sweeps (not all pairs).
  ContourStack big = oneSlice({circle(0, 0, 100, 5000)});
  const auto t1 = std::chrono::steady_clock::now();
  validateContours(big);
  const double ms1 = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  std::printf("validate one 5000-point contour: %.3f ms\n", ms1);
  EXPECT_LT(ms1, 20.0);
}

// --- DICOM RT Structure Set ---------------------------------------------------------------

namespace {
std::string rtstructSmall() {
  const std::string p = std::string(VOXLAB_SHARED_DATA) + "/contours/rtstruct_small.dcm";
  return std::filesystem::exists(p) ? p : std::string();
}
}  // namespace

#define REQUIRE_RTSTRUCT(var)                                                                          \
  const std::string var = rtstructSmall();                                                             \
  if (var.empty()) {                                                                                   \
    GTEST_SKIP() << "shared data not found: " << VOXLAB_SHARED_DATA << "/contours/rtstruct_small.dcm"; \
  }

TEST(ContourRtStruct, ReadsTheSmallStructureSet) {
  REQUIRE_RTSTRUCT(path);
  std::vector<std::string> notes;
  size_t skipped = 99;
  ContourStack s = readRtStruct(path, "", &notes, &skipped);
  EXPECT_EQ(s.name, "patient");
  ASSERT_EQ(s.slices.size(), 3u);
  EXPECT_DOUBLE_EQ(s.slices[0].z, -200);
  EXPECT_DOUBLE_EQ(s.slices[1].z, -190);
  EXPECT_DOUBLE_EQ(s.slices[2].z, -180);
  for (const auto& sl : s.slices) {
    ASSERT_EQ(sl.contours.size(), 1u);
    const Contour& c = sl.contours[0];
    EXPECT_TRUE(c.closed);
    ASSERT_GE(c.points.size(), 3u);
    EXPECT_FALSE(c.points.front().x == c.points.back().x && c.points.front().y == c.points.back().y) << c.name;
  }
  // Every contour of this file repeats its closing point: 5, 6, 6 points stored, 4, 5, 5 read.
  EXPECT_EQ(s.slices[0].contours[0].points.size(), 4u);
  EXPECT_EQ(s.slices[1].contours[0].points.size(), 5u);
  EXPECT_EQ(s.slices[2].contours[0].points.size(), 5u);
  EXPECT_EQ(s.slices[0].contours[0].points[0].x, -200);
  EXPECT_EQ(s.slices[0].contours[0].points[0].y, 150);
  EXPECT_EQ(skipped, 0u);  // the chosen ROI has only CLOSED_PLANAR items
  ASSERT_EQ(notes.size(), 2u);
  for (const auto& n : notes) {
    EXPECT_NE(n.find("skipped"), std::string::npos) << n;
    EXPECT_NE(n.find("1 POINT"), std::string::npos) << n;
  }
  EXPECT_NO_THROW(validateContours(s));
  // By name and by number: the same stack.
  ContourStack byName = readRtStruct(path, "patient", nullptr);
  ContourStack byNumber = readRtStruct(path, "1", nullptr);
  EXPECT_EQ(formatContours(byName), formatContours(s));
  EXPECT_EQ(formatContours(byNumber), formatContours(s));
}

TEST(ContourRtStruct, ReadsTheSameWithAFileMetaHeader) {
  REQUIRE_RTSTRUCT(path);
  // Preamble, "DICM" and a minimal explicit-VR meta group naming implicit VR little endian (the
  // bare file's encoding), then the original dataset.
  auto element = [](uint16_t elem, const char* vr, const std::string& value) {
    std::string v = value;
    if (v.size() % 2) v.push_back('\0');
    std::string e;
    iotest::putValue<uint16_t>(e, 0x0002, false);
    iotest::putValue<uint16_t>(e, elem, false);
    e += vr;
    if (std::string(vr) == "OB") {
      iotest::putValue<uint16_t>(e, 0, false);
      iotest::putValue<uint32_t>(e, uint32_t(v.size()), false);
    } else {
      iotest::putValue<uint16_t>(e, uint16_t(v.size()), false);
    }
    return e + v;
  };
  std::string meta = element(0x0001, "OB", std::string("\0\1", 2)) +
                     element(0x0002, "UI", "1.2.840.10008.5.1.4.1.1.481.3") + element(0x0003, "UI", "1.2.3.4") +
                     element(0x0010, "UI", "1.2.840.10008.1.2");
  std::string len;
  iotest::putValue<uint32_t>(len, uint32_t(meta.size()), false);
  const std::string bytes = std::string(128, '\0') + "DICM" + element(0x0000, "UL", len) + meta + iotest::readAll(path);
  TempDir tmp;
  iotest::writeBytes(tmp.file("with_meta.dcm"), bytes);
  EXPECT_EQ(formatContours(readRtStruct(tmp.file("with_meta.dcm"), "", nullptr)),
            formatContours(readRtStruct(path, "", nullptr)));
}

TEST(ContourRtStruct, PointRoiIsSkippedWithANote) {
  REQUIRE_RTSTRUCT(path);
  std::vector<std::string> notes;
  size_t skipped = 0;
  try {
    readRtStruct(path, "2", &notes, &skipped);
    ADD_FAILURE() << "a POINT-only ROI has no contours";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no CLOSED_PLANAR contours"), std::string::npos) << e.what();
  }
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("skipped: type POINT"), std::string::npos) << notes[0];
}

TEST(ContourRtStruct, UnknownRoiListsTheAvailableOnes) {
  REQUIRE_RTSTRUCT(path);
  try {
    readRtStruct(path, "liver", nullptr);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no ROI 'liver'"), std::string::npos) << m;
    EXPECT_NE(m.find("'patient'"), std::string::npos) << m;
  }
  EXPECT_THROW(readRtStruct("/nonexistent.dcm", "", nullptr), InputError);
}

// --- the stages through the driver ------------------------------------------------------------

namespace {
voxlab::driver::CsvTable runStages(const TempDir& tmp, const std::string& datasets, int* rc) {
  const std::string cfg = tmp.file("c.yaml");
  std::ofstream(cfg) << "experiment: test/contour_io\ndatasets:\n" << datasets << "steps: []\nrepeats: 1\nwarmups: 0\n";
  std::vector<std::string> args = {"voxlab", "run", cfg, "--no-progress", "--out", tmp.file("out")};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream o, e;
  *rc = voxlab::driver::cliMain(int(argv.size()), argv.data(), o, e);
  return voxlab::driver::readCsv(tmp.file("out/runs.csv"));
}
}  // namespace

TEST(ContourStages, FileCountsAndValidates) {
  TempDir tmp;
  writeContourFile(oneSlice({circle(0, 0, 5, 12, "c"), circle(0, 0, 2, 6, "h", false)}), tmp.file("ok.contours"));
  iotest::writeBytes(tmp.file("eight.contours"),
                     std::string(kHeader) + "slice 1\ncontour eight\n0 0\n1 1\n1 0\n0 1\nend\n");
  int rc = -1;
  auto t = runStages(tmp,
                     "  ok: {stage: contour.file, params: {path: " + tmp.file("ok.contours") +
                         "}}\n"
                         "  bad: {stage: contour.file, params: {path: " +
                         tmp.file("eight.contours") +
                         "}}\n"
                         "  unchecked: {stage: contour.file, params: {path: " +
                         tmp.file("eight.contours") + ", validate: false}}\n",
                     &rc);
  EXPECT_EQ(rc, 1);  // the bad point failed
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.cell(0, "status"), "ok");
  EXPECT_EQ(t.cell(0, "source.slices"), "1");
  EXPECT_EQ(t.cell(0, "source.contours"), "2");
  EXPECT_EQ(t.cell(0, "source.points"), "18");
  EXPECT_EQ(t.cell(1, "status"), "failed");
  EXPECT_NE(t.cell(1, "message").find("slice 0 (z = 1): contour 0 'eight' crosses itself"), std::string::npos)
      << t.cell(1, "message");
  EXPECT_EQ(t.cell(2, "status"), "ok");
  EXPECT_EQ(t.cell(2, "source.points"), "4");
}

TEST(ContourStages, RtStructWarnsAboutSkippedRois) {
  REQUIRE_RTSTRUCT(path);
  TempDir tmp;
  int rc = -1;
  auto t = runStages(tmp, "  rt: {stage: contour.rtstruct, params: {path: " + path + "}}\n", &rc);
  EXPECT_EQ(rc, 0);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.cell(0, "source.slices"), "3");
  EXPECT_EQ(t.cell(0, "source.contours"), "3");
  EXPECT_EQ(t.cell(0, "source.points"), "14");
  EXPECT_EQ(t.cell(0, "source.skipped_items"), "0");
  EXPECT_NE(t.cell(0, "message").find("ROI 2 'Isocenter 1': skipped"), std::string::npos);
}
