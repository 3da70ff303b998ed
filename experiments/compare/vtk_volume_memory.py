#!/usr/bin/env python3
"""Peak memory of VTK's CPU vtkFixedPointVolumeRayCastMapper on a 512^3 float volume, for the
side-by-side with vr.fast (configs/bench/vr_fast_512.yaml): the same samples (the hydrogen
orbital voxlab writes, read from its gzip NRRD), the thesis's hydrogen transfer function scaled
to 0..1 data (white alpha .15 on [50, 100)/255, red .15 on [100, 200]/255, blue .8 above),
Phong shading, trilinear interpolation, sample distance 1, one 512 x 512 frame offscreen.

    build/bin/voxlab run configs/bench/vr_fast_512_volume.yaml --out /tmp/vr512   # writes the NRRD
    /tmp/vtkvenv/bin/python experiments/compare/vtk_volume_memory.py /tmp/vr512/volumes/p0000_h_field.nrrd

Prints the process's peak RSS (getrusage, as /usr/bin/time -v reports it) after importing VTK,
after loading the samples (held once: the VTK array wraps the numpy buffer) and after the
first render (gradients, encoded normals and the space-leaping volume are built there), and
the first render's time.
"""
import argparse
import resource
import time
import zlib

import numpy as np
import vtk
from vtk.util import numpy_support

from vtk_volume import shaded_property  # the same shading as the CThead side-by-side


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def read_nrrd(path):
    """The samples, decompressed straight into their array (the volume held once, no copies)."""
    with open(path, "rb") as f:
        head = b""
        while not head.endswith(b"\n\n"):
            head += f.read(1)
        fields = {}
        for line in head.decode().splitlines()[1:]:
            if ":" in line and not line.startswith("#"):
                k, v = line.split(":", 1)
                fields[k.strip()] = v.strip()
        assert fields["type"] == "float" and fields["endian"] == "little", fields
        sizes = [int(s) for s in fields["sizes"].split()]
        out = np.empty(sizes[0] * sizes[1] * sizes[2], dtype="<f4")
        view = memoryview(out).cast("B")
        if fields["encoding"] == "gzip":
            z = zlib.decompressobj(16 + zlib.MAX_WBITS)
            pos = 0
            while True:
                chunk = f.read(1 << 22)
                if not chunk:
                    break
                piece = z.decompress(chunk)
                view[pos:pos + len(piece)] = piece
                pos += len(piece)
            piece = z.flush()
            view[pos:pos + len(piece)] = piece
            pos += len(piece)
        else:
            pos = f.readinto(view)
        assert pos == len(view), (pos, len(view))
    return out.reshape(sizes[2], sizes[1], sizes[0]), sizes


def hydrogen_property():
    s, eps = 1.0 / 255.0, 1e-6
    opacity = vtk.vtkPiecewiseFunction()
    colour = vtk.vtkColorTransferFunction()
    for lo, hi, rgb, a in ((50 * s, 100 * s, (1, 1, 1), 0.15), (100 * s, 200 * s, (1, 0, 0), 0.15),
                           (200 * s + eps, 1.0, (0, 0, 1), 0.8)):
        opacity.AddPoint(lo - eps, 0.0)
        opacity.AddPoint(lo, a)
        opacity.AddPoint(hi - eps, a)
        colour.AddRGBPoint(lo, *rgb)
        colour.AddRGBPoint(hi - eps, *rgb)
    opacity.AddPoint(1.0, 0.8)
    return shaded_property(opacity, colour)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("nrrd")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    after_import = peak_mb()
    vol, sizes = read_nrrd(a.nrrd)
    img = vtk.vtkImageData()
    img.SetDimensions(*sizes)
    img.SetSpacing(1, 1, 1)
    arr = numpy_support.numpy_to_vtk(vol.ravel(), deep=False, array_type=vtk.VTK_FLOAT)
    img.GetPointData().SetScalars(arr)
    after_load = peak_mb()
    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputData(img)
    mapper.SetNumberOfThreads(a.threads)
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(1.0)
    mapper.SetInteractiveSampleDistance(1.0)
    mapper.SetImageSampleDistance(1.0)
    mapper.SetMinimumImageSampleDistance(1.0)
    mapper.SetMaximumImageSampleDistance(1.0)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(hydrogen_property())
    ren = vtk.vtkRenderer()
    ren.AddVolume(volume)
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(a.size, a.size)
    win.AddRenderer(ren)
    ren.ResetCamera()
    t = time.perf_counter()
    win.Render()
    first_ms = (time.perf_counter() - t) * 1e3
    print("vtk %s: dims %s, peak RSS after import %.0f MB, after load %.0f MB, after first render %.0f MB; "
          "first render %.0f ms" % (vtk.vtkVersion.GetVTKVersion(), "x".join(map(str, sizes)), after_import,
                                    after_load, peak_mb(), first_ms))


if __name__ == "__main__":
    main()
