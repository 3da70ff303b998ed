#!/usr/bin/env python3
"""Side-by-side: voxlab's shaded front-to-back ray caster against VTK's CPU
vtkFixedPointVolumeRayCastMapper on CThead, 512x512, sample distance 1 voxel.

Setup (once):
    python3 -m venv /tmp/vtkvenv && /tmp/vtkvenv/bin/pip install vtk numpy
    cmake -S . -B build-vrb -G Ninja -DCMAKE_BUILD_TYPE=Release -DVOXLAB_BUILD_TESTS=OFF
    ninja -C build-vrb bench_volren
Run (from the repository root):
    /tmp/vtkvenv/bin/python experiments/compare/vtk_volume.py [--renders 10] [--threads 1 2] [--rounds 3]

What it does
  * VTK: reads the 113 CThead slices (256x256 big-endian uint16, spacing 1,1,2) into a
    vtkImageData, classifies with the piecewise equivalent of voxlab's ctheadTF() (see
    engine/volren/transfer.cpp: CT units mapped linearly -1117..2248 -> 0..3272; skin
    [794.4, 1134.7) colour (1, .79, .6) alpha .12, bone >= 1377.8 white alpha .8; on integer
    data the steps fall between 794|795, 1134|1135 and 1377|1378), shades with ambient .2,
    diffuse .7, specular .3, power 20 and the renderer's default headlight, trilinear
    interpolation, SampleDistance 1 (world units = 1 voxel along the view axis y),
    ScalarOpacityUnitDistance 1 (so no opacity correction at the sample distance),
    AutoAdjustSampleDistances off, ImageSampleDistance 1. Orthographic camera looking along -y
    (voxlab view angles 90,0,0: up = -z, right = +x), zoom 1.5: parallel scale =
    |worldMax - worldMin| / (2 * 1.5). Offscreen render window (EGL on this machine).
    One warm-up render (gradients, tables, space-leaping volume are built there), then
    --renders timed renders per thread count (mapper.SetNumberOfThreads).
  * voxlab: runs build-vrb/bin/bench_volren --benchmark_filter=Compare (levoy_f2b trilinear
    step 1, Phong, epsilon 0 / 0.01 / 0.1, and vr.fast also at VTK's own 255/32767; identical
    camera, TF, image size), both the thesis
    renderer (vr.levoy, `f2b`) and the fast modern one (vr.fast, `fast`: classification,
    normals and empty-space map built once and kept across frames, as VTK keeps its tables),
    reads its times from the JSON output and its images from results/compare/.
  * Times: wall-clock per render (medians), and the CPU time of the same renders (VTK: process
    CPU time over the timed renders / renders; voxlab: Google Benchmark's cpu_time), because
    the machine is shared and wall times under load are inflated.
  * Errors: RMSE / max abs over RGB in [0, 1] (8-bit PNGs). Each renderer is scored against its
    OWN fine-step render, so that the two models' difference is not counted as either one's
    error: voxlab's images against voxlab's referenceRender (trilinear step 0.1, no termination,
    opacity correction), VTK's against a VTK render at SampleDistance 0.1 (opacity corrected by
    ScalarOpacityUnitDistance 1). The cross-model RMSE (each image against the OTHER renderer's
    fine-step render) and the difference of the two fine-step renders themselves are reported
    separately: they measure how far the models differ, not how well either converges.
  Writes results/compare/vtk_f2b.png, vtk_ref_sd0.1.png, diff images and summary.json / .md.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SIZE = 512
ZOOM = 1.5
NX, NY, NZ = 256, 256, 113
SPACING = (1.0, 1.0, 2.0)


def ct_map(t):
    """voxlab CtMapping: thesis CT units -> data values."""
    return 0 + (t - -1117) * (3272 - 0) / (2248 - -1117)


def load_cthead(data_dir):
    vol = np.empty((NZ, NY, NX), dtype=np.uint16)
    for k in range(NZ):
        path = os.path.join(data_dir, "volumes", "cthead", "CThead.%d" % (k + 1))
        vol[k] = np.fromfile(path, dtype=">u2").reshape(NY, NX)
    return vol


def make_image_data(vol):
    img = vtk.vtkImageData()
    img.SetDimensions(NX, NY, NZ)
    img.SetSpacing(*SPACING)
    img.SetOrigin(0, 0, 0)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(vol).ravel(), deep=True,
                                     array_type=vtk.VTK_UNSIGNED_SHORT)
    arr.SetName("ct")
    img.GetPointData().SetScalars(arr)
    return img


def make_property():
    skin_lo, skin_hi, bone_lo = ct_map(-300), ct_map(50), ct_map(300)  # 794.4, 1134.7, 1377.8
    a, b, c = math.ceil(skin_lo), math.ceil(skin_hi), math.ceil(bone_lo)  # first integer inside
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(a - 1, 0.0)
    opacity.AddPoint(a, 0.12)
    opacity.AddPoint(b - 1, 0.12)
    opacity.AddPoint(b, 0.0)
    opacity.AddPoint(c - 1, 0.0)
    opacity.AddPoint(c, 0.8)
    opacity.AddPoint(65535, 0.8)
    colour = vtk.vtkColorTransferFunction()
    colour.AddRGBPoint(0, 1.0, 0.79, 0.6)
    colour.AddRGBPoint(b - 1, 1.0, 0.79, 0.6)
    colour.AddRGBPoint(c, 1.0, 1.0, 1.0)
    colour.AddRGBPoint(65535, 1.0, 1.0, 1.0)
    return shaded_property(opacity, colour)


def shaded_property(opacity, colour):
    """voxlab's Levoy shading in VTK's terms: trilinear, Phong with ambient .2, diffuse .7,
    specular .3, power 20, opacity unit distance 1 (no correction at sample distance 1)."""
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colour)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)
    prop.SetScalarOpacityUnitDistance(1.0)
    return prop


class VtkScene:
    def __init__(self, img, sample_distance=1.0):
        self.mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        self.mapper.SetInputData(img)
        self.mapper.AutoAdjustSampleDistancesOff()
        self.mapper.LockSampleDistanceToInputSpacingOff()
        self.mapper.SetSampleDistance(sample_distance)
        self.mapper.SetInteractiveSampleDistance(sample_distance)
        self.mapper.SetImageSampleDistance(1.0)
        self.mapper.SetMinimumImageSampleDistance(1.0)
        self.mapper.SetMaximumImageSampleDistance(1.0)
        self.mapper.IntermixIntersectingGeometryOff()
        self.volume = vtk.vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(make_property())
        self.ren = vtk.vtkRenderer()
        self.ren.SetBackground(0, 0, 0)
        self.ren.AddVolume(self.volume)
        self.win = vtk.vtkRenderWindow()
        self.win.SetOffScreenRendering(1)
        self.win.SetSize(SIZE, SIZE)
        self.win.SetMultiSamples(0)
        self.win.AddRenderer(self.ren)
        # voxlab Camera::fromAngles(90,0,0, worldMin, worldMax, 512, 512, ortho, zoom 1.5)
        wmax = np.array([(NX - 1) * SPACING[0], (NY - 1) * SPACING[1], (NZ - 1) * SPACING[2]])
        centre = wmax / 2
        diameter = float(np.linalg.norm(wmax))
        cam = self.ren.GetActiveCamera()
        cam.ParallelProjectionOn()
        cam.SetFocalPoint(*centre)
        cam.SetPosition(centre[0], centre[1] + diameter, centre[2])  # forward = -y
        cam.SetViewUp(0, 0, -1)
        cam.SetParallelScale(diameter / (2 * ZOOM))
        cam.SetClippingRange(0.1, 3 * diameter)

    def set_threads(self, n):
        self.mapper.SetNumberOfThreads(n)

    def render(self):
        self.volume.Modified()  # make sure the mapper recasts every frame
        self.win.Render()

    def grab(self):
        w2i = vtk.vtkWindowToImageFilter()
        w2i.SetInput(self.win)
        w2i.SetInputBufferTypeToRGB()
        w2i.ReadFrontBufferOff()
        w2i.Update()
        out = w2i.GetOutput()
        w, h, _ = out.GetDimensions()
        a = numpy_support.vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)
        return np.flipud(a[:, :, :3]).copy()  # VTK rows start at the bottom


def write_png(path, rgb_u8):
    h, w, _ = rgb_u8.shape
    img = vtk.vtkImageData()
    img.SetDimensions(w, h, 1)
    arr = numpy_support.numpy_to_vtk(np.flipud(rgb_u8).reshape(-1, 3).copy(), deep=True,
                                     array_type=vtk.VTK_UNSIGNED_CHAR)
    arr.SetNumberOfComponents(3)
    img.GetPointData().SetScalars(arr)
    wr = vtk.vtkPNGWriter()
    wr.SetFileName(path)
    wr.SetInputData(img)
    wr.Write()


def read_png_rgb(path):
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    out = r.GetOutput()
    w, h, _ = out.GetDimensions()
    a = numpy_support.vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)
    return np.flipud(a[:, :, :3]).copy()


def err(a, ref):
    d = a.astype(np.float64) / 255.0 - ref.astype(np.float64) / 255.0
    return {"rmse": float(np.sqrt(np.mean(d * d))), "max_abs": float(np.abs(d).max())}


def run_voxlab(bench, threads, min_time, outdir, fast_only=False, json_name="bench_volren_compare.json"):
    kinds = "fast" if fast_only else "f2b|setup|fast|fast_noskip|fast_build"
    filt = "Compare/voxlab/(%s)/.*threads:(%s)/" % (kinds, "|".join(str(t) for t in threads))
    env = dict(os.environ, VOXLAB_COMPARE_DIR=outdir)
    out_json = os.path.join(outdir, json_name)
    cmd = [bench, "--benchmark_filter=" + filt, "--benchmark_out_format=json", "--benchmark_out=" + out_json,
           "--benchmark_min_time=%g" % min_time, "--benchmark_counters_tabular=true"]
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, cwd=ROOT, env=env, check=True)
    with open(out_json) as f:
        data = json.load(f)
    if not data.get("benchmarks"):
        raise RuntimeError("no Compare benchmarks ran (filter %s)" % filt)
    rows = {}
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            raise RuntimeError(b["name"] + ": " + b.get("error_message", ""))
        rows[b["name"].replace("/real_time", "")] = b
    return rows, data["context"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--renders", type=int, default=10, help="timed VTK renders per thread count")
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--min-time", type=float, default=5.0, help="voxlab --benchmark_min_time (s)")
    ap.add_argument("--data", default=os.environ.get("VOXLAB_SHARED_DATA", os.path.join(ROOT, "..", "shared", "data")))
    ap.add_argument("--bench", default=os.path.join(ROOT, "build-vrb", "bin", "bench_volren"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "compare"))
    ap.add_argument("--skip-voxlab", action="store_true", help="reuse images, time VTK only")
    ap.add_argument("--rounds", type=int, default=1,
                    help="alternate VTK and voxlab this many times (rounds after the first time VTK and vr.fast only); "
                         "times are medians over the rounds, ratios the median of the per-round ratios")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    vol = load_cthead(args.data)
    img = make_image_data(vol)
    print("CThead", vol.shape, "range", int(vol.min()), int(vol.max()), flush=True)

    # --- VTK and voxlab timings, alternating for --rounds rounds ------------------------------
    scene = VtkScene(img, 1.0)
    rounds_vtk, rounds_vox = [], []
    vox_rows, context = ({}, {})
    for rnd in range(args.rounds):
        vtk_rows = {}
        for n in args.threads:
            scene.set_threads(n)
            t0 = time.perf_counter()
            scene.render()
            first = time.perf_counter() - t0
            times = []
            c0 = time.process_time()
            for _ in range(args.renders):
                t0 = time.perf_counter()
                scene.render()
                times.append(time.perf_counter() - t0)
            cpu = (time.process_time() - c0) / args.renders
            vtk_rows[n] = {"first_render_s": first, "mean_s": float(np.mean(times)), "cpu_s": cpu,
                           "load_avg": os.getloadavg()[0],
                           "median_s": float(np.median(times)), "min_s": float(np.min(times)),
                           "mapper_time_to_draw_s": scene.mapper.GetTimeToDraw(), "renders": args.renders}
            print("round %d VTK threads:%d first %.3f s, median %.3f s, min %.3f s, cpu %.3f s (load %.1f)" %
                  (rnd, n, first, vtk_rows[n]["median_s"], vtk_rows[n]["min_s"], cpu, vtk_rows[n]["load_avg"]),
                  flush=True)
        rounds_vtk.append(vtk_rows)
        if not args.skip_voxlab:
            rows, ctx = run_voxlab(args.bench, args.threads, args.min_time, args.out, fast_only=rnd > 0,
                                   json_name="bench_volren_compare.json" if rnd == 0 else
                                   "bench_volren_compare_round%d.json" % rnd)
            if rnd == 0:
                vox_rows, context = rows, ctx
            rounds_vox.append(rows)
    # medians over the rounds
    vtk_rows = {}
    for n in args.threads:
        per = [r[n] for r in rounds_vtk]
        vtk_rows[n] = dict(per[0])
        for k in ("median_s", "cpu_s", "load_avg", "min_s", "mean_s"):
            vtk_rows[n][k] = float(np.median([p[k] for p in per]))
        vtk_rows[n]["rounds"] = [{"median_s": p["median_s"], "cpu_s": p["cpu_s"], "load_avg": p["load_avg"]} for p in per]
    for name in list(vox_rows):
        per = [r[name] for r in rounds_vox if name in r]
        if len(per) > 1:
            vox_rows[name] = dict(vox_rows[name])
            vox_rows[name]["real_time"] = float(np.median([p["real_time"] for p in per]))
            vox_rows[name]["cpu_time"] = float(np.median([p["cpu_time"] for p in per]))
            vox_rows[name]["rounds_real_time"] = [p["real_time"] for p in per]
    # paired per-round ratios (VTK wall / voxlab wall in the same round)
    paired = {}
    for name in vox_rows:
        rs = []
        for rv, rx in zip(rounds_vtk, rounds_vox):
            n = int(name.rsplit("threads:", 1)[1])
            if name in rx and n in rv:
                rs.append(rv[n]["median_s"] * 1e3 / rx[name]["real_time"])
        if len(rs) > 1:
            paired[name] = {"median": float(np.median(rs)), "min": float(np.min(rs)), "max": float(np.max(rs)), "rounds": rs}
    vtk_img = scene.grab()
    write_png(os.path.join(args.out, "vtk_f2b.png"), vtk_img)

    ref_scene = VtkScene(img, 0.1)
    ref_scene.render()
    vtk_ref = ref_scene.grab()
    write_png(os.path.join(args.out, "vtk_ref_sd0.1.png"), vtk_ref)

    ref = read_png_rgb(os.path.join(args.out, "reference.png"))
    summary = {"size": SIZE, "zoom": ZOOM, "vtk_version": vtk.vtkVersion.GetVTKVersion(),
               "render_window": scene.win.GetClassName(), "vtk": vtk_rows, "voxlab": {},
               "errors_vs_own_reference": {}, "errors_cross_model": {},
               "errors_vs_voxlab_reference": {}, "bench_context": context, "rounds": args.rounds,
               "paired_ratios": paired}
    own, cross = summary["errors_vs_own_reference"], summary["errors_cross_model"]
    own["vtk_f2b"] = err(vtk_img, vtk_ref)
    cross["vtk_f2b"] = err(vtk_img, ref)
    summary["reference_difference"] = err(vtk_ref, ref)  # the two models' fine-step renders
    summary["errors_vs_voxlab_reference"]["vtk_f2b"] = err(vtk_img, ref)
    summary["errors_vs_voxlab_reference"]["vtk_ref_sd0.1"] = err(vtk_ref, ref)
    summary["vtk_error_vs_vtk_sd0.1"] = err(vtk_img, vtk_ref)
    # pixel alignment check: best integer shift of the VTK image against the reference
    best = None
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            e = err(np.roll(np.roll(vtk_img, dy, 0), dx, 1), ref)["rmse"]
            if best is None or e < best[0]:
                best = (e, dx, dy)
    summary["vtk_best_shift"] = {"rmse": best[0], "dx": best[1], "dy": best[2]}
    for eps in ("0", "vtk", "0.01", "0.1"):
        for stem, key in (("voxlab_f2b_eps", "voxlab_eps"), ("voxlab_fast_eps", "voxlab_fast_eps")):
            path = os.path.join(args.out, stem + eps + ".png")
            if not os.path.exists(path):
                continue
            im = read_png_rgb(path)
            summary["errors_vs_voxlab_reference"][key + eps] = own[key + eps] = err(im, ref)
            cross[key + eps] = err(im, vtk_ref)
    for name, b in vox_rows.items():
        summary["voxlab"][name] = {"real_time_ms": b["real_time"], "cpu_time_ms": b["cpu_time"],
                                   "rounds_real_time_ms": b.get("rounds_real_time"),
                                   "iterations": b["iterations"],
                                   "rmse_float": b.get("rmse"), "samples": b.get("samples"),
                                   "skipped": b.get("skipped"), "levoy_maxdiff": b.get("levoy_maxdiff"),
                                   "terminated": b.get("terminated")}
    # diff images (x4) for inspection
    for name, a in (("vtk", vtk_img),):
        d = np.clip(np.abs(a.astype(np.int32) - ref.astype(np.int32)) * 4, 0, 255).astype(np.uint8)
        write_png(os.path.join(args.out, "diff_x4_%s_vs_reference.png" % name), d)

    # --- ratios ---------------------------------------------------------------------------
    lines = ["| renderer | threads | wall ms / render | VTK / voxlab (wall) | paired VTK / voxlab per round (median, min-max) "
             "| CPU ms / render | VTK / voxlab (CPU) | RMSE vs its own step/10 render | cross-model RMSE (vs the other's step/10 render) |",
             "|---|---|---|---|---|---|---|---|---|"]
    errs = own
    summary["ratios"] = {}
    summary["cpu_ratios"] = {}
    for n in args.threads:
        vt = vtk_rows[n]["median_s"] * 1e3
        vc = vtk_rows[n]["cpu_s"] * 1e3
        lines.append("| VTK fixed-point (median of %d; load %.1f) | %d | %.1f | 1.00 | | %.1f | 1.00 | %.4f | %.4f |" %
                     (args.renders, vtk_rows[n]["load_avg"], n, vt, vc, errs["vtk_f2b"]["rmse"], cross["vtk_f2b"]["rmse"]))
        for kind, label in (("f2b/trilinear", "voxlab vr.levoy f2b"), ("fast", "voxlab vr.fast")):
            for eps in ("0", "vtk", "0.01", "0.1"):  # vtk: VTK's own termination, 255/32767
                key = "Compare/voxlab/%s/eps:%s/threads:%d" % (kind, eps, n)
                if key not in summary["voxlab"]:
                    continue
                t = summary["voxlab"][key]["real_time_ms"]
                c = summary["voxlab"][key]["cpu_time_ms"]
                summary["ratios"][key] = vt / t
                summary["cpu_ratios"][key] = vc / c
                ek = ("voxlab_eps" if kind != "fast" else "voxlab_fast_eps") + eps
                e = errs.get(ek, {}).get("rmse", float("nan"))
                xe = cross.get(ek, {}).get("rmse", float("nan"))
                pr = paired.get(key)
                prs = "%.2f (%.2f-%.2f)" % (pr["median"], pr["min"], pr["max"]) if pr else ""
                if n == 1:
                    cs, crs = "%.1f" % c, "%.2f" % (vc / c)
                else:  # Google Benchmark's CPU time is the main thread's only
                    cs, crs = "n/a", "n/a"
                lines.append("| %s eps %s | %d | %.1f | %.2f | %s | %s | %s | %.4f | %.4f |" %
                             (label, "255/32767 (VTK's)" if eps == "vtk" else eps, n, t, vt / t, prs, cs, crs, e, xe))
        for key, label in (("Compare/voxlab/fast_noskip/eps:0.01/threads:%d" % n, "(vr.fast eps 0.01 without empty-space skipping)"),
                           ("Compare/voxlab/setup/threads:%d" % n, "(vr.levoy per-frame toFloat+classify, included above)"),
                           ("Compare/voxlab/fast_build/threads:%d" % n, "(vr.fast build, once per volume + TF; not per frame)")):
            if key in summary["voxlab"]:
                cs = "%.1f" % summary["voxlab"][key]["cpu_time_ms"] if n == 1 else "n/a"
                lines.append("| %s | %d | %.1f | | | %s | | | |" % (label, n, summary["voxlab"][key]["real_time_ms"], cs))
    lines.append("")
    lines.append("The two step/10 renders differ by RMSE %.4f (max %.4f): the models' own difference (classification, "
                 "shading, opacity), which every cross-model RMSE includes." %
                 (summary["reference_difference"]["rmse"], summary["reference_difference"]["max_abs"]))
    md = "\n".join(lines)
    summary["table_md"] = md
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write(md + "\n")
    print(md)
    print("VTK vs its own SampleDistance 0.1 render: rmse %.4f" % summary["vtk_error_vs_vtk_sd0.1"]["rmse"])
    print("VTK best integer shift vs reference:", summary["vtk_best_shift"])
    print("render window:", summary["render_window"])


if __name__ == "__main__":
    sys.exit(main())
