// contour.file and contour.rtstruct: contour-stack sources (the input of chapter 6's
// reconstruction), each checked against the thesis's input requirement (§6.9) by default.
#include "core/contours.h"
#include "contour/contour_io.h"
#include "contour/rtstruct.h"
#include "contour/rtstruct_rois.h"
#include "core/counters.h"
#include "core/error.h"
#include "core/stage.h"

namespace voxlab {
namespace {

const CounterTable<ContourStack>& stackCounters() {
  using S = const ContourStack&;
  static const CounterTable<ContourStack> t = {
      {"slices", "slices (distinct z) in the stack", [](S s) { return double(s.slices.size()); }},
      {"contours", "contours over all slices", [](S s) { return double(s.numContours()); }},
      {"points", "contour points over all slices (a repeated closing point not counted)",
       [](S s) { return double(s.numPoints()); }}};
  return t;
}

ParamSpec validateParam() {
  return pBool("validate", true,
               "check the thesis's input requirement (§6.9): closed contours, at least 3 distinct points, non-zero "
               "area, no self-crossing and no two contours of a slice crossing (touching and keyholes are accepted)");
}

void reportStack(StageContext& ctx, ContourStack stack) {
  if (ctx.params().getBool("validate")) contour::validateContours(stack);
  stackCounters().report(ctx, stack);
  ctx.outputContours("contours", std::move(stack));
}

class ContourFileSource : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "contour.file";
    i.doc =
        "Contour stack from a plain text file (format 'voxlab-contours 1': slices 'slice <z>', contours "
        "'contour [open] [<label>]' ... 'end', one 'x y' point per line; see the README). Any slice order, "
        "orientation and start point; a repeated closing point is dropped; equal z merge. Syntax errors are "
        "located file:line:col.";
    i.thesis = "§6.7, §6.9";
    i.params = {pRequiredFile("path", "contour file, e.g. ../shared/data/contours/sphere.contours"), validateParam()};
    i.outputs = {{"contours", DataKind::Contours, false, "the slices sorted by z"}};
    i.counters = stackCounters().columns();
    return i;
  }
  void run(StageContext& ctx) override { reportStack(ctx, contour::readContourFile(ctx.params().getString("path"))); }
};
VOXLAB_REGISTER_STAGE(ContourFileSource);

class RtStructSource : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "contour.rtstruct";
    i.doc =
        "Contour stack from a DICOM RT Structure Set (DCMTK; with or without a file meta header): the "
        "CLOSED_PLANAR contours of one ROI, x and y in mm, each contour's slice z from its (planar) points; a "
        "repeated closing point is dropped. POINT and OPEN_PLANAR items are skipped with a warning. An ROI without "
        "CLOSED_PLANAR contours (e.g. an empty one) is an error when named, and passed over with a warning when "
        "the ROI is chosen automatically. Contour Data is parsed from its decimal strings in one pass (a 52,000-point "
        "ROI loads in tens of ms); a value that is not a finite number is an error naming its item and position.";
    i.thesis = "§6.7, §6.9";
    i.params = {pRequiredFile("path", "RT Structure Set file, e.g. ../shared/data/contours/rtstruct_small.dcm"),
                pString("roi", "", "ROI number or name; empty = the first ROI with CLOSED_PLANAR contours"),
                validateParam()};
    i.outputs = {{"contours", DataKind::Contours, false, "the ROI's slices sorted by z (mm)"}};
    i.counters = stackCounters().columns();
    counters().appendTo(i.counters);
    i.probe = [](const Params& p) -> std::map<std::string, std::string> {
      contour::checkRtStructRoi(p.getString("path"), p.getString("roi"));  // voxlab check: the file and its ROI
      return {};
    };
    return i;
  }
  struct Report {
    size_t skipped_items = 0;
  };
  static const CounterTable<Report>& counters() {
    static const CounterTable<Report> t = {{"skipped_items",
                                            "contour items of the chosen ROI that are not CLOSED_PLANAR (skipped)",
                                            &Report::skipped_items}};
    return t;
  }
  void run(StageContext& ctx) override {
    std::vector<std::string> notes;
    Report rep;
    ContourStack s = contour::readRtStruct(ctx.params().getString("path"), ctx.params().getString("roi"), &notes,
                                           &rep.skipped_items);
    for (const auto& n : notes) ctx.warn(n);
    counters().report(ctx, rep);
    reportStack(ctx, std::move(s));
  }
};
VOXLAB_REGISTER_STAGE(RtStructSource);

}  // namespace
}  // namespace voxlab
