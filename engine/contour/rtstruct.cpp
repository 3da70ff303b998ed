#include "contour/rtstruct.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>
#include <fmt/format.h>

#include "core/error.h"

namespace voxlab::contour {
namespace {

std::string str(DcmItem* item, const DcmTagKey& tag) {
  OFString s;
  if (item->findAndGetOFString(tag, s).good()) return std::string(s.c_str());
  return {};
}

struct Roi {
  std::string number, name;
};

bool isNumber(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

bool sameNumber(const std::string& a, const std::string& b) {
  return isNumber(a) && isNumber(b) && std::strtoll(a.c_str(), nullptr, 10) == std::strtoll(b.c_str(), nullptr, 10);
}

/// Contour Data as numbers. A DS value (the VR of Contour Data) is parsed from the element's
/// whole backslash-separated string in one pass with std::from_chars: DCMTK's getVM() and
/// getFloat64(v, pos) each rescan the string up to value `pos`, quadratic in the points of a
/// contour (seconds for a 50,000-point ROI). Other encodings (a binary VR in a hostile file) go
/// through DCMTK per value. Throws InputError naming the first value that is not a finite number.
std::vector<double> contourValues(DcmElement* data, const std::string& where) {
  std::vector<double> out;
  char* text = nullptr;
  Uint32 len = 0;
  if (data->ident() == EVR_DS && data->getString(text, len).good()) {
    if (!text) return out;
    const char* p = text;
    const char* const end = text + len;
    while (p <= end) {
      const char* q = static_cast<const char*>(std::memchr(p, '\\', size_t(end - p)));
      if (!q) q = end;
      // One value: surrounding spaces allowed (DS pads), one leading '+' allowed.
      const char* a = p;
      const char* b = q;
      while (a < b && (*a == ' ' || *a == '\0')) ++a;
      while (b > a && (b[-1] == ' ' || b[-1] == '\0')) --b;
      if (a < b && *a == '+' && b - a > 1 && a[1] != '-' && a[1] != '+') ++a;
      double v = 0;
      const auto r = std::from_chars(a, b, v);
      if (a == b || r.ec != std::errc() || r.ptr != b || !std::isfinite(v)) {
        if (q == end && a == b && out.empty() && p == text) return out;  // an empty element: no values
        throw InputError(fmt::format("{}: Contour Data value {} is not a number", where, out.size() + 1));
      }
      out.push_back(v);
      if (q == end) break;
      p = q + 1;
    }
    return out;
  }
  const unsigned long vm = data->getVM();
  out.reserve(vm);
  for (unsigned long k = 0; k < vm; ++k) {
    Float64 v = 0;
    if (data->getFloat64(v, k).bad() || !std::isfinite(v))
      throw InputError(fmt::format("{}: Contour Data value {} is not a number", where, k + 1));
    out.push_back(v);
  }
  return out;
}

}  // namespace

ContourStack readRtStruct(const std::string& path, const std::string& roi, std::vector<std::string>* notes) {
  return readRtStruct(path, roi, notes, nullptr);
}

ContourStack readRtStruct(const std::string& path, const std::string& roi, std::vector<std::string>* notes,
                          size_t* skipped_items) {
  if (!dcmDataDict.isDictionaryLoaded())
    throw InputError(path + ": the DICOM data dictionary is not loaded (DCMTK looks for " DCM_DICT_DEFAULT_PATH
                            "; set DCMDICTPATH or install libdcmtk17)");
  DcmFileFormat file;
  // ERM_autoDetect: a file with a meta header ("DICM" preamble) or a bare dataset.
  OFCondition st = file.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength, ERM_autoDetect);
  if (st.bad()) throw InputError(path + ": cannot read DICOM file: " + st.text());
  DcmDataset* ds = file.getDataset();
  const std::string modality = str(ds, DCM_Modality);
  if (!modality.empty() && modality != "RTSTRUCT")
    throw InputError(path + ": expected an RT Structure Set (Modality RTSTRUCT), found Modality " + modality);

  // Structure Set ROI Sequence: number and name of each ROI.
  std::vector<Roi> rois;
  DcmSequenceOfItems* seq = nullptr;
  if (ds->findAndGetSequence(DCM_StructureSetROISequence, seq).good() && seq)
    for (unsigned long i = 0; i < seq->card(); ++i) {
      DcmItem* it = seq->getItem(i);
      rois.push_back({str(it, DCM_ROINumber), str(it, DCM_ROIName)});
    }
  // ROI Contour Sequence: the contour items per referenced ROI number.
  DcmSequenceOfItems* rcs = nullptr;
  ds->findAndGetSequence(DCM_ROIContourSequence, rcs);
  if (rois.empty() || !rcs)
    throw InputError(path + ": no Structure Set ROI Sequence / ROI Contour Sequence (not an RT Structure Set?)");
  auto contoursOf = [&](const std::string& number) -> DcmSequenceOfItems* {
    for (unsigned long i = 0; i < rcs->card(); ++i) {
      DcmItem* it = rcs->getItem(i);
      if (sameNumber(str(it, DCM_ReferencedROINumber), number)) {
        DcmSequenceOfItems* cs = nullptr;
        if (it->findAndGetSequence(DCM_ContourSequence, cs).good()) return cs;
        return nullptr;
      }
    }
    return nullptr;
  };
  auto countType = [&](DcmSequenceOfItems* cs, const std::string& type) {
    size_t n = 0;
    if (cs)
      for (unsigned long i = 0; i < cs->card(); ++i) n += str(cs->getItem(i), DCM_ContourGeometricType) == type;
    return n;
  };
  auto label = [](const Roi& r) { return fmt::format("ROI {} '{}'", r.number, r.name); };

  const Roi* chosen = nullptr;
  if (roi.empty()) {
    for (const auto& r : rois) {
      if (countType(contoursOf(r.number), "CLOSED_PLANAR") > 0) {
        if (!chosen) chosen = &r;
      } else if (notes) {
        DcmSequenceOfItems* cs = contoursOf(r.number);
        notes->push_back(
            fmt::format("{}: skipped, no CLOSED_PLANAR contours ({} POINT, {} OPEN_PLANAR, {} items in all)", label(r),
                        countType(cs, "POINT"), countType(cs, "OPEN_PLANAR"), cs ? cs->card() : 0));
      }
    }
    if (!chosen) throw InputError(path + ": no ROI has CLOSED_PLANAR contours");
  } else {
    for (const auto& r : rois)
      if (sameNumber(r.number, roi)) chosen = &r;
    if (!chosen)
      for (const auto& r : rois)
        if (r.name == roi) chosen = &r;
    if (!chosen) {
      std::string avail;
      for (const auto& r : rois) avail += (avail.empty() ? "" : ", ") + fmt::format("{} '{}'", r.number, r.name);
      throw InputError(path + ": no ROI '" + roi + "' (by number or name); available: " + avail);
    }
  }

  ContourStack stack;
  stack.name = chosen->name;
  DcmSequenceOfItems* cs = contoursOf(chosen->number);
  size_t skipped = 0;
  const unsigned long n = cs ? cs->card() : 0;
  for (unsigned long i = 0; i < n; ++i) {
    DcmItem* it = cs->getItem(i);
    const std::string type = str(it, DCM_ContourGeometricType);
    const std::string where = fmt::format("{}: {} contour item {}", path, label(*chosen), i + 1);
    if (type != "CLOSED_PLANAR") {
      ++skipped;
      if (notes)
        notes->push_back(
            fmt::format("{} skipped: type {} (only CLOSED_PLANAR is read)", where, type.empty() ? "(none)" : type));
      continue;
    }
    DcmElement* data = nullptr;
    if (it->findAndGetElement(DCM_ContourData, data).bad() || !data) throw InputError(where + ": no Contour Data");
    const std::vector<double> values = contourValues(data, where);
    const size_t vm = values.size();
    if (vm % 3 != 0 || vm == 0)
      throw InputError(fmt::format("{}: expected Contour Data as x\\y\\z triples, found {} values", where, vm));
    std::string npts = str(it, DCM_NumberOfContourPoints);
    if (!npts.empty() && isNumber(npts) && std::strtoul(npts.c_str(), nullptr, 10) != vm / 3)
      throw InputError(
          fmt::format("{}: Number of Contour Points is {} but Contour Data holds {} points", where, npts, vm / 3));
    Contour c;
    c.name = fmt::format("{} item {}", chosen->name, i + 1);
    double z0 = 0, zmin = INFINITY, zmax = -INFINITY;
    c.points.reserve(vm / 3);
    for (size_t k = 0; k < vm / 3; ++k) {
      const double* v = &values[3 * k];
      if (k == 0) z0 = v[2];
      zmin = std::min(zmin, v[2]);
      zmax = std::max(zmax, v[2]);
      c.points.push_back({v[0], v[1]});
    }
    if (zmax - zmin > 1e-3)
      throw InputError(
          fmt::format("{}: the points are not on one plane z = const (z from {} to {} mm)", where, zmin, zmax));
    auto& p = c.points;
    if (p.size() >= 2 && p.front().x == p.back().x && p.front().y == p.back().y) p.pop_back();
    // Contours of one plane share a slice even when their z strings differ in rounding.
    auto same = std::find_if(stack.slices.begin(), stack.slices.end(),
                             [&](const ContourSlice& s) { return std::abs(s.z - z0) <= 1e-3; });
    if (same != stack.slices.end()) {
      same->contours.push_back(std::move(c));
    } else {
      ContourSlice s;
      s.z = z0;
      s.contours.push_back(std::move(c));
      stack.slices.push_back(std::move(s));
    }
  }
  if (stack.slices.empty())
    throw InputError(fmt::format(
        "{}: {} has no CLOSED_PLANAR contours ({} of its {} contour items skipped: {} POINT, {} OPEN_PLANAR)", path,
        label(*chosen), skipped, n, countType(cs, "POINT"), countType(cs, "OPEN_PLANAR")));
  stack.normalise();
  if (skipped_items) *skipped_items = skipped;
  return stack;
}

}  // namespace voxlab::contour
